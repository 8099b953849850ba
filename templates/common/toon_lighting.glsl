// ---- toonc shading library: one light (templates/common/toon_lighting.glsl) ----
// The toon model of docs/shading-model.md. Vectors are view space: N the surface normal, V
// toward the camera, L toward the light, all unit length.

// Light multiplier for diffuse intensity d = clamp(N.L, 0, 1): shade_color in the unlit band,
// white (or the band's color) in the lit ones{{#maps_shade}}; the shade map's `shade_tint` multiplies
// every tone below the top band{{/maps_shade}}.
vec3 toon_band_tone(float d{{#maps_shade}}, vec3 shade_tint{{/maps_shade}}) {
{{#diffuse_step}}
{{#diffuse_feather}}
	float lit = toon_feathered_step(band_threshold, toon_feather_width(band_feather_px, d), d);
{{/diffuse_feather}}
{{^diffuse_feather}}
	float lit = toon_hard_step(band_threshold, d);
{{/diffuse_feather}}
{{/diffuse_step}}
{{#diffuse_curve}}
	// The band curve, sampled clamped at texel centres.
	float curve = toon_sample_band_curve(d);
{{#diffuse_curve_log2_remap}}
	// The study's remap: log2(1 + c) gives low values a stronger effect.
	float lit = clamp(log2(1.0 + curve), 0.0, 1.0);
{{/diffuse_curve_log2_remap}}
{{^diffuse_curve_log2_remap}}
	float lit = clamp(curve, 0.0, 1.0);
{{/diffuse_curve_log2_remap}}
{{/diffuse_curve}}
{{#diffuse_graded}}
	// Graded shape: the lit band keeps the Lambert gradient.
	lit *= d;
{{/diffuse_graded}}
{{^diffuse_bands}}
	return mix(shade_color{{#maps_shade}} * shade_tint{{/maps_shade}}, vec3(1.0, 1.0, 1.0), lit);
{{/diffuse_bands}}
{{#diffuse_bands}}
{{#diffuse_feather}}
	float w = toon_feather_width(band_feather_px, d);
{{/diffuse_feather}}
	vec3 tone = shade_color{{#maps_shade}} * shade_tint{{/maps_shade}};
{{band_mix_lines}}
	return tone;
{{/diffuse_bands}}
}

{{#specular}}
// Toon Blinn-Phong highlight color (before the light's radiance), on the lit side only.
vec3 toon_specular(vec3 N, vec3 V, vec3 L, float d) {
	vec3 H = toon_safe_normalize(V + L);
	float n_dot_h = clamp(dot(N, H), 0.0, 1.0);
	// The exponent never reaches 0, so pow never sees 0^0 when gloss is 0.
	float blinn_phong = pow(n_dot_h, max(specular_gloss * specular_gloss, 0.001)) * (1.0 - step(d, 0.0));
{{#specular_feather}}
	float highlight = toon_feathered_step(specular_threshold, toon_feather_width(specular_feather_px, blinn_phong), blinn_phong);
{{/specular_feather}}
{{^specular_feather}}
	float highlight = toon_hard_step(specular_threshold, blinn_phong);
{{/specular_feather}}
	return highlight * specular_strength * specular_color;
}

{{/specular}}
{{#rim}}
// Rim light color (before the light's radiance): bright where the surface turns away from the
// camera, masked by N.L so the rim sits on the lit side (the study's rim).
vec3 toon_rim(vec3 N, vec3 V, float n_dot_l) {
	float facing_away = clamp(1.0 - clamp(dot(V, N), 0.0, 1.0) + rim_lift, 0.0, 1.0);
	float rim = facing_away * pow(clamp(n_dot_l, 0.0, 1.0), max(1.0 - rim_spread, 0.001));
{{#rim_feather}}
	float lit = toon_feathered_step(1.0 - rim_threshold, toon_feather_width(rim_feather_px, rim), rim);
{{/rim_feather}}
{{^rim_feather}}
	float lit = toon_hard_step(1.0 - rim_threshold, rim);
{{/rim_feather}}
{{#rim_graded}}
	lit *= rim;
{{/rim_graded}}
	return lit * rim_strength * rim_color;
}

{{/rim}}
{{^lights_accumulate}}
// Adds one light's toon diffuse and specular. `radiance` is the light's color times its
// distance attenuation{{#shadow}}; `shadow` is the received-shadow factor (1 = unshadowed){{/shadow}}{{#maps_lighting}};
// `surface` what the maps steer (templates/common/toon_surface.glsl){{/maps_lighting}}.
void toon_light(vec3 N, vec3 V, vec3 L, vec3 radiance{{#shadow}}, float shadow{{/shadow}}{{#maps_lighting}}, ToonSurface surface{{/maps_lighting}}, inout vec3 diffuse{{#specular}}, inout vec3 specular{{/specular}}) {
{{#controls_shading_shift}}
	// The painted shading shift moves N.L before banding, so everything below follows it.
	float n_dot_l = dot(N, L) + surface.shading_shift;
{{/controls_shading_shift}}
{{^controls_shading_shift}}
	float n_dot_l = dot(N, L);
{{/controls_shading_shift}}
	float d = clamp(n_dot_l, 0.0, 1.0);
{{#shadows_fold}}
	// Shadows folded in before banding: shadow edges become cel edges too.
	d *= shadow;
{{/shadows_fold}}
	vec3 tone = toon_band_tone(d{{#maps_shade}}, surface.shade_tint{{/maps_shade}});
{{#rim}}
	tone += toon_rim(N, V, n_dot_l){{#controls_rim_mask}} * surface.rim_mask{{/controls_rim_mask}};
{{/rim}}
	vec3 light_diffuse = radiance * tone;
{{#specular}}
	vec3 light_specular = radiance * toon_specular(N, V, L, d){{#controls_specular_mask}} * surface.specular_mask{{/controls_specular_mask}};
{{/specular}}
{{#shadows_after}}
	light_diffuse *= shadow;
{{#specular}}
	light_specular *= shadow;
{{/specular}}
{{/shadows_after}}
{{#lights_clamp}}
	// Clamped per light so bright or HDR lights keep flat cel colors (the study's "no emission").
	light_diffuse = clamp(light_diffuse, 0.0, 1.0);
{{#specular}}
	light_specular = clamp(light_specular, 0.0, 1.0);
{{/specular}}
{{/lights_clamp}}
	diffuse += light_diffuse;
{{#specular}}
	specular += light_specular;
{{/specular}}
}
{{/lights_accumulate}}
{{#lights_accumulate}}
// Accumulate-then-quantize, step 1: adds one light to `sum` (rgb: radiance x (N.L + 2^-10), the
// hue's weights; a: luminance x N.L, the intensity){{#specular}} and its highlight to `specular`{{/specular}}. Bands are
// applied once, to the total, by toon_resolve_accumulated. The hue's weights never reach 0, so
// where no light reaches (N.L <= 0 for all) the shade side keeps the lights' hue, as per_light
// gives it, instead of turning black at the terminator.
void toon_accumulate_light(vec3 N, vec3 V, vec3 L, vec3 radiance{{#shadow}}, float shadow{{/shadow}}{{#maps_lighting}}, ToonSurface surface{{/maps_lighting}}, inout vec4 sum{{#specular}}, inout vec3 specular{{/specular}}) {
	float d = clamp(dot(N, L){{#controls_shading_shift}} + surface.shading_shift{{/controls_shading_shift}}, 0.0, 1.0);
{{#shadows_fold}}
	d *= shadow;
{{/shadows_fold}}
{{#shadows_after}}
	radiance *= shadow;
{{/shadows_after}}
	sum += vec4(radiance * (d + 0.0009765625), toon_luminance(radiance) * d);
{{#specular}}
	vec3 light_specular = radiance * toon_specular(N, V, L, d){{#controls_specular_mask}} * surface.specular_mask{{/controls_specular_mask}};
{{#lights_clamp}}
	light_specular = clamp(light_specular, 0.0, 1.0);
{{/lights_clamp}}
	specular += light_specular;
{{/specular}}
}

// Accumulate-then-quantize, step 2: bands the summed intensity once and colors it by the
// lights' average hue (luminance is linear, so the weights' own luminance normalizes them).
vec3 toon_resolve_accumulated(vec3 N, vec3 V, vec4 sum{{#maps_lighting}}, ToonSurface surface{{/maps_lighting}}) {
	float d = clamp(sum.a, 0.0, 1.0);
	vec3 hue = clamp(sum.rgb / max(toon_luminance(sum.rgb), 0.0001), 0.0, 1.0);
	vec3 tone = toon_band_tone(d{{#maps_shade}}, surface.shade_tint{{/maps_shade}});
{{#rim}}
	tone += toon_rim(N, V, d){{#controls_rim_mask}} * surface.rim_mask{{/controls_rim_mask}};
{{/rim}}
	vec3 diffuse = hue * tone;
{{#lights_clamp}}
	diffuse = clamp(diffuse, 0.0, 1.0);
{{/lights_clamp}}
	return diffuse;
}
{{/lights_accumulate}}

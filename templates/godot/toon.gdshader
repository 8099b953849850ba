// {{header}}
// Toon pass for Godot 4.3+. Edit the look in the inspector: every uniform below has a range.
// Lighting runs in light(), once per light; ambient comes from the preset (the scene's
// environment ambient is disabled for this material so it does not add an unstyled term).
shader_type spatial;
render_mode ambient_light_disabled;

{{uniforms}}

{{#diffuse_curve}}
// The band curve (a CurveTexture in the material), sampled at texel centres only.
uniform sampler2D band_curve : filter_linear, repeat_disable;

{{/diffuse_curve}}
{{helpers}}

{{#diffuse_curve}}
// A CurveTexture of width w holds curve(i / w) in texel i (not i / (w - 1)), so x maps to
// u = x + 0.5 / w, clamped to the first and last texel centres: the ends never wrap.
float toon_sample_band_curve(float x) {
	float size = float(textureSize(band_curve, 0).x);
	float u = clamp(x + 0.5 / size, 0.5 / size, 1.0 - 0.5 / size);
	return textureLod(band_curve, vec2(u, 0.5), 0.0).r;
}

{{/diffuse_curve}}
{{lighting}}

void fragment() {
	ALBEDO = base_color;
{{#ambient}}
	EMISSION = base_color * ambient_color;
{{/ambient}}
}

void light() {
	// LIGHT_COLOR includes a factor of PI; the toon model wants the light's plain color.
	// ATTENUATION is distance falloff x received shadow: for a directional light that is the
	// shadow alone; for omni and spot lights the two cannot be told apart, so it is used as
	// their falloff (as GLSL/HLSL do, where only light 0, the key light, receives shadows).
	vec3 radiance = LIGHT_COLOR / PI * (LIGHT_IS_DIRECTIONAL ? 1.0 : ATTENUATION);
{{#shadow}}
	float shadow = LIGHT_IS_DIRECTIONAL ? ATTENUATION : 1.0;
{{/shadow}}
	vec3 diffuse = vec3(0.0, 0.0, 0.0);
{{#specular}}
	vec3 specular = vec3(0.0, 0.0, 0.0);
{{/specular}}
	toon_light(NORMAL, VIEW, LIGHT, radiance{{#shadow}}, shadow{{/shadow}}, diffuse{{#specular}}, specular{{/specular}});
	// The engine multiplies DIFFUSE_LIGHT by ALBEDO afterwards: do not multiply here.
	DIFFUSE_LIGHT += diffuse;
{{#specular}}
	SPECULAR_LIGHT += specular;
{{/specular}}
}

// {{header}}
// Toon pass for Godot 4.3+. Edit the look in the inspector: every uniform below has a range.
// Lighting runs in light(), once per light; ambient comes from the preset (the scene's
// environment ambient is disabled for this material so it does not add an unstyled term).{{#hatching_folded}}
// The hatch ink is folded in (hatching.passes "folded", docs/hatching.md): the directional (key)
// light mixes it over the toon color in light(); there is no hatch next_pass.{{/hatching_folded}}
shader_type spatial;
render_mode ambient_light_disabled;

{{uniforms}}

{{^baked}}
{{color_space}}

{{/baked}}
{{#texture_declarations}}
{{texture_declarations}}
{{/texture_declarations}}
{{#hatching_folded}}
{{#hatching_triplanar}}
// Object-space position and normal, for the triplanar hatch projection.
varying vec3 object_position;
varying vec3 object_normal;

{{/hatching_triplanar}}
{{/hatching_folded}}
{{#maps_lighting}}
// What the maps steer in light(), read once per fragment in fragment().
{{#maps_shade}}
varying vec3 toon_shade_tint;
{{/maps_shade}}
{{#controls_shading_shift}}
varying float toon_shading_shift;
{{/controls_shading_shift}}
{{#controls_specular_mask}}
varying float toon_specular_mask;
{{/controls_specular_mask}}
{{#controls_rim_mask}}
varying float toon_rim_mask;
{{/controls_rim_mask}}

{{/maps_lighting}}
{{helpers}}

{{#diffuse_curve}}
{{band_curve_sampler}}

{{/diffuse_curve}}
{{#pass_maps}}
{{map_texels}}

{{surface}}

{{/pass_maps}}
{{lighting}}

{{#hatching_folded}}
{{#hatch_texture}}
// Texels per tile side (the pattern is square).
float hatch_texture_size() {
	return float(textureSize(hatch_pattern, 0).x);
}

vec4 hatch_texel(vec2 uv, float lod) {
	return textureLod(hatch_pattern, uv, lod);
}

{{/hatch_texture}}
{{hatch_math}}

{{#hatching_triplanar}}
void vertex() {
	object_position = VERTEX;
	object_normal = NORMAL;
}

{{/hatching_triplanar}}
{{/hatching_folded}}
void fragment() {
{{#maps_surface}}
	ToonSurface surface = toon_surface({{#maps_uv}}UV{{/maps_uv}}{{#maps_uv}}{{#maps_vertex_color}}, {{/maps_vertex_color}}{{/maps_uv}}{{#maps_vertex_color}}COLOR{{/maps_vertex_color}});
{{/maps_surface}}
{{#maps_base}}
	ALBEDO = surface.albedo;
{{/maps_base}}
{{^maps_base}}
	ALBEDO = base_color;
{{/maps_base}}
{{#maps_normal}}
	// The engine applies it to NORMAL before light() (the formula of toon_normal_mapped).
	NORMAL_MAP = normal_map_texel(normal_map_uv(UV)).rgb;
	NORMAL_MAP_DEPTH = normal_map_strength;
{{/maps_normal}}
{{#maps_alpha_cutout}}
	ALPHA = toon_alpha(UV);
	ALPHA_SCISSOR_THRESHOLD = alpha_cutoff;
{{/maps_alpha_cutout}}
{{#maps_shade}}
	toon_shade_tint = surface.shade_tint;
{{/maps_shade}}
{{#controls_shading_shift}}
	toon_shading_shift = surface.shading_shift;
{{/controls_shading_shift}}
{{#controls_specular_mask}}
	toon_specular_mask = surface.specular_mask;
{{/controls_specular_mask}}
{{#controls_rim_mask}}
	toon_rim_mask = surface.rim_mask;
{{/controls_rim_mask}}
{{#ambient}}
{{^baked}}
	EMISSION = toon_emission_color(toon_linear_color({{#maps_base}}surface.albedo{{/maps_base}}{{^maps_base}}base_color{{/maps_base}}) * toon_linear_color(ambient_color){{#maps_emission}} + surface.emission{{/maps_emission}});
{{/baked}}
{{#baked}}
	EMISSION = {{#maps_base}}surface.albedo{{/maps_base}}{{^maps_base}}base_color{{/maps_base}} * ambient_color{{#maps_emission}} + surface.emission{{/maps_emission}};
{{/baked}}
{{/ambient}}
{{^ambient}}
{{#maps_emission}}
{{^baked}}
	EMISSION = toon_emission_color(surface.emission);
{{/baked}}
{{#baked}}
	EMISSION = surface.emission;
{{/baked}}
{{/maps_emission}}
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
{{#maps_lighting}}
	ToonSurface surface;
{{#maps_shade}}
	surface.shade_tint = toon_shade_tint;
{{/maps_shade}}
{{#controls_shading_shift}}
	surface.shading_shift = toon_shading_shift;
{{/controls_shading_shift}}
{{#controls_specular_mask}}
	surface.specular_mask = toon_specular_mask;
{{/controls_specular_mask}}
{{#controls_rim_mask}}
	surface.rim_mask = toon_rim_mask;
{{/controls_rim_mask}}
{{/maps_lighting}}
	toon_light(NORMAL, VIEW, LIGHT, radiance{{#shadow}}, shadow{{/shadow}}{{#maps_lighting}}, surface{{/maps_lighting}}, diffuse{{#specular}}, specular{{/specular}});
{{#hatching_folded}}
	// Folded hatch: the ink's alpha from the key light (the directional light, as the layered
	// pass uses). The engine sums ALBEDO * DIFFUSE_LIGHT + SPECULAR_LIGHT + EMISSION, so this
	// light's share is scaled by (1 - ink) and the ink color added where ALBEDO does not touch it;
	// the ambient EMISSION is taken back by ink x ambient, which makes the sum exactly
	// mix(toon, hatch_color, ink) with one directional light. Other lights are not darkened under
	// the ink (they cannot know the key light's mask): see docs/hatching.md.
	float ink = 0.0;
	if (LIGHT_IS_DIRECTIONAL) {
{{#hatching_received_shadow}}
		float depth = hatch_shadow_depth(dot(NORMAL, LIGHT), ATTENUATION);
{{/hatching_received_shadow}}
{{^hatching_received_shadow}}
		float depth = hatch_shadow_depth(dot(NORMAL, LIGHT), 1.0);
{{/hatching_received_shadow}}
{{#hatching_screen}}
		float coverage = hatch_coverage(FRAGCOORD.xy, VIEWPORT_SIZE.y, depth);
{{/hatching_screen}}
{{#hatching_triplanar}}
		float coverage = hatch_coverage(object_position, object_normal, depth);
{{/hatching_triplanar}}
		ink = hatch_alpha(coverage, depth);
	}
	// The engine multiplies DIFFUSE_LIGHT by ALBEDO afterwards: do not multiply here.
	DIFFUSE_LIGHT += diffuse * (1.0 - ink);
{{^baked}}
	SPECULAR_LIGHT += {{#specular}}specular * (1.0 - ink) + {{/specular}}ink * (toon_linear_color(hatch_color){{#ambient}} - toon_linear_color(base_color) * toon_linear_color(ambient_color){{/ambient}});
{{/baked}}
{{#baked}}
	SPECULAR_LIGHT += {{#specular}}specular * (1.0 - ink) + {{/specular}}ink * (hatch_color{{#ambient}} - base_color * ambient_color{{/ambient}});
{{/baked}}
{{/hatching_folded}}
{{^hatching_folded}}
	// The engine multiplies DIFFUSE_LIGHT by ALBEDO afterwards: do not multiply here.
	DIFFUSE_LIGHT += diffuse;
{{#specular}}
	SPECULAR_LIGHT += specular;
{{/specular}}
{{/hatching_folded}}
}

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
// Colors for the toon model, which works in linear light. Godot's Compatibility renderer
// (OUTPUT_IS_SRGB) hands `source_color` uniforms over as the sRGB-encoded values the material
// holds and converts ALBEDO and EMISSION to linear itself; Forward+ and Mobile hand them over
// linear. light() therefore decodes them here (the exact sRGB curve Godot uses), and EMISSION is
// encoded back where Godot expects sRGB. Measured in Godot 4.6 (docs/godot.md, "Godot parity").
vec3 toon_linear_color(vec3 c) {
	if (OUTPUT_IS_SRGB) {
		return mix(c / 12.92, pow((c + 0.055) / 1.055, vec3(2.4)), step(vec3(0.04045), c));
	}
	return c;
}

vec3 toon_emission_color(vec3 linear) {
	if (OUTPUT_IS_SRGB) {
		return mix(linear * 12.92, 1.055 * pow(linear, vec3(1.0 / 2.4)) - 0.055, step(vec3(0.0031308), linear));
	}
	return linear;
}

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
{{helpers}}

{{#diffuse_curve}}
{{band_curve_sampler}}

{{/diffuse_curve}}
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
	ALBEDO = base_color;
{{#ambient}}
{{^baked}}
	EMISSION = toon_emission_color(toon_linear_color(base_color) * toon_linear_color(ambient_color));
{{/baked}}
{{#baked}}
	EMISSION = base_color * ambient_color;
{{/baked}}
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

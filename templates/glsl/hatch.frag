#version 450
// {{header}}
// Hatch pass, fragment stage: patterned shadow ink (docs/shading-model.md#hatching), alpha-blended
// over the toon pass. Draw it after the toon pass with depth test less-or-equal, no depth write,
// and blending src_alpha / one_minus_src_alpha. Interface: docs/shader-interface.md.

layout(location = 0) in vec3 view_position;
layout(location = 1) in vec3 view_normal;
{{#hatching_triplanar}}
layout(location = 2) in vec3 object_position;
layout(location = 3) in vec3 object_normal;
{{/hatching_triplanar}}
{{#maps_alpha_cutout}}
layout(location = 4) in vec2 uv;
{{/maps_alpha_cutout}}

layout(location = 0) out vec4 out_color;

{{frame_block}}

{{material_block}}

{{#texture_declarations}}
{{texture_declarations}}
{{/texture_declarations}}
{{helpers}}

{{#hatch_band_curve}}
{{band_curve_sampler}}

{{/hatch_band_curve}}
{{#hatching_received_shadow}}
{{received_shadow}}

{{/hatching_received_shadow}}
{{#hatch_texture}}
// Texels per tile side (the pattern is square).
float hatch_texture_size() {
	return float(textureSize(sampler2D(hatch_pattern, hatch_pattern_sampler), 0).x);
}

vec4 hatch_texel(vec2 uv, float lod) {
	return textureLod(sampler2D(hatch_pattern, hatch_pattern_sampler), uv, lod);
}

{{/hatch_texture}}
{{hatch_math}}

{{#maps_alpha_cutout}}
{{map_texels}}

{{surface}}

{{/maps_alpha_cutout}}
void main() {
{{#hatching_received_shadow}}
	float shadow = toon_received_shadow(view_position, view_normal);
{{/hatching_received_shadow}}
{{^hatching_received_shadow}}
	float shadow = 1.0;
{{/hatching_received_shadow}}
	float depth = hatch_shadow_depth(hatch_key_n_dot_l(view_position, view_normal), shadow);
{{#hatching_screen}}
	float coverage = hatch_coverage(gl_FragCoord.xy, viewport.y, depth);
{{/hatching_screen}}
{{#hatching_triplanar}}
	float coverage = hatch_coverage(object_position, object_normal, depth);
{{/hatching_triplanar}}
	out_color = vec4(hatch_color, hatch_alpha(coverage, depth));
{{#maps_alpha_cutout}}
	// maps.alpha "cutout": no ink where the toon pass cut the surface away.
	if (toon_alpha(uv) < alpha_cutoff) {
		discard;
	}
{{/maps_alpha_cutout}}
}

#version 450
// {{header}}
// Toon pass, fragment stage{{#hatching_folded}}, with the hatch ink mixed in (hatching.passes "folded",
// docs/hatching.md: one draw, no hatch pass){{/hatching_folded}}. Interface: docs/shader-interface.md.

layout(location = 0) in vec3 view_position;
layout(location = 1) in vec3 view_normal;
{{#hatching_folded}}
{{#hatching_triplanar}}
layout(location = 2) in vec3 object_position;
layout(location = 3) in vec3 object_normal;
{{/hatching_triplanar}}
{{/hatching_folded}}
{{#maps_uv}}
layout(location = 4) in vec2 uv;
{{/maps_uv}}
{{#maps_normal}}
layout(location = 5) in vec4 view_tangent;
{{/maps_normal}}
{{#maps_vertex_color}}
layout(location = 6) in vec4 vertex_color;
{{/maps_vertex_color}}

layout(location = 0) out vec4 out_color;

{{frame_block}}

{{material_block}}

{{#texture_declarations}}
{{texture_declarations}}
{{/texture_declarations}}
{{helpers}}

{{#diffuse_curve}}
{{band_curve_sampler}}

{{/diffuse_curve}}
{{#toon_shadow_map}}
{{received_shadow}}

{{/toon_shadow_map}}
{{#pass_maps}}
{{map_texels}}

{{surface}}

{{/pass_maps}}
{{lighting}}

{{host}}

{{#hatching_folded}}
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

// The ink's alpha at this fragment (the layered hatch pass computes the same, as its alpha).
float toon_hatch_alpha() {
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
	return hatch_alpha(coverage, depth);
}

{{/hatching_folded}}
void main() {
{{#maps_surface}}
	ToonSurface surface = toon_surface({{surface_arguments}});
{{/maps_surface}}
{{#maps_normal}}
	vec3 N = toon_normal_mapped(view_normal, view_tangent, normal_map_texel(normal_map_uv(uv)));
{{/maps_normal}}
{{#hatching_folded}}
	// Folded: the ink is mixed into the unclamped toon color here (layered blends it over the
	// stored color, which an 8-bit target has clamped: the two differ only where the toon exceeds 1).
	vec3 toon = toon_shade(view_position, {{shading_normal}}{{shadow_argument}}{{#maps_surface}}, surface{{/maps_surface}});
	out_color = vec4(mix(toon, hatch_color, toon_hatch_alpha()), 1.0);
{{/hatching_folded}}
{{^hatching_folded}}
	out_color = vec4(toon_shade(view_position, {{shading_normal}}{{shadow_argument}}{{#maps_surface}}, surface{{/maps_surface}}), 1.0);
{{/hatching_folded}}
{{#maps_alpha_cutout}}
	// maps.alpha "cutout", after the shading so its derivatives stay in uniform control flow.
	if (toon_alpha(uv) < alpha_cutoff) {
		discard;
	}
{{/maps_alpha_cutout}}
}

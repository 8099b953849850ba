vec3 edge_fetch_color(ivec2 q) {
	return texelFetch(scene_color, q, 0).rgb;
}
{{#edges_normal_buffer}}

// Decoded as Godot documents its normal_roughness buffer: xyz * 2 - 1, renormalized.
vec3 edge_fetch_normal(ivec2 q) {
	return normalize(texelFetch(scene_normal, q, 0).xyz * 2.0 - 1.0);
}
{{/edges_normal_buffer}}
{{#edges_depth}}

float edge_fetch_ndc_depth(ivec2 q) {
	return texelFetch(scene_depth, q, 0).r;
}
{{/edges_depth}}

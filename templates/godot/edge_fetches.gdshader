// Linear, as the edge math expects: Compatibility's screen texture holds the sRGB-encoded frame.
vec3 edge_fetch_color(ivec2 q) {
	return toon_frame_color(texelFetch(screen_texture, q, 0).rgb);
}
{{#edges_normal_buffer}}

// The documented unpacking of the normal_roughness buffer: xyz * 2 - 1, renormalized.
vec3 edge_fetch_normal(ivec2 q) {
	return normalize(texelFetch(normal_roughness_texture, q, 0).xyz * 2.0 - 1.0);
}
{{/edges_normal_buffer}}
{{#edges_depth}}

float edge_fetch_ndc_depth(ivec2 q) {
	float depth = texelFetch(depth_texture, q, 0).r;
#if CURRENT_RENDERER == RENDERER_COMPATIBILITY
	return depth * 2.0 - 1.0;
#else
	return depth;
#endif
}
{{/edges_depth}}

float3 edge_fetch_color(int2 q) {
	return scene_color.Load(int3(q, 0)).rgb;
}
{{#edges_normal_buffer}}

// Decoded as Godot documents its normal_roughness buffer: xyz * 2 - 1, renormalized.
float3 edge_fetch_normal(int2 q) {
	return normalize(scene_normal.Load(int3(q, 0)).xyz * 2.0 - 1.0);
}
{{/edges_normal_buffer}}
{{#edges_depth}}

float edge_fetch_ndc_depth(int2 q) {
	return scene_depth.Load(int3(q, 0)).r;
}
{{/edges_depth}}
{{#edges_dilate}}

// The second pass reads the first pass's mask.
float edge_dilate_source(int2 q, int2 size, float2 depth_terms, float4 ray_terms) {
	return edge_mask.Load(int3(q, 0)).a;
}
{{/edges_dilate}}

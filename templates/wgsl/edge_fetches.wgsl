fn edge_fetch_color(q: vec2i) -> vec3f {
	return textureLoad(scene_color, q, 0).rgb;
}
{{#edges_normal_buffer}}

// Decoded as Godot documents its normal_roughness buffer: xyz * 2 - 1, renormalized.
fn edge_fetch_normal(q: vec2i) -> vec3f {
	return normalize(textureLoad(scene_normal, q, 0).xyz * 2.0 - 1.0);
}
{{/edges_normal_buffer}}
{{#edges_depth}}

fn edge_fetch_ndc_depth(q: vec2i) -> f32 {
	return textureLoad(scene_depth, q, 0);
}
{{/edges_depth}}
{{#edges_dilate}}

// The second pass reads the first pass's mask.
fn edge_dilate_source(q: vec2i, size: vec2i, depth_terms: vec2f, ray_terms: vec4f) -> f32 {
	return textureLoad(edge_mask, q, 0).a;
}
{{/edges_dilate}}

// {{header}}
// Edge pass for WGSL (WebGPU): finds edges in the frame's {{edge_sources}} and draws lines over
// the scene color. Entries: edges_vs (a screen-covering triangle, draw 3 vertices without a
// vertex buffer), edges_fs (detection and lines; alpha = the line mask){{#edges_dilate}},
// edges_dilate_fs (second pass: widens edges_fs's mask to {{edge_thickness}} px and draws the lines){{/edges_dilate}}.
// Interface: docs/shader-interface.md, "Edge pass" and "WGSL".

{{frame_block}}

{{material_block}}

{{edge_textures}}

{{edge_fetches}}

{{edge_math}}

@vertex
fn edges_vs(@builtin(vertex_index) vertex_index: u32) -> @builtin(position) vec4f {
	// Vertex 0, 1, 2 -> (-1, -1), (3, -1), (-1, 3): the triangle contains the whole [-1, 1] square.
	let corner = vec2f(f32((vertex_index << 1u) & 2u), f32(vertex_index & 2u));
	return vec4f(corner * 2.0 - 1.0, 0.0, 1.0);
}

// The screen size in pixels, from the color attachment.
fn edge_screen_size() -> vec2i {
	return vec2i(textureDimensions(scene_color));
}

@fragment
fn edges_fs(@builtin(position) frag_coord: vec4f) -> @location(0) vec4f {
	let p = vec2i(frag_coord.xy);
	// WGSL indexes matrices [column][row], as GLSL: P[2][2], P[3][2], P[0][0], P[1][1], P[2][0], P[2][1].
	let depth_terms = vec2f(frame.projection[2][2], frame.projection[3][2]);
	let ray_terms = vec4f(frame.projection[0][0], frame.projection[1][1], frame.projection[2][0], frame.projection[2][1]);
	let mask = edge_mask_at(p, edge_screen_size(), depth_terms, ray_terms);
	let scene = edge_fetch_color(p);
	return vec4f(mix(scene, {{mat}}edge_line_color, mask * {{mat}}edge_opacity), mask);
}
{{#edges_dilate}}

@fragment
fn edges_dilate_fs(@builtin(position) frag_coord: vec4f) -> @location(0) vec4f {
	let p = vec2i(frag_coord.xy);
	let mask = edge_dilate(p, edge_screen_size(), vec2f(0.0), vec4f(0.0));
	let scene = edge_fetch_color(p);
	return vec4f(mix(scene, {{mat}}edge_line_color, mask * {{mat}}edge_opacity), mask);
}
{{/edges_dilate}}

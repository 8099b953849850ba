// {{header}}
// Edge lines for Godot 4.3+: a post pass over the rendered frame that finds edges in its
// {{edge_sources}} and draws lines over it. Put it on a MeshInstance3D with a 2 x 2 QuadMesh
// in front of the camera (edges_quad.tscn does that; docs/godot.md, "Edge lines").
{{#edges_normal_buffer}}
// The normal buffer (hint_normal_roughness_texture) exists only in the Forward+ renderer.
{{/edges_normal_buffer}}
{{#edges_dilate}}
// Lines {{edge_thickness}} px wide in ONE pass: the edge detector runs at every offset of a disc
// that wide, about pi t^2 / 4 detections per pixel (t = 3: 9, t = 8: 52); the GLSL/HLSL
// targets use a real second pass instead.
{{/edges_dilate}}
shader_type spatial;
// No lighting, fog or depth writes: the quad only shows the frame it reads.
render_mode unshaded, fog_disabled, depth_draw_never;

{{uniforms}}

{{edge_textures}}

{{edge_fetches}}

{{edge_math}}

void vertex() {
	// The 2 x 2 quad straight into clip space, at the near plane of Godot 4.3+'s reversed Z, so
	// it covers the screen whatever the camera does.
	POSITION = vec4(VERTEX.xy, 1.0, 1.0);
}

void fragment() {
	ivec2 p = ivec2(FRAGCOORD.xy);
	ivec2 size = textureSize(screen_texture, 0);
	vec2 depth_terms = vec2(PROJECTION_MATRIX[2][2], PROJECTION_MATRIX[3][2]);
	vec4 ray_terms = vec4(PROJECTION_MATRIX[0][0], PROJECTION_MATRIX[1][1], PROJECTION_MATRIX[2][0],
			PROJECTION_MATRIX[2][1]);
{{#edges_dilate}}
	float mask = edge_dilate(p, size, depth_terms, ray_terms);
{{/edges_dilate}}
{{^edges_dilate}}
	float mask = edge_mask_at(p, size, depth_terms, ray_terms);
{{/edges_dilate}}
	ALBEDO = mix(edge_fetch_color(p), edge_line_color, mask * edge_opacity);
}

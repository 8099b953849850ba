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
// No lighting, fog or depth writes: the quad only blends its lines over the frame.
render_mode unshaded, fog_disabled, depth_draw_never;

{{uniforms}}

{{edge_textures}}

{{color_space}}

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
	// The lines go over the frame as it is when the quad draws (last: it is transparent and
	// nearest), where they are only. Rewriting every pixel from screen_texture would erase what
	// the transparent pass drew after that copy was taken (the layered hatch ink, transparent
	// objects), and in Compatibility would send every byte through Godot's ALBEDO decode and
	// encode, which do not invert each other in the shade (docs/godot.md, "Edge lines in Godot").
	float coverage = mask * edge_opacity;
{{^baked}}
	vec3 line = toon_linear_color(edge_line_color);
{{/baked}}
{{#baked}}
	vec3 line = edge_line_color;  // the baked constant is linear already
{{/baked}}
	if (OUTPUT_IS_SRGB) {
		// Compatibility blends over the sRGB-encoded frame: a partly covering line is mixed in
		// linear light here, over the screen copy, and written opaque.
		ALBEDO = toon_emission_color(mix(edge_fetch_color(p), line, coverage));
		ALPHA = coverage > 0.0 ? 1.0 : 0.0;
	} else {
		ALBEDO = line;
		ALPHA = coverage;
	}
}

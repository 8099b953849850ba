// {{header}}
// Edge pass for HLSL (Shader Model 5.0+): finds edges in the frame's {{edge_sources}} and
// draws lines over the scene color. Entries: edges_vs (a screen-covering triangle, draw 3
// vertices without a vertex buffer), edges_ps (detection and lines; alpha = the line mask){{#edges_dilate}},
// edges_dilate_ps (second pass: widens edges_ps's mask to {{edge_thickness}} px and draws the lines){{/edges_dilate}}.
// Interface: docs/shader-interface.md, "Edge pass".

{{frame_block}}

{{material_block}}

{{edge_textures}}

{{edge_fetches}}

{{edge_math}}

float4 edges_vs(uint vertex_id : SV_VertexID) : SV_Position {
	// Vertex 0, 1, 2 -> (-1, -1), (3, -1), (-1, 3): the triangle contains the whole [-1, 1] square.
	float2 corner = float2(float((vertex_id << 1) & 2), float(vertex_id & 2));
	return float4(corner * 2.0 - 1.0, 0.0, 1.0);
}

// The screen size in pixels, from the color attachment.
int2 edge_screen_size() {
	uint width, height;
	scene_color.GetDimensions(width, height);
	return int2(int(width), int(height));
}

float4 edges_ps(float4 frag_coord : SV_Position) : SV_Target0 {
	int2 p = int2(frag_coord.xy);
	// HLSL indexes [row][column]; the GLSL P[2][2], P[3][2], P[0][0], P[1][1], P[2][0], P[2][1].
	float2 depth_terms = float2(projection[2][2], projection[2][3]);
	float4 ray_terms = float4(projection[0][0], projection[1][1], projection[0][2], projection[1][2]);
	float mask = edge_mask_at(p, edge_screen_size(), depth_terms, ray_terms);
	float3 scene = edge_fetch_color(p);
	return float4(lerp(scene, edge_line_color, mask * edge_opacity), mask);
}
{{#edges_dilate}}

float4 edges_dilate_ps(float4 frag_coord : SV_Position) : SV_Target0 {
	int2 p = int2(frag_coord.xy);
	float mask = edge_dilate(p, edge_screen_size(), float2(0.0, 0.0), float4(0.0, 0.0, 0.0, 0.0));
	float3 scene = edge_fetch_color(p);
	return float4(lerp(scene, edge_line_color, mask * edge_opacity), mask);
}
{{/edges_dilate}}

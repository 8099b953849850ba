#version 450
#extension GL_EXT_samplerless_texture_functions : require
// {{header}}
// Edge pass, fragment stage: finds edges in the frame's {{edge_sources}} and draws
// lines over the scene color. Interface: docs/shader-interface.md, "Edge pass".
{{#edges_dilate}}
// The lines are {{edge_thickness}} px wide: this pass writes the one-pixel mask to alpha and
// edges_dilate.frag widens it in a second pass.
{{/edges_dilate}}

layout(location = 0) out vec4 out_color;  // rgb: scene with lines, linear; a: the line mask

{{frame_block}}

{{material_block}}

{{edge_textures}}

{{edge_fetches}}

{{edge_math}}

void main() {
	ivec2 p = ivec2(gl_FragCoord.xy);
	ivec2 size = textureSize(scene_color, 0);
	vec2 depth_terms = vec2(projection[2][2], projection[3][2]);
	vec4 ray_terms = vec4(projection[0][0], projection[1][1], projection[2][0], projection[2][1]);
	float mask = edge_mask_at(p, size, depth_terms, ray_terms);
	vec3 scene = edge_fetch_color(p);
	out_color = vec4(mix(scene, edge_line_color, mask * edge_opacity), mask);
}

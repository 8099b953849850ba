#version 450
#extension GL_EXT_samplerless_texture_functions : require
// {{header}}
// Edge pass, second fragment stage: widens the one-pixel line mask that edges.frag wrote (its
// alpha) to {{edge_thickness}} px with a disc, then draws the lines over the scene color.
// A real second pass: about pi t^2 / 4 mask reads per pixel instead of that many full edge
// detections. Interface: docs/shader-interface.md, "Edge pass".

layout(location = 0) out vec4 out_color;  // rgb: scene with lines, linear; a: the widened mask

{{material_block}}

{{edge_textures}}

{{edge_fetches}}

// The first pass's output: alpha holds the one-pixel line mask.
{{edge_mask_declaration}}

float edge_dilate_source(ivec2 q, ivec2 size, vec2 depth_terms, vec4 ray_terms) {
	return texelFetch(edge_mask, q, 0).a;
}

{{edge_math}}

void main() {
	ivec2 p = ivec2(gl_FragCoord.xy);
	ivec2 size = textureSize(scene_color, 0);
	float mask = edge_dilate(p, size, vec2(0.0), vec4(0.0));
	vec3 scene = edge_fetch_color(p);
	out_color = vec4(mix(scene, edge_line_color, mask * edge_opacity), mask);
}

#version 450
// {{header}}
// Outline pass, fragment stage: one flat color.

layout(location = 0) out vec4 out_color;

{{material_block}}

void main() {
	out_color = vec4(outline_color, 1.0);
}

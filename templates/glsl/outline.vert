#version 450
// {{header}}
// Outline pass, vertex stage: the inverted hull. Draw with front faces culled.

layout(location = 0) in vec3 position;
{{^outline_smoothed}}
layout(location = 1) in vec3 normal;
{{/outline_smoothed}}
{{#outline_smoothed}}
// The normals at this position averaged: the hull stays closed at hard edges (outline.normals).
layout(location = 5) in vec3 smooth_normal;
{{/outline_smoothed}}
{{#maps_alpha_cutout}}
layout(location = 2) in vec2 texcoord;

layout(location = 4) out vec2 uv;
{{/maps_alpha_cutout}}

{{frame_block}}

{{material_block}}

{{#outline_pixels}}
{{outline_math}}

{{/outline_pixels}}
void main() {
{{#maps_alpha_cutout}}
	uv = texcoord;
{{/maps_alpha_cutout}}
{{#outline_model}}
	// Width in object units.
	gl_Position = projection * model_view * vec4(position + {{#outline_smoothed}}smooth_normal{{/outline_smoothed}}{{^outline_smoothed}}normal{{/outline_smoothed}} * outline_width, 1.0);
{{/outline_model}}
{{#outline_pixels}}
	// Width in screen pixels: offset in clip space along the projected normal.
	vec4 clip = projection * model_view * vec4(position, 1.0);
	vec4 normal_clip = projection * vec4(mat3(normal_matrix) * {{#outline_smoothed}}smooth_normal{{/outline_smoothed}}{{^outline_smoothed}}normal{{/outline_smoothed}}, 0.0);
	gl_Position = outline_offset_clip(clip, normal_clip.xy, viewport.xy);
{{/outline_pixels}}
}

#version 450
// {{header}}
// Hatch pass, vertex stage: the toon pass's geometry again, drawn over it. Interface:
// docs/shader-interface.md.

layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
{{#maps_alpha_cutout}}
layout(location = 2) in vec2 texcoord;
{{/maps_alpha_cutout}}

layout(location = 0) out vec3 view_position;
layout(location = 1) out vec3 view_normal;
{{#hatching_triplanar}}
layout(location = 2) out vec3 object_position;
layout(location = 3) out vec3 object_normal;
{{/hatching_triplanar}}
{{#maps_alpha_cutout}}
layout(location = 4) out vec2 uv;
{{/maps_alpha_cutout}}

{{frame_block}}

void main() {
	vec4 p = model_view * vec4(position, 1.0);
	view_position = p.xyz;
	view_normal = mat3(normal_matrix) * normal;
{{#maps_alpha_cutout}}
	uv = texcoord;
{{/maps_alpha_cutout}}
{{#hatching_triplanar}}
	// The pattern is projected in object space, so it sticks to the object as it moves.
	object_position = position;
	object_normal = normal;
{{/hatching_triplanar}}
	gl_Position = projection * p;
}

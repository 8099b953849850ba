#version 450
// {{header}}
// Toon pass, vertex stage. Interface: docs/shader-interface.md.

layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;

layout(location = 0) out vec3 view_position;
layout(location = 1) out vec3 view_normal;
{{#hatching_folded}}
{{#hatching_triplanar}}
layout(location = 2) out vec3 object_position;
layout(location = 3) out vec3 object_normal;
{{/hatching_triplanar}}
{{/hatching_folded}}

{{frame_block}}

void main() {
	vec4 p = model_view * vec4(position, 1.0);
	view_position = p.xyz;
	view_normal = mat3(normal_matrix) * normal;
{{#hatching_folded}}
{{#hatching_triplanar}}
	// The folded hatch pattern is projected in object space, so it sticks to the object.
	object_position = position;
	object_normal = normal;
{{/hatching_triplanar}}
{{/hatching_folded}}
	gl_Position = projection * p;
}

#version 450
// {{header}}
// Toon pass, vertex stage. Interface: docs/shader-interface.md.

layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
{{#maps_uv}}
layout(location = 2) in vec2 texcoord;
{{/maps_uv}}
{{#maps_normal}}
layout(location = 3) in vec4 tangent;
{{/maps_normal}}
{{#maps_vertex_color}}
layout(location = 4) in vec4 color;
{{/maps_vertex_color}}

layout(location = 0) out vec3 view_position;
layout(location = 1) out vec3 view_normal;
{{#hatching_folded}}
{{#hatching_triplanar}}
layout(location = 2) out vec3 object_position;
layout(location = 3) out vec3 object_normal;
{{/hatching_triplanar}}
{{/hatching_folded}}
{{#maps_uv}}
layout(location = 4) out vec2 uv;
{{/maps_uv}}
{{#maps_normal}}
layout(location = 5) out vec4 view_tangent;
{{/maps_normal}}
{{#maps_vertex_color}}
layout(location = 6) out vec4 vertex_color;
{{/maps_vertex_color}}

{{frame_block}}

void main() {
	vec4 p = model_view * vec4(position, 1.0);
	view_position = p.xyz;
	view_normal = mat3(normal_matrix) * normal;
{{#maps_uv}}
	uv = texcoord;
{{/maps_uv}}
{{#maps_normal}}
	// A tangent is a direction on the surface: it moves with model_view (w: the bitangent's sign).
	view_tangent = vec4(mat3(model_view) * tangent.xyz, tangent.w);
{{/maps_normal}}
{{#maps_vertex_color}}
	vertex_color = color;
{{/maps_vertex_color}}
{{#hatching_folded}}
{{#hatching_triplanar}}
	// The folded hatch pattern is projected in object space, so it sticks to the object.
	object_position = position;
	object_normal = normal;
{{/hatching_triplanar}}
{{/hatching_folded}}
	gl_Position = projection * p;
}

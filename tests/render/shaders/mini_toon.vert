#version 450
// A hand-written minimal toon vertex shader following docs/shader-interface.md, used to test
// the renderer independently of the emitted shaders.
layout(std140, set = 0, binding = 0) uniform Frame {
  mat4 model_view;
  mat4 projection;
  mat4 normal_matrix;
  vec4 viewport;
  vec4 light_position[4];
  vec4 light_color[4];
  ivec4 light_count;
} frame;
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 0) out vec3 view_position;
layout(location = 1) out vec3 view_normal;
void main() {
  vec4 p = frame.model_view * vec4(position, 1.0);
  view_position = p.xyz;
  view_normal = mat3(frame.normal_matrix) * normal;
  gl_Position = frame.projection * p;
}

#version 450
// Minimal model-unit inverted-hull outline vertex shader.
layout(std140, set = 0, binding = 0) uniform Frame {
  mat4 model_view;
  mat4 projection;
  mat4 normal_matrix;
  vec4 viewport;
  vec4 light_position[4];
  vec4 light_color[4];
  ivec4 light_count;
} frame;
layout(std140, set = 0, binding = 1) uniform OutlineMaterial {
  vec4 outline_color;
  float outline_width;
} material;
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
void main() {
  gl_Position = frame.projection * frame.model_view * vec4(position + normal * material.outline_width, 1.0);
}

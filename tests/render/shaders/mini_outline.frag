#version 450
layout(std140, set = 0, binding = 1) uniform OutlineMaterial {
  vec4 outline_color;
  float outline_width;
} material;
layout(location = 0) out vec4 out_color;
void main() { out_color = vec4(material.outline_color.rgb, 1.0); }

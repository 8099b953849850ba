#version 450
// Minimal step toon (docs/shading-model.md, step mode, flat, one directional light, clamp),
// with the feather taken from fwidth like the model says.
layout(std140, set = 0, binding = 0) uniform Frame {
  mat4 model_view;
  mat4 projection;
  mat4 normal_matrix;
  vec4 viewport;
  vec4 light_position[4];
  vec4 light_color[4];
  ivec4 light_count;
} frame;
layout(std140, set = 0, binding = 1) uniform ToonMaterial {
  vec4 base_color;
  vec4 shade_color;
  vec4 ambient_color;
  float band_threshold;
  float band_feather_px;
} material;
layout(location = 0) in vec3 view_position;
layout(location = 1) in vec3 view_normal;
layout(location = 0) out vec4 out_color;
float feathered_step(float edge, float w, float x) {
  return w > 0.0 ? smoothstep(edge, edge + w, x) : (x > edge ? 1.0 : 0.0);
}
void main() {
  vec3 n = normalize(view_normal);
  vec3 sum = vec3(0.0);
  for (int i = 0; i < frame.light_count.x; ++i) {
    vec3 l = normalize(frame.light_position[i].xyz);
    float d = clamp(dot(n, l), 0.0, 1.0);
    float w = material.band_feather_px * fwidth(d);
    float b = feathered_step(material.band_threshold, w, d);
    vec3 tone = mix(material.shade_color.rgb, vec3(1.0), b);
    sum += clamp(frame.light_color[i].rgb * tone, 0.0, 1.0);
  }
  out_color = vec4(material.base_color.rgb * (material.ambient_color.rgb + sum), 1.0);
}

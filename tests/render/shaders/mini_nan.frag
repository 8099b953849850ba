#version 450
// Deliberately broken: sqrt of a negative uniform-derived value (NaN) on the left half and a
// division by zero (Inf) on the right, so the float-target NaN/Inf check can be seen to fire.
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
void main() {
  float bad = view_position.x < 0.0 ? sqrt(-1.0 - material.band_threshold) : 1.0 / (material.band_threshold - material.band_threshold);
  out_color = vec4(bad, bad, bad, 1.0);
}

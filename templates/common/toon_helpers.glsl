// ---- toonc shading library: helpers (templates/common/toon_helpers.glsl) ----

// v scaled to unit length, or the zero vector when v has no length (V + L = 0): never NaN.
vec3 toon_safe_normalize(vec3 v) {
	return v * inversesqrt(max(dot(v, v), 0.000000000001));
}

{{#any_feather}}
// 1 strictly above `edge`, 0 at or below it. A feather w > 0 ramps over [edge, edge + w], so
// a threshold of exactly 0 keeps the unlit side unlit and exactly 1 lights nothing.
float toon_feathered_step(float edge, float w, float x) {
	return w > 0.0 ? smoothstep(edge, edge + w, x) : 1.0 - step(x, edge);
}

{{/any_feather}}
{{#any_hard_step}}
// 1 strictly above `edge`, 0 at or below it (a hard cel edge).
float toon_hard_step(float edge, float x) {
	return 1.0 - step(x, edge);
}

{{/any_hard_step}}
{{#diffuse_curve}}
{{^godot}}
// Texture coordinate of x in a LUT of `size` texels, clamped to the first and last texel
// centres so that sampling at 0 or 1 never blends with the opposite end.
float toon_lut_uv(float x, float size) {
	return clamp(x, 0.0, 1.0) * (size - 1.0) / size + 0.5 / size;
}

{{/godot}}
{{/diffuse_curve}}
{{#lights_accumulate}}
// Perceived brightness of a linear color (ITU-R BT.709 weights).
float toon_luminance(vec3 c) {
	return dot(c, vec3(0.2126, 0.7152, 0.0722));
}

{{/lights_accumulate}}

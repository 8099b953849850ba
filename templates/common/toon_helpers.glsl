// ---- toonc shading library: helpers (templates/common/toon_helpers.glsl) ----

// v scaled to unit length, or the zero vector when v has no length (V + L = 0): never NaN.
vec3 toon_safe_normalize(vec3 v) {
	return v * inversesqrt(max(dot(v, v), 0.000000000001));
}

{{#any_feather}}
// Width in x of a feather `px` pixels wide: the round screen gradient of x (|grad x|, not
// fwidth's |dx| + |dy|, which turns wide feathers into diamonds) times px, bounded to 1/8 in x.
// The bound: on a silhouette the helper pixels extrapolate the normal past edge-on triangles,
// so the gradient there is unbounded and an unbounded feather would draw lit silhouette pixels
// in the ramp (docs/shading-model.md, "Feathers").
float toon_feather_width(float px, float x) {
	return min(px * length(vec2(dFdx(x), dFdy(x))), 0.125);
}

// 1 above the ramp [edge, edge + w], 0 at or below `edge`. The ramp is never narrower than the
// tie width 2^-10 (docs/shading-model.md, "Ties"), so a threshold of exactly 0 keeps the
// unlit side unlit and exactly 1 lights nothing.
float toon_feathered_step(float edge, float w, float x) {
	return smoothstep(edge, edge + max(w, 0.0009765625), x);
}

{{/any_feather}}
{{#any_hard_step}}
// A hard cel edge: 0 at or below `edge`, 1 from edge + 2^-10 up. The 2^-10 ramp is the tie
// rule (docs/shading-model.md, "Ties"): a surface whose value sits on the threshold (a floor
// under a 30 degree sun at threshold 0.5) jitters by a few ulp, and smoothstep is flat at its
// start, so that jitter moves the result by ~1e-5, not from 0 to 1; GLSL and HLSL agree.
float toon_hard_step(float edge, float x) {
	return smoothstep(edge, edge + 0.0009765625, x);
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

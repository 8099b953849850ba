// A CurveTexture of width w holds curve(i / w) in texel i (not i / (w - 1)), so x maps to
// u = x + 0.5 / w, clamped to the first and last texel centres: the ends never wrap.
float toon_sample_band_curve(float x) {
	float size = float(textureSize(band_curve, 0).x);
	float u = clamp(x + 0.5 / size, 0.5 / size, 1.0 - 0.5 / size);
	return textureLod(band_curve, vec2(u, 0.5), 0.0).r;
}

float toon_sample_band_curve(float x) {
	float size = float(textureSize(sampler2D(band_curve, band_curve_sampler), 0).x);
	return textureLod(sampler2D(band_curve, band_curve_sampler), vec2(toon_lut_uv(x, size), 0.5), 0.0).r;
}

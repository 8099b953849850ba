float toon_sample_band_curve(float x) {
	uint width, height;
	band_curve.GetDimensions(width, height);
	return band_curve.SampleLevel(band_curve_sampler, float2(toon_lut_uv(x, float(width)), 0.5), 0.0).r;
}

fn toon_sample_band_curve(x: f32) -> f32 {
	let size = f32(textureDimensions(band_curve).x);
	return textureSampleLevel(band_curve, band_curve_sampler, vec2f(toon_lut_uv(x, size), 0.5), 0.0).r;
}

// Texels per tile side (the pattern is square).
fn hatch_texture_size() -> f32 {
	return f32(textureDimensions(hatch_pattern).x);
}

fn hatch_texel(uv: vec2f, lod: f32) -> vec4f {
	return textureSampleLevel(hatch_pattern, hatch_pattern_sampler, uv, lod);
}

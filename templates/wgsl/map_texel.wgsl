fn {{map}}_map_texel(uv: vec2f) -> vec4f {
	return textureSample({{map}}_map, {{map}}_map_sampler, uv);
}

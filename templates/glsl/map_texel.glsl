vec4 {{map}}_map_texel(vec2 uv) {
	return texture(sampler2D({{map}}_map, {{map}}_map_sampler), uv);
}

vec4 {{map}}_map_texel(vec2 uv) {
	return texture({{map}}_map, uv);
}

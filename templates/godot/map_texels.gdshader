{{#maps_base}}
vec4 base_map_texel(vec2 uv) {
	return texture(base_map, uv);
}

{{/maps_base}}
{{#maps_shade}}
vec4 shade_map_texel(vec2 uv) {
	return texture(shade_map, uv);
}

{{/maps_shade}}
{{#maps_normal}}
vec4 normal_map_texel(vec2 uv) {
	return texture(normal_map, uv);
}

{{/maps_normal}}
{{#maps_control}}
vec4 control_map_texel(vec2 uv) {
	return texture(control_map, uv);
}

{{/maps_control}}
{{#maps_emission}}
vec4 emission_map_texel(vec2 uv) {
	return texture(emission_map, uv);
}

{{/maps_emission}}

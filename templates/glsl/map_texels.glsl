{{#maps_base}}
vec4 base_map_texel(vec2 uv) {
	return texture(sampler2D(base_map, base_map_sampler), uv);
}

{{/maps_base}}
{{#maps_shade}}
vec4 shade_map_texel(vec2 uv) {
	return texture(sampler2D(shade_map, shade_map_sampler), uv);
}

{{/maps_shade}}
{{#maps_normal}}
vec4 normal_map_texel(vec2 uv) {
	return texture(sampler2D(normal_map, normal_map_sampler), uv);
}

{{/maps_normal}}
{{#maps_control}}
vec4 control_map_texel(vec2 uv) {
	return texture(sampler2D(control_map, control_map_sampler), uv);
}

{{/maps_control}}
{{#maps_emission}}
vec4 emission_map_texel(vec2 uv) {
	return texture(sampler2D(emission_map, emission_map_sampler), uv);
}

{{/maps_emission}}

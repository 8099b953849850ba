{{#maps_base}}
float4 base_map_texel(float2 uv) {
	return base_map.Sample(base_map_sampler, uv);
}

{{/maps_base}}
{{#maps_shade}}
float4 shade_map_texel(float2 uv) {
	return shade_map.Sample(shade_map_sampler, uv);
}

{{/maps_shade}}
{{#maps_normal}}
float4 normal_map_texel(float2 uv) {
	return normal_map.Sample(normal_map_sampler, uv);
}

{{/maps_normal}}
{{#maps_control}}
float4 control_map_texel(float2 uv) {
	return control_map.Sample(control_map_sampler, uv);
}

{{/maps_control}}
{{#maps_emission}}
float4 emission_map_texel(float2 uv) {
	return emission_map.Sample(emission_map_sampler, uv);
}

{{/maps_emission}}

float4 {{map}}_map_texel(float2 uv) {
	return {{map}}_map.Sample({{map}}_map_sampler, uv);
}

// 1 where view-space point p is lit by light 0, 0 where something nearer the light hides it.
float toon_received_shadow(float3 p) {
	float4 s = mul(view_to_shadow, float4(p, 1.0));
	float3 ndc = s.xyz / s.w;
	float2 uv = ndc.xy * 0.5 + 0.5;
	if (any(uv < 0.0) || any(uv > 1.0) || ndc.z > 1.0) return 1.0;
	float occluder = shadow_map.SampleLevel(shadow_sampler, uv, 0.0).r;
	return ndc.z - shadow_params.x <= occluder ? 1.0 : 0.0;
}

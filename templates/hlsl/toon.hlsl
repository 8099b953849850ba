// {{header}}
// Toon pass for HLSL (Shader Model 5.0+): vertex entry toon_vs, pixel entry toon_ps.
// The same resources as the GLSL version (docs/shader-interface.md); [[vk::binding]] gives the
// Vulkan set/binding, register() the D3D slot.

{{frame_block}}

{{material_block}}

{{#diffuse_curve}}
// The band curve LUT: lut_size x 1, red channel.
[[vk::binding(2, 0)]] Texture2D band_curve : register(t2);
[[vk::binding(3, 0)]] SamplerState band_curve_sampler : register(s3);

{{/diffuse_curve}}
{{#shadow}}
// Depth of the scene seen from light 0, and the matrix from view space to its clip space.
[[vk::binding(4, 0)]] Texture2D shadow_map : register(t4);
[[vk::binding(5, 0)]] SamplerState shadow_sampler : register(s5);
[[vk::binding(6, 0)]] cbuffer Shadow : register(b6) {
	float4x4 view_to_shadow;
	float4 shadow_params;  // x: depth bias
};

{{/shadow}}
struct ToonVertexInput {
	[[vk::location(0)]] float3 position : POSITION;
	[[vk::location(1)]] float3 normal : NORMAL;
};

struct ToonVaryings {
	float4 clip_position : SV_Position;
	[[vk::location(0)]] float3 view_position : TEXCOORD0;
	[[vk::location(1)]] float3 view_normal : TEXCOORD1;
};

{{helpers}}

{{#diffuse_curve}}
float toon_sample_band_curve(float x) {
	uint width, height;
	band_curve.GetDimensions(width, height);
	return band_curve.SampleLevel(band_curve_sampler, float2(toon_lut_uv(x, float(width)), 0.5), 0.0).r;
}

{{/diffuse_curve}}
{{#shadow}}
// 1 where view-space point p is lit by light 0, 0 where something nearer the light hides it.
float toon_received_shadow(float3 p) {
	float4 s = mul(view_to_shadow, float4(p, 1.0));
	float3 ndc = s.xyz / s.w;
	float2 uv = ndc.xy * 0.5 + 0.5;
	if (any(uv < 0.0) || any(uv > 1.0) || ndc.z > 1.0) return 1.0;
	float occluder = shadow_map.SampleLevel(shadow_sampler, uv, 0.0).r;
	return ndc.z - shadow_params.x <= occluder ? 1.0 : 0.0;
}

{{/shadow}}
{{lighting}}

{{host}}

ToonVaryings toon_vs(ToonVertexInput input) {
	ToonVaryings output;
	float4 p = mul(model_view, float4(input.position, 1.0));
	output.view_position = p.xyz;
	output.view_normal = mul((float3x3)normal_matrix, input.normal);
	output.clip_position = mul(projection, p);
	return output;
}

float4 toon_ps(ToonVaryings input) : SV_Target0 {
	return float4(toon_shade(input.view_position, input.view_normal), 1.0);
}

// {{header}}
// Hatch pass for HLSL (Shader Model 5.0+): vertex entry hatch_vs, pixel entry hatch_ps.
// Patterned shadow ink (docs/shading-model.md#hatching), alpha-blended over the toon pass: draw
// it after the toon pass with depth test less-or-equal, no depth write, and blending
// src_alpha / inv_src_alpha. The same resources as the GLSL version (docs/shader-interface.md).

{{frame_block}}

{{material_block}}

{{#texture_declarations}}
{{texture_declarations}}
{{/texture_declarations}}
struct HatchVertexInput {
	[[vk::location(0)]] float3 position : POSITION;
	[[vk::location(1)]] float3 normal : NORMAL;
{{#maps_alpha_cutout}}
	[[vk::location(2)]] float2 texcoord : TEXCOORD0;
{{/maps_alpha_cutout}}
};

struct HatchVaryings {
	float4 clip_position : SV_Position;
	[[vk::location(0)]] float3 view_position : TEXCOORD0;
	[[vk::location(1)]] float3 view_normal : TEXCOORD1;
{{#hatching_triplanar}}
	[[vk::location(2)]] float3 object_position : TEXCOORD2;
	[[vk::location(3)]] float3 object_normal : TEXCOORD3;
{{/hatching_triplanar}}
{{#maps_alpha_cutout}}
	[[vk::location(4)]] float2 uv : TEXCOORD4;
{{/maps_alpha_cutout}}
};

{{helpers}}

{{#hatch_band_curve}}
{{band_curve_sampler}}

{{/hatch_band_curve}}
{{#hatching_received_shadow}}
{{received_shadow}}

{{/hatching_received_shadow}}
{{#hatch_texture}}
// Texels per tile side (the pattern is square).
float hatch_texture_size() {
	uint width, height;
	hatch_pattern.GetDimensions(width, height);
	return float(width);
}

float4 hatch_texel(float2 uv, float lod) {
	return hatch_pattern.SampleLevel(hatch_pattern_sampler, uv, lod);
}

{{/hatch_texture}}
{{hatch_math}}
{{#maps_alpha_cutout}}

{{map_texels}}

{{surface}}
{{/maps_alpha_cutout}}

HatchVaryings hatch_vs(HatchVertexInput input) {
	HatchVaryings output;
	float4 p = mul(model_view, float4(input.position, 1.0));
	output.view_position = p.xyz;
	output.view_normal = mul((float3x3)normal_matrix, input.normal);
{{#maps_alpha_cutout}}
	output.uv = input.texcoord;
{{/maps_alpha_cutout}}
{{#hatching_triplanar}}
	// The pattern is projected in object space, so it sticks to the object as it moves.
	output.object_position = input.position;
	output.object_normal = input.normal;
{{/hatching_triplanar}}
	output.clip_position = mul(projection, p);
	return output;
}

float4 hatch_ps(HatchVaryings input) : SV_Target0 {
{{#hatching_received_shadow}}
	float shadow = toon_received_shadow(input.view_position, input.view_normal);
{{/hatching_received_shadow}}
{{^hatching_received_shadow}}
	float shadow = 1.0;
{{/hatching_received_shadow}}
	float depth = hatch_shadow_depth(hatch_key_n_dot_l(input.view_position, input.view_normal), shadow);
{{#hatching_screen}}
	// SV_Position.xy in the pixel stage is the pixel centre, as gl_FragCoord.xy.
	float coverage = hatch_coverage(input.clip_position.xy, viewport.y, depth);
{{/hatching_screen}}
{{#hatching_triplanar}}
	float coverage = hatch_coverage(input.object_position, input.object_normal, depth);
{{/hatching_triplanar}}
{{#maps_alpha_cutout}}
	// maps.alpha "cutout": no ink where the toon pass cut the surface away.
	clip(toon_alpha(input.uv) - alpha_cutoff);
{{/maps_alpha_cutout}}
	return float4(hatch_color, hatch_alpha(coverage, depth));
}

// {{header}}
// Toon pass for HLSL (Shader Model 5.0+): vertex entry toon_vs, pixel entry toon_ps.{{#hatching_folded}}
// The hatch ink is mixed in here (hatching.passes "folded", docs/hatching.md: no hatch pass).{{/hatching_folded}}
// The same resources as the GLSL version (docs/shader-interface.md); [[vk::binding]] gives the
// Vulkan set/binding, register() the D3D slot.

{{frame_block}}

{{material_block}}

{{#texture_declarations}}
{{texture_declarations}}
{{/texture_declarations}}
struct ToonVertexInput {
	[[vk::location(0)]] float3 position : POSITION;
	[[vk::location(1)]] float3 normal : NORMAL;
{{#maps_uv}}
	[[vk::location(2)]] float2 texcoord : TEXCOORD0;
{{/maps_uv}}
{{#maps_normal}}
	[[vk::location(3)]] float4 tangent : TANGENT;
{{/maps_normal}}
{{#maps_vertex_color}}
	[[vk::location(4)]] float4 color : COLOR;
{{/maps_vertex_color}}
};

struct ToonVaryings {
	float4 clip_position : SV_Position;
	[[vk::location(0)]] float3 view_position : TEXCOORD0;
	[[vk::location(1)]] float3 view_normal : TEXCOORD1;
{{#hatching_folded}}
{{#hatching_triplanar}}
	[[vk::location(2)]] float3 object_position : TEXCOORD2;
	[[vk::location(3)]] float3 object_normal : TEXCOORD3;
{{/hatching_triplanar}}
{{/hatching_folded}}
{{#maps_uv}}
	[[vk::location(4)]] float2 uv : TEXCOORD4;
{{/maps_uv}}
{{#maps_normal}}
	[[vk::location(5)]] float4 view_tangent : TEXCOORD5;
{{/maps_normal}}
{{#maps_vertex_color}}
	[[vk::location(6)]] float4 vertex_color : TEXCOORD6;
{{/maps_vertex_color}}
};

{{helpers}}

{{#diffuse_curve}}
{{band_curve_sampler}}

{{/diffuse_curve}}
{{#toon_shadow_map}}
{{received_shadow}}

{{/toon_shadow_map}}
{{#pass_maps}}
{{map_texels}}

{{surface}}

{{/pass_maps}}
{{lighting}}

{{host}}

{{#hatching_folded}}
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

// The ink's alpha at this fragment (the layered hatch pass computes the same, as its alpha).
float toon_hatch_alpha(ToonVaryings input) {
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
	return hatch_alpha(coverage, depth);
}

{{/hatching_folded}}
ToonVaryings toon_vs(ToonVertexInput input) {
	ToonVaryings output;
	float4 p = mul(model_view, float4(input.position, 1.0));
	output.view_position = p.xyz;
	output.view_normal = mul((float3x3)normal_matrix, input.normal);
{{#maps_uv}}
	output.uv = input.texcoord;
{{/maps_uv}}
{{#maps_normal}}
	// A tangent is a direction on the surface: it moves with model_view (w: the bitangent's sign).
	output.view_tangent = float4(mul((float3x3)model_view, input.tangent.xyz), input.tangent.w);
{{/maps_normal}}
{{#maps_vertex_color}}
	output.vertex_color = input.color;
{{/maps_vertex_color}}
{{#hatching_folded}}
{{#hatching_triplanar}}
	// The folded hatch pattern is projected in object space, so it sticks to the object.
	output.object_position = input.position;
	output.object_normal = input.normal;
{{/hatching_triplanar}}
{{/hatching_folded}}
	output.clip_position = mul(projection, p);
	return output;
}

float4 toon_ps(ToonVaryings input) : SV_Target0 {
{{#maps_surface}}
	ToonSurface surface = toon_surface({{surface_arguments}});
{{/maps_surface}}
{{#maps_normal}}
	float3 N = toon_normal_mapped(input.view_normal, input.view_tangent, normal_map_texel(normal_map_uv(input.uv)));
{{/maps_normal}}
{{#hatching_folded}}
	// Folded: the ink is mixed into the unclamped toon color here (layered blends it over the
	// stored color, which an 8-bit target has clamped: the two differ only where the toon exceeds 1).
	float3 toon = toon_shade(input.view_position, {{shading_normal}}{{shadow_argument}}{{#maps_surface}}, surface{{/maps_surface}});
{{#maps_alpha_cutout}}
	// maps.alpha "cutout", after the shading so its derivatives stay in uniform control flow.
	clip(toon_alpha(input.uv) - alpha_cutoff);
{{/maps_alpha_cutout}}
	return float4(lerp(toon, hatch_color, toon_hatch_alpha(input)), 1.0);
{{/hatching_folded}}
{{^hatching_folded}}
{{^maps_alpha_cutout}}
	return float4(toon_shade(input.view_position, {{shading_normal}}{{shadow_argument}}{{#maps_surface}}, surface{{/maps_surface}}), 1.0);
{{/maps_alpha_cutout}}
{{#maps_alpha_cutout}}
	float3 toon = toon_shade(input.view_position, {{shading_normal}}{{shadow_argument}}{{#maps_surface}}, surface{{/maps_surface}});
	// maps.alpha "cutout", after the shading so its derivatives stay in uniform control flow.
	clip(toon_alpha(input.uv) - alpha_cutoff);
	return float4(toon, 1.0);
{{/maps_alpha_cutout}}
{{/hatching_folded}}
}

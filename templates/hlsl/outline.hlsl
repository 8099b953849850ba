// {{header}}
// Outline pass for HLSL (Shader Model 5.0+): vertex entry outline_vs, pixel entry outline_ps.
// The inverted hull: draw with front faces culled.

{{frame_block}}

{{material_block}}

struct OutlineVertexInput {
	[[vk::location(0)]] float3 position : POSITION;
{{^outline_smoothed}}
	[[vk::location(1)]] float3 normal : NORMAL;
{{/outline_smoothed}}
{{#outline_smoothed}}
	// The normals at this position averaged: the hull stays closed at hard edges (outline.normals).
	[[vk::location(5)]] float3 smooth_normal : NORMAL1;
{{/outline_smoothed}}
{{#maps_alpha_cutout}}
	[[vk::location(2)]] float2 texcoord : TEXCOORD0;
{{/maps_alpha_cutout}}
};
{{#maps_alpha_cutout}}

struct OutlineVaryings {
	float4 clip_position : SV_Position;
	[[vk::location(4)]] float2 uv : TEXCOORD4;
};

{{texture_declarations}}
{{map_texels}}

{{surface}}
{{/maps_alpha_cutout}}

{{#outline_pixels}}
{{outline_math}}

{{/outline_pixels}}
{{^maps_alpha_cutout}}
float4 outline_vs(OutlineVertexInput input) : SV_Position {
{{#outline_model}}
	// Width in object units.
	return mul(projection, mul(model_view, float4(input.position + {{#outline_smoothed}}input.smooth_normal{{/outline_smoothed}}{{^outline_smoothed}}input.normal{{/outline_smoothed}} * outline_width, 1.0)));
{{/outline_model}}
{{#outline_pixels}}
	// Width in screen pixels: offset in clip space along the projected normal.
	float4 clip = mul(projection, mul(model_view, float4(input.position, 1.0)));
	float4 normal_clip = mul(projection, float4(mul((float3x3)normal_matrix, {{#outline_smoothed}}input.smooth_normal{{/outline_smoothed}}{{^outline_smoothed}}input.normal{{/outline_smoothed}}), 0.0));
	return outline_offset_clip(clip, normal_clip.xy, viewport.xy);
{{/outline_pixels}}
}

float4 outline_ps() : SV_Target0 {
	return float4(outline_color, 1.0);
}
{{/maps_alpha_cutout}}
{{#maps_alpha_cutout}}
OutlineVaryings outline_vs(OutlineVertexInput input) {
	OutlineVaryings output;
	output.uv = input.texcoord;
{{#outline_model}}
	// Width in object units.
	output.clip_position = mul(projection, mul(model_view, float4(input.position + input.normal * outline_width, 1.0)));
{{/outline_model}}
{{#outline_pixels}}
	// Width in screen pixels: offset in clip space along the projected normal.
	float4 clip = mul(projection, mul(model_view, float4(input.position, 1.0)));
	float4 normal_clip = mul(projection, float4(mul((float3x3)normal_matrix, input.normal), 0.0));
	output.clip_position = outline_offset_clip(clip, normal_clip.xy, viewport.xy);
{{/outline_pixels}}
	return output;
}

float4 outline_ps(OutlineVaryings input) : SV_Target0 {
	// maps.alpha "cutout": the hull is cut where the surface is, so no line outlines a hole.
	clip(toon_alpha(input.uv) - alpha_cutoff);
	return float4(outline_color, 1.0);
}
{{/maps_alpha_cutout}}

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
};

{{#outline_pixels}}
{{outline_math}}

{{/outline_pixels}}
float4 outline_vs(OutlineVertexInput input) : SV_Position {
{{#outline_model}}
	// Width in object units.
	return mul(projection, mul(model_view, float4(input.position + {{outline_normal}} * outline_width, 1.0)));
{{/outline_model}}
{{#outline_pixels}}
	// Width in screen pixels: offset in clip space along the projected normal.
	float4 clip = mul(projection, mul(model_view, float4(input.position, 1.0)));
	float4 normal_clip = mul(projection, float4(mul((float3x3)normal_matrix, {{outline_normal}}), 0.0));
	return outline_offset_clip(clip, normal_clip.xy, viewport.xy);
{{/outline_pixels}}
}

float4 outline_ps() : SV_Target0 {
	return float4(outline_color, 1.0);
}

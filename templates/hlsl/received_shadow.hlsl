// 1 where view-space point p (interpolated surface normal n) is lit by light 0, 0 where something
// nearer the light hides it. shadow_params.x is the depth bias; shadow_params.y the PCF radius r:
// the mean of (2r+1)^2 nearest-texel comparisons around the point (r = 0: one tap, a hard edge;
// at most 3).
// A surface turned away from the light (N.L <= 0) is in its own shadow, as a shadow ray from it
// says, and gets 0 without a lookup: the map holds only the faces toward the light, and just
// past the terminator a tessellated silhouette can leave nothing in front of the point there.
float toon_received_shadow(float3 p, float3 n) {
	float4 light = light_position[0];
	if (dot(n, light.xyz - p * light.w) <= 0.0) return 0.0;
	float4 s = mul(view_to_shadow, float4(p, 1.0));
	float3 ndc = s.xyz / s.w;
	float2 uv = ndc.xy * 0.5 + 0.5;
	if (any(uv < 0.0) || any(uv > 1.0) || ndc.z > 1.0) return 1.0;
	int radius = clamp(int(shadow_params.y), 0, 3);
	uint width, height;
	shadow_map.GetDimensions(width, height);
	float2 texel = 1.0 / float2(width, height);
	float lit = 0.0;
	for (int y = -radius; y <= radius; ++y) {
		for (int x = -radius; x <= radius; ++x) {
			float occluder = shadow_map.SampleLevel(shadow_sampler, uv + float2(x, y) * texel, 0.0).r;
			lit += ndc.z - shadow_params.x <= occluder ? 1.0 : 0.0;
		}
	}
	float taps = float(2 * radius + 1);
	return lit / (taps * taps);
}

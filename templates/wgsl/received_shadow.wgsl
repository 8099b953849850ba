// 1 where view-space point p (interpolated surface normal n) is lit by light 0, 0 where something
// nearer the light hides it. shadow_params.x is the depth bias; shadow_params.y the PCF radius r:
// the mean of (2r+1)^2 nearest-texel comparisons around the point (r = 0: one tap, a hard edge;
// at most 3).
// A surface turned away from the light (N.L <= 0) is in its own shadow, as a shadow ray from it
// says, and gets 0 without a lookup: the map holds only the faces toward the light, and just
// past the terminator a tessellated silhouette can leave nothing in front of the point there.
fn toon_received_shadow(p: vec3f, n: vec3f) -> f32 {
	let light = frame.light_position[0];
	if (dot(n, light.xyz - p * light.w) <= 0.0) { return 0.0; }
	let s = shadow.view_to_shadow * vec4f(p, 1.0);
	let ndc = s.xyz / s.w;
	let uv = ndc.xy * 0.5 + 0.5;
	if (any(uv < vec2f(0.0)) || any(uv > vec2f(1.0)) || ndc.z > 1.0) { return 1.0; }
	let radius = clamp(i32(shadow.shadow_params.y), 0, 3);
	let texel = 1.0 / vec2f(textureDimensions(shadow_map));
	var lit = 0.0;
	for (var y = -radius; y <= radius; y++) {
		for (var x = -radius; x <= radius; x++) {
			let occluder = textureSampleLevel(shadow_map, shadow_sampler, uv + vec2f(f32(x), f32(y)) * texel, 0);
			lit += select(0.0, 1.0, ndc.z - shadow.shadow_params.x <= occluder);
		}
	}
	let taps = f32(2 * radius + 1);
	return lit / (taps * taps);
}

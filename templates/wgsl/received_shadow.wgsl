// 1 where view-space point p is lit by light 0, 0 where something nearer the light hides it.
fn toon_received_shadow(p: vec3f) -> f32 {
	let s = shadow.view_to_shadow * vec4f(p, 1.0);
	let ndc = s.xyz / s.w;
	let uv = ndc.xy * 0.5 + 0.5;
	if (any(uv < vec2f(0.0)) || any(uv > vec2f(1.0)) || ndc.z > 1.0) { return 1.0; }
	let occluder = textureSampleLevel(shadow_map, shadow_sampler, uv, 0);
	return select(0.0, 1.0, ndc.z - shadow.shadow_params.x <= occluder);
}

// 1 where view-space point p is lit by light 0, 0 where something nearer the light hides it.
float toon_received_shadow(vec3 p) {
	vec4 s = view_to_shadow * vec4(p, 1.0);
	vec3 ndc = s.xyz / s.w;
	vec2 uv = ndc.xy * 0.5 + 0.5;
	if (any(lessThan(uv, vec2(0.0))) || any(greaterThan(uv, vec2(1.0))) || ndc.z > 1.0) return 1.0;
	float occluder = textureLod(sampler2D(shadow_map, shadow_sampler), uv, 0.0).r;
	return ndc.z - shadow_params.x <= occluder ? 1.0 : 0.0;
}

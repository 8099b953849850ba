#version 450
// {{header}}
// Toon pass, fragment stage. Interface: docs/shader-interface.md.

layout(location = 0) in vec3 view_position;
layout(location = 1) in vec3 view_normal;

layout(location = 0) out vec4 out_color;

{{frame_block}}

{{material_block}}

{{#diffuse_curve}}
// The band curve LUT: lut_size x 1, red channel.
layout(set = 0, binding = 2) uniform texture2D band_curve;
layout(set = 0, binding = 3) uniform sampler band_curve_sampler;

{{/diffuse_curve}}
{{#shadow}}
// Depth of the scene seen from light 0, and the matrix from view space to its clip space.
layout(set = 0, binding = 4) uniform texture2D shadow_map;
layout(set = 0, binding = 5) uniform sampler shadow_sampler;
layout(std140, set = 0, binding = 6) uniform Shadow {
	mat4 view_to_shadow;
	vec4 shadow_params;  // x: depth bias
};

{{/shadow}}
{{helpers}}

{{#diffuse_curve}}
float toon_sample_band_curve(float x) {
	float size = float(textureSize(sampler2D(band_curve, band_curve_sampler), 0).x);
	return textureLod(sampler2D(band_curve, band_curve_sampler), vec2(toon_lut_uv(x, size), 0.5), 0.0).r;
}

{{/diffuse_curve}}
{{#shadow}}
// 1 where view-space point p is lit by light 0, 0 where something nearer the light hides it.
float toon_received_shadow(vec3 p) {
	vec4 s = view_to_shadow * vec4(p, 1.0);
	vec3 ndc = s.xyz / s.w;
	vec2 uv = ndc.xy * 0.5 + 0.5;
	if (any(lessThan(uv, vec2(0.0))) || any(greaterThan(uv, vec2(1.0))) || ndc.z > 1.0) return 1.0;
	float occluder = textureLod(sampler2D(shadow_map, shadow_sampler), uv, 0.0).r;
	return ndc.z - shadow_params.x <= occluder ? 1.0 : 0.0;
}

{{/shadow}}
{{lighting}}

{{host}}

void main() {
	out_color = vec4(toon_shade(view_position, view_normal), 1.0);
}

#version 450
// The accompanying study's toon shader (week 2), written by hand the way its author wrote it in
// Godot, ported line for line to GLSL 450 with toonc's host interface. It is the reference input
// for `toonc cost`: what a hand-written shader of this look costs, against what toonc emits.
// Kept as the study had it: ALBEDO multiplied inside the light loop, no guards on pow or
// normalize, the curve sampled clamped to [0.01, 0.99] as its week 4 fix did.

layout(location = 0) in vec3 view_position;
layout(location = 1) in vec3 view_normal;
layout(location = 0) out vec4 out_color;

layout(std140, set = 0, binding = 0) uniform Frame {
	mat4 model_view;
	mat4 projection;
	mat4 normal_matrix;
	vec4 viewport;
	vec4 light_position[4];
	vec4 light_color[4];
	ivec4 light_count;
};

layout(std140, set = 0, binding = 1) uniform StudyMaterial {
	vec3 albedo;
	float gloss;
	float shininess;
	float rim_threshold;
	float rim_spread;
};

layout(set = 0, binding = 2) uniform texture2D diffuse_steps;
layout(set = 0, binding = 3) uniform sampler diffuse_steps_sampler;

void main() {
	vec3 N = normalize(view_normal);
	vec3 VIEW = normalize(-view_position);
	vec3 diffuse_light = vec3(0.0);
	vec3 specular_light = vec3(0.0);
	for (int i = 0; i < light_count.x; ++i) {
		vec3 LIGHT = normalize(light_position[i].xyz);
		vec3 LIGHT_COLOR = light_color[i].rgb;
		vec3 halfway = normalize(VIEW + LIGHT);
		float NdotL = dot(N, LIGHT);

		float diffuseIntensity = max(NdotL, 0.);
		float stepper = texture(sampler2D(diffuse_steps, diffuse_steps_sampler), vec2(clamp(diffuseIntensity, 0.01, 0.99), 0.)).r;
		float litness = clamp(log2(1. + stepper), 0., 1.);
		diffuseIntensity *= litness;

		float specularIntensity = max(dot(N, halfway), 0.);
		specularIntensity = pow(specularIntensity, gloss * gloss) * step(0.0000001, shininess);

		vec3 diffuse = albedo * LIGHT_COLOR * diffuseIntensity;
		vec3 specular = LIGHT_COLOR * step(0.1, specularIntensity);

		float rimLightIntensity = 1. - dot(VIEW, N);
		float inverteRimthreshold = 1. - rim_threshold;
		float invertedRimSpread = 1. - rim_spread;
		float rimLight = rimLightIntensity * pow(NdotL, invertedRimSpread);
		rimLight = step(inverteRimthreshold, rimLight) * rimLight;
		diffuse += rimLight;

		diffuse = clamp(diffuse, 0., 1.);
		specular = clamp(specular, 0., 1.);
		diffuse_light += diffuse;
		specular_light += specular;
	}
	out_color = vec4(diffuse_light + specular_light, 1.0);
}

// ---- toonc host interface (templates/common/toon_host.glsl) ----
// GLSL and HLSL only: reads the lights of the Frame block (docs/shader-interface.md) and runs
// the toon model for each. Godot's engine does this part itself and calls light().

// Direction toward light i from view-space point p, and the light's radiance there.
void toon_light_at(int i, vec3 p, out vec3 L, out vec3 radiance) {
{{#lights_point}}
	vec4 light = light_position[i];
	// w = 0: xyz is the direction toward the light; w = 1: xyz is the light's position.
	vec3 to_light = light.xyz - p * light.w;
	float dist = length(to_light);
	L = toon_safe_normalize(to_light);
	float range = max(light_color[i].w, 0.0001);
	float falloff = clamp(1.0 - (dist / range) * (dist / range), 0.0, 1.0);
	radiance = light_color[i].rgb * mix(1.0, falloff * falloff, light.w);
{{#lights_spot}}
	// Spot lights, Godot's SpotLight3D cone: light_spot[i].xyz is where the cone points, .w the
	// cosine of its half angle; light_spot_params[i].x is spot_angle_attenuation, .y 1 for a
	// spot and 0 for any other light.
	float cone_cos = light_spot[i].w;
	float spot_cos = max(dot(-L, light_spot[i].xyz), cone_cos);
	float spot_rim = max((1.0 - spot_cos) / max(1.0 - cone_cos, 0.0001), 0.0001);
	radiance *= mix(1.0, 1.0 - pow(spot_rim, light_spot_params[i].x), light_spot_params[i].y);
{{/lights_spot}}
{{/lights_point}}
{{^lights_point}}
	// The scene has directional lights only: xyz is the direction toward the light.
	L = toon_safe_normalize(light_position[i].xyz);
	radiance = light_color[i].rgb;
{{/lights_point}}
}

// The toon color of a fragment at view-space position p with interpolated normal n{{#shadow}} and
// light 0's received shadow key_shadow (only the key light receives shadows){{/shadow}}{{#maps_surface}},
// given what the maps give it{{/maps_surface}}.
vec3 toon_shade(vec3 p, vec3 n{{#shadow}}, float key_shadow{{/shadow}}{{#maps_surface}}, ToonSurface surface{{/maps_surface}}) {
	vec3 N = toon_safe_normalize(n);
	vec3 V = toon_safe_normalize(-p);
	vec3 diffuse = vec3(0.0, 0.0, 0.0);
{{#specular}}
	vec3 specular = vec3(0.0, 0.0, 0.0);
{{/specular}}
{{#lights_accumulate}}
	vec4 sum = vec4(0.0, 0.0, 0.0, 0.0);
{{/lights_accumulate}}
{{#lights_single}}
	// The scene has one light: light 0, no loop.
	vec3 L;
	vec3 radiance;
	toon_light_at(0, p, L, radiance);
{{^lights_accumulate}}
	toon_light(N, V, L, radiance{{#shadow}}, key_shadow{{/shadow}}{{#maps_lighting}}, surface{{/maps_lighting}}, diffuse{{#specular}}, specular{{/specular}});
{{/lights_accumulate}}
{{#lights_accumulate}}
	toon_accumulate_light(N, V, L, radiance{{#shadow}}, key_shadow{{/shadow}}{{#maps_lighting}}, surface{{/maps_lighting}}, sum{{#specular}}, specular{{/specular}});
{{/lights_accumulate}}
{{/lights_single}}
{{^lights_single}}
	// A uniform loop bound keeps the derivatives (dFdx, dFdy) in uniform control flow.
	int count = min(light_count.x, 4);
	for (int i = 0; i < count; ++i) {
		vec3 L;
		vec3 radiance;
		toon_light_at(i, p, L, radiance);
{{^lights_accumulate}}
		toon_light(N, V, L, radiance{{#shadow}}, i == 0 ? key_shadow : 1.0{{/shadow}}{{#maps_lighting}}, surface{{/maps_lighting}}, diffuse{{#specular}}, specular{{/specular}});
{{/lights_accumulate}}
{{#lights_accumulate}}
		toon_accumulate_light(N, V, L, radiance{{#shadow}}, i == 0 ? key_shadow : 1.0{{/shadow}}{{#maps_lighting}}, surface{{/maps_lighting}}, sum{{#specular}}, specular{{/specular}});
{{/lights_accumulate}}
	}
{{/lights_single}}
{{#lights_accumulate}}
	diffuse = toon_resolve_accumulated(N, V, sum{{#maps_lighting}}, surface{{/maps_lighting}});
{{/lights_accumulate}}
	return {{#maps_base}}surface.albedo{{/maps_base}}{{^maps_base}}base_color{{/maps_base}} * ({{#ambient}}ambient_color + {{/ambient}}diffuse){{#specular}} + specular{{/specular}}{{#maps_emission}} + surface.emission{{/maps_emission}};
}

// {{header}}
// Hatch pass for Godot 4.3+: the toon material's next_pass (docs/shading-model.md#hatching), as
// in the study's week 4. An alpha mask: the ink color wherever the key light leaves shade, in
// the pattern's strokes; transparent elsewhere.{{#hatching_received_shadow}} It owns the received shadows (ATTENUATION),
// so the toon pass under it leaves them out.{{/hatching_received_shadow}}
shader_type spatial;
render_mode blend_mix, depth_draw_never, cull_back, ambient_light_disabled, specular_disabled;

{{uniforms}}
{{^baked}}

{{color_space}}

// The toon pass under the ink. The Compatibility renderer (OUTPUT_IS_SRGB) keeps the frame
// sRGB-encoded and blends a transparent pass over the encoded values, which darkens a partly
// transparent ink against the linear-light blend of the other targets (measured: docs/godot.md,
// "Godot parity"); there this pass reads what is under it and blends in linear light itself.
// Forward+ and Mobile blend in linear light and leave it unread (the engine still copies it).
uniform sampler2D toon_under : hint_screen_texture, filter_nearest;
{{/baked}}

{{#texture_declarations}}
{{texture_declarations}}
{{/texture_declarations}}
{{#hatching_triplanar}}
// Object-space position and normal, for the triplanar projection.
varying vec3 object_position;
varying vec3 object_normal;

{{/hatching_triplanar}}
{{helpers}}

{{#hatch_band_curve}}
{{band_curve_sampler}}

{{/hatch_band_curve}}
{{#hatch_texture}}
// Texels per tile side (the pattern is square).
float hatch_texture_size() {
	return float(textureSize(hatch_pattern, 0).x);
}

vec4 hatch_texel(vec2 uv, float lod) {
	return textureLod(hatch_pattern, uv, lod);
}

{{/hatch_texture}}
{{hatch_math}}

{{#maps_alpha_cutout}}
{{map_texels}}

{{surface}}

{{/maps_alpha_cutout}}
{{#hatching_triplanar}}
void vertex() {
	object_position = VERTEX;
	object_normal = NORMAL;
}

{{/hatching_triplanar}}
void fragment() {
	// The ink shows as emitted color (no lighting on it); light() decides where it is drawn.
	ALBEDO = vec3(0.0, 0.0, 0.0);
{{^baked}}
	EMISSION = OUTPUT_IS_SRGB ? vec3(0.0, 0.0, 0.0) : hatch_color;  // Compatibility: light() blends
{{/baked}}
{{#baked}}
	EMISSION = hatch_color;
{{/baked}}
	ALPHA = 0.0;
{{#maps_alpha_cutout}}
	// maps.alpha "cutout": no ink where the toon pass cut the surface away.
	if (toon_alpha(UV) < alpha_cutoff) {
		discard;
	}
{{/maps_alpha_cutout}}
}

void light() {
	// The key light is the directional light (GLSL/HLSL: light 0); other lights leave the mask alone.
	if (LIGHT_IS_DIRECTIONAL) {
{{#hatching_received_shadow}}
		float depth = hatch_shadow_depth(dot(NORMAL, LIGHT), ATTENUATION);
{{/hatching_received_shadow}}
{{^hatching_received_shadow}}
		float depth = hatch_shadow_depth(dot(NORMAL, LIGHT), 1.0);
{{/hatching_received_shadow}}
{{#hatching_screen}}
		float coverage = hatch_coverage(FRAGCOORD.xy, VIEWPORT_SIZE.y, depth);
{{/hatching_screen}}
{{#hatching_triplanar}}
		float coverage = hatch_coverage(object_position, object_normal, depth);
{{/hatching_triplanar}}
{{^baked}}
		float ink = hatch_alpha(coverage, depth);
		if (OUTPUT_IS_SRGB) {
			// ink over the toon color in linear light, written opaque where there is ink
			// (SPECULAR_LIGHT reaches the output as it is); elsewhere nothing is written.
			vec3 under = toon_frame_color(texture(toon_under, SCREEN_UV).rgb);
			SPECULAR_LIGHT = mix(under, toon_linear_color(hatch_color), ink);
			ALPHA = step(0.000001, ink);
		} else {
			ALPHA = ink;
		}
{{/baked}}
{{#baked}}
		ALPHA = hatch_alpha(coverage, depth);
{{/baked}}
	}
}

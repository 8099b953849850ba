// The sRGB transfer curve, decoding.
vec3 toon_srgb_to_linear(vec3 c) {
	return mix(c / 12.92, pow((c + 0.055) / 1.055, vec3(2.4)), step(vec3(0.04045), c));
}
{{#color_space_srgb_encode}}

// The sRGB transfer curve, encoding.
vec3 toon_linear_to_srgb(vec3 linear) {
	return mix(linear * 12.92, 1.055 * pow(linear, vec3(1.0 / 2.4)) - 0.055, step(vec3(0.0031308), linear));
}
{{/color_space_srgb_encode}}
{{#color_space_power_decode}}

// Compatibility's own encode of the frame, 1.055 x^(1/2.4) - 0.055, has no linear segment: its
// inverse is the power curve alone. The exact curve (toon_srgb_to_linear) decodes the darkest
// bytes up to half too low (byte 2: 0.0006 for 0.0012; measured on comic_ink's hatch,
// docs/godot.md).
vec3 toon_power_to_linear(vec3 c) {
	return pow((c + 0.055) / 1.055, vec3(2.4));
}
{{/color_space_power_decode}}
{{#color_space_pass}}

// Colors for the toon model, which works in linear light. Godot's Compatibility renderer
// (OUTPUT_IS_SRGB) hands `source_color` uniforms over as the sRGB-encoded values the material
// holds and converts ALBEDO and EMISSION to linear itself; Forward+ and Mobile hand them over
// linear. light() therefore decodes them here (the exact sRGB curve), and EMISSION is encoded
// back where Godot expects sRGB. Measured in Godot 4.6 (docs/godot.md, "Godot parity").
vec3 toon_linear_color(vec3 c) {
	if (OUTPUT_IS_SRGB) {
		return toon_srgb_to_linear(c);
	}
	return c;
}
{{/color_space_pass}}

{{#color_space_emission}}
// The Compatibility renderer decodes EMISSION with the cubic fit
// e * (e * (e * 0.305306011 + 0.682171111) + 0.012522878), not the exact curve (measured: it
// gives Godot's output at every value tried, docs/godot.md). So the value handed over is the
// cubic's inverse, by Newton's method from the exact encoding (already within 2%: three steps
// reach float precision), and the engine's decode gives `linear` back.
vec3 toon_emission_color(vec3 linear) {
	if (OUTPUT_IS_SRGB) {
		vec3 e = toon_linear_to_srgb(linear);
		for (int i = 0; i < 3; i++) {
			vec3 decoded = e * (e * (e * 0.305306011 + 0.682171111) + 0.012522878);
			vec3 slope = e * (e * 0.915918033 + 1.364342222) + 0.012522878;
			e = max(e - (decoded - linear) / slope, vec3(0.0));
		}
		return e;
	}
	return linear;
}

{{/color_space_emission}}
{{#color_space_frame}}
// The frame Godot drew, read back (hint_screen_texture), to linear: Compatibility holds it
// in its own encoding; Forward+ and Mobile hand it over linear.
vec3 toon_frame_color(vec3 c) {
	if (OUTPUT_IS_SRGB) {
		return toon_power_to_linear(c);
	}
	return c;
}
{{/color_space_frame}}
{{#color_space_resolve}}
// A viewport's texture, shown by a canvas shader, holds sRGB-encoded bytes in every renderer:
// Compatibility's encoding there, the sRGB curve elsewhere. Decode and encode with the same
// pair, so that a pixel whose samples agree keeps its byte.
vec3 toon_view_to_linear(vec3 c) {
#if CURRENT_RENDERER == RENDERER_COMPATIBILITY
	return toon_power_to_linear(c);
#else
	return toon_srgb_to_linear(c);
#endif
}

vec3 toon_linear_to_view(vec3 linear) {
#if CURRENT_RENDERER == RENDERER_COMPATIBILITY
	return 1.055 * pow(linear, vec3(1.0 / 2.4)) - 0.055;
#else
	return toon_linear_to_srgb(linear);
#endif
}
{{/color_space_resolve}}

vec4 {{map}}_map_texel(vec2 uv) {
{{#map_linear_color}}
{{^baked}}
	// The toon math reads these texels as linear light; the Compatibility renderer hands a
	// source_color texture over sRGB-encoded (Forward+ decodes it itself), as its colors.
	vec4 texel = texture({{map}}_map, uv);
	return vec4(toon_linear_color(texel.rgb), texel.a);
{{/baked}}
{{#baked}}
	return texture({{map}}_map, uv);
{{/baked}}
{{/map_linear_color}}
{{^map_linear_color}}
	return texture({{map}}_map, uv);
{{/map_linear_color}}
}

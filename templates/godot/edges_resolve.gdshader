// {{header}}
// Anti-aliased edge lines for Godot 4.3+ (docs/godot.md, "Anti-aliased lines"): the 3D view is
// drawn N times wider and taller in a SubViewport, with the edge material's edge_supersampling
// (and the toon material's *_feather_px and a pixel outline's width) N times larger, and this
// shader shows that viewport at its own size, each pixel the mean of its N x N samples in linear
// light: the lines' coverage of a pixel becomes its blend. Put it on a TextureRect whose texture
// is the SubViewport's ViewportTexture, sized to the picture (stretch mode Scale).
//
// Not Viewport.scaling_3d_scale: measured in Compatibility, its bilinear filter averages the
// sRGB-encoded bytes (a half-covered black line over white comes out 128, not 188), and the
// scaled frame encodes its darkest values lower.
shader_type canvas_item;

// Samples per pixel along each axis: the edge material's edge_supersampling.
uniform int samples_per_side : hint_range(1, 4, 1) = 2;

{{color_space}}

void fragment() {
	int n = max(samples_per_side, 1);
	// The first sample of this pixel's block: UV is the pixel's center in the picture.
	ivec2 first = ivec2(floor(UV * vec2(textureSize(TEXTURE, 0)) / float(n))) * n;
	vec3 sum = vec3(0.0);
	for (int j = 0; j < n; j++) {
		for (int i = 0; i < n; i++) {
			sum += toon_view_to_linear(texelFetch(TEXTURE, first + ivec2(i, j), 0).rgb);
		}
	}
	COLOR = vec4(toon_linear_to_view(sum / float(n * n)), 1.0);
}

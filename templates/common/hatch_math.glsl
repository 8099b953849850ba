// ---- toonc shading library: hatching (templates/common/hatch_math.glsl) ----
// Patterned shadow ink (docs/shading-model.md#hatching). The layer finds how deep in shade a
// fragment is (0 = fully lit, 1 = deepest), looks the pattern up at the fragment's tile
// coordinates and returns the ink's alpha; the skeleton blends hatch_color over the toon color.

{{^godot}}
// N.L of light 0, the key light, at view-space point p with normal n (GLSL and HLSL; Godot's
// light() gets LIGHT from the engine). Without any light the fragment is in full shade.
float hatch_key_n_dot_l(vec3 p, vec3 n) {
	if (light_count.x < 1) return -1.0;
	vec4 light = light_position[0];
	// w = 0: xyz is the direction toward the light; w = 1: xyz is the light's position.
	vec3 L = toon_safe_normalize(light.xyz - p * light.w);
	return dot(toon_safe_normalize(n), L);
}

{{/godot}}
{{#hatching_banded}}
// How lit the toon bands make a fragment with diffuse d = clamp(N.L, 0, 1): 1 in the lit band,
// 0 in the unlit one{{#diffuse_bands}}, a step between them per band{{/diffuse_bands}}. Hard edges, so the mask follows the cel edge.
float hatch_banded_light(float d) {
{{#diffuse_step}}
	return toon_hard_step(band_threshold, d);
{{/diffuse_step}}
{{#diffuse_bands}}
	float lit = 0.0;
{{hatch_band_lines}}
	return lit;
{{/diffuse_bands}}
{{#diffuse_curve}}
	// Sampled clamped at the LUT's texel centres, so the lit end never wraps into shade.
	float curve = toon_sample_band_curve(d);
{{#diffuse_curve_log2_remap}}
	return clamp(log2(1.0 + curve), 0.0, 1.0);
{{/diffuse_curve_log2_remap}}
{{^diffuse_curve_log2_remap}}
	return clamp(curve, 0.0, 1.0);
{{/diffuse_curve_log2_remap}}
{{/diffuse_curve}}
}

{{/hatching_banded}}
// Shadow depth in [0, 1]: 1 - light x received shadow. `n_dot_l` is the key light's N.L,
// `shadow` its received-shadow factor (1 = unshadowed).
float hatch_shadow_depth(float n_dot_l, float shadow) {
{{#hatching_banded}}
	float light = hatch_banded_light(clamp(n_dot_l, 0.0, 1.0));
{{/hatching_banded}}
{{#hatching_continuous}}
	// Continuous tone: 1 from N.L = hatch_tone_start up, falling smoothly to 0 at N.L = -1, so
	// the density keeps growing across the unlit side instead of stopping at the terminator.
	float light = clamp((n_dot_l + 1.0) / max(hatch_tone_start + 1.0, 0.0001), 0.0, 1.0);
{{/hatching_continuous}}
	return clamp(1.0 - light * shadow, 0.0, 1.0);
}

{{#hatching_rotation}}
// uv turned counter-clockwise by hatch_rotation_degrees.
vec2 hatch_rotate(vec2 uv) {
	float a = radians(hatch_rotation_degrees);
	float c = cos(a);
	float s = sin(a);
	return vec2(c * uv.x - s * uv.y, s * uv.x + c * uv.y);
}

{{/hatching_rotation}}
{{#hatching_screen}}
// Tile coordinates of a pixel: pixels divided by the tile's size in pixels, so tiles stay square
// at any aspect ratio and cover the same fraction of the screen height at any resolution. A
// scale of 0 is kept at a tiny positive size (the pattern then averages out, it never divides by 0).
vec2 hatch_screen_uv(vec2 frag_px, float viewport_height) {
	vec2 uv = frag_px / max(hatch_scale * viewport_height, 0.0001);
{{#hatching_rotation}}
	uv = hatch_rotate(uv);
{{/hatching_rotation}}
	return uv;
}

{{#hatch_texture}}
// Mip level for a texture of `texture_size` texels per tile: log2 of texels per pixel, one level
// sharper (a threshold blurred to gray would fill in instead of drawing strokes; the soft edge
// hides the slight minification). Exact in screen space, so no derivatives are needed.
float hatch_screen_lod(float texture_size, float viewport_height) {
	return max(log2(texture_size / max(hatch_scale * viewport_height, 0.0001)) - 1.0, 0.0);
}

{{/hatch_texture}}
{{/hatching_screen}}
{{#hatching_triplanar}}
// Triplanar blend weights from the object-space normal: sharp, so each face shows one projection.
vec3 hatch_triplanar_weights(vec3 n) {
	vec3 w = abs(n);
	w = w * w;
	w = w * w;
	return w / max(w.x + w.y + w.z, 0.000001);
}

// Object-space position as tile coordinates on one projection plane.
vec2 hatch_object_uv(vec2 plane_position) {
	vec2 uv = plane_position / max(hatch_scale, 0.0001);
{{#hatching_rotation}}
	uv = hatch_rotate(uv);
{{/hatching_rotation}}
	return uv;
}

{{/hatching_triplanar}}
{{#hatching_procedural}}
// The pattern value at tile coordinate uv: 0 on a stroke's centre line, rising to 1 between
// strokes. A texel draws once the shade's density exceeds its value, so strokes thicken with depth.
float hatch_procedural_value(vec2 uv) {
{{#hatching_procedural_lines}}
	return abs(fract(uv.y) - 0.5) * 2.0;
{{/hatching_procedural_lines}}
{{#hatching_procedural_cross_hatch}}
	// The second, diagonal set only starts at half density: deep shade adds strokes, light shade
	// keeps the first set alone (nested stroke sets).
	float first = abs(fract(uv.y) - 0.5) * 2.0;
	float second = abs(fract((uv.x + uv.y) * 0.70710678) - 0.5) * 2.0;
	return min(first, 0.5 + 0.5 * second);
{{/hatching_procedural_cross_hatch}}
{{#hatching_procedural_dots}}
	// Halftone: distance from the cell's centre, 1 at its corners.
	return length(fract(uv) - vec2(0.5, 0.5)) * 1.41421356;
{{/hatching_procedural_dots}}
}

// How much of a pixel a procedural tile still resolves: 1 at 2 px per tile and above, 0 at 1 px
// and below, where the pattern would only alias into speckle and its mean coverage is used instead.
float hatch_procedural_detail(vec2 uv) {
	float tiles_per_px = max(max(fwidth(uv.x), fwidth(uv.y)), 0.000001);
	return clamp(1.0 / tiles_per_px - 1.0, 0.0, 1.0);
}

{{/hatching_procedural}}
{{#hatching_thresholds}}
// Ink coverage of a pattern value v at shadow depth `depth`: the density grows with depth up to
// hatch_max_density; a value below the density draws.
float hatch_threshold_coverage(float v, float depth) {
	float density = depth * hatch_max_density;
{{#hatching_soft}}
	// A soft edge hatch_edge_softness wide{{#hatching_procedural}} (at least one pixel's change of v){{/hatching_procedural}}: never a 0 / 0.
	float w = max({{#hatching_procedural}}max(hatch_edge_softness, fwidth(v)){{/hatching_procedural}}{{^hatching_procedural}}hatch_edge_softness{{/hatching_procedural}}, 0.00001);
	return clamp((density - v) / w, 0.0, 1.0);
{{/hatching_soft}}
{{^hatching_soft}}
	return 1.0 - step(density, v);
{{/hatching_soft}}
}

{{/hatching_thresholds}}
{{#hatching_threshold_texture}}
// How much stroke detail a mip level still holds: the finest strokes are 1/16 of a tile apart, so
// from lod log2(size / 32) on they are under 2 texels apart and blur into gray, and a blurred
// threshold would lose the light tones. There the coverage fades to its mean, the density itself
// (generated textures are tone-calibrated: density t covers a fraction t).
float hatch_texture_detail(float lod, float texture_size) {
	return clamp(log2(texture_size / 32.0) - lod, 0.0, 1.0);
}

{{/hatching_threshold_texture}}
{{#hatching_rgb_texture}}
// Ink coverage from an R, G, B hatch texel (dark = stroke): R is the light-shade pattern, G the
// middle, B the deep one; between them the patterns cross-fade with depth.
float hatch_rgb_coverage(vec3 texel, float depth) {
	vec3 ink = vec3(1.0, 1.0, 1.0) - clamp(texel, 0.0, 1.0);
	float level = depth * 3.0;
	float coverage = mix(ink.r, ink.g, clamp(level - 1.0, 0.0, 1.0));
	return mix(coverage, ink.b, clamp(level - 2.0, 0.0, 1.0));
}

{{/hatching_rgb_texture}}
{{#hatching_triplanar}}
{{#hatch_texture}}
// Mip level from how fast the tile coordinates change per pixel (the triplanar footprint varies),
// one level sharper, as in screen space.
float hatch_derivative_lod(vec2 uv, float texture_size) {
	float tiles_per_px = max(max(fwidth(uv.x), fwidth(uv.y)), 0.000001);
	return max(log2(tiles_per_px * texture_size) - 1.0, 0.0);
}

{{/hatch_texture}}
{{/hatching_triplanar}}
// Ink coverage of the pattern at tile coordinates uv (`lod`: the texture's mip level) and depth.
float hatch_tile_coverage(vec2 uv, float lod, float depth) {
{{#hatching_threshold_texture}}
	float resolved = hatch_threshold_coverage(hatch_texel(uv, lod).r, depth);
	return mix(depth * hatch_max_density, resolved, hatch_texture_detail(lod, hatch_texture_size()));
{{/hatching_threshold_texture}}
{{#hatching_rgb_texture}}
	return hatch_rgb_coverage(hatch_texel(uv, lod).rgb, depth);
{{/hatching_rgb_texture}}
{{#hatching_procedural}}
	float resolved = hatch_threshold_coverage(hatch_procedural_value(uv), depth);
	return mix(depth * hatch_max_density, resolved, hatch_procedural_detail(uv));
{{/hatching_procedural}}
}

{{#hatching_screen}}
// Ink coverage at pixel frag_px (screen space).
float hatch_coverage(vec2 frag_px, float viewport_height, float depth) {
	vec2 uv = hatch_screen_uv(frag_px, viewport_height);
{{#hatch_texture}}
	return hatch_tile_coverage(uv, hatch_screen_lod(hatch_texture_size(), viewport_height), depth);
{{/hatch_texture}}
{{^hatch_texture}}
	return hatch_tile_coverage(uv, 0.0, depth);
{{/hatch_texture}}
}

{{/hatching_screen}}
{{#hatching_triplanar}}
// Ink coverage at object-space point p with object-space normal n: the three planar projections,
// blended by how much the surface faces each axis.
float hatch_coverage(vec3 p, vec3 n, float depth) {
	vec3 w = hatch_triplanar_weights(n);
	vec2 uv_x = hatch_object_uv(p.yz);
	vec2 uv_y = hatch_object_uv(p.zx);
	vec2 uv_z = hatch_object_uv(p.xy);
{{#hatch_texture}}
	float size = hatch_texture_size();
	return w.x * hatch_tile_coverage(uv_x, hatch_derivative_lod(uv_x, size), depth) +
		w.y * hatch_tile_coverage(uv_y, hatch_derivative_lod(uv_y, size), depth) +
		w.z * hatch_tile_coverage(uv_z, hatch_derivative_lod(uv_z, size), depth);
{{/hatch_texture}}
{{^hatch_texture}}
	return w.x * hatch_tile_coverage(uv_x, 0.0, depth) + w.y * hatch_tile_coverage(uv_y, 0.0, depth) +
		w.z * hatch_tile_coverage(uv_z, 0.0, depth);
{{/hatch_texture}}
}

{{/hatching_triplanar}}
// The ink's alpha: none where fully lit; the opacity rises from hatch_light_shade_opacity in the
// lightest shade to hatch_opacity in the deepest, so light shade stays less pronounced.
float hatch_alpha(float coverage, float depth) {
	float in_shade = 1.0 - step(depth, 0.0);
	return clamp(coverage, 0.0, 1.0) * in_shade * mix(hatch_light_shade_opacity, hatch_opacity, depth);
}

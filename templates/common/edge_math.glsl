// ---- toonc shading library: screen-space edges (templates/common/edge_math.glsl) ----
// One source for every target. The skeleton defines the fetches this file calls:
//   vec3  edge_fetch_color(ivec2 q)      linear scene color at pixel q (already clamped)
//   vec3  edge_fetch_normal(ivec2 q)     unit view-space normal at q (normal source / grazing mask)
//   float edge_fetch_ndc_depth(ivec2 q)  the depth buffer at q as NDC z (depth source)
// `size` is the screen in pixels; every neighbour is clamped to it, so a border pixel sees its
// own row again, never the opposite border (no wrap).

ivec2 edge_clamp(ivec2 q, ivec2 size) {
	return clamp(q, ivec2(0, 0), size - ivec2(1, 1));
}

// The neighbour i pixels right and j pixels down of p, in the picture's pixels: a supersampled
// frame has `edge_supersampling` samples per pixel along each axis, so the taps are that many
// samples apart and the detector measures the same differences as on a frame of one sample.
ivec2 edge_tap(ivec2 p, int i, int j) {
	return p + ivec2(i, j) * int(edge_supersampling + 0.5);
}

{{#edges_detector}}
// A per-axis response below `tolerance` counts as no edge (the study's edge tolerance), then the
// magnitude of what is left.
float edge_magnitude(vec2 response, float tolerance) {
	vec2 kept = response * step(vec2(tolerance, tolerance), abs(response));
	return length(kept);
}

// 1 where the magnitude reaches the source's minimum: a line pixel, else 0.
float edge_line(float magnitude, float min_magnitude) {
	return step(min_magnitude, magnitude);
}

// Several sources into one line mask: the strongest line, or the weighted sum (capped at 1).
float edge_combine(float mask, float source_mask) {
{{#edges_combine_sum}}
	return min(mask + source_mask, 1.0);
{{/edges_combine_sum}}
{{^edges_combine_sum}}
	return max(mask, source_mask);
{{/edges_combine_sum}}
}

{{^edges_roberts}}
// Sobel 3x3 over a neighbourhood (tl = top left ... br = bottom right; c, the centre, has weight
// 0): x = right column minus left column, y = bottom row minus top row, weights 1 2 1. A unit
// step between two flat regions gives a response of 4.
vec2 edge_sobel(float tl, float t, float tr, float l, float r, float bl, float b, float br) {
	float x = (tr + 2.0 * r + br) - (tl + 2.0 * l + bl);
	float y = (bl + 2.0 * b + br) - (tl + 2.0 * t + tr);
	return vec2(x, y);
}
{{/edges_roberts}}
{{#edges_roberts}}
// Roberts cross 2x2 (c = this pixel, r = right, b = below, br = diagonal): the two diagonal
// differences. Cheaper than Sobel (4 samples instead of 8), but noisier and half a pixel off.
vec2 edge_roberts(float c, float r, float b, float br) {
	return vec2(c - br, r - b);
}
{{/edges_roberts}}

{{#edges_color}}
// Scene color to one gray value, by the preset's method (the study's four conversions).
float edge_gray(vec3 rgb) {
{{#edges_color_lightness}}
	return (max(max(rgb.r, rgb.g), rgb.b) + min(min(rgb.r, rgb.g), rgb.b)) * 0.5;
{{/edges_color_lightness}}
{{#edges_color_average}}
	return (rgb.r + rgb.g + rgb.b) / 3.0;
{{/edges_color_average}}
{{#edges_color_bt601}}
	return dot(rgb, vec3(0.299, 0.587, 0.114));
{{/edges_color_bt601}}
{{#edges_color_bt709}}
	return dot(rgb, vec3(0.2126, 0.7152, 0.0722));
{{/edges_color_bt709}}
}

float edge_color_value(ivec2 q, ivec2 size) {
	return edge_gray(edge_fetch_color(edge_clamp(q, size)));
}

vec2 edge_color_response(ivec2 p, ivec2 size) {
{{^edges_roberts}}
	return edge_sobel(edge_color_value(edge_tap(p, -1, -1), size), edge_color_value(edge_tap(p, 0, -1), size),
		edge_color_value(edge_tap(p, 1, -1), size), edge_color_value(edge_tap(p, -1, 0), size),
		edge_color_value(edge_tap(p, 1, 0), size), edge_color_value(edge_tap(p, -1, 1), size),
		edge_color_value(edge_tap(p, 0, 1), size), edge_color_value(edge_tap(p, 1, 1), size));
{{/edges_roberts}}
{{#edges_roberts}}
	return edge_roberts(edge_color_value(p, size), edge_color_value(edge_tap(p, 1, 0), size),
		edge_color_value(edge_tap(p, 0, 1), size), edge_color_value(edge_tap(p, 1, 1), size));
{{/edges_roberts}}
}

float edge_color_line(ivec2 p, ivec2 size) {
	float magnitude = edge_magnitude(edge_color_response(p, size), edge_color_tolerance);
	return edge_color_weight * edge_line(magnitude, edge_color_min_magnitude);
}

{{/edges_color}}
{{#edges_normal}}
{{^edges_normal_per_channel}}
// The normal squashed to one gray value: the mean of its three components.
float edge_normal_value(ivec2 q, ivec2 size) {
	vec3 n = edge_fetch_normal(edge_clamp(q, size));
	return (n.x + n.y + n.z) / 3.0;
}

vec2 edge_normal_response(ivec2 p, ivec2 size) {
{{^edges_roberts}}
	return edge_sobel(edge_normal_value(edge_tap(p, -1, -1), size), edge_normal_value(edge_tap(p, 0, -1), size),
		edge_normal_value(edge_tap(p, 1, -1), size), edge_normal_value(edge_tap(p, -1, 0), size),
		edge_normal_value(edge_tap(p, 1, 0), size), edge_normal_value(edge_tap(p, -1, 1), size),
		edge_normal_value(edge_tap(p, 0, 1), size), edge_normal_value(edge_tap(p, 1, 1), size));
{{/edges_roberts}}
{{#edges_roberts}}
	return edge_roberts(edge_normal_value(p, size), edge_normal_value(edge_tap(p, 1, 0), size),
		edge_normal_value(edge_tap(p, 0, 1), size), edge_normal_value(edge_tap(p, 1, 1), size));
{{/edges_roberts}}
}

float edge_normal_magnitude(ivec2 p, ivec2 size) {
	return edge_magnitude(edge_normal_response(p, size), edge_normal_tolerance);
}
{{/edges_normal_per_channel}}
{{#edges_normal_per_channel}}
// Per channel: the kernel runs on x, y and z of the normal and the three magnitudes are summed,
// so an edge between normals that differ in any one component shows.
float edge_normal_magnitude(ivec2 p, ivec2 size) {
{{^edges_roberts}}
	vec3 tl = edge_fetch_normal(edge_clamp(edge_tap(p, -1, -1), size));
	vec3 t = edge_fetch_normal(edge_clamp(edge_tap(p, 0, -1), size));
	vec3 tr = edge_fetch_normal(edge_clamp(edge_tap(p, 1, -1), size));
	vec3 l = edge_fetch_normal(edge_clamp(edge_tap(p, -1, 0), size));
	vec3 r = edge_fetch_normal(edge_clamp(edge_tap(p, 1, 0), size));
	vec3 bl = edge_fetch_normal(edge_clamp(edge_tap(p, -1, 1), size));
	vec3 b = edge_fetch_normal(edge_clamp(edge_tap(p, 0, 1), size));
	vec3 br = edge_fetch_normal(edge_clamp(edge_tap(p, 1, 1), size));
	float mx = edge_magnitude(edge_sobel(tl.x, t.x, tr.x, l.x, r.x, bl.x, b.x, br.x), edge_normal_tolerance);
	float my = edge_magnitude(edge_sobel(tl.y, t.y, tr.y, l.y, r.y, bl.y, b.y, br.y), edge_normal_tolerance);
	float mz = edge_magnitude(edge_sobel(tl.z, t.z, tr.z, l.z, r.z, bl.z, b.z, br.z), edge_normal_tolerance);
{{/edges_roberts}}
{{#edges_roberts}}
	vec3 c = edge_fetch_normal(edge_clamp(p, size));
	vec3 r = edge_fetch_normal(edge_clamp(edge_tap(p, 1, 0), size));
	vec3 b = edge_fetch_normal(edge_clamp(edge_tap(p, 0, 1), size));
	vec3 br = edge_fetch_normal(edge_clamp(edge_tap(p, 1, 1), size));
	float mx = edge_magnitude(edge_roberts(c.x, r.x, b.x, br.x), edge_normal_tolerance);
	float my = edge_magnitude(edge_roberts(c.y, r.y, b.y, br.y), edge_normal_tolerance);
	float mz = edge_magnitude(edge_roberts(c.z, r.z, b.z, br.z), edge_normal_tolerance);
{{/edges_roberts}}
	return mx + my + mz;
}
{{/edges_normal_per_channel}}

float edge_normal_line(ivec2 p, ivec2 size) {
	return edge_normal_weight * edge_line(edge_normal_magnitude(p, size), edge_normal_min_magnitude);
}

{{/edges_normal}}
{{#edges_depth}}
// View distance from the depth buffer. depth_terms = (P[2][2], P[3][2]) of the projection that
// wrote it: NDC z = P[2][2] + P[3][2] / distance for every perspective projection (standard or
// reversed Z, [0, 1] or [-1, 1] NDC), so distance = P[3][2] / (z + P[2][2]). The guard keeps an
// infinite far plane (reversed Z, z = 0 at infinity) finite.
float edge_view_distance(float ndc_z, vec2 depth_terms) {
	float denominator = ndc_z + depth_terms.x;
	float sign_fix = depth_terms.y < 0.0 ? -1.0 : 1.0;
	return depth_terms.y / (sign_fix * max(sign_fix * denominator, 1.0e-30));
}

float edge_depth_value(ivec2 q, ivec2 size, vec2 depth_terms) {
	return edge_view_distance(edge_fetch_ndc_depth(edge_clamp(q, size)), depth_terms);
}

vec2 edge_depth_response(ivec2 p, ivec2 size, vec2 depth_terms) {
{{^edges_roberts}}
	vec2 response = edge_sobel(edge_depth_value(edge_tap(p, -1, -1), size, depth_terms),
		edge_depth_value(edge_tap(p, 0, -1), size, depth_terms), edge_depth_value(edge_tap(p, 1, -1), size, depth_terms),
		edge_depth_value(edge_tap(p, -1, 0), size, depth_terms), edge_depth_value(edge_tap(p, 1, 0), size, depth_terms),
		edge_depth_value(edge_tap(p, -1, 1), size, depth_terms), edge_depth_value(edge_tap(p, 0, 1), size, depth_terms),
		edge_depth_value(edge_tap(p, 1, 1), size, depth_terms));
{{/edges_roberts}}
{{#edges_roberts}}
	vec2 response = edge_roberts(edge_depth_value(p, size, depth_terms),
		edge_depth_value(edge_tap(p, 1, 0), size, depth_terms), edge_depth_value(edge_tap(p, 0, 1), size, depth_terms),
		edge_depth_value(edge_tap(p, 1, 1), size, depth_terms));
{{/edges_roberts}}
{{#edges_depth_scaled}}
	// Relative to this pixel's distance: the same threshold means the same at 1 m and at 1 km.
	response /= edge_depth_value(p, size, depth_terms);
{{/edges_depth_scaled}}
	return response;
}

{{#edges_grazing_mask}}
// N.V at pixel p: 1 facing the camera, 0 edge-on. ray_terms = (P[0][0], P[1][1], P[2][0],
// P[2][1]) turn the pixel's NDC into the view-space ray through it.
float edge_facing(ivec2 p, ivec2 size, vec4 ray_terms) {
	vec2 ndc = (vec2(p) + vec2(0.5, 0.5)) / vec2(size) * 2.0 - vec2(1.0, 1.0);
	vec3 ray = vec3((ndc.x + ray_terms.z) / ray_terms.x, (ndc.y + ray_terms.w) / ray_terms.y, -1.0);
	return max(dot(edge_fetch_normal(edge_clamp(p, size)), -normalize(ray)), 0.0);
}

{{/edges_grazing_mask}}
float edge_depth_line(ivec2 p, ivec2 size, vec2 depth_terms, vec4 ray_terms) {
	float magnitude = edge_magnitude(edge_depth_response(p, size, depth_terms), edge_depth_tolerance);
{{#edges_grazing_mask}}
	// A plane's own depth slope grows like 1 / (N.V); scaling by N.V keeps floors seen edge-on
	// from filling with lines, while real steps in depth stay far above the threshold.
	magnitude *= edge_facing(p, size, ray_terms);
{{/edges_grazing_mask}}
	return edge_depth_weight * edge_line(magnitude, edge_depth_min_magnitude);
}

{{/edges_depth}}
// The line mask at pixel p: every enabled source, combined.
float edge_mask_at(ivec2 p, ivec2 size, vec2 depth_terms, vec4 ray_terms) {
	float mask = 0.0;
{{#edges_color}}
	mask = edge_combine(mask, edge_color_line(p, size));
{{/edges_color}}
{{#edges_normal}}
	mask = edge_combine(mask, edge_normal_line(p, size));
{{/edges_normal}}
{{#edges_depth}}
	mask = edge_combine(mask, edge_depth_line(p, size, depth_terms, ray_terms));
{{/edges_depth}}
	return mask;
}
{{/edges_detector}}
{{#edges_dilate}}
{{#edges_one_pass_dilate}}

// One pass (a Godot spatial shader cannot hand a buffer to a second pass): the mask at q is the
// detector itself, run again at every disc offset below.
float edge_dilate_source(ivec2 q, ivec2 size, vec2 depth_terms, vec4 ray_terms) {
	return edge_mask_at(q, size, depth_terms, ray_terms);
}
{{/edges_one_pass_dilate}}

// Thick lines: the largest mask value in a disc `edge_thickness_px` wide around p. The disc holds
// the offsets (i, j) with (i - c)^2 + (j - c)^2 <= (t / 2)^2, c = 0 for odd and 0.5 for even
// widths, so a one-pixel line comes out exactly t pixels wide. edge_dilate_source(q) is the
// mask at q: a texture fetch in a second pass (GLSL/HLSL), or the detector itself (Godot).
// Cost: about pi t^2 / 4 mask reads per pixel (t = 3: 9, t = 8: 52, t = 16: 208).
float edge_dilate(ivec2 p, ivec2 size, vec2 depth_terms, vec4 ray_terms) {
	// The width in samples of the frame: edge_supersampling of them per picture pixel.
	float t = floor(edge_thickness_px * floor(edge_supersampling + 0.5) + 0.5);
	float c = 0.5 - fract(t * 0.5);
	float radius_sq = t * t * 0.25;
	int reach = int(t * 0.5) + 1;
	float mask = 0.0;
	for (int j = -reach; j <= reach; j++) {
		for (int i = -reach; i <= reach; i++) {
			vec2 d = vec2(float(i) - c, float(j) - c);
			if (dot(d, d) <= radius_sq) {
				mask = max(mask, edge_dilate_source(edge_clamp(p + ivec2(i, j), size), size, depth_terms, ray_terms));
			}
		}
	}
	return mask;
}
{{/edges_dilate}}

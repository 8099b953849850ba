// ---- toonc shading library: outline (templates/common/outline_math.glsl) ----

// Moves a clip-space position outward along the projected normal so that the inverted hull
// shows `outline_width` pixels wide on screen, whatever the aspect ratio. `viewport` is the
// target size in pixels. A normal that projects to nothing (facing the camera) is not moved.
vec4 outline_offset_clip(vec4 clip, vec2 normal_clip, vec2 viewport) {
	vec2 normal_px = normal_clip * viewport;
	float len = length(normal_px);
	vec2 dir = len > 0.000001 ? normal_px / len : vec2(0.0, 0.0);
	float width = outline_width;
{{#outline_fade}}
	// Beyond outline_fade_distance the line thins with depth, as a world-space line would.
	width *= min(1.0, outline_fade_distance / max(clip.w, 0.000001));
{{/outline_fade}}
	vec2 offset_ndc = dir * width * 2.0 / viewport;
	return vec4(clip.xy + offset_ndc * clip.w, clip.z, clip.w);
}

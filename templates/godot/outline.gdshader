// {{header}}
// Outline pass for Godot 4.3+: the toon material's next_pass. An inverted hull: vertices
// pushed out along the normal, front faces culled, drawn in one flat color.
shader_type spatial;
render_mode unshaded, cull_front;

{{uniforms}}
{{#maps_alpha_cutout}}

{{texture_declarations}}

{{map_texels}}

{{surface}}
{{/maps_alpha_cutout}}

{{#outline_pixels}}
{{outline_math}}

{{/outline_pixels}}
void vertex() {
{{#outline_model}}
	// Width in object units.
	VERTEX += NORMAL * outline_width;
{{/outline_model}}
{{#outline_pixels}}
	// Width in screen pixels: offset in clip space along the projected normal.
	vec4 clip = PROJECTION_MATRIX * MODELVIEW_MATRIX * vec4(VERTEX, 1.0);
	vec4 normal_clip = PROJECTION_MATRIX * vec4(MODELVIEW_NORMAL_MATRIX * NORMAL, 0.0);
	POSITION = outline_offset_clip(clip, normal_clip.xy, VIEWPORT_SIZE);
{{/outline_pixels}}
}

void fragment() {
	ALBEDO = outline_color;
{{#maps_alpha_cutout}}
	// maps.alpha "cutout": the hull is cut where the surface is, so no line outlines a hole.
	ALPHA = toon_alpha(UV);
	ALPHA_SCISSOR_THRESHOLD = alpha_cutoff;
{{/maps_alpha_cutout}}
}

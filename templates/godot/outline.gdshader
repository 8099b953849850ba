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
{{#outline_smoothed}}
// The normals at this position averaged, so the hull stays closed at hard edges: CUSTOM0.xyz,
// which Godot's glTF importer fills from TEXCOORD_2 (x, y) and TEXCOORD_3 (z) as
// `toonc smooth-normals` writes them. A mesh without them (CUSTOM0 = 0) keeps its own NORMAL.
vec3 outline_smoothed_normal(vec3 custom0, vec3 normal) {
	return dot(custom0, custom0) > 0.25 ? normalize(custom0) : normal;
}

{{/outline_smoothed}}
void vertex() {
{{#outline_model}}
	// Width in object units.
	VERTEX += {{#outline_smoothed}}outline_smoothed_normal(CUSTOM0.xyz, NORMAL){{/outline_smoothed}}{{^outline_smoothed}}NORMAL{{/outline_smoothed}} * outline_width;
{{/outline_model}}
{{#outline_pixels}}
	// Width in screen pixels: offset in clip space along the projected normal.
	vec4 clip = PROJECTION_MATRIX * MODELVIEW_MATRIX * vec4(VERTEX, 1.0);
	vec4 normal_clip = PROJECTION_MATRIX * vec4(MODELVIEW_NORMAL_MATRIX * {{#outline_smoothed}}outline_smoothed_normal(CUSTOM0.xyz, NORMAL){{/outline_smoothed}}{{^outline_smoothed}}NORMAL{{/outline_smoothed}}, 0.0);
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

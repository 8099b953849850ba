#version 450
// {{header}}
// Outline pass, fragment stage: one flat color.

{{#maps_alpha_cutout}}
layout(location = 4) in vec2 uv;

{{/maps_alpha_cutout}}
layout(location = 0) out vec4 out_color;

{{material_block}}

{{#maps_alpha_cutout}}
{{texture_declarations}}
{{map_texels}}

{{surface}}

{{/maps_alpha_cutout}}
void main() {
{{#maps_alpha_cutout}}
	// maps.alpha "cutout": the hull is cut where the surface is, so no line outlines a hole.
	if (toon_alpha(uv) < alpha_cutoff) {
		discard;
	}
{{/maps_alpha_cutout}}
	out_color = vec4(outline_color, 1.0);
}

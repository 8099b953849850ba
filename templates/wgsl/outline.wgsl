// {{header}}
// Outline pass for WGSL (WebGPU): vertex entry outline_vs, fragment entry outline_fs.
// The inverted hull: draw with front faces culled. Interface: docs/shader-interface.md, "WGSL".

{{frame_block}}

{{material_block}}

{{#maps_alpha_cutout}}
{{texture_declarations}}

{{map_texels}}

{{surface}}

{{/maps_alpha_cutout}}
struct OutlineVaryings {
	@builtin(position) clip_position: vec4f,
{{#maps_alpha_cutout}}
	@location(4) uv: vec2f,
{{/maps_alpha_cutout}}
};

{{#outline_pixels}}
{{outline_math}}

{{/outline_pixels}}
// Frame.projection uses the Vulkan clip convention (y down); WebGPU's clip y points up.
fn outline_to_webgpu_clip(clip: vec4f) -> vec4f {
	return vec4f(clip.x, -clip.y, clip.z, clip.w);
}

{{#outline_smoothed}}
// smooth_normal: the normals at this position averaged, so the hull stays closed at hard edges
// (outline.normals "smoothed", vertex input 5).
{{/outline_smoothed}}
@vertex
fn outline_vs(@location(0) position: vec3f, {{#outline_smoothed}}@location(5) smooth_normal: vec3f{{/outline_smoothed}}{{^outline_smoothed}}@location(1) normal: vec3f{{/outline_smoothed}}{{#maps_alpha_cutout}}, @location(2) texcoord: vec2f{{/maps_alpha_cutout}}) -> OutlineVaryings {
	var varyings: OutlineVaryings;
{{#maps_alpha_cutout}}
	varyings.uv = texcoord;
{{/maps_alpha_cutout}}
{{#outline_model}}
	// Width in object units.
	varyings.clip_position = outline_to_webgpu_clip(frame.projection * (frame.model_view * vec4f(position + {{#outline_smoothed}}smooth_normal{{/outline_smoothed}}{{^outline_smoothed}}normal{{/outline_smoothed}} * {{mat}}outline_width, 1.0)));
{{/outline_model}}
{{#outline_pixels}}
	// Width in screen pixels: offset in clip space along the projected normal.
	let clip = frame.projection * (frame.model_view * vec4f(position, 1.0));
	let normal_clip = frame.projection * vec4f((frame.normal_matrix * vec4f({{#outline_smoothed}}smooth_normal{{/outline_smoothed}}{{^outline_smoothed}}normal{{/outline_smoothed}}, 0.0)).xyz, 0.0);
	varyings.clip_position = outline_to_webgpu_clip(outline_offset_clip(clip, normal_clip.xy, frame.viewport.xy));
{{/outline_pixels}}
	return varyings;
}

@fragment
fn outline_fs(in: OutlineVaryings) -> @location(0) vec4f {
{{#maps_alpha_cutout}}
	// maps.alpha "cutout": the hull is cut where the surface is, so no line outlines a hole.
	if (toon_alpha(in.uv) < {{mat}}alpha_cutoff) {
		discard;
	}
{{/maps_alpha_cutout}}
	return vec4f({{mat}}outline_color, 1.0);
}

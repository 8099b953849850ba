// {{header}}
// Outline pass for WGSL (WebGPU): vertex entry outline_vs, fragment entry outline_fs.
// The inverted hull: draw with front faces culled. Interface: docs/shader-interface.md, "WGSL".

{{frame_block}}

{{material_block}}

{{#outline_pixels}}
{{outline_math}}

{{/outline_pixels}}
// Frame.projection uses the Vulkan clip convention (y down); WebGPU's clip y points up.
fn outline_to_webgpu_clip(clip: vec4f) -> vec4f {
	return vec4f(clip.x, -clip.y, clip.z, clip.w);
}

@vertex
fn outline_vs(@location(0) position: vec3f, @location(1) normal: vec3f) -> @builtin(position) vec4f {
{{#outline_model}}
	// Width in object units.
	return outline_to_webgpu_clip(frame.projection * (frame.model_view * vec4f(position + normal * {{mat}}outline_width, 1.0)));
{{/outline_model}}
{{#outline_pixels}}
	// Width in screen pixels: offset in clip space along the projected normal.
	let clip = frame.projection * (frame.model_view * vec4f(position, 1.0));
	let normal_clip = frame.projection * vec4f((frame.normal_matrix * vec4f(normal, 0.0)).xyz, 0.0);
	return outline_to_webgpu_clip(outline_offset_clip(clip, normal_clip.xy, frame.viewport.xy));
{{/outline_pixels}}
}

@fragment
fn outline_fs() -> @location(0) vec4f {
	return vec4f({{mat}}outline_color, 1.0);
}

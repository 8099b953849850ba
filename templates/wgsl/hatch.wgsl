// {{header}}
// Hatch pass for WGSL (WebGPU): vertex entry hatch_vs, fragment entry hatch_fs.
// Patterned shadow ink (docs/shading-model.md#hatching), alpha-blended over the toon pass: draw
// it after the toon pass with depth compare less-equal, no depth write, and blending
// src-alpha / one-minus-src-alpha. The same bindings as the GLSL version (docs/shader-interface.md).

{{frame_block}}

{{material_block}}

{{#texture_declarations}}
{{texture_declarations}}
{{/texture_declarations}}
struct HatchVaryings {
	@builtin(position) clip_position: vec4f,
	@location(0) view_position: vec3f,
	@location(1) view_normal: vec3f,
{{#hatching_triplanar}}
	@location(2) object_position: vec3f,
	@location(3) object_normal: vec3f,
{{/hatching_triplanar}}
{{#maps_alpha_cutout}}
	@location(4) uv: vec2f,
{{/maps_alpha_cutout}}
};

{{helpers}}

{{#hatch_band_curve}}
{{band_curve_sampler}}

{{/hatch_band_curve}}
{{#hatching_received_shadow}}
{{received_shadow}}

{{/hatching_received_shadow}}
{{#hatch_texture}}
{{hatch_texture}}

{{/hatch_texture}}
{{hatch_math}}

{{#maps_alpha_cutout}}
{{map_texels}}

{{surface}}

{{/maps_alpha_cutout}}
@vertex
fn hatch_vs(@location(0) position: vec3f, @location(1) normal: vec3f{{#maps_alpha_cutout}}, @location(2) texcoord: vec2f{{/maps_alpha_cutout}}) -> HatchVaryings {
	var varyings: HatchVaryings;
	let p = frame.model_view * vec4f(position, 1.0);
	varyings.view_position = p.xyz;
	// The upper 3x3 of normal_matrix: w = 0 leaves out its translation.
	varyings.view_normal = (frame.normal_matrix * vec4f(normal, 0.0)).xyz;
{{#maps_alpha_cutout}}
	varyings.uv = texcoord;
{{/maps_alpha_cutout}}
{{#hatching_triplanar}}
	// The pattern is projected in object space, so it sticks to the object as it moves.
	varyings.object_position = position;
	varyings.object_normal = normal;
{{/hatching_triplanar}}
	// Frame.projection uses the Vulkan clip convention (y down); WebGPU's clip y points up.
	let clip = frame.projection * p;
	varyings.clip_position = vec4f(clip.x, -clip.y, clip.z, clip.w);
	return varyings;
}

@fragment
fn hatch_fs(in: HatchVaryings) -> @location(0) vec4f {
{{#hatching_received_shadow}}
	let shadow = toon_received_shadow(in.view_position, in.view_normal);
{{/hatching_received_shadow}}
{{^hatching_received_shadow}}
	let shadow = 1.0;
{{/hatching_received_shadow}}
	let depth = hatch_shadow_depth(hatch_key_n_dot_l(in.view_position, in.view_normal), shadow);
{{#hatching_screen}}
	// @builtin(position).xy in the fragment stage is the pixel centre, as gl_FragCoord.xy.
	let coverage = hatch_coverage(in.clip_position.xy, frame.viewport.y, depth);
{{/hatching_screen}}
{{#hatching_triplanar}}
	let coverage = hatch_coverage(in.object_position, in.object_normal, depth);
{{/hatching_triplanar}}
	let ink = vec4f({{mat}}hatch_color, hatch_alpha(coverage, depth));
{{#maps_alpha_cutout}}
	// maps.alpha "cutout": no ink where the toon pass cut the surface away.
	if (toon_alpha(in.uv) < {{mat}}alpha_cutoff) {
		discard;
	}
{{/maps_alpha_cutout}}
	return ink;
}

// {{header}}
// Toon pass for WGSL (WebGPU): vertex entry toon_vs, fragment entry toon_fs.{{#hatching_folded}}
// The hatch ink is mixed in here (hatching.passes "folded", docs/hatching.md: no hatch pass).{{/hatching_folded}}
// The same bindings as the Vulkan GLSL version, in @group(0) (docs/shader-interface.md, "WGSL").

{{frame_block}}

{{material_block}}

{{#texture_declarations}}
{{texture_declarations}}
{{/texture_declarations}}
struct ToonVaryings {
	@builtin(position) clip_position: vec4f,
	@location(0) view_position: vec3f,
	@location(1) view_normal: vec3f,
{{#hatching_folded}}
{{#hatching_triplanar}}
	@location(2) object_position: vec3f,
	@location(3) object_normal: vec3f,
{{/hatching_triplanar}}
{{/hatching_folded}}
{{#maps_uv}}
	@location(4) uv: vec2f,
{{/maps_uv}}
{{#maps_normal}}
	@location(5) view_tangent: vec4f,
{{/maps_normal}}
{{#maps_vertex_color}}
	@location(6) vertex_color: vec4f,
{{/maps_vertex_color}}
};

{{helpers}}

{{#diffuse_curve}}
{{band_curve_sampler}}

{{/diffuse_curve}}
{{#toon_shadow_map}}
{{received_shadow}}

{{/toon_shadow_map}}
{{#pass_maps}}
{{map_texels}}

{{surface}}

{{/pass_maps}}
{{lighting}}

{{host}}

{{#hatching_folded}}
{{#hatch_texture}}
{{hatch_texture}}

{{/hatch_texture}}
{{hatch_math}}

// The ink's alpha at this fragment (the layered hatch pass computes the same, as its alpha).
fn toon_hatch_alpha(in: ToonVaryings) -> f32 {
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
	return hatch_alpha(coverage, depth);
}

{{/hatching_folded}}
@vertex
fn toon_vs(@location(0) position: vec3f, @location(1) normal: vec3f{{#maps_uv}}, @location(2) texcoord: vec2f{{/maps_uv}}{{#maps_normal}}, @location(3) tangent: vec4f{{/maps_normal}}{{#maps_vertex_color}}, @location(4) color: vec4f{{/maps_vertex_color}}) -> ToonVaryings {
	var varyings: ToonVaryings;
	let p = frame.model_view * vec4f(position, 1.0);
	varyings.view_position = p.xyz;
	// The upper 3x3 of normal_matrix: w = 0 leaves out its translation.
	varyings.view_normal = (frame.normal_matrix * vec4f(normal, 0.0)).xyz;
{{#maps_uv}}
	varyings.uv = texcoord;
{{/maps_uv}}
{{#maps_normal}}
	// A tangent is a direction on the surface: it moves with model_view (w: the bitangent's sign).
	varyings.view_tangent = vec4f((frame.model_view * vec4f(tangent.xyz, 0.0)).xyz, tangent.w);
{{/maps_normal}}
{{#maps_vertex_color}}
	varyings.vertex_color = color;
{{/maps_vertex_color}}
{{#hatching_folded}}
{{#hatching_triplanar}}
	// The folded hatch pattern is projected in object space, so it sticks to the object.
	varyings.object_position = position;
	varyings.object_normal = normal;
{{/hatching_triplanar}}
{{/hatching_folded}}
	// Frame.projection uses the Vulkan clip convention (y down); WebGPU's clip y points up.
	let clip = frame.projection * p;
	varyings.clip_position = vec4f(clip.x, -clip.y, clip.z, clip.w);
	return varyings;
}

@fragment
fn toon_fs(in: ToonVaryings) -> @location(0) vec4f {
{{#maps_surface}}
	let surface = toon_surface({{surface_arguments}});
{{/maps_surface}}
{{#maps_normal}}
	let N = toon_normal_mapped(in.view_normal, in.view_tangent, normal_map_texel(normal_map_uv(in.uv)));
{{/maps_normal}}
{{#hatching_folded}}
	// Folded: the ink is mixed into the unclamped toon color here (layered blends it over the
	// stored color, which an 8-bit target has clamped: the two differ only where the toon exceeds 1).
	let toon = toon_shade(in.view_position, {{shading_normal}}{{shadow_argument}}{{#maps_surface}}, surface{{/maps_surface}});
	let color = vec4f(mix(toon, {{mat}}hatch_color, toon_hatch_alpha(in)), 1.0);
{{/hatching_folded}}
{{^hatching_folded}}
	let color = vec4f(toon_shade(in.view_position, {{shading_normal}}{{shadow_argument}}{{#maps_surface}}, surface{{/maps_surface}}), 1.0);
{{/hatching_folded}}
{{#maps_alpha_cutout}}
	// maps.alpha "cutout", after the shading so its derivatives stay in uniform control flow.
	if (toon_alpha(in.uv) < {{mat}}alpha_cutoff) {
		discard;
	}
{{/maps_alpha_cutout}}
	return color;
}

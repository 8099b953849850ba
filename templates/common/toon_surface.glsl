// ---- toonc shading library: texture maps (templates/common/toon_surface.glsl) ----
// What the preset's maps and the mesh's vertex colors give one fragment (docs/shading-model.md,
// "Maps"). Each <name>_map_texel(uv) is the target's filtered read of that texture; the
// coordinates are the mesh's uv (origin at the image's top-left texel, as glTF and Vulkan).
{{map_uvs}}
{{#maps_alpha_cutout}}

// The base map's alpha, which maps.alpha "cutout" compares with alpha_cutoff (toon and outline
// passes alike, so both cut the same pixels).
float toon_alpha(vec2 uv) {
	return base_map_texel(base_map_uv(uv)).a;
}
{{/maps_alpha_cutout}}
{{#maps_normal}}

// The normal map's normal in view space. Tangent space is MikkTSpace's: T = tangent.xyz
// (made orthogonal to N), B = cross(N, T) * tangent.w, and the texel's red and green are +T and
// +B (the OpenGL / glTF / Godot convention). Blue is rebuilt from them as Godot does, and
// normal_map_strength blends from the mesh normal (0) to the map's (1), as NORMAL_MAP_DEPTH.
vec3 toon_normal_mapped(vec3 n, vec4 tangent, vec4 texel) {
	vec3 N = toon_safe_normalize(n);
	vec3 T = toon_safe_normalize(tangent.xyz - N * dot(N, tangent.xyz));
	vec3 B = cross(N, T) * tangent.w;
	vec2 xy = texel.xy * 2.0 - 1.0;
	float z = sqrt(max(1.0 - dot(xy, xy), 0.0));
	return toon_safe_normalize(mix(N, T * xy.x + B * xy.y + N * z, normal_map_strength));
}
{{/maps_normal}}
{{#maps_surface}}

// One fragment's surface: its albedo and emission, and what steers its lighting.
struct ToonSurface {
{{#maps_base}}
	vec3 albedo;          // base_color x the base map
{{/maps_base}}
{{#maps_emission}}
	vec3 emission;        // the emission map x emission_strength, added after lighting
{{/maps_emission}}
{{#maps_shade}}
	vec3 shade_tint;      // the shade map: multiplies shade_color and the band colors below the top band
{{/maps_shade}}
{{#controls_shading_shift}}
	float shading_shift;  // added to N.L before banding
{{/controls_shading_shift}}
{{#controls_specular_mask}}
	float specular_mask;  // multiplies the highlight
{{/controls_specular_mask}}
{{#controls_rim_mask}}
	float rim_mask;       // multiplies the rim light
{{/controls_rim_mask}}
};

// Reads the maps at uv{{#maps_vertex_color}} and the interpolated vertex color{{/maps_vertex_color}}.
ToonSurface toon_surface({{surface_parameters}}) {
	ToonSurface s;
{{#maps_control}}
	vec4 control = control_map_texel(control_map_uv(uv));
{{/maps_control}}
{{#maps_base}}
	s.albedo = base_color * base_map_texel(base_map_uv(uv)).rgb;
{{/maps_base}}
{{#maps_emission}}
	s.emission = emission_map_texel(emission_map_uv(uv)).rgb * emission_strength;
{{/maps_emission}}
{{#maps_shade}}
	s.shade_tint = shade_map_texel(shade_map_uv(uv)).rgb;
{{/maps_shade}}
{{#controls_shading_shift}}
	// 0.5 is no shift; 0 and 1 move N.L by -/+ shading_shift_strength.
	s.shading_shift = ({{shading_shift_source}} * 2.0 - 1.0) * shading_shift_strength;
{{/controls_shading_shift}}
{{#controls_specular_mask}}
	s.specular_mask = {{specular_mask_source}};
{{/controls_specular_mask}}
{{#controls_rim_mask}}
	s.rim_mask = {{rim_mask_source}};
{{/controls_rim_mask}}
	return s;
}
{{/maps_surface}}

// maps.{{map}}'s texture coordinates{{#map_uv}}: uv * scale + offset{{/map_uv}}.
vec2 {{map}}_map_uv(vec2 uv) {
{{#map_uv}}
	return uv * vec2({{map}}_map_scale_u, {{map}}_map_scale_v) + vec2({{map}}_map_offset_u, {{map}}_map_offset_v);
{{/map_uv}}
{{^map_uv}}
	return uv;
{{/map_uv}}
}

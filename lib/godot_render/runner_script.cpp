// The GDScript of toonc's Godot render project (res://toonc/runner.gd, the main scene's script).
// It reads res://toonc/jobs.json and, for each job, builds the job's scene in a SubViewport of
// the job's size, MSAA and 3D scaling (camera, lights, environment, ArrayMeshes from toonc's
// own mesh data), loads the emitted material with Godot's ResourceLoader (its next_pass chain
// and textures come with it), lets the engine draw a fixed number of frames and prints the
// viewport's pixels as Godot read them back (Image, RGBA8, rows top to bottom; a job with a
// resolve shader reads back the smaller viewport that shows the 3D one through it):
//   TOONC-BEGIN <job>
//   TOONC-LOAD-FAILED <job> <res:// path>       (when ResourceLoader returned null)
//   TOONC-FRAME <job> <width> <height> <base64 of width*height*4 bytes>
//   TOONC-END <job>
// and TOONC-DONE after the last job. Godot's own errors arrive on stderr between the markers.
#include "godot_render/godot_project.h"

namespace toonc::godot_render {

const char* const kRunnerScript = R"GD(extends Node
# toonc's render runner (written by toonc, lib/godot_render/runner_script.cpp). See the header there.

const MSAA := {1: Viewport.MSAA_DISABLED, 2: Viewport.MSAA_2X, 4: Viewport.MSAA_4X, 8: Viewport.MSAA_8X}


func vec3(a: Array) -> Vector3:
	return Vector3(a[0], a[1], a[2])


# Godot's directional light shines along its -Z axis; `toward` points at the light.
func light_basis(toward: Vector3) -> Basis:
	var up := Vector3.UP if abs(toward.normalized().dot(Vector3.UP)) < 0.99 else Vector3.BACK
	return Basis.looking_at(-toward.normalized(), up)


func load_mesh(o: Dictionary) -> ArrayMesh:
	var f := FileAccess.open(o["mesh"], FileAccess.READ)
	if f == null:
		printerr("ERROR: toonc runner: cannot open ", o["mesh"])
		return null
	var nv: int = o["vertex_count"]
	var ni: int = o["index_count"]
	var pos := f.get_buffer(nv * 12).to_float32_array()
	var nor := f.get_buffer(nv * 12).to_float32_array()
	var tex := f.get_buffer(nv * 8).to_float32_array()
	var tan := f.get_buffer(nv * 16).to_float32_array()
	var col := f.get_buffer(nv * 16).to_float32_array()
	var idx := f.get_buffer(ni * 4).to_int32_array()
	var verts := PackedVector3Array()
	var norms := PackedVector3Array()
	var uvs := PackedVector2Array()
	var colors := PackedColorArray()
	verts.resize(nv)
	norms.resize(nv)
	uvs.resize(nv)
	colors.resize(nv)
	for i in nv:
		verts[i] = Vector3(pos[3 * i], pos[3 * i + 1], pos[3 * i + 2])
		norms[i] = Vector3(nor[3 * i], nor[3 * i + 1], nor[3 * i + 2])
		uvs[i] = Vector2(tex[2 * i], tex[2 * i + 1])
		colors[i] = Color(col[4 * i], col[4 * i + 1], col[4 * i + 2], col[4 * i + 3])
	var arrays := []
	arrays.resize(Mesh.ARRAY_MAX)
	arrays[Mesh.ARRAY_VERTEX] = verts
	arrays[Mesh.ARRAY_NORMAL] = norms
	arrays[Mesh.ARRAY_TEX_UV] = uvs
	arrays[Mesh.ARRAY_TANGENT] = tan
	arrays[Mesh.ARRAY_COLOR] = colors
	arrays[Mesh.ARRAY_INDEX] = idx
	var mesh := ArrayMesh.new()
	mesh.add_surface_from_arrays(Mesh.PRIMITIVE_TRIANGLES, arrays)
	return mesh


# The material chain without its outline pass (objects the lavapipe scene draws without one).
func without_outline(m: Material) -> Material:
	if m == null:
		return null
	var rest := without_outline(m.next_pass)
	if m is ShaderMaterial and m.shader != null and m.shader.resource_path.ends_with("/outline.gdshader"):
		return rest
	var copy: Material = m.duplicate()
	copy.next_pass = rest
	return copy


func environment(job: Dictionary) -> Environment:
	var env := Environment.new()
	env.background_mode = Environment.BG_COLOR
	# Godot writes the background color as given, sRGB-encoded; the scene's is linear.
	env.background_color = Color(job["background"][0], job["background"][1], job["background"][2]).linear_to_srgb()
	env.background_energy_multiplier = 1.0
	env.ambient_light_source = Environment.AMBIENT_SOURCE_DISABLED
	env.reflected_light_source = Environment.REFLECTION_SOURCE_DISABLED
	env.tonemap_mode = Environment.TONE_MAPPER_LINEAR
	env.tonemap_exposure = 1.0
	env.tonemap_white = 1.0
	env.glow_enabled = false
	env.fog_enabled = false
	env.adjustment_enabled = false
	return env


# The lavapipe scene, mirrored: camera, directional lights, environment, toonc's meshes.
func build_scene(vp: SubViewport, job: Dictionary, material: Material) -> Camera3D:
	var we := WorldEnvironment.new()
	we.environment = environment(job)
	vp.add_child(we)
	var cam := Camera3D.new()
	vp.add_child(cam)
	var c: Dictionary = job["camera"]
	cam.fov = c["fov"]
	cam.near = c["near"]
	cam.far = c["far"]
	cam.look_at_from_position(vec3(c["eye"]), vec3(c["target"]), vec3(c["up"]))
	cam.current = true
	for l in job["lights"]:
		var light := DirectionalLight3D.new()
		light.basis = light_basis(vec3(l["direction"]))
		light.light_energy = l["energy"]
		# light_color is sRGB-encoded (Godot converts it to linear); the scene's is linear.
		light.light_color = Color(l["color"][0], l["color"][1], l["color"][2]).linear_to_srgb()
		light.shadow_enabled = false
		vp.add_child(light)
	for o in job["objects"]:
		var mi := MeshInstance3D.new()
		mi.mesh = load_mesh(o)
		mi.cast_shadow = GeometryInstance3D.SHADOW_CASTING_SETTING_OFF
		mi.material_override = material if o["outline"] else without_outline(material)
		mi.transform = Transform3D(Basis(Vector3.UP, deg_to_rad(o["rotate_y"])).scaled(Vector3.ONE * o["scale"]), vec3(o["translate"]))
		vp.add_child(mi)
	return cam


func load_or_say(id: String, path: String) -> Resource:
	var r := ResourceLoader.load(path)
	if r == null:
		print("TOONC-LOAD-FAILED ", id, " ", path)
	return r


func run_job(job: Dictionary) -> void:
	var id: String = job["id"]
	print("TOONC-BEGIN ", id)
	var material: Material = null
	if job.has("material"):
		material = load_or_say(id, job["material"])
		if material == null:
			print("TOONC-END ", id)
			return
	var instance: PackedScene = null
	if job.has("instance"):
		instance = load_or_say(id, job["instance"])
		if instance == null:
			print("TOONC-END ", id)
			return
	var vp := SubViewport.new()
	vp.size = Vector2i(job["width"], job["height"])
	vp.msaa_3d = MSAA[int(job["msaa"])]
	if job.has("scaling_3d_scale"):
		vp.scaling_3d_mode = Viewport.SCALING_3D_MODE_BILINEAR
		vp.scaling_3d_scale = float(job["scaling_3d_scale"])
	vp.render_target_update_mode = SubViewport.UPDATE_ALWAYS
	vp.own_world_3d = true
	add_child(vp)
	if instance != null:
		# A project's own scene (examples/godot/main.tscn), as it is: its camera, lights, environment.
		vp.add_child(instance.instantiate())
	else:
		var cam := build_scene(vp, job, material)
		if job.has("overlay"):
			var overlay: PackedScene = load_or_say(id, job["overlay"])
			if overlay != null:
				cam.add_child(overlay.instantiate())
	var shown := vp
	if job.has("resolve"):
		shown = resolve_view(id, vp, job["resolve"])
		if shown == null:
			vp.queue_free()
			print("TOONC-END ", id)
			return
	for i in int(job["frames"]):
		await RenderingServer.frame_post_draw
	var image := shown.get_texture().get_image()
	image.convert(Image.FORMAT_RGBA8)
	print("TOONC-FRAME ", id, " ", image.get_width(), " ", image.get_height(), " ", Marshalls.raw_to_base64(image.get_data()))
	print("TOONC-END ", id)
	if shown != vp:
		shown.queue_free()
	vp.queue_free()
	await RenderingServer.frame_post_draw


# The 3D view shown at 1/factor of its size through a canvas shader (edges_resolve.gdshader):
# a TextureRect of the view's ViewportTexture, stretched, in a SubViewport of the picture's size.
func resolve_view(id: String, view: SubViewport, resolve: Dictionary) -> SubViewport:
	var shader: Shader = load_or_say(id, resolve["shader"])
	if shader == null:
		return null
	var factor := int(resolve["factor"])
	var out := SubViewport.new()
	out.size = view.size / factor
	out.render_target_update_mode = SubViewport.UPDATE_ALWAYS
	var rect := TextureRect.new()
	rect.texture = view.get_texture()
	rect.expand_mode = TextureRect.EXPAND_IGNORE_SIZE
	rect.stretch_mode = TextureRect.STRETCH_SCALE
	rect.size = Vector2(out.size)
	var material := ShaderMaterial.new()
	material.shader = shader
	material.set_shader_parameter("samples_per_side", factor)
	rect.material = material
	out.add_child(rect)
	add_child(out)
	return out


func _ready() -> void:
	var jobs = JSON.parse_string(FileAccess.get_file_as_string("res://toonc/jobs.json"))
	for job in jobs:
		await run_job(job)
	print("TOONC-DONE")
)GD";

}  // namespace toonc::godot_render

// Real models (docs/models.md): a model file read with the Open Asset Import Library (Debian's
// libassimp; OBJ, glTF 2, Collada, FBX, .blend, 3DS and the rest of its formats) into toonc's one
// vertex layout (render/mesh.h), and `toonc smooth-normals`, which writes the averaged normals an
// outline hull needs into a glTF file where Godot's importer keeps them.
//
// Loading flattens the node hierarchy (every mesh in the file's root space), triangulates, drops
// points and lines, welds identical vertices and flips V so that UV (0, 0) is the image's top-left
// corner. What a file lacks is made here: normals (assimp's smooth normals), tangents
// (render::compute_tangents), smoothed normals (render::compute_smooth_normals, unless the file
// carries them in TEXCOORD_2/3 as `toonc smooth-normals` writes them). The mesh is then moved and
// scaled into the unit sphere at the origin, so the test scenes frame any model like their sphere.
#pragma once

#include <cstddef>
#include <string>

#include "image/image.h"
#include "render/mesh.h"
#include "render/vecmath.h"

namespace toonc::model {

// The base (albedo / diffuse) texture the model's first material names, for the maps branch of
// the renderer and for the report. Decoded with stb_image (PNG, JPEG, TGA, BMP, ...).
struct BaseTexture {
  std::string path;      // as the material names it ("" when it names none; "*0" when embedded)
  std::string resolved;  // the file read, "" when embedded or not found
  bool embedded = false; // inside the model file (e.g. a .glb's buffer)
  ImageRGBA8 image;      // empty when it could not be read (see `problem`)
  std::string problem;   // why `image` is empty although a texture is named
};

struct ModelInfo {
  std::string format;          // the importer's file extension, e.g. "dae"
  size_t meshes = 0;           // meshes in the file (after splitting by primitive type)
  size_t materials = 0;
  size_t vertices = 0, triangles = 0;
  bool had_normals = true;     // every mesh came with normals (else assimp made smooth ones)
  bool had_tangents = true;    // ... with tangents (else render::compute_tangents)
  bool had_uvs = false;        // at least one mesh has TEXCOORD_0
  bool had_colors = false;     // at least one mesh has vertex colors
  bool smooth_normals_from_file = false;  // TEXCOORD_2/3 held unit normals (toonc smooth-normals)
  render::Vec3 fit_center;     // the model-space point moved to the origin
  double fit_scale = 1;        // then scaled by this (bounding sphere radius 1)
};

struct Model {
  render::Mesh mesh;
  BaseTexture base_texture;
  ModelInfo info;
};

// A model with more triangles than this is refused (bounded time and memory: the CPU reference
// rasterizes every triangle).
constexpr size_t kMaxTriangles = 2'000'000;

// False with *error = "<path>: cannot load model: <reason>" when the file is missing, unreadable,
// of an unknown format, broken, or holds no triangles.
bool load_model(const std::string& path, Model* model, std::string* error);

// One line for people: format, counts, what was generated, the base texture.
std::string describe(const Model& model);

struct SmoothNormalsReport {
  enum class Failure { None, Model, OutputName, Write };
  Failure failure = Failure::None;  // what went wrong when write_smoothed_normals_gltf is false
  size_t meshes = 0, vertices = 0;
  size_t split_positions = 0;  // positions where the mesh's own normals differ (hard edges)
};

// `toonc smooth-normals IN -o OUT`: reads IN (any format load_model reads), writes OUT as glTF 2
// (`.gltf` with a `.bin` next to it, or `.glb`) with, per vertex, the normals at its position
// averaged, in TEXCOORD_2 = (x, y) and TEXCOORD_3 = (z, 0), in each mesh's own space (the node
// hierarchy and materials are kept). Godot's glTF importer turns TEXCOORD_2 + TEXCOORD_3 into
// CUSTOM0 (RGBA float), which the Godot outline shader reads with `outline.normals: "smoothed"`
// (docs/models.md). TEXCOORD_0 and _1 are written too (zeros / a copy of TEXCOORD_0 when absent)
// because glTF wants texture coordinate sets numbered without gaps.
bool write_smoothed_normals_gltf(const std::string& in, const std::string& out, SmoothNormalsReport* report,
                                 std::string* error);

}  // namespace toonc::model

// Procedural meshes for test renders, each with a tessellation parameter so that the bench can
// trade geometric error for time. Triangles wind counter-clockwise seen from outside (front
// faces, as docs/shader-interface.md's pipeline state expects). Normals are unit length.
//
// The cube has hard edges: each face has its own vertices with the face normal, for both the
// shading and the outline hull. Extruding along those normals splits the hull at every edge,
// which is the known "outline gap" of inverted-hull outlines on hard-edged meshes; the cube is
// here to show it. Every mesh also carries the averaged normal at each position
// (`smooth_normal`, what `outline.normals: "smoothed"` reads), and `smooth_normals_for_hull`
// gives a copy whose `normal` is that averaged one (the `smooth_hull` scene switch).
//
// One vertex layout for every mesh, procedural or loaded from a model file (lib/model): the GPU
// vertex buffer is this struct as it stands, and docs/shader-interface.md ("Vertex inputs") gives
// each member's location. A member a shader does not declare is simply not read.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace toonc::render {

// The vertex inputs of docs/shader-interface.md ("Vertex inputs"), one interleaved buffer: a
// shader declares the ones it reads (location 0 position, 1 normal, 2 uv, 3 tangent, 4 color,
// 5 smooth normal).
struct Vertex {
  float position[3];                   // location 0: object space
  float normal[3];                     // location 1: object space, unit length
  float uv[2] = {0, 0};                // location 2: TEXCOORD_0; (0, 0) is the image's top-left corner (glTF, Vulkan)
  float tangent[4] = {1, 0, 0, 1};     // location 3: MikkTSpace: xyz along +u, w: bitangent = cross(N, T) * w points to -v (image up)
  float color[4] = {1, 1, 1, 1};       // location 4: vertex color, linear RGBA; (1, 1, 1, 1) when the mesh has none
  float smooth_normal[3] = {0, 0, 1};  // location 5: the normals at this position averaged (unit length)
};

struct Mesh {
  std::string name;
  std::vector<Vertex> vertices;
  std::vector<uint32_t> indices;  // triangle list
  bool has_uvs = false;  // procedural meshes have UVs; a model may not (then all 0)
  // Whether `color` holds the mesh's own vertex colors: the procedural meshes paint theirs as the
  // object-space normal * 0.5 + 0.5 (docs/rendering.md); a loaded model has them when its file does.
  bool has_colors = false;
};

// Fills `tangent` from positions, normals and UVs (per-triangle tangents accumulated per vertex,
// Gram-Schmidt against the normal, handedness from the UV winding; not MikkTSpace's exact
// weighting) and `smooth_normal` (normals averaged over all vertices at the same position).
// Model loading calls compute_tangents when a file has none (the generators set their own exact
// tangents) and both generators and loading call compute_smooth_normals.
void compute_tangents(Mesh& mesh);
void compute_smooth_normals(Mesh& mesh);

enum class MeshKind { UvSphere, IcoSphere, Torus, Cube, Plane };

// Parses "uvsphere", "icosphere", "torus", "cube", "plane"; false when unknown.
bool parse_mesh_kind(const std::string& text, MeshKind* kind);
const char* mesh_kind_name(MeshKind kind);

// `tess` means, by kind: uvsphere: segments around (rings = tess / 2); icosphere: subdivision
// level; torus: segments around the ring (tube sides = tess / 2); cube: quads per edge; plane:
// quads per edge. Sizes: unit radius sphere, torus R = 0.7, r = 0.3, cube of half-size 0.7,
// plane of half-size 1 in the XZ plane facing +Y.
struct TessRange {
  int min = 1, max = 1;
};
// The `tess` values each kind accepts (uvsphere and torus 3..4096, icosphere 0..7, cube 1..256,
// plane 1..1024). Scene files and `--tess` refuse a value outside it (render/scene.h).
TessRange tess_range(MeshKind kind);
// The shapes' sizes in object space, the one place they are spelled (make_mesh, the shadow
// pass's bounds and the CPU reference read them): sphere radius, torus major radius, cube
// half-size, plane half-size in `size`; the torus's tube radius in `minor`; `bound` is the
// radius of a sphere around the origin that holds the whole mesh.
struct MeshSize {
  double size = 1, minor = 0, bound = 1;
};
MeshSize mesh_size(MeshKind kind);
// Expects tess within tess_range(kind) (scenes are validated); clamps to it otherwise.
Mesh make_mesh(MeshKind kind, int tess);

Mesh make_uv_sphere(double radius, int segments, int rings);
Mesh make_icosphere(double radius, int subdivisions);
Mesh make_torus(double major_radius, int segments, double minor_radius, int sides);
Mesh make_cube(double half_size, int quads_per_edge);
Mesh make_plane(double half_size, int quads_per_edge);

// A copy whose normals are averaged over all vertices at the same position: a closed hull for
// outlines on hard-edged meshes.
Mesh smooth_normals_for_hull(const Mesh& mesh);

}  // namespace toonc::render

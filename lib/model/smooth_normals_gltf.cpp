// `toonc smooth-normals`: the averaged normals of each mesh written into TEXCOORD_2/3 of a glTF 2
// file with assimp's exporter (model/model.h says why those sets: Godot keeps them as CUSTOM0).
#include "model/model.h"

#include <assimp/Exporter.hpp>
#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include <tuple>

namespace toonc::model {
namespace {

using Key = std::tuple<float, float, float>;

// assimp keeps UVs with (0, 0) at the bottom-left and its glTF exporter writes v' = 1 - v; a value
// stored as 1 - x reaches the file as x.
constexpr float as_exported(float x) { return 1.0f - x; }

// Averaged normal per position: each distinct normal there counts once (render::compute_smooth_normals
// applies the same rule to the meshes toonc renders).
void smooth_mesh(aiMesh& m, SmoothNormalsReport* report) {
  std::map<Key, std::set<Key>> normals;
  for (unsigned i = 0; i < m.mNumVertices; ++i) {
    const aiVector3D &p = m.mVertices[i], &n = m.mNormals[i];
    normals[{p.x, p.y, p.z}].insert({n.x, n.y, n.z});
  }
  std::map<Key, aiVector3D> averaged;
  for (const auto& [p, set] : normals) {
    aiVector3D sum(0, 0, 0);
    for (const Key& n : set) sum += aiVector3D(std::get<0>(n), std::get<1>(n), std::get<2>(n));
    if (set.size() > 1) ++report->split_positions;
    averaged[p] = sum.SquareLength() > 1e-20f ? sum.Normalize() : aiVector3D(0, 1, 0);
  }
  auto channel = [&](unsigned c) {
    if (!m.mTextureCoords[c]) m.mTextureCoords[c] = new aiVector3D[m.mNumVertices]();
    m.mNumUVComponents[c] = 2;
    return m.mTextureCoords[c];
  };
  bool had_uv0 = m.HasTextureCoords(0);
  aiVector3D* uv0 = channel(0);
  if (!had_uv0) std::fill(uv0, uv0 + m.mNumVertices, aiVector3D(0, as_exported(0), 0));
  if (!m.HasTextureCoords(1)) std::copy(uv0, uv0 + m.mNumVertices, channel(1));
  aiVector3D* xy = channel(2);
  aiVector3D* z0 = channel(3);
  for (unsigned i = 0; i < m.mNumVertices; ++i) {
    const aiVector3D& p = m.mVertices[i];
    const aiVector3D& n = averaged[{p.x, p.y, p.z}];
    xy[i] = aiVector3D(n.x, as_exported(n.y), 0);
    z0[i] = aiVector3D(n.z, as_exported(0), 0);
  }
  ++report->meshes;
  report->vertices += m.mNumVertices;
}

}  // namespace

bool write_smoothed_normals_gltf(const std::string& in, const std::string& out, SmoothNormalsReport* report,
                                 std::string* error) {
  namespace fs = std::filesystem;
  using Failure = SmoothNormalsReport::Failure;
  *report = {};
  std::error_code ec;
  if (!fs::is_regular_file(in, ec)) {
    report->failure = Failure::Model;
    *error = in + ": cannot load model: no such file";
    return false;
  }
  std::string ext = fs::path(out).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  if (ext != ".gltf" && ext != ".glb") {
    report->failure = Failure::OutputName;
    *error = out + ": the output must be a glTF 2 file, `.gltf` or `.glb`";
    return false;
  }
  Assimp::Importer importer;
  // The hierarchy, materials and every mesh's own space stay as they are; only triangles are needed
  // (a hull of points and lines means nothing) and every vertex needs a normal to average.
  const aiScene* scene = importer.ReadFile(in, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                                                   aiProcess_GenSmoothNormals | aiProcess_ValidateDataStructure);
  if (!scene || (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE) || !scene->mRootNode) {
    std::string why = importer.GetErrorString();
    *error = in + ": cannot load model: " + (why.empty() ? "the importer gave no scene" : why);
    report->failure = Failure::Model;
    return false;
  }
  aiScene* editable = importer.GetOrphanedScene();  // ours now; the exporter reads it
  for (unsigned i = 0; i < editable->mNumMeshes; ++i)
    if (editable->mMeshes[i]->HasNormals()) smooth_mesh(*editable->mMeshes[i], report);
  Assimp::Exporter exporter;
  aiReturn r = exporter.Export(editable, ext == ".glb" ? "glb2" : "gltf2", out);
  delete editable;
  if (r != AI_SUCCESS) {
    *error = out + ": cannot write glTF: " + exporter.GetErrorString();
    report->failure = Failure::Write;
    return false;
  }
  return true;
}

}  // namespace toonc::model

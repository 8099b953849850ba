// load_model: assimp's scene -> one render::Mesh in toonc's vertex layout (model/model.h).
#include "model/model.h"

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <stb_image.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <vector>

namespace toonc::model {
namespace {

namespace fs = std::filesystem;

// Render loading: triangles only, V down (normals where missing: after). The node transforms are
// applied here (append_mesh), not by aiProcess_PreTransformVertices, because the smoothed normals
// a file carries in TEXCOORD_2/3 must turn with the mesh's normals and assimp does not know that.
constexpr unsigned kRenderFlags = aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_SortByPType |
                                  aiProcess_FlipUVs | aiProcess_ValidateDataStructure;

// Every (mesh, node-to-root transform) the hierarchy draws.
void collect_instances(const aiNode& node, const aiMatrix4x4& parent,
                       std::vector<std::pair<unsigned, aiMatrix4x4>>* instances) {
  const aiMatrix4x4 m = parent * node.mTransformation;
  for (unsigned i = 0; i < node.mNumMeshes; ++i) instances->push_back({node.mMeshes[i], m});
  for (unsigned i = 0; i < node.mNumChildren; ++i) collect_instances(*node.mChildren[i], m, instances);
}

aiVector3D unit(aiVector3D v) { return v.NormalizeSafe(); }

// The file's own smoothed normals: TEXCOORD_2 = (x, y), TEXCOORD_3 = (z, 0), each of unit length
// (what write_smoothed_normals_gltf writes). Anything else in those sets is some other data.
bool file_smooth_normals(const aiMesh& m) {
  if (!m.HasTextureCoords(2) || !m.HasTextureCoords(3)) return false;
  for (unsigned i = 0; i < m.mNumVertices; ++i) {
    const aiVector3D& a = m.mTextureCoords[2][i];
    const aiVector3D& b = m.mTextureCoords[3][i];
    double len = std::sqrt(double(a.x) * a.x + double(a.y) * a.y + double(b.x) * b.x);
    if (std::fabs(len - 1) > 1e-3 || std::fabs(b.y) > 1e-6) return false;
  }
  return true;
}

// Appends one triangle mesh of the scene, moved into the root's space by `to_root`.
void append_mesh(const aiMesh& m, const aiMatrix4x4& to_root, render::Mesh* out, ModelInfo* info,
                 bool* smooth_from_file) {
  const aiMatrix3x3 linear(to_root);
  aiMatrix3x3 normal_matrix = linear;
  normal_matrix.Inverse().Transpose();  // normals turn with the inverse-transpose
  const uint32_t base = uint32_t(out->vertices.size());
  const bool uvs = m.HasTextureCoords(0), colors = m.HasVertexColors(0), tangents = m.HasTangentsAndBitangents();
  const bool own_smooth = file_smooth_normals(m);
  info->had_uvs |= uvs;
  info->had_colors |= colors;
  info->had_tangents &= tangents;
  *smooth_from_file &= own_smooth;
  for (unsigned i = 0; i < m.mNumVertices; ++i) {
    render::Vertex v{};
    const aiVector3D p = to_root * m.mVertices[i];
    aiVector3D n = unit(normal_matrix * (m.HasNormals() ? m.mNormals[i] : aiVector3D(0, 1, 0)));
    v.position[0] = p.x, v.position[1] = p.y, v.position[2] = p.z;
    v.normal[0] = n.x, v.normal[1] = n.y, v.normal[2] = n.z;
    if (uvs) v.uv[0] = m.mTextureCoords[0][i].x, v.uv[1] = m.mTextureCoords[0][i].y;
    if (tangents) {
      aiVector3D t = unit(linear * m.mTangents[i]), b = linear * m.mBitangents[i];
      v.tangent[0] = t.x, v.tangent[1] = t.y, v.tangent[2] = t.z;
      v.tangent[3] = ((n ^ t) * b) < 0 ? -1.0f : 1.0f;  // ^ is assimp's cross product, * its dot
    }
    if (colors) {
      const aiColor4D& c = m.mColors[0][i];
      v.color[0] = c.r, v.color[1] = c.g, v.color[2] = c.b, v.color[3] = c.a;
    } else {
      std::fill(v.color, v.color + 4, 1.0f);
    }
    if (own_smooth) {
      aiVector3D sn = unit(normal_matrix * aiVector3D(m.mTextureCoords[2][i].x, m.mTextureCoords[2][i].y,
                                                      m.mTextureCoords[3][i].x));
      v.smooth_normal[0] = sn.x, v.smooth_normal[1] = sn.y, v.smooth_normal[2] = sn.z;
    }
    out->vertices.push_back(v);
  }
  for (unsigned f = 0; f < m.mNumFaces; ++f) {
    const aiFace& face = m.mFaces[f];
    if (face.mNumIndices != 3) continue;  // SortByPType left triangles only; be sure
    // A mirroring transform turns the winding around; put it back so front faces stay front.
    const bool mirrored = linear.Determinant() < 0;
    for (int k : {0, 1, 2}) out->indices.push_back(base + face.mIndices[mirrored ? 2 - k : k]);
  }
}

// Center of the bounding box and the radius around it that holds every vertex.
void fit_unit_sphere(render::Mesh* mesh, ModelInfo* info) {
  double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
  for (const auto& v : mesh->vertices)
    for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], double(v.position[k])), hi[k] = std::max(hi[k], double(v.position[k]));
  double c[3] = {(lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, (lo[2] + hi[2]) / 2};
  double r2 = 0;
  for (const auto& v : mesh->vertices) {
    double d2 = 0;
    for (int k = 0; k < 3; ++k) d2 += (v.position[k] - c[k]) * (v.position[k] - c[k]);
    r2 = std::max(r2, d2);
  }
  double scale = r2 > 0 ? 1 / std::sqrt(r2) : 1;
  for (auto& v : mesh->vertices)
    for (int k = 0; k < 3; ++k) v.position[k] = float((v.position[k] - c[k]) * scale);
  info->fit_center = {c[0], c[1], c[2]};
  info->fit_scale = scale;
}

ImageRGBA8 from_stb(unsigned char* pixels, int w, int h) {
  ImageRGBA8 image(w, h);
  std::copy(pixels, pixels + size_t(w) * h * 4, image.pixels.begin());
  stbi_image_free(pixels);
  return image;
}

// The first material's base color texture (glTF) or diffuse texture (everything else).
void read_base_texture(const aiScene& scene, const fs::path& model_dir, BaseTexture* tex) {
  if (scene.mNumMeshes == 0) return;
  const aiMaterial* mat = scene.mMaterials[scene.mMeshes[0]->mMaterialIndex];
  aiString name;
  if (mat->GetTexture(aiTextureType_BASE_COLOR, 0, &name) != AI_SUCCESS &&
      mat->GetTexture(aiTextureType_DIFFUSE, 0, &name) != AI_SUCCESS)
    return;
  tex->path = name.C_Str();
  int w = 0, h = 0, n = 0;
  if (const aiTexture* embedded = scene.GetEmbeddedTexture(name.C_Str())) {
    tex->embedded = true;
    if (embedded->mHeight == 0) {  // compressed bytes (PNG, JPEG, ...) of mWidth bytes
      unsigned char* px = stbi_load_from_memory(reinterpret_cast<const unsigned char*>(embedded->pcData),
                                                int(embedded->mWidth), &w, &h, &n, 4);
      if (px) tex->image = from_stb(px, w, h);
      else tex->problem = std::string("cannot decode the embedded texture: ") + stbi_failure_reason();
    } else {  // raw ARGB8888 texels
      tex->image = ImageRGBA8(int(embedded->mWidth), int(embedded->mHeight));
      for (size_t i = 0; i < size_t(embedded->mWidth) * embedded->mHeight; ++i) {
        const aiTexel& t = embedded->pcData[i];
        uint8_t* p = &tex->image.pixels[i * 4];
        p[0] = t.r, p[1] = t.g, p[2] = t.b, p[3] = t.a;
      }
    }
    return;
  }
  std::string file = tex->path;
  if (file.rfind("file://", 0) == 0) file = file.substr(7);
  fs::path candidate = model_dir / file;
  std::error_code ec;
  if (!fs::is_regular_file(candidate, ec)) candidate = model_dir / fs::path(file).filename();  // a stale folder
  if (!fs::is_regular_file(candidate, ec)) {
    tex->problem = "the texture file `" + tex->path + "` is not next to the model";
    return;
  }
  tex->resolved = candidate.string();
  if (!stbi_info(tex->resolved.c_str(), &w, &h, &n) || w > 16384 || h > 16384) {
    tex->problem = "`" + tex->resolved + "` is not an image stb_image reads, or larger than 16384 pixels";
    return;
  }
  unsigned char* px = stbi_load(tex->resolved.c_str(), &w, &h, &n, 4);
  if (px) tex->image = from_stb(px, w, h);
  else tex->problem = "cannot decode `" + tex->resolved + "`: " + stbi_failure_reason();
}

}  // namespace

bool load_model(const std::string& path, Model* model, std::string* error) {
  auto fail = [&](const std::string& why) {
    *error = path + ": cannot load model: " + why;
    return false;
  };
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) return fail("no such file");
  Assimp::Importer importer;
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  const aiScene* scene = importer.ReadFile(path, kRenderFlags);
  if (!scene || (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE) || !scene->mRootNode) {
    std::string why = importer.GetErrorString();
    return fail(why.empty() ? "the importer gave no scene" : why);
  }
  Model m;
  for (unsigned i = 0; i < scene->mNumMeshes; ++i)
    if (!scene->mMeshes[i]->HasNormals()) m.info.had_normals = false;
  if (!m.info.had_normals) scene = importer.ApplyPostProcessing(aiProcess_GenSmoothNormals);
  if (!scene) return fail(std::string("cannot generate normals: ") + importer.GetErrorString());
  m.mesh.name = fs::path(path).stem().string();
  m.info.format = fs::path(path).extension().string();
  if (!m.info.format.empty()) m.info.format.erase(0, 1);
  m.info.meshes = scene->mNumMeshes;
  m.info.materials = scene->mNumMaterials;
  std::vector<std::pair<unsigned, aiMatrix4x4>> instances;
  collect_instances(*scene->mRootNode, aiMatrix4x4(), &instances);
  size_t triangles = 0;
  for (const auto& [index, unused] : instances)
    if (scene->mMeshes[index]->mPrimitiveTypes & aiPrimitiveType_TRIANGLE) triangles += scene->mMeshes[index]->mNumFaces;
  if (triangles == 0) return fail("the file holds no triangles");
  if (triangles > kMaxTriangles)
    return fail(std::to_string(triangles) + " triangles; at most " + std::to_string(kMaxTriangles) + " are rendered");
  bool smooth_from_file = true;
  for (const auto& [index, to_root] : instances) {
    const aiMesh& mesh = *scene->mMeshes[index];
    if (!(mesh.mPrimitiveTypes & aiPrimitiveType_TRIANGLE)) continue;
    append_mesh(mesh, to_root, &m.mesh, &m.info, &smooth_from_file);
  }
  m.mesh.has_uvs = m.info.had_uvs;
  m.mesh.has_colors = m.info.had_colors;
  if (!m.info.had_tangents) render::compute_tangents(m.mesh);
  m.info.smooth_normals_from_file = smooth_from_file;
  if (!smooth_from_file) render::compute_smooth_normals(m.mesh);
  fit_unit_sphere(&m.mesh, &m.info);
  m.info.vertices = m.mesh.vertices.size();
  m.info.triangles = m.mesh.indices.size() / 3;
  read_base_texture(*scene, fs::path(path).parent_path(), &m.base_texture);
  *model = std::move(m);
  return true;
}

std::string describe(const Model& m) {
  std::ostringstream s;
  const ModelInfo& i = m.info;
  s << m.mesh.name << " (" << i.format << "): " << i.triangles << " triangles, " << i.vertices << " vertices, "
    << i.meshes << " mesh(es), " << i.materials << " material(s); UVs " << (i.had_uvs ? "yes" : "no")
    << ", vertex colors " << (i.had_colors ? "yes" : "no") << ", normals " << (i.had_normals ? "from the file" : "generated")
    << ", tangents " << (i.had_tangents ? "from the file" : "generated") << ", smoothed normals "
    << (i.smooth_normals_from_file ? "from TEXCOORD_2/3" : "computed") << "; base texture ";
  const BaseTexture& t = m.base_texture;
  if (t.path.empty()) s << "none";
  else if (!t.image.empty()) s << (t.embedded ? "embedded " + t.path : t.resolved) << " (" << t.image.width << "x" << t.image.height << ")";
  else s << t.path << " not read: " << t.problem;
  return s.str();
}

}  // namespace toonc::model

// Formats read through Assimp: STL, 3DS, glTF/GLB (OBJ, OFF, PLY and VRML have readers of their own).
#include "core/common/status.h"
#include "core/io/polygon_soup.h"

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <filesystem>
#include <array>
#include <map>

namespace spheremorph::core {

namespace fs = std::filesystem;

namespace {

std::string resolveTexture(const aiMaterial* mat, aiTextureType type, const fs::path& folder,
                           std::vector<std::string>& notes) {
  if (mat->GetTextureCount(type) == 0) return {};
  aiString rel;
  if (mat->GetTexture(type, 0, &rel) != AI_SUCCESS) return {};
  std::string name = rel.C_Str();
  if (name.empty() || name[0] == '*') return {};  // embedded textures are not supported
  for (char& c : name)
    if (c == '\\') c = '/';
  fs::path p = fs::path(name).is_absolute() ? fs::path(name) : folder / name;
  std::error_code ec;
  if (!fs::is_regular_file(p, ec)) {
    notes.push_back("texture " + name + " was not found; the model is drawn with its flat colour");
    return {};
  }
  return fs::weakly_canonical(p, ec).string();
}

} // namespace

PolygonSoup readWithAssimp(const std::string& path, bool weldSeams) {
  readFileBytes(path);  // uniform errors for missing / folder / unreadable / (checked below) empty
  std::error_code ec;
  if (fs::file_size(path, ec) == 0) throw Error(Status::BadInput, "the file is empty");

  Assimp::Importer importer;
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  const aiScene* scene = importer.ReadFile(
      path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_PreTransformVertices |
                aiProcess_SortByPType | aiProcess_ValidateDataStructure);
  if (!scene) {
    std::string why = importer.GetErrorString();
    if (why.empty()) why = "unknown reason";
    throw Error(Status::BadInput, "the file could not be read (" + why + ")");
  }
  if (!scene->HasMeshes()) throw Error(Status::BadInput, "the file contains no triangle geometry");

  PolygonSoup soup;
  const fs::path folder = fs::path(path).parent_path();
  for (unsigned m = 0; m < scene->mNumMaterials; ++m) {
    const aiMaterial* mat = scene->mMaterials[m];
    Material out;
    aiString name;
    if (mat->Get(AI_MATKEY_NAME, name) == AI_SUCCESS) out.name = name.C_Str();
    aiColor3D diffuse(0.8f, 0.8f, 0.8f);
    if (mat->Get(AI_MATKEY_COLOR_DIFFUSE, diffuse) == AI_SUCCESS) out.diffuse = {diffuse.r, diffuse.g, diffuse.b};
    out.diffuseTexture = resolveTexture(mat, aiTextureType_DIFFUSE, folder, soup.notes);
    out.normalMap = resolveTexture(mat, aiTextureType_NORMALS, folder, soup.notes);
    if (out.normalMap.empty()) out.normalMap = resolveTexture(mat, aiTextureType_HEIGHT, folder, soup.notes);
    soup.materials.push_back(out);
  }

  bool anyNormals = true, anyUV = true;
  for (unsigned i = 0; i < scene->mNumMeshes; ++i) {
    anyNormals = anyNormals && scene->mMeshes[i]->HasNormals();
    anyUV = anyUV && scene->mMeshes[i]->HasTextureCoords(0);
  }
  // Welding by exact position: Assimp splits vertices at normal/UV seams, which would leave the
  // surface open along every seam. The first copy keeps its attributes.
  std::map<std::array<double, 3>, long long> welded;
  long long seamCopies = 0;
  for (unsigned i = 0; i < scene->mNumMeshes; ++i) {
    const aiMesh* mesh = scene->mMeshes[i];
    if (!(mesh->mPrimitiveTypes & aiPrimitiveType_TRIANGLE)) continue;
    std::vector<long long> remap(mesh->mNumVertices);
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
      const aiVector3D& p = mesh->mVertices[v];
      const std::array<double, 3> key{p.x, p.y, p.z};
      if (weldSeams) {
        auto it = welded.find(key);
        if (it != welded.end()) {
          remap[v] = it->second;
          ++seamCopies;
          continue;
        }
      }
      remap[v] = static_cast<long long>(soup.positions.size());
      if (weldSeams) welded.emplace(key, remap[v]);
      soup.positions.emplace_back(p.x, p.y, p.z);
      if (anyNormals) soup.normals.emplace_back(mesh->mNormals[v].x, mesh->mNormals[v].y, mesh->mNormals[v].z);
      if (anyUV) soup.uvs.emplace_back(mesh->mTextureCoords[0][v].x, mesh->mTextureCoords[0][v].y);
    }
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices < 3) continue;
      std::vector<long long> poly;
      for (unsigned k = 0; k < face.mNumIndices; ++k) {
        const unsigned idx = face.mIndices[k];
        if (idx >= mesh->mNumVertices) throw Error(Status::BadInput, "a face refers to a vertex that does not exist");
        poly.push_back(remap[idx]);
      }
      soup.polygons.push_back(std::move(poly));
      soup.polygonMaterial.push_back(static_cast<int>(mesh->mMaterialIndex));
    }
  }
  if (seamCopies > 0)
    soup.notes.push_back("joined " + std::to_string(seamCopies) +
                         " vertices that were split at normal or texture seams");
  return soup;
}

} // namespace spheremorph::core

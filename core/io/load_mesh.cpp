#include "core/io/load_mesh.h"

#include "core/common/status.h"
#include "core/io/polygon_soup.h"
#include "core/mesh/tangents.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>

namespace spheremorph::core {

namespace fs = std::filesystem;

std::string readFileBytes(const std::string& path) {
  std::error_code ec;
  const auto status = fs::status(path, ec);
  if (ec || !fs::exists(status)) throw Error(Status::BadInput, "the file does not exist");
  if (fs::is_directory(status)) throw Error(Status::BadInput, "this is a folder, not a mesh file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(Status::BadInput, "the file cannot be opened for reading (check its permissions)");
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw Error(Status::BadInput, "reading the file failed");
  return ss.str();
}

std::vector<std::string> supportedMeshExtensions() {
  return {"obj", "off", "ply", "stl", "wrl", "vrml", "3ds", "gltf", "glb"};
}

namespace {

std::string lowerExtension(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  if (!ext.empty() && ext[0] == '.') ext.erase(0, 1);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

// Guesses the format of a file with an unknown extension from its first bytes.
std::string sniffFormat(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::string head(64, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(std::max<std::streamsize>(0, in.gcount())));
  if (head.rfind("ply", 0) == 0) return "ply";
  if (head.find("OFF") != std::string::npos && head.find("OFF") < 8) return "off";
  if (head.rfind("#VRML", 0) == 0) return "wrl";
  if (head.rfind("solid", 0) == 0) return "stl";
  if (head.rfind("glTF", 0) == 0) return "glb";
  return "";
}

// Turns the soup into a triangle mesh: checks numbers and indices, fan-triangulates polygons.
Mesh triangulate(PolygonSoup& soup, const LoadOptions& options, std::vector<std::string>& notes) {
  const long long nv = static_cast<long long>(soup.positions.size());
  if (nv == 0) throw Error(Status::BadInput, "the file contains no vertices");
  if (soup.polygons.empty()) throw Error(Status::BadInput, "the file contains no faces");

  double maxAbs = 0.0;
  for (long long i = 0; i < nv; ++i) {
    const auto& p = soup.positions[static_cast<std::size_t>(i)];
    if (!p.allFinite())
      throw Error(Status::BadInput, "vertex " + std::to_string(i) + " has a NaN or infinite coordinate");
    maxAbs = std::max(maxAbs, p.cwiseAbs().maxCoeff());
  }
  if (maxAbs > 1e12) {
    std::ostringstream reach;  // (std::to_string cut to a width printed 1e300 as "100000000000")
    reach << std::setprecision(3) << maxAbs;
    throw Error(Status::BadInput, "coordinates reach " + reach.str() +
                                      "; values beyond 1e12 are too large to process reliably (rescale the model)");
  }

  std::vector<std::array<int, 3>> tris;
  std::vector<int> triMaterial;
  tris.reserve(soup.polygons.size() * 2);
  long long polygonsSplit = 0;
  for (std::size_t p = 0; p < soup.polygons.size(); ++p) {
    const auto& poly = soup.polygons[p];
    if (poly.size() < 3)
      throw Error(Status::BadInput, "face " + std::to_string(p) + " has fewer than 3 vertices");
    for (long long idx : poly) {
      if (idx < 0 || idx >= nv)
        throw Error(Status::BadInput, "face " + std::to_string(p) + " refers to vertex " + std::to_string(idx) +
                                          " but the file has only " + std::to_string(nv) + " vertices");
    }
    if (poly.size() > 3) {
      if (!options.triangulate)
        throw Error(Status::BadInput, "face " + std::to_string(p) + " has " + std::to_string(poly.size()) +
                                          " vertices and triangulation is off");
      ++polygonsSplit;
    }
    for (std::size_t k = 1; k + 1 < poly.size(); ++k) {
      tris.push_back({static_cast<int>(poly[0]), static_cast<int>(poly[k]), static_cast<int>(poly[k + 1])});
      if (!soup.polygonMaterial.empty()) triMaterial.push_back(soup.polygonMaterial[p]);
    }
  }
  if (polygonsSplit > 0)
    notes.push_back("triangulated " + std::to_string(polygonsSplit) + " polygons with more than 3 vertices");

  Mesh m;
  m.V.resize(nv, 3);
  for (long long i = 0; i < nv; ++i) m.V.row(i) = soup.positions[static_cast<std::size_t>(i)];
  m.F.resize(static_cast<Eigen::Index>(tris.size()), 3);
  for (std::size_t i = 0; i < tris.size(); ++i)
    m.F.row(static_cast<Eigen::Index>(i)) << tris[i][0], tris[i][1], tris[i][2];
  if (soup.normals.size() == soup.positions.size()) {
    m.N.resize(nv, 3);
    for (long long i = 0; i < nv; ++i) {
      Eigen::Vector3d n = soup.normals[static_cast<std::size_t>(i)];
      if (!n.allFinite() || n.norm() == 0) n = Eigen::Vector3d::Zero();
      else n.normalize();
      m.N.row(i) = n;
    }
  }
  if (soup.uvs.size() == soup.positions.size()) {
    m.UV.resize(nv, 2);
    for (long long i = 0; i < nv; ++i) {
      Eigen::Vector2d uv = soup.uvs[static_cast<std::size_t>(i)];
      m.UV.row(i) = uv.allFinite() ? uv : Eigen::Vector2d::Zero();
    }
  }
  // Every loader that gives UVs gets tangents, so that a material's normal map can be applied.
  if (m.hasUV()) m.T = computeTangents(m.V, m.F, m.N, m.UV);
  if (!triMaterial.empty() && !soup.materials.empty()) {
    m.faceMaterial = Eigen::Map<const Eigen::VectorXi>(triMaterial.data(), static_cast<Eigen::Index>(triMaterial.size()));
    m.materials = soup.materials;
  }
  return m;
}

} // namespace

LoadResult loadMesh(const std::string& path, const LoadOptions& options) {
  const std::string fileName = fs::path(path).filename().string();
  try {
    std::string format = lowerExtension(path);
    std::error_code ec;
    if (fs::is_directory(path, ec)) throw Error(Status::BadInput, "this is a folder, not a mesh file");
    if (!fs::exists(path, ec)) throw Error(Status::BadInput, "the file does not exist");
    const auto known = supportedMeshExtensions();
    if (std::find(known.begin(), known.end(), format) == known.end()) {
      const std::string sniffed = sniffFormat(path);
      if (sniffed.empty())
        throw Error(Status::BadInput, "unknown file type '" + format +
                                          "' (supported: obj, off, ply, stl, wrl, 3ds, gltf, glb)");
      format = sniffed;
    }
    PolygonSoup soup;
    if (format == "off") soup = readOff(path);
    else if (format == "ply") soup = readPly(path);
    else if (format == "obj") soup = readObj(path);
    else if (format == "wrl" || format == "vrml") soup = readVrml(path);
    else soup = readWithAssimp(path, options.weldSeams);

    LoadResult result;
    result.format = format == "vrml" ? "wrl" : format;
    result.notes = soup.notes;
    result.mesh = triangulate(soup, options, result.notes);
    result.mesh.name = fileName;
    return result;
  } catch (const Error& e) {
    throw Error(e.status(), fileName + ": " + e.what());
  }
}

} // namespace spheremorph::core

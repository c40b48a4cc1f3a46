// Wavefront OBJ + MTL reader. Our own rather than Assimp's so that vertex order (and so landmark
// indices) is kept, coordinates stay double precision, and every error names its line.
#include "core/common/status.h"
#include "core/io/polygon_soup.h"

#include <cstdlib>
#include <filesystem>
#include <map>
#include <sstream>

namespace spheremorph::core {

namespace fs = std::filesystem;

namespace {

[[noreturn]] void failAt(int line, const std::string& what) {
  throw Error(Status::BadInput, "line " + std::to_string(line) + ": " + what);
}

std::string restOfLine(std::istringstream& ls) {
  std::string rest;
  std::getline(ls, rest);
  const auto b = rest.find_first_not_of(" \t");
  const auto e = rest.find_last_not_of(" \t\r");
  return b == std::string::npos ? std::string() : rest.substr(b, e - b + 1);
}

std::string textureFile(const fs::path& folder, std::string name, std::vector<std::string>& notes) {
  // Options such as "-bm 1.0 file.png" precede the file name: keep the last word.
  const auto space = name.find_last_of(" \t");
  if (space != std::string::npos) name = name.substr(space + 1);
  for (char& c : name)
    if (c == '\\') c = '/';
  const fs::path p = fs::path(name).is_absolute() ? fs::path(name) : folder / name;
  std::error_code ec;
  if (!fs::is_regular_file(p, ec)) {
    notes.push_back("texture " + name + " was not found; the model is drawn with its flat colour");
    return {};
  }
  return fs::weakly_canonical(p, ec).string();
}

void readMtl(const fs::path& path, std::map<std::string, int>& byName, PolygonSoup& soup) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) {
    soup.notes.push_back("material library " + path.filename().string() + " was not found; using a default material");
    return;
  }
  std::istringstream in(readFileBytes(path.string()));
  std::string line;
  Material* current = nullptr;
  const fs::path folder = path.parent_path();
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    std::string key;
    ls >> key;
    if (key == "newmtl") {
      Material m;
      m.name = restOfLine(ls);
      byName[m.name] = static_cast<int>(soup.materials.size());
      soup.materials.push_back(m);
      current = &soup.materials.back();
    } else if (!current) {
      continue;
    } else if (key == "Kd") {
      double r = 0.8, g = 0.8, b = 0.8;
      ls >> r >> g >> b;
      if (ls) current->diffuse = {r, g, b};
    } else if (key == "map_Kd") {
      current->diffuseTexture = textureFile(folder, restOfLine(ls), soup.notes);
    } else if (key == "map_Bump" || key == "map_bump" || key == "bump" || key == "norm" || key == "map_Kn") {
      current->normalMap = textureFile(folder, restOfLine(ls), soup.notes);
    }
  }
}

// Parses "v", "v/t", "v//n", "v/t/n" (1-based, negative = relative).
bool parseCorner(const std::string& s, long long nv, long long nt, long long nn, long long& v, long long& t, long long& n) {
  t = n = -1;
  long long parts[3] = {0, 0, 0};
  bool present[3] = {false, false, false};
  int idx = 0;
  std::size_t pos = 0;
  while (idx < 3) {
    const std::size_t slash = s.find('/', pos);
    const std::string tok = s.substr(pos, slash == std::string::npos ? std::string::npos : slash - pos);
    if (!tok.empty()) {
      char* end = nullptr;
      parts[idx] = std::strtoll(tok.c_str(), &end, 10);
      if (*end != '\0' || parts[idx] == 0) return false;
      present[idx] = true;
    }
    ++idx;
    if (slash == std::string::npos) break;
    pos = slash + 1;
  }
  if (!present[0]) return false;
  auto resolve = [](long long i, long long count) { return i < 0 ? count + i : i - 1; };
  v = resolve(parts[0], nv);
  if (present[1]) t = resolve(parts[1], nt);
  if (present[2]) n = resolve(parts[2], nn);
  return true;
}

} // namespace

PolygonSoup readObj(const std::string& path) {
  const std::string text = readFileBytes(path);
  if (text.empty()) throw Error(Status::BadInput, "the file is empty");
  PolygonSoup soup;
  std::vector<Eigen::Vector2d> texcoords;
  std::vector<Eigen::Vector3d> normals;
  std::vector<long long> vertexTex, vertexNormal;  // first corner's attribute index per vertex
  std::map<std::string, int> materialByName;
  int currentMaterial = -1;
  long long seamCorners = 0;
  bool anyTex = false, anyNormal = false;

  std::istringstream in(text);
  std::string line;
  int lineNo = 0;
  while (std::getline(in, line)) {
    ++lineNo;
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ls(line);
    std::string key;
    ls >> key;
    if (key == "v") {
      Eigen::Vector3d p;
      if (!(ls >> p.x() >> p.y() >> p.z())) failAt(lineNo, "a vertex needs three numeric coordinates");
      soup.positions.push_back(p);
      vertexTex.push_back(-1);
      vertexNormal.push_back(-1);
    } else if (key == "vt") {
      Eigen::Vector2d t(0, 0);
      if (!(ls >> t.x())) failAt(lineNo, "a texture coordinate needs a number");
      ls >> t.y();
      texcoords.push_back(t);
    } else if (key == "vn") {
      Eigen::Vector3d n;
      if (!(ls >> n.x() >> n.y() >> n.z())) failAt(lineNo, "a normal needs three numbers");
      normals.push_back(n);
    } else if (key == "f") {
      std::vector<long long> poly;
      std::string corner;
      while (ls >> corner) {
        long long v = 0, t = -1, n = -1;
        if (!parseCorner(corner, static_cast<long long>(soup.positions.size()), static_cast<long long>(texcoords.size()),
                         static_cast<long long>(normals.size()), v, t, n))
          failAt(lineNo, "malformed face corner '" + corner + "'");
        if (v < 0 || v >= static_cast<long long>(soup.positions.size()))
          failAt(lineNo, "a face refers to vertex " + corner + ", which is not defined before it");
        if (t >= static_cast<long long>(texcoords.size()) || n >= static_cast<long long>(normals.size()))
          failAt(lineNo, "a face refers to a texture coordinate or normal that does not exist");
        auto& vt = vertexTex[static_cast<std::size_t>(v)];
        auto& vn = vertexNormal[static_cast<std::size_t>(v)];
        if (t >= 0) {
          anyTex = true;
          if (vt < 0) vt = t;
          else if (vt != t && texcoords[static_cast<std::size_t>(vt)] != texcoords[static_cast<std::size_t>(t)]) ++seamCorners;
        }
        if (n >= 0) {
          anyNormal = true;
          if (vn < 0) vn = n;
        }
        poly.push_back(v);
      }
      if (poly.size() < 3) failAt(lineNo, "a face needs at least 3 vertices");
      soup.polygons.push_back(std::move(poly));
      soup.polygonMaterial.push_back(currentMaterial);
    } else if (key == "mtllib") {
      readMtl(fs::path(path).parent_path() / restOfLine(ls), materialByName, soup);
    } else if (key == "usemtl") {
      const std::string name = restOfLine(ls);
      auto it = materialByName.find(name);
      if (it == materialByName.end()) {
        Material m;
        m.name = name;
        it = materialByName.emplace(name, static_cast<int>(soup.materials.size())).first;
        soup.materials.push_back(m);
      }
      currentMaterial = it->second;
    }
  }
  if (!soup.materials.empty()) {
    // Faces before any usemtl get the first material.
    for (int& m : soup.polygonMaterial)
      if (m < 0) m = 0;
  } else {
    soup.polygonMaterial.clear();
  }
  if (anyTex) {
    for (long long t : vertexTex) soup.uvs.push_back(t >= 0 ? texcoords[static_cast<std::size_t>(t)] : Eigen::Vector2d::Zero());
  }
  if (anyNormal) {
    for (long long n : vertexNormal) soup.normals.push_back(n >= 0 ? normals[static_cast<std::size_t>(n)] : Eigen::Vector3d::Zero());
  }
  if (seamCorners > 0)
    soup.notes.push_back(std::to_string(seamCorners) +
                         " face corners use a different texture coordinate than their vertex's first use "
                         "(texture seams); each vertex keeps its first texture coordinate");
  return soup;
}

} // namespace spheremorph::core

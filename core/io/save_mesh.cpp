#include "core/io/save_mesh.h"

#include "core/common/status.h"
#include "core/io/check_cancel.h"
#include "core/io/gltf_writer.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>

namespace spheremorph::core {

namespace fs = std::filesystem;

void writeFileAtomically(const std::string& path, const std::string& bytes) {
  writeFileAtomically(path, [&bytes](std::ostream& out) { out.write(bytes.data(), static_cast<std::streamsize>(bytes.size())); });
}

void writeFileAtomically(const std::string& path, const std::function<void(std::ostream&)>& write) {
  const fs::path target(path);
  std::random_device rd;
  // (Appended piece by piece: GCC 12 warns falsely (-Wrestrict) on "." + std::string.)
  std::string name = ".";
  name += target.filename().string();
  name += ".tmp";
  name += std::to_string(rd());
  const fs::path tmp = target.parent_path() / name;
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw Error(Status::Failed, "cannot write " + path + " (is the folder writable?)");
    try {
      write(out);
    } catch (...) {
      out.close();
      std::error_code ec;
      fs::remove(tmp, ec);
      throw;
    }
    out.flush();
    if (!out) {
      out.close();
      std::error_code ec;
      fs::remove(tmp, ec);
      throw Error(Status::Failed, "writing " + path + " failed (disk full?)");
    }
  }
  std::error_code ec;
  fs::rename(tmp, target, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw Error(Status::Failed, "cannot replace " + path + ": " + ec.message());
  }
}

namespace {

// Shortest text that reads back as exactly `v`.
std::string fmt(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

// Appends "prefix x y z\n" without temporary strings (hot loop of the OBJ writer).
void appendRow(std::string& out, const char* prefix, const double* v, int n) {
  out += prefix;
  char buf[32];
  for (int i = 0; i < n; ++i) {
    out += ' ';
    const auto r = std::to_chars(buf, buf + sizeof buf, v[i]);
    out.append(buf, r.ptr);
  }
  out += '\n';
}

// The message of a write cancelled during its encoding.
constexpr const char* kCancelled = "writing was cancelled";

// Writes the OBJ text of `m` to `os`, a megabyte at a time (the whole text of a 1.2M-face mesh
// with normals took 141 MB more than the mesh itself).
void writeObj(std::ostream& os, const Mesh& m, const std::string& mtlName, Progress& progress) {
  constexpr std::size_t kChunk = 1 << 20;
  std::string out = "# written by Spheremorph\n";
  out.reserve(kChunk + 4096);
  const auto spill = [&](bool always = false) {
    if (!always && out.size() < kChunk) return;
    os.write(out.data(), static_cast<std::streamsize>(out.size()));
    out.clear();
  };
  if (!mtlName.empty()) out += "mtllib " + mtlName + "\n";
  for (Eigen::Index i = 0; i < m.V.rows(); ++i) {
    checkCancel(progress, i, kCancelled);
    appendRow(out, "v", m.V.row(i).data(), 3);
    spill();
  }
  const bool uv = m.hasUV(), n = m.hasNormals();
  if (uv)
    for (Eigen::Index i = 0; i < m.UV.rows(); ++i) {
      appendRow(out, "vt", m.UV.row(i).data(), 2);
      spill();
    }
  if (n)
    for (Eigen::Index i = 0; i < m.N.rows(); ++i) {
      checkCancel(progress, i, kCancelled);
      appendRow(out, "vn", m.N.row(i).data(), 3);
      spill();
    }
  const bool mats = !mtlName.empty() && m.faceMaterial.size() == m.F.rows();
  int current = -1;
  for (Eigen::Index f = 0; f < m.F.rows(); ++f) {
    checkCancel(progress, f, kCancelled);
    if (mats && m.faceMaterial(f) != current) {
      current = m.faceMaterial(f);
      if (current >= 0 && current < static_cast<int>(m.materials.size()))
        out += "usemtl " + (m.materials[static_cast<std::size_t>(current)].name.empty()
                                ? "material" + std::to_string(current)
                                : m.materials[static_cast<std::size_t>(current)].name) + "\n";
    }
    out += "f";
    for (int k = 0; k < 3; ++k) {
      const std::string i = std::to_string(m.F(f, k) + 1);
      out += " " + i;
      if (uv && n) out += "/" + i + "/" + i;
      else if (uv) out += "/" + i;
      else if (n) out += "//" + i;
    }
    out += "\n";
    spill();
  }
  spill(true);
}

std::string encodeMtl(const Mesh& m) {
  std::string out = "# written by Spheremorph\n";
  for (std::size_t i = 0; i < m.materials.size(); ++i) {
    const Material& mat = m.materials[i];
    out += "newmtl " + (mat.name.empty() ? "material" + std::to_string(i) : mat.name) + "\n";
    out += "Kd " + fmt(mat.diffuse.x()) + " " + fmt(mat.diffuse.y()) + " " + fmt(mat.diffuse.z()) + "\n";
    if (!mat.diffuseTexture.empty()) out += "map_Kd " + mat.diffuseTexture + "\n";
    if (!mat.normalMap.empty()) out += "map_Bump " + mat.normalMap + "\n";
  }
  return out;
}

std::string encodePly(const Mesh& m, Progress& progress) {
  const bool n = m.hasNormals(), uv = m.hasUV();
  std::string out = "ply\nformat binary_little_endian 1.0\ncomment written by Spheremorph\n";
  out += "element vertex " + std::to_string(m.V.rows()) + "\n";
  out += "property double x\nproperty double y\nproperty double z\n";
  if (n) out += "property float nx\nproperty float ny\nproperty float nz\n";
  if (uv) out += "property float u\nproperty float v\n";
  out += "element face " + std::to_string(m.F.rows()) + "\n";
  out += "property list uchar int vertex_indices\nend_header\n";
  auto put = [&](const auto& value) { out.append(reinterpret_cast<const char*>(&value), sizeof value); };
  for (Eigen::Index i = 0; i < m.V.rows(); ++i) {
    checkCancel(progress, i, kCancelled);
    for (int c = 0; c < 3; ++c) put(m.V(i, c));
    if (n)
      for (int c = 0; c < 3; ++c) put(static_cast<float>(m.N(i, c)));
    if (uv)
      for (int c = 0; c < 2; ++c) put(static_cast<float>(m.UV(i, c)));
  }
  for (Eigen::Index f = 0; f < m.F.rows(); ++f) {
    put(static_cast<unsigned char>(3));
    for (int c = 0; c < 3; ++c) put(static_cast<int>(m.F(f, c)));
  }
  return out;
}

std::string encodeOff(const Mesh& m) {
  std::string out = "OFF\n" + std::to_string(m.V.rows()) + " " + std::to_string(m.F.rows()) + " 0\n";
  for (Eigen::Index i = 0; i < m.V.rows(); ++i)
    out += fmt(m.V(i, 0)) + " " + fmt(m.V(i, 1)) + " " + fmt(m.V(i, 2)) + "\n";
  for (Eigen::Index f = 0; f < m.F.rows(); ++f)
    out += "3 " + std::to_string(m.F(f, 0)) + " " + std::to_string(m.F(f, 1)) + " " + std::to_string(m.F(f, 2)) + "\n";
  return out;
}

} // namespace

void saveMesh(const Mesh& mesh, const std::string& path, Progress& progress) {
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == ".obj") {
    // The OBJ first: a cancel during its (long) writing must not leave a new .mtl beside the old .obj.
    const std::string mtl = mesh.materials.empty() ? std::string() : fs::path(path).stem().string() + ".mtl";
    writeFileAtomically(path, [&](std::ostream& os) { writeObj(os, mesh, mtl, progress); });
    if (!mtl.empty()) writeFileAtomically((fs::path(path).parent_path() / mtl).string(), encodeMtl(mesh));
  } else if (ext == ".ply") {
    writeFileAtomically(path, encodePly(mesh, progress));
  } else if (ext == ".off") {
    writeFileAtomically(path, encodeOff(mesh));
  } else if (ext == ".gltf" || ext == ".glb") {
    writeFileAtomically(path, encodeGltf(mesh, {}, ext == ".glb", progress));
  } else {
    throw Error(Status::Failed, "cannot write '" + path + "': unknown extension (use .obj, .ply, .off, .gltf or .glb)");
  }
}

} // namespace spheremorph::core

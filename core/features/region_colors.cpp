#include "core/features/region_colors.h"

#include "core/common/status.h"
#include "core/io/save_mesh.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace spheremorph::core {

std::array<unsigned char, 3> regionColour(int index) {
  const double h = std::fmod(index * 137.50776405, 360.0) / 60.0;
  const double s = index % 2 ? 0.55 : 0.8, v = index % 3 == 2 ? 0.75 : 0.95;
  const double c = v * s, x = c * (1 - std::abs(std::fmod(h, 2.0) - 1)), m = v - c;
  double r = 0, g = 0, b = 0;
  switch (static_cast<int>(h) % 6) {
  case 0: r = c; g = x; break;
  case 1: r = x; g = c; break;
  case 2: g = c; b = x; break;
  case 3: g = x; b = c; break;
  case 4: r = x; b = c; break;
  default: r = c; b = x; break;
  }
  auto byte = [](double t) { return static_cast<unsigned char>(std::clamp(std::lround(255.0 * t), 0L, 255L)); };
  return {byte(r + m), byte(g + m), byte(b + m)};
}

MatX3d regionVertexColours(const FeatureRegions& regions) {
  MatX3d C(regions.label.size(), 3);
  for (std::size_t v = 0; v < regions.label.size(); ++v) {
    const auto c = regionColour(regions.label[v]);
    C.row(static_cast<Eigen::Index>(v)) << c[0] / 255.0, c[1] / 255.0, c[2] / 255.0;
  }
  return C;
}

void saveColouredPly(const Mesh& mesh, const MatX3d& C, const std::string& path) {
  if (C.rows() != mesh.V.rows()) throw Error(Status::Failed, path + ": one colour per vertex is needed");
  std::string out = "ply\nformat binary_little_endian 1.0\ncomment written by spheremorph (feature regions)\n";
  out += "element vertex " + std::to_string(mesh.vertexCount()) + "\n";
  out += "property float x\nproperty float y\nproperty float z\n";
  out += "property uchar red\nproperty uchar green\nproperty uchar blue\n";
  out += "element face " + std::to_string(mesh.faceCount()) + "\n";
  out += "property list uchar int vertex_indices\nend_header\n";
  auto put = [&out](const void* p, std::size_t n) { out.append(static_cast<const char*>(p), n); };
  for (int v = 0; v < mesh.vertexCount(); ++v) {
    for (int k = 0; k < 3; ++k) {
      const float f = static_cast<float>(mesh.V(v, k));
      put(&f, 4);
    }
    for (int k = 0; k < 3; ++k) {
      const unsigned char c = static_cast<unsigned char>(std::clamp(std::lround(255.0 * C(v, k)), 0L, 255L));
      put(&c, 1);
    }
  }
  for (int f = 0; f < mesh.faceCount(); ++f) {
    const unsigned char three = 3;
    put(&three, 1);
    for (int k = 0; k < 3; ++k) {
      const std::int32_t i = mesh.F(f, k);
      put(&i, 4);
    }
  }
  writeFileAtomically(path, out);
}

} // namespace spheremorph::core

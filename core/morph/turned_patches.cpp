#include "core/morph/turned_patches.h"

#include <algorithm>
#include <cmath>

namespace spheremorph::core {

namespace {

constexpr double kPi = 3.14159265358979323846;

// Face f's centroid in V.
Eigen::Vector3d centroid(const MatX3d& V, const MatX3i& F, int f) {
  return (V.row(F(f, 0)) + V.row(F(f, 1)) + V.row(F(f, 2))).transpose() / 3.0;
}

// Grows the patch of faces beyond half a turn from `seed` (marking them in `seen`).
TurnedPatch growPatch(const MergedMesh& m, const Connectivity& conn, const Eigen::VectorXd& turn,
                      const Eigen::VectorXd& areaA, int seed, std::vector<char>& seen) {
  TurnedPatch p;
  std::vector<int> stack{seed};
  seen[static_cast<std::size_t>(seed)] = 1;
  while (!stack.empty()) {
    const int f = stack.back();
    stack.pop_back();
    ++p.faces;
    p.area += areaA(f);
    p.maxTurnDeg = std::max(p.maxTurnDeg, turn(f) * 180.0 / kPi);
    p.centroidA += areaA(f) * centroid(m.VA, m.F, f);
    p.centroidB += areaA(f) * centroid(m.VB, m.F, f);
    for (int k = 0; k < 3; ++k) {
      const int h = conn.twin[static_cast<std::size_t>(3 * f + k)];
      if (h < 0) continue;
      const int g = Connectivity::face(h);
      if (seen[static_cast<std::size_t>(g)] || !(turn(g) > kPi)) continue;
      seen[static_cast<std::size_t>(g)] = 1;
      stack.push_back(g);
    }
  }
  if (p.area > 0) p.centroidA /= p.area, p.centroidB /= p.area;
  return p;
}

} // namespace

std::vector<TurnedPatch> turnedOverPatches(const MergedMesh& merged, const Connectivity& conn, const Eigen::VectorXd& turn,
                                           const Eigen::VectorXd& areaA, double minArea) {
  std::vector<TurnedPatch> out;
  const int nf = merged.faceCount();
  if (turn.size() != nf || areaA.size() != nf || !(turn.array() > kPi).any()) return out;
  const double total = std::max(areaA.sum(), 1e-300);
  std::vector<char> seen(static_cast<std::size_t>(nf), 0);
  for (int f = 0; f < nf; ++f) {
    if (seen[static_cast<std::size_t>(f)] || !(turn(f) > kPi)) continue;
    TurnedPatch p = growPatch(merged, conn, turn, areaA, f, seen);
    p.area /= total;
    if (p.area >= minArea) out.push_back(p);
  }
  std::sort(out.begin(), out.end(), [](const TurnedPatch& a, const TurnedPatch& b) { return a.area > b.area; });
  return out;
}

} // namespace spheremorph::core

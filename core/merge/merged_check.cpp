#include "core/merge/merged_check.h"

#include "core/common/status.h"
#include "core/mesh/connectivity.h"

#include <algorithm>
#include <numeric>
#include <vector>

namespace spheremorph::core {

std::string mergedMeshProblem(const MatX3i& F, int vertexCount) {
  const int nf = static_cast<int>(F.rows());
  if (nf == 0) return "the merged mesh has no faces";
  std::vector<char> used(vertexCount, 0);
  int degenerate = 0;
  for (int f = 0; f < nf; ++f) {
    for (int k = 0; k < 3; ++k) {
      const int v = F(f, k);
      if (v < 0 || v >= vertexCount) return "merged face " + std::to_string(f) + " refers to a missing vertex";
      used[v] = 1;
    }
    if (F(f, 0) == F(f, 1) || F(f, 1) == F(f, 2) || F(f, 2) == F(f, 0)) ++degenerate;
  }
  if (degenerate) return std::to_string(degenerate) + " merged faces are degenerate (a repeated vertex)";
  const int unused = vertexCount - static_cast<int>(std::count(used.begin(), used.end(), 1));
  if (unused) return std::to_string(unused) + " merged vertices belong to no face";
  Connectivity c;
  try {
    c = buildConnectivity(F, vertexCount);
  } catch (const Error& e) {
    return std::string("the merged mesh is not manifold: ") + e.what();
  }
  const int boundary = static_cast<int>(std::count(c.twin.begin(), c.twin.end(), -1));
  if (boundary) return "the merged mesh is not closed (" + std::to_string(boundary) + " boundary edges)";
  // Components through shared edges.
  std::vector<int> parent(nf);
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  for (int h = 0; h < 3 * nf; ++h) parent[find(h / 3)] = find(c.twin[h] / 3);
  int components = 0;
  for (int f = 0; f < nf; ++f) components += find(f) == f;
  if (components != 1) return "the merged mesh has " + std::to_string(components) + " components";
  const long long euler = static_cast<long long>(vertexCount) - c.edgeCount() + nf;
  if (euler != 2) return "the merged mesh has Euler characteristic " + std::to_string(euler) + " instead of 2";
  return {};
}

} // namespace spheremorph::core

#pragma once
// Model pairs with a known true map, for measuring correspondence (issue 13): B is A remeshed
// (CGAL PMP isotropic remeshing, another edge length) and smoothly bent and twisted, and every B
// vertex records the point of A it came from.
#include "core/mesh/mesh.h"

#include <utility>
#include <vector>

namespace spheremorph::core {

// Options of makeGroundTruthPair().
struct GroundTruthOptions {
  double edgeLengthFactor = 1.4;  // remeshing target edge length, times A's mean edge length
  int remeshIterations = 3;
  double bendDeg = 35;            // bend over the model's longest extent (about its shortest axis)
  double twistDeg = 30;           // twist about the longest axis over that extent
};

// B and, for every B vertex, where it came from on A.
struct GroundTruthPair {
  Mesh b;
  std::vector<int> sourceFace;  // #VB: the face of A
  MatX3d sourceBary;            // #VB x 3: barycentric coordinates in that face
  // The point of A that B's vertex v came from.
  [[nodiscard]] Eigen::Vector3d source(const Mesh& a, int v) const;
};

// Remeshes A, locates every new vertex on A (closest point, CGAL AABB tree) and deforms the
// result by a smooth bend and twist (rotations whose angle varies linearly along A's longest
// bounding-box axis), so the true map B -> A is known at every B vertex.
GroundTruthPair makeGroundTruthPair(const Mesh& a, const GroundTruthOptions& options = {});

// `count` landmark pairs (A vertex, B vertex) from the truth, spread over A in farthest-point
// order from vertex 0: each A vertex with the B vertex whose source lies nearest to it.
std::vector<std::pair<int, int>> groundTruthPairs(const Mesh& a, const GroundTruthPair& truth, int count);

// Mean over B's vertices of |where `onA` puts each B vertex − its true source| / √area(A).
// onA: #VB x 3 the positions on A that a computed map gives B's vertices.
double groundTruthError(const Mesh& a, const GroundTruthPair& truth, const MatX3d& onA);

} // namespace spheremorph::core

#include "core/mesh/surface_distance.h"

#include "core/common/parallel_for.h"
#include "core/mesh/cgal_surface_mesh.h"

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace spheremorph::core {
namespace {

using Primitive = CGAL::AABB_face_graph_triangle_primitive<CgalSurfaceMesh>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<CgalKernel, Primitive>>;

// Sample k (0..4) of face f: k = 0 the centroid, 1..3 weighted 2/3 towards corner k-1.
Eigen::Vector3d faceSample(const MatX3d& V, const MatX3i& F, int f, int k) {
  const Eigen::Vector3d a = V.row(F(f, 0)), b = V.row(F(f, 1)), c = V.row(F(f, 2));
  if (k == 0) return (a + b + c) / 3.0;
  const Eigen::Vector3d corner[3] = {a, b, c};
  return (4.0 * corner[k - 1] + corner[k % 3] + corner[(k + 1) % 3]) / 6.0;
}

} // namespace

OneSidedDistance surfaceDistance(const MatX3d& V, const MatX3i& F, const MatX3d& W, const MatX3i& G,
                                 double scale, int threads) {
  const CgalSurfaceMesh target = toCgalSurfaceMesh(W, G);
  Tree tree(faces(target).first, faces(target).second, target);
  tree.accelerate_distance_queries();
  const int vertexSamples = static_cast<int>(V.rows()), count = vertexSamples + 4 * static_cast<int>(F.rows());
  std::vector<double> distance(static_cast<std::size_t>(count));
  constexpr int kChunk = 4096;
  parallelFor((count + kChunk - 1) / kChunk, threads, [&](int chunk, int) {
    for (int i = chunk * kChunk; i < std::min(count, (chunk + 1) * kChunk); ++i) {
      const Eigen::Vector3d p = i < vertexSamples ? Eigen::Vector3d(V.row(i))
                                                  : faceSample(V, F, (i - vertexSamples) / 4, (i - vertexSamples) % 4);
      distance[static_cast<std::size_t>(i)] = std::sqrt(tree.squared_distance(CgalKernel::Point_3(p.x(), p.y(), p.z())));
    }
  });
  OneSidedDistance d;
  for (double x : distance) {
    d.max = std::max(d.max, x);
    d.mean += x;
  }
  if (count > 0) d.mean /= count;
  d.max /= scale;
  d.mean /= scale;
  return d;
}

TwoSidedDistance twoSidedDistance(const MatX3d& V, const MatX3i& F, const MatX3d& W, const MatX3i& G,
                                  double scale, int threads) {
  return {surfaceDistance(V, F, W, G, scale, threads), surfaceDistance(W, G, V, F, scale, threads)};
}

} // namespace spheremorph::core

#include "core/mesh/ground_truth.h"

#include "core/mesh/cgal_surface_mesh.h"

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Polygon_mesh_processing/locate.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace spheremorph::core {

namespace {

namespace PMP = CGAL::Polygon_mesh_processing;
using Kernel = CgalKernel;
using SurfaceMesh = CgalSurfaceMesh;

double meanEdgeLength(const Mesh& m) {
  double sum = 0;
  for (int f = 0; f < m.faceCount(); ++f)
    for (int k = 0; k < 3; ++k) sum += (m.V.row(m.F(f, k)) - m.V.row(m.F(f, (k + 1) % 3))).norm();
  return sum / (3.0 * m.faceCount());
}

// Rotation by `deg` degrees about unit axis `axis`.
Eigen::Matrix3d rotation(double deg, const Eigen::Vector3d& axis) {
  return Eigen::AngleAxisd(deg * M_PI / 180, axis).toRotationMatrix();
}

} // namespace

Eigen::Vector3d GroundTruthPair::source(const Mesh& a, int v) const {
  const int f = sourceFace[v];
  return sourceBary(v, 0) * a.V.row(a.F(f, 0)).transpose() + sourceBary(v, 1) * a.V.row(a.F(f, 1)).transpose() +
         sourceBary(v, 2) * a.V.row(a.F(f, 2)).transpose();
}

GroundTruthPair makeGroundTruthPair(const Mesh& a, const GroundTruthOptions& options) {
  const SurfaceMesh original = toCgalSurfaceMesh(a.V, a.F);
  SurfaceMesh sm = original;
  PMP::isotropic_remeshing(faces(sm), options.edgeLengthFactor * meanEdgeLength(a), sm,
                           CGAL::parameters::number_of_iterations(options.remeshIterations));
  sm.collect_garbage();
  using Primitive = CGAL::AABB_face_graph_triangle_primitive<SurfaceMesh>;
  CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>> tree;
  PMP::build_AABB_tree(original, tree);
  GroundTruthPair r;
  r.b.V.resize(static_cast<Eigen::Index>(sm.number_of_vertices()), 3);
  r.sourceFace.resize(sm.number_of_vertices());
  r.sourceBary.resize(static_cast<Eigen::Index>(sm.number_of_vertices()), 3);
  for (auto v : sm.vertices()) {
    const auto loc = PMP::locate_with_AABB_tree(sm.point(v), tree, original);
    const int i = static_cast<int>(v.idx());
    r.sourceFace[i] = static_cast<int>(loc.first.idx());
    // CGAL's coordinates belong to source(h), target(h), target(next(h)) for h = halfedge(face):
    // put each at its vertex's corner in A's face.
    const auto h = original.halfedge(loc.first);
    const int corners[3] = {static_cast<int>(original.source(h).idx()), static_cast<int>(original.target(h).idx()),
                            static_cast<int>(original.target(original.next(h)).idx())};
    for (int k = 0; k < 3; ++k)
      for (int c = 0; c < 3; ++c)
        if (a.F(r.sourceFace[i], c) == corners[k]) r.sourceBary(i, c) = loc.second[k];
    r.b.V.row(i) = r.source(a, i).transpose();
  }
  r.b.F = facesOfCgalSurfaceMesh(sm);
  // The bend and the twist: angles growing linearly along the longest axis, about the centre.
  const Eigen::Vector3d lo = a.V.colwise().minCoeff(), hi = a.V.colwise().maxCoeff(), centre = 0.5 * (lo + hi);
  Eigen::Index longest, shortest;
  (hi - lo).maxCoeff(&longest);
  (hi - lo).minCoeff(&shortest);
  const Eigen::Vector3d along = Eigen::Vector3d::Unit(longest), across = Eigen::Vector3d::Unit(shortest);
  for (int i = 0; i < r.b.vertexCount(); ++i) {
    const Eigen::Vector3d p = r.b.V.row(i).transpose() - centre;
    const double s = p.dot(along) / (hi - lo)(longest);  // -0.5 .. 0.5
    const Eigen::Vector3d q = rotation(options.bendDeg * s, across) * rotation(options.twistDeg * s, along) * p;
    r.b.V.row(i) = (q + centre).transpose();
  }
  r.b.name = a.name + " (remeshed, bent and twisted)";
  return r;
}

std::vector<std::pair<int, int>> groundTruthPairs(const Mesh& a, const GroundTruthPair& truth, int count) {
  std::vector<std::pair<int, int>> pairs;
  std::vector<double> dist(a.vertexCount(), std::numeric_limits<double>::infinity());
  int next = 0;
  for (int k = 0; k < count; ++k) {
    int best = 0;
    double bestD = std::numeric_limits<double>::infinity();
    for (int v = 0; v < truth.b.vertexCount(); ++v)
      if (const double d = (truth.source(a, v) - a.V.row(next).transpose()).norm(); d < bestD) bestD = d, best = v;
    pairs.emplace_back(next, best);
    for (int v = 0; v < a.vertexCount(); ++v) dist[v] = std::min(dist[v], (a.V.row(v) - a.V.row(next)).norm());
    next = static_cast<int>(std::max_element(dist.begin(), dist.end()) - dist.begin());
  }
  return pairs;
}

double groundTruthError(const Mesh& a, const GroundTruthPair& truth, const MatX3d& onA) {
  const double scale = std::sqrt(faceAreas(a.V, a.F).sum());
  double sum = 0;
  for (int v = 0; v < truth.b.vertexCount(); ++v) sum += (onA.row(v).transpose() - truth.source(a, v)).norm();
  return sum / truth.b.vertexCount() / scale;
}

} // namespace spheremorph::core

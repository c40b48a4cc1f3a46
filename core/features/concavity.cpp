#include "core/features/concavity.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <Eigen/Geometry>
#include <CGAL/Surface_mesh.h>
#include <CGAL/convex_hull_3.h>

#include <algorithm>
#include <array>
#include <limits>
#include <map>

namespace spheremorph::core {

namespace {
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;
using Hull = CGAL::Surface_mesh<Point>;
} // namespace

ConcavityResult computeConcavity(const Mesh& mesh, const ConcavityOptions& options, Progress& progress) {
  ConcavityResult r;
  const int n = mesh.vertexCount();
  if (n < 4) {
    r.status = Status::BadInput;
    r.message = "concavity needs at least 4 vertices";
    return r;
  }
  progress.report(0.0, "concavity: convex hull");
  std::vector<Point> pts(n);
  for (int v = 0; v < n; ++v) pts[v] = Point(mesh.V(v, 0), mesh.V(v, 1), mesh.V(v, 2));
  Hull hull;
  CGAL::convex_hull_3(pts.begin(), pts.end(), hull);
  if (hull.number_of_faces() < 4) {
    r.status = Status::BadInput;
    r.message = "the vertices are coplanar: the convex hull has no interior";
    return r;
  }
  if (progress.cancelled()) {
    r.status = Status::Cancelled;
    r.message = "cancelled";
    return r;
  }

  // Hull vertices back to mesh vertices (exact coordinate match; duplicates share a hull vertex).
  std::map<std::array<double, 3>, int> hullIndex;
  r.hullV.resize(static_cast<Eigen::Index>(hull.number_of_vertices()), 3);
  std::map<Hull::Vertex_index, int> vid;
  int h = 0;
  for (auto v : hull.vertices()) {
    const Point& p = hull.point(v);
    r.hullV.row(h) << p.x(), p.y(), p.z();
    hullIndex[{p.x(), p.y(), p.z()}] = h;
    vid[v] = h++;
  }
  r.hullF.resize(static_cast<Eigen::Index>(hull.number_of_faces()), 3);
  std::vector<Eigen::Vector3d> normal, origin;
  int f = 0;
  for (auto face : hull.faces()) {
    int k = 0;
    for (auto v : CGAL::vertices_around_face(hull.halfedge(face), hull)) r.hullF(f, k++) = vid[v];
    const Eigen::Vector3d a = r.hullV.row(r.hullF(f, 0)), b = r.hullV.row(r.hullF(f, 1)),
                          c = r.hullV.row(r.hullF(f, 2));
    Eigen::Vector3d nrm = (b - a).cross(c - a);
    if (nrm.norm() > 0) {
      normal.push_back(nrm.normalized());
      origin.push_back(a);
    }
    ++f;
  }

  r.diagonal = boundingBoxDiagonal(mesh.V);
  const double zero = options.zeroTolerance * r.diagonal;
  r.intensity.resize(n);
  r.onHull.assign(n, 0);
  for (int v = 0; v < n; ++v) {
    if ((v & 1023) == 0) {
      progress.report(0.2 + 0.8 * v / n, "concavity: distances");
      if (progress.cancelled()) {
        r.status = Status::Cancelled;
        r.message = "cancelled";
        return r;
      }
    }
    const Eigen::Vector3d p = mesh.V.row(v);
    if (hullIndex.count({p.x(), p.y(), p.z()})) {
      r.onHull[v] = 1;
      r.intensity(v) = 0;
      continue;
    }
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < normal.size(); ++i) best = std::min(best, normal[i].dot(origin[i] - p));
    r.intensity(v) = best <= zero ? 0.0 : best;
  }
  r.normalised = r.intensity / std::max(r.diagonal, 1e-300);
  r.maxIntensity = r.intensity.maxCoeff();
  progress.report(1.0, "concavity");
  return r;
}

} // namespace spheremorph::core

#include "core/merge/sphere_samples.h"

#include "core/common/status.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/convex_hull_3.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>

namespace spheremorph::core {

namespace {
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using SurfaceMesh = CGAL::Surface_mesh<Point>;

// cos and sin of 2π k / n, exact when the angle is a multiple of a quarter turn.
void exactCosSin(long long k, long long n, double& c, double& s) {
  k %= n;
  if (k < 0) k += n;
  if ((4 * k) % n == 0) {
    const int q = static_cast<int>(4 * k / n);
    const double cs[4] = {1, 0, -1, 0}, sn[4] = {0, 1, 0, -1};
    c = cs[q];
    s = sn[q];
    return;
  }
  const double angle = 2.0 * M_PI * static_cast<double>(k) / static_cast<double>(n);
  c = std::cos(angle);
  s = std::sin(angle);
}
} // namespace

Mesh makeConvexHull(const MatX3d& points) {
  std::vector<Point> pts;
  pts.reserve(points.rows());
  for (Eigen::Index i = 0; i < points.rows(); ++i) pts.emplace_back(points(i, 0), points(i, 1), points(i, 2));
  SurfaceMesh sm;
  CGAL::convex_hull_3(pts.begin(), pts.end(), sm);
  Mesh m;
  m.V.resize(static_cast<Eigen::Index>(sm.number_of_vertices()), 3);
  std::vector<int> index(sm.num_vertices(), -1);
  int next = 0;
  for (auto v : sm.vertices()) {
    const Point& p = sm.point(v);
    index[v.idx()] = next;
    m.V.row(next++) << p.x(), p.y(), p.z();
  }
  m.F.resize(static_cast<Eigen::Index>(sm.number_of_faces()), 3);
  int f = 0;
  for (auto face : sm.faces()) {
    int k = 0;
    for (auto v : CGAL::vertices_around_face(sm.halfedge(face), sm)) {
      if (k < 3) m.F(f, k) = index[v.idx()];
      ++k;
    }
    if (k != 3) throw Error(Status::Failed, "convex hull produced a non-triangular face");
    ++f;
  }
  if (signedVolume(m.V, m.F) < 0) m.F.col(1).swap(m.F.col(2));
  return m;
}

Mesh makeRandomSphereHull(int n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal;
  MatX3d P(n, 3);
  for (int i = 0; i < n; ++i) {
    Eigen::Vector3d p;
    do p = Eigen::Vector3d(normal(rng), normal(rng), normal(rng));
    while (p.norm() < 1e-3);
    P.row(i) = p.normalized().transpose();
  }
  return makeConvexHull(P);
}

Mesh makeUvSphere(int rings, int segments) {
  Mesh m;
  const int nv = 2 + (rings - 1) * segments;
  m.V.resize(nv, 3);
  m.V.row(0) << 0, 0, 1;
  m.V.row(nv - 1) << 0, 0, -1;
  for (int i = 1; i < rings; ++i) {
    double ct, st;  // polar angle π i / rings = 2π i / (2 rings)
    exactCosSin(i, 2LL * rings, ct, st);
    for (int j = 0; j < segments; ++j) {
      double cp, sp;
      exactCosSin(j, segments, cp, sp);
      m.V.row(1 + (i - 1) * segments + j) << st * cp, st * sp, ct;
    }
  }
  auto ring = [&](int i, int j) { return 1 + (i - 1) * segments + ((j % segments) + segments) % segments; };
  std::vector<Eigen::Vector3i> faces;
  for (int j = 0; j < segments; ++j) {
    faces.emplace_back(0, ring(1, j), ring(1, j + 1));
    faces.emplace_back(nv - 1, ring(rings - 1, j + 1), ring(rings - 1, j));
  }
  for (int i = 1; i + 1 < rings; ++i)
    for (int j = 0; j < segments; ++j) {
      const int a = ring(i, j), b = ring(i + 1, j), c = ring(i + 1, j + 1), d = ring(i, j + 1);
      faces.emplace_back(a, b, c);
      faces.emplace_back(a, c, d);
    }
  m.F.resize(static_cast<Eigen::Index>(faces.size()), 3);
  for (std::size_t f = 0; f < faces.size(); ++f) m.F.row(static_cast<Eigen::Index>(f)) = faces[f].transpose();
  return m;
}

Eigen::Matrix3d rotationMatrix(const Eigen::Vector3d& axis, double angle) {
  return Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
}

Mesh rotatedMesh(const Mesh& mesh, const Eigen::Matrix3d& R) {
  Mesh m = mesh;
  m.V = mesh.V * R.transpose();
  if (mesh.hasNormals()) m.N = mesh.N * R.transpose();
  if (mesh.hasTangents()) m.T.leftCols<3>() = mesh.T.leftCols<3>() * R.transpose();
  return m;
}

MatX3d centralProjection(const MatX3d& V) {
  MatX3d S = V;
  for (Eigen::Index i = 0; i < S.rows(); ++i) S.row(i).normalize();
  return S;
}

} // namespace spheremorph::core

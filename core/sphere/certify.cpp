#include "core/sphere/certify.h"

#include "core/sphere/sphere_geometry.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <cmath>
#include <limits>

namespace spheremorph::core {

SphereCertificate certifySphereMap(const MatX3d& sphere, const MatX3i& F) {
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  SphereCertificate cert;
  cert.minDet = std::numeric_limits<double>::infinity();
  const int nV = static_cast<int>(sphere.rows());
  std::vector<char> badVertex(nV, 0);
  for (int v = 0; v < nV; ++v) {
    const double n = sphere.row(v).norm();
    if (!std::isfinite(n) || std::abs(n - 1.0) > 1e-6) badVertex[v] = 1;
  }
  const K::Point_3 origin(CGAL::ORIGIN);
  double area = 0.0;
  for (int f = 0; f < F.rows(); ++f) {
    const int i = F(f, 0), j = F(f, 1), k = F(f, 2);
    if (i < 0 || j < 0 || k < 0 || i >= nV || j >= nV || k >= nV || badVertex[i] || badVertex[j] || badVertex[k]) {
      ++cert.degenerate;
      continue;
    }
    const K::Point_3 a(sphere(i, 0), sphere(i, 1), sphere(i, 2));
    const K::Point_3 b(sphere(j, 0), sphere(j, 1), sphere(j, 2));
    const K::Point_3 c(sphere(k, 0), sphere(k, 1), sphere(k, 2));
    const CGAL::Orientation o = CGAL::orientation(origin, a, b, c);
    if (o == CGAL::NEGATIVE) ++cert.flipped;
    else if (o == CGAL::COPLANAR) ++cert.degenerate;
    const Eigen::Vector3d A = rowOf(sphere, i), B = rowOf(sphere, j), C = rowOf(sphere, k);
    cert.minDet = std::min(cert.minDet, tripleProduct(A, B, C));
    area += sphericalTriangleArea(A, B, C);
  }
  if (F.rows() == 0) cert.minDet = 0;
  cert.degree = static_cast<int>(std::lround(area / (4.0 * M_PI)));
  return cert;
}

} // namespace spheremorph::core

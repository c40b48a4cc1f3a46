#pragma once
// Exact orientation tests on points of the unit sphere (CGAL filtered predicates behind a plain
// interface, so that only one translation unit parses CGAL).
#include <Eigen/Core>

namespace spheremorph::core {

// Sign (-1, 0, +1) of det[a b c] = a·(b×c), evaluated exactly: +1 when c lies left of the great
// circle from a to b (the spherical triangle abc is counter-clockwise seen from outside).
// CGAL::orientation(ORIGIN, a, b, c) of the Epick kernel.
int sphereOrientation(const double* a, const double* b, const double* c);

// The same for Eigen vectors.
inline int sphereOrientation(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  return sphereOrientation(a.data(), b.data(), c.data());
}

} // namespace spheremorph::core

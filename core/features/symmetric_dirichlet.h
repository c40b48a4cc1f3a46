#pragma once
// The symmetric Dirichlet energy of a triangle mapped into 3D (Smith, Schaefer 2015; Schmidt,
// Born, Campen, Kobbelt 2019): ‖J‖² + ‖J⁺‖² = σ1² + σ2² + σ1⁻² + σ2⁻², 4 for an isometry and
// infinite for a degenerate image, with its gradient and a positive semi-definite Hessian.
#include <Eigen/Core>

namespace spheremorph::core {

// A rest triangle: its inverse edge matrix in a 2D frame of its own plane and its area.
struct RestTriangle {
  Eigen::Matrix2d inverseEdges;  // inverse of [q1 − q0, q2 − q0] (2D columns)
  double area = 0;
};

// The rest triangle of corners q0, q1, q2 (3D); area 0 for a degenerate one.
RestTriangle restTriangle(const Eigen::Vector3d& q0, const Eigen::Vector3d& q1, const Eigen::Vector3d& q2);

// Energy, gradient and Hessian with respect to the image corners (p0, p1, p2 stacked: 9 entries).
struct SymmetricDirichletTerm {
  double value = 0;                            // ‖J‖² + ‖J⁺‖² (infinite for a degenerate image)
  Eigen::Matrix<double, 9, 1> gradient;        // d value / d(p0, p1, p2)
  Eigen::Matrix<double, 9, 9> hessian;         // the exact Hessian projected onto the PSD cone
};

// The energy of the map from `rest` onto the image triangle p0, p1, p2 (value only).
double symmetricDirichlet(const RestTriangle& rest, const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
                          const Eigen::Vector3d& p2);

// The same with its gradient and projected Hessian (unset when the value is infinite).
SymmetricDirichletTerm symmetricDirichletTerm(const RestTriangle& rest, const Eigen::Vector3d& p0,
                                              const Eigen::Vector3d& p1, const Eigen::Vector3d& p2);

// The same energy for a triangle of unit vectors u0, u1, u2 on the sphere, with its area taken
// from det[u0 u1 u2] / 2 (the flat triangle's area for small ones): S·(1 + 4·area_rest²/det²) with
// S = ‖J‖², so it grows without bound as the spherical triangle flips (det → 0), which the flat
// triangle's own area does not. Infinite for det <= 0. gaussNewton: a cheaper PSD Hessian (no
// 9 x 9 eigensolve), for where this term only regularises.
SymmetricDirichletTerm sphereSymmetricDirichletTerm(const RestTriangle& rest, const Eigen::Vector3d& u0,
                                                    const Eigen::Vector3d& u1, const Eigen::Vector3d& u2,
                                                    bool derivatives = true, bool gaussNewton = false);

} // namespace spheremorph::core

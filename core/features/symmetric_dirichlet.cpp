#include "core/features/symmetric_dirichlet.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include <array>
#include <cmath>
#include <limits>

namespace spheremorph::core {

namespace {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

// The columns x1, x2 of J = [p1 − p0, p2 − p0] · inverseEdges (3 x 2).
void jacobianColumns(const RestTriangle& rest, const Vec3& p0, const Vec3& p1, const Vec3& p2, Vec3& x1, Vec3& x2) {
  const Vec3 e1 = p1 - p0, e2 = p2 - p0;
  const Eigen::Matrix2d& D = rest.inverseEdges;
  x1 = e1 * D(0, 0) + e2 * D(1, 0);
  x2 = e1 * D(0, 1) + e2 * D(1, 1);
}

// x_k = Σ_i coef[k][i]·p_i: how the columns of J depend on the corners (a constant linear map).
std::array<std::array<double, 3>, 2> cornerCoefficients(const RestTriangle& rest) {
  const Eigen::Matrix2d& D = rest.inverseEdges;
  return {{{-(D(0, 0) + D(1, 0)), D(0, 0), D(1, 0)}, {-(D(0, 1) + D(1, 1)), D(0, 1), D(1, 1)}}};
}

// The Hessian of the symmetric Dirichlet energy σ1² + σ2² + σ1⁻² + σ2⁻² over the columns
// (x1, x2) of a 3 x 2 Jacobian J = U Σ Vᵀ, with its negative eigenvalues clamped to 0, in closed
// form (the eigensystem of Smith, de Goes, Kim 2019, "Analytic eigensystems for isotropic distortion
// energies", extended from 2 x 2 to 3 x 2): the stretches u_i v_iᵀ (2 + 6σ_i⁻⁴), the twist and the
// flip (u2 v1ᵀ ∓ u1 v2ᵀ)/√2 ((ψ1 ± ψ2)/(σ1 ± σ2)), and the out-of-plane directions n v_iᵀ, which
// only add wwᵀ to JᵀJ (ψ_i/σ_i = 2 − 2σ_i⁻⁴). Replaces a 6 x 6 eigensolve per face.
Eigen::Matrix<double, 6, 6> projectedHessian(const Vec3& x1, const Vec3& x2) {
  Eigen::Matrix<double, 3, 2> J;
  J << x1, x2;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig;
  eig.computeDirect(J.transpose() * J);
  const Eigen::Vector2d s2 = eig.eigenvalues().cwiseMax(std::numeric_limits<double>::min());
  const Eigen::Matrix2d V = eig.eigenvectors();
  const double s[2] = {std::sqrt(s2(0)), std::sqrt(s2(1))};
  const Vec3 u[2] = {J * V.col(0) / s[0], J * V.col(1) / s[1]};
  const Vec3 n = u[0].cross(u[1]);
  // vec of the 3 x 2 matrix a bᵀ, by columns (x1 first).
  auto vec = [](const Vec3& a, const Eigen::Vector2d& b) {
    Eigen::Matrix<double, 6, 1> e;
    e << a * b(0), a * b(1);
    return e;
  };
  Eigen::Matrix<double, 6, 6> H = Eigen::Matrix<double, 6, 6>::Zero();
  auto add = [&H](double lambda, const Eigen::Matrix<double, 6, 1>& e) {
    if (lambda > 0) H += lambda * e * e.transpose();
  };
  const double p3 = std::pow(s[0] * s[1], 3);
  for (int i = 0; i < 2; ++i) {
    const double inv4 = 1 / (s2(i) * s2(i));
    add(2 + 6 * inv4, vec(u[i], V.col(i)));
    add(2 - 2 * inv4, vec(n, V.col(i)));
  }
  const Eigen::Matrix<double, 6, 1> a = vec(u[1], V.col(0)), b = vec(u[0], V.col(1));
  add(2 - 2 * (s2(0) - s[0] * s[1] + s2(1)) / p3, (a - b) / std::sqrt(2.0));
  add(2 + 2 * (s2(0) + s[0] * s[1] + s2(1)) / p3, (a + b) / std::sqrt(2.0));
  return H;
}

} // namespace

RestTriangle restTriangle(const Vec3& q0, const Vec3& q1, const Vec3& q2) {
  RestTriangle r;
  const Vec3 e1 = q1 - q0, e2 = q2 - q0;
  const double l1 = e1.norm();
  const Vec3 n = e1.cross(e2);
  r.area = 0.5 * n.norm();
  if (!(l1 > 0) || !(r.area > 0)) return r;
  const Vec3 a1 = e1 / l1, a2 = n.normalized().cross(a1);
  Eigen::Matrix2d E;
  E << l1, e2.dot(a1), 0, e2.dot(a2);
  r.inverseEdges = E.inverse();
  return r;
}

double symmetricDirichlet(const RestTriangle& rest, const Vec3& p0, const Vec3& p1, const Vec3& p2) {
  Vec3 x1, x2;
  jacobianColumns(rest, p0, p1, p2, x1, x2);
  const double S = x1.squaredNorm() + x2.squaredNorm();
  const double q = x1.cross(x2).squaredNorm();  // det JᵀJ
  if (!(q > 0)) return std::numeric_limits<double>::infinity();
  return S + S / q;  // tr JᵀJ + tr (JᵀJ)⁻¹, the latter = tr / det for 2 x 2
}

SymmetricDirichletTerm symmetricDirichletTerm(const RestTriangle& rest, const Vec3& p0, const Vec3& p1, const Vec3& p2) {
  SymmetricDirichletTerm t;
  Vec3 x1, x2;
  jacobianColumns(rest, p0, p1, p2, x1, x2);
  const double S = x1.squaredNorm() + x2.squaredNorm();
  const double c = x1.dot(x2), n1 = x1.squaredNorm(), n2 = x2.squaredNorm();
  const double q = n1 * n2 - c * c;
  if (!(q > 0)) {
    t.value = std::numeric_limits<double>::infinity();
    return t;
  }
  t.value = S + S / q;
  // E(x) = S·(1 + 1/q) over x = (x1, x2): ∇E = f ∇S + S ∇f with f = 1 + 1/q, ∇f = −∇q / q².
  Eigen::Matrix<double, 6, 1> X, gq;
  X << x1, x2;
  gq << 2 * n2 * x1 - 2 * c * x2, 2 * n1 * x2 - 2 * c * x1;
  const double f = 1 + 1 / q;
  const Eigen::Matrix<double, 6, 1> gS = 2 * X, gf = -gq / (q * q);
  const Eigen::Matrix<double, 6, 1> gx = f * gS + S * gf;
  const Eigen::Matrix<double, 6, 6> Hx = projectedHessian(x1, x2);
  // The chain rule through the (constant) linear map from corners to columns.
  const auto coef = cornerCoefficients(rest);
  for (int i = 0; i < 3; ++i) {
    t.gradient.segment<3>(3 * i) = coef[0][i] * gx.head<3>() + coef[1][i] * gx.tail<3>();
    for (int j = 0; j < 3; ++j) {
      Mat3 h = Mat3::Zero();
      for (int k = 0; k < 2; ++k)
        for (int l = 0; l < 2; ++l) h += coef[k][i] * coef[l][j] * Hx.block<3, 3>(3 * k, 3 * l);
      t.hessian.block<3, 3>(3 * i, 3 * j) = h;
    }
  }
  return t;
}

SymmetricDirichletTerm sphereSymmetricDirichletTerm(const RestTriangle& rest, const Vec3& u0, const Vec3& u1,
                                                    const Vec3& u2, bool derivatives, bool gaussNewton) {
  SymmetricDirichletTerm t;
  Vec3 x1, x2;
  jacobianColumns(rest, u0, u1, u2, x1, x2);
  const double S = x1.squaredNorm() + x2.squaredNorm();
  const double det = u0.dot(u1.cross(u2));
  const double c = 4 * rest.area * rest.area;
  if (!(det > 0)) {
    t.value = std::numeric_limits<double>::infinity();
    return t;
  }
  const double f = 1 + c / (det * det);
  t.value = S * f;
  if (!derivatives) return t;
  const auto coef = cornerCoefficients(rest);
  const Vec3 u[3] = {u0, u1, u2};
  Eigen::Matrix<double, 9, 1> gS, gd;
  Eigen::Matrix<double, 9, 9> HS = Eigen::Matrix<double, 9, 9>::Zero();
  for (int i = 0; i < 3; ++i) {
    gS.segment<3>(3 * i) = 2 * (coef[0][i] * x1 + coef[1][i] * x2);
    gd.segment<3>(3 * i) = u[(i + 1) % 3].cross(u[(i + 2) % 3]);
    for (int j = 0; j < 3; ++j)
      HS.block<3, 3>(3 * i, 3 * j) = 2 * (coef[0][i] * coef[0][j] + coef[1][i] * coef[1][j]) * Mat3::Identity();
  }
  const double d2 = det * det, d3 = d2 * det;
  t.gradient = f * gS - (2 * S * c / d3) * gd;
  if (gaussNewton) {
    // E = S + g(S, det), g = c·S/det²: f·∇²S plus the PSD part of g's 2 x 2 Hessian in (S, det)
    // pulled back through [∇S ∇det]; the term g_det·∇²det is dropped. No 9 x 9 eigensolve.
    Eigen::Matrix2d G;
    G << 0, -2 * c / d3, -2 * c / d3, 6 * S * c / (d2 * d2);
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> e2(G);
    Eigen::Matrix<double, 2, 9> J;
    J.row(0) = gS.transpose();
    J.row(1) = gd.transpose();
    t.hessian = f * HS + J.transpose() * (e2.eigenvectors() * e2.eigenvalues().cwiseMax(0.0).asDiagonal() *
                                          e2.eigenvectors().transpose()) * J;
    return t;
  }
  auto skew = [](const Vec3& v) {
    Mat3 m;
    m << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
    return m;
  };
  Eigen::Matrix<double, 9, 9> Hd = Eigen::Matrix<double, 9, 9>::Zero();
  for (int i = 0; i < 3; ++i) {  // d²det / du_i du_{i+1} = −[u_{i+2}]×, and its transpose below the diagonal
    Hd.block<3, 3>(3 * i, 3 * ((i + 1) % 3)) = -skew(u[(i + 2) % 3]);
    Hd.block<3, 3>(3 * ((i + 1) % 3), 3 * i) = skew(u[(i + 2) % 3]);
  }
  Eigen::Matrix<double, 9, 9> H = f * HS - (2 * c / d3) * (gS * gd.transpose() + gd * gS.transpose()) +
                                  (6 * S * c / (d2 * d2)) * gd * gd.transpose() - (2 * S * c / d3) * Hd;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 9, 9>> eig(H);
  t.hessian = eig.eigenvectors() * eig.eigenvalues().cwiseMax(0.0).asDiagonal() * eig.eigenvectors().transpose();
  return t;
}

} // namespace spheremorph::core

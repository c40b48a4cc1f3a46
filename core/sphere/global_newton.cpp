#include "core/sphere/global_newton.h"

#include "core/sphere/sphere_geometry.h"

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include <cmath>
#include <limits>
#include <vector>

namespace spheremorph::core {

namespace {

// The barrier objective, or −∞ when a face is at or below its margin.
double barrierValue(const MatX3d& X, const MatX3i& F, const MatX3d& P, double mu, const Eigen::VectorXd& margin) {
  double v = 0;
  for (int i = 0; i < X.rows(); ++i) v += P.row(i).dot(X.row(i));
  for (int f = 0; f < F.rows(); ++f) {
    const double s = tripleProduct(rowOf(X, F(f, 0)), rowOf(X, F(f, 1)), rowOf(X, F(f, 2))) - margin[f];
    if (!(s > 0)) return -std::numeric_limits<double>::infinity();
    v += mu * std::log(s);
  }
  return v;
}

} // namespace

double globalBarrierStep(MatX3d& X, const MatX3i& F, const MatX3d& P, double mu, const Eigen::VectorXd& margin) {
  const int nV = static_cast<int>(X.rows()), nF = static_cast<int>(F.rows());
  const double f0 = barrierValue(X, F, P, mu, margin);
  if (!std::isfinite(f0)) return 0;
  // Tangent bases T_v = [t1 t2].
  std::vector<Eigen::Matrix<double, 3, 2>> T(nV);
  for (int v = 0; v < nV; ++v) {
    const Eigen::Vector3d x = rowOf(X, v);
    Eigen::Vector3d t1 = std::abs(x.x()) < 0.9 ? Eigen::Vector3d::UnitX().cross(x) : Eigen::Vector3d::UnitY().cross(x);
    t1.normalize();
    T[v].col(0) = t1;
    T[v].col(1) = x.cross(t1);
  }
  Eigen::VectorXd g = Eigen::VectorXd::Zero(2 * nV);
  Eigen::VectorXd lambda = Eigen::VectorXd::Zero(nV);  // x·(ambient gradient): the sphere's curvature
  Eigen::VectorXd trace = Eigen::VectorXd::Zero(nV);
  std::vector<Eigen::Triplet<double>> trip;
  trip.reserve(static_cast<std::size_t>(36) * nF + 2 * nV);
  for (int v = 0; v < nV; ++v) {
    g.segment<2>(2 * v) += T[v].transpose() * rowOf(P, v);
    lambda[v] += P.row(v).dot(X.row(v));
  }
  for (int f = 0; f < nF; ++f) {
    const int id[3] = {F(f, 0), F(f, 1), F(f, 2)};
    const Eigen::Vector3d p[3] = {rowOf(X, id[0]), rowOf(X, id[1]), rowOf(X, id[2])};
    const double s = tripleProduct(p[0], p[1], p[2]) - margin[f];
    Eigen::Vector2d j[3];
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d dk = p[(k + 1) % 3].cross(p[(k + 2) % 3]);  // ∂det/∂p_k
      j[k] = T[id[k]].transpose() * dk;
      g.segment<2>(2 * id[k]) += (mu / s) * j[k];
      lambda[id[k]] += (mu / s) * p[k].dot(dk);
    }
    const double w = mu / (s * s);
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) {
        const Eigen::Matrix2d B = w * j[a] * j[b].transpose();
        if (a == b) trace[id[a]] += B.trace();
        for (int r = 0; r < 2; ++r)
          for (int c = 0; c < 2; ++c) trip.emplace_back(2 * id[a] + r, 2 * id[b] + c, B(r, c));
      }
  }
  for (int v = 0; v < nV; ++v) {
    const double shift = std::max(lambda[v], 1e-3 * trace[v] + 1e-12);
    trip.emplace_back(2 * v, 2 * v, shift);
    trip.emplace_back(2 * v + 1, 2 * v + 1, shift);
  }
  Eigen::SparseMatrix<double> A(2 * nV, 2 * nV);
  A.setFromTriplets(trip.begin(), trip.end());
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(A);
  if (solver.info() != Eigen::Success) return 0;
  const Eigen::VectorXd d = solver.solve(g);
  if (!d.allFinite()) return 0;
  const double slope = g.dot(d);
  if (!(slope > 0)) return 0;
  MatX3d step(nV, 3);
  double longest = 0;
  for (int v = 0; v < nV; ++v) {
    step.row(v) = (T[v] * d.segment<2>(2 * v)).transpose();
    longest = std::max(longest, step.row(v).norm());
  }
  double alpha = longest > 0.5 ? 0.5 / longest : 1.0;
  MatX3d Y(nV, 3);
  for (int ls = 0; ls < 40; ++ls, alpha *= 0.5) {
    Y = X + alpha * step;
    normaliseRows(Y);
    const double fy = barrierValue(Y, F, P, mu, margin);
    if (fy >= f0 + 1e-4 * alpha * slope) {
      X = std::move(Y);
      return fy - f0;
    }
  }
  return 0;
}

} // namespace spheremorph::core

#include "core/sphere/ipopt_sphere.h"

#include "core/common/ipopt_solve.h"
#include "core/mesh/edge_key.h"
#include "core/sphere/sphere_geometry.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>

namespace spheremorph::core {

namespace {

// M(c)_ij = ε_ijk c_k: the block ∂²det/∂a∂b of det[a b c] (and cyclically).
inline void epsilonBlock(const double* c, double M[3][3]) {
  M[0][0] = M[1][1] = M[2][2] = 0;
  M[0][1] = c[2];
  M[0][2] = -c[1];
  M[1][0] = -c[2];
  M[1][2] = c[0];
  M[2][0] = c[1];
  M[2][1] = -c[0];
}

inline void cross(const double* a, const double* b, double* out) {
  out[0] = a[1] * b[2] - a[2] * b[1];
  out[1] = a[2] * b[0] - a[0] * b[2];
  out[2] = a[0] * b[1] - a[1] * b[0];
}

inline double dot(const double* a, const double* b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

// Variables x (3#V), #V sphere equalities, #F orientation inequalities; exact Hessians.
class SphereNlp : public IpoptProblem {
public:
  SphereNlp(int nV, const MatX3i& F, const MatX3d& P, const Eigen::VectorXd& eps) : F_(F), P_(P), eps_(eps) {
    nV_ = nV;
    nF_ = static_cast<int>(F.rows());
    buildHessianStructure();
  }

  void sizes(int& m, int& nnz_jac, int& nnz_h) const override {
    m = nV_ + nF_;
    nnz_jac = 3 * nV_ + 9 * nF_;
    nnz_h = static_cast<int>(3 * nV_ + 6 * edgeBase_.size());
  }

  void bounds(double*, double*, double* gl, double* gu) const override {
    for (int v = 0; v < nV_; ++v) gl[v] = gu[v] = 1.0;
    for (int f = 0; f < nF_; ++f) {
      gl[nV_ + f] = eps_[f];
      gu[nV_ + f] = 2e19;
    }
  }

  double objective(const double* x) const override {
    double obj = 0;
    for (int v = 0; v < nV_; ++v) obj -= P_(v, 0) * x[3 * v] + P_(v, 1) * x[3 * v + 1] + P_(v, 2) * x[3 * v + 2];
    return obj;
  }

  void gradient(const double*, double* g) const override {
    for (int v = 0; v < nV_; ++v)
      for (int k = 0; k < 3; ++k) g[3 * v + k] = -P_(v, k);
  }

  void constraints(const double* x, double* g) const override {
    for (int v = 0; v < nV_; ++v) g[v] = dot(x + 3 * v, x + 3 * v);
    for (int f = 0; f < nF_; ++f) {
      const double *a = x + 3 * F_(f, 0), *b = x + 3 * F_(f, 1), *c = x + 3 * F_(f, 2);
      double bc[3];
      cross(b, c, bc);
      g[nV_ + f] = dot(a, bc);
    }
  }

  void jacobian(const double* x, int* iRow, int* jCol, double* values) const override {
    int at = 0;
    if (!values) {
      for (int v = 0; v < nV_; ++v)
        for (int k = 0; k < 3; ++k, ++at) {
          iRow[at] = v;
          jCol[at] = 3 * v + k;
        }
      for (int f = 0; f < nF_; ++f)
        for (int j = 0; j < 3; ++j)
          for (int k = 0; k < 3; ++k, ++at) {
            iRow[at] = nV_ + f;
            jCol[at] = 3 * F_(f, j) + k;
          }
      return;
    }
    for (int v = 0; v < nV_; ++v)
      for (int k = 0; k < 3; ++k) values[at++] = 2 * x[3 * v + k];
    for (int f = 0; f < nF_; ++f) {
      const double* p[3] = {x + 3 * F_(f, 0), x + 3 * F_(f, 1), x + 3 * F_(f, 2)};
      for (int j = 0; j < 3; ++j) {
        double d[3];
        cross(p[(j + 1) % 3], p[(j + 2) % 3], d);  // ∂det/∂p_j
        for (int k = 0; k < 3; ++k) values[at++] = d[k];
      }
    }
  }

  void hessian(const double* x, double obj_factor, const double* lambda, int* iRow, int* jCol,
               double* values) const override {
    (void)obj_factor;  // the objective is linear
    const int nDiag = 3 * nV_;
    if (!values) {
      for (int i = 0; i < nDiag; ++i) iRow[i] = jCol[i] = i;
      for (const auto& [key, base] : edgeBase_) {
        const int hi = edgeKeyFirst(key), lo = edgeKeySecond(key);
        int at = base;
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j < 3; ++j)
            if (i != j) {
              iRow[at] = 3 * hi + i;
              jCol[at] = 3 * lo + j;
              ++at;
            }
      }
      return;
    }
    const int total = nDiag + 6 * static_cast<int>(edgeBase_.size());
    for (int i = 0; i < total; ++i) values[i] = 0;
    for (int v = 0; v < nV_; ++v)
      for (int k = 0; k < 3; ++k) values[3 * v + k] = 2 * lambda[v];
    for (int f = 0; f < nF_; ++f) {
      const double l = lambda[nV_ + f];
      if (l == 0) continue;
      for (int j = 0; j < 3; ++j) {
        // Block ∂²det/∂p_j ∂p_{j+1} = M(p_{j+2}).
        const int a = F_(f, j), b = F_(f, (j + 1) % 3), c = F_(f, (j + 2) % 3);
        double M[3][3];
        epsilonBlock(x + 3 * c, M);
        const int hi = std::max(a, b), lo = std::min(a, b);
        const int base = edgeBase_.at(directedEdgeKey(hi, lo));
        // Entries are stored for (hi comp i, lo comp j), i != j, in row-major order skipping i == j.
        for (int i = 0; i < 3; ++i)
          for (int k = 0; k < 3; ++k) {
            if (i == k) continue;
            const double val = a == hi ? M[i][k] : M[k][i];  // ∂²/∂hi_i ∂lo_k
            values[base + slot(i, k)] += l * val;
          }
      }
    }
  }

private:
  static int slot(int i, int k) { return i * 2 + (k > i ? k - 1 : k); }

  void buildHessianStructure() {
    int next = 3 * nV_;
    for (int f = 0; f < nF_; ++f)
      for (int j = 0; j < 3; ++j) {
        const int a = F_(f, j), b = F_(f, (j + 1) % 3);
        const auto k = directedEdgeKey(std::max(a, b), std::min(a, b));
        if (edgeBase_.emplace(k, next).second) next += 6;
      }
  }

  const MatX3i& F_;
  const MatX3d& P_;
  const Eigen::VectorXd& eps_;
  int nV_ = 0, nF_ = 0;
  std::unordered_map<std::uint64_t, int> edgeBase_;
};

} // namespace

IpoptSphereResult ipoptThesisMap(const MatX3d& X0, const MatX3i& F, const MatX3d& P, const Eigen::VectorXd& eps, int maxIterations,
                                 Progress& progress) {
  const SphereNlp nlp(static_cast<int>(X0.rows()), F, P, eps);
  IpoptOptions options;
  options.maxIterations = maxIterations;
  options.tolerance = 1e-8;
  options.stage = "optimising the map (Ipopt)";
  options.progressIterations = 200;
  const IpoptSolveResult run = solveIpopt(nlp, Eigen::Map<const Eigen::VectorXd>(X0.data(), X0.size()), options, progress);
  IpoptSphereResult out;
  if (!run.initialised) {
    out.X = X0;
    out.message = "Ipopt could not be initialised";
    return out;
  }
  out.iterations = run.iterations;
  out.converged = run.converged;
  out.message = run.message;
  if (run.cancelled) {
    out.X = X0;
    out.converged = false;
    out.cancelled = true;
    out.message = "cancelled";
    return out;
  }
  if (run.x.size() == X0.size()) {
    out.X = Eigen::Map<const MatX3d>(run.x.data(), X0.rows(), 3);
  } else {
    out.X = X0;
    out.converged = false;
  }
  normaliseRows(out.X);
  out.objective = sphereObjective(out.X, P);
  return out;
}

} // namespace spheremorph::core

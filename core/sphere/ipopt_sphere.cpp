#include "core/sphere/ipopt_sphere.h"

#include "core/sphere/sphere_geometry.h"

#include <IpIpoptApplication.hpp>
#include <IpTNLP.hpp>

#include <cmath>
#include <cstdint>
#include <unordered_map>

namespace spheremorph::core {

namespace {

using Ipopt::Index;
using Ipopt::Number;

// M(c)_ij = ε_ijk c_k: the block ∂²det/∂a∂b of det[a b c] (and cyclically).
inline void epsilonBlock(const Number* c, Number M[3][3]) {
  M[0][0] = M[1][1] = M[2][2] = 0;
  M[0][1] = c[2];
  M[0][2] = -c[1];
  M[1][0] = -c[2];
  M[1][2] = c[0];
  M[2][0] = c[1];
  M[2][1] = -c[0];
}

inline void cross(const Number* a, const Number* b, Number* out) {
  out[0] = a[1] * b[2] - a[2] * b[1];
  out[1] = a[2] * b[0] - a[0] * b[2];
  out[2] = a[0] * b[1] - a[1] * b[0];
}

inline Number dot(const Number* a, const Number* b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

// Thrown from a callback when the user cancels: Ipopt's catch-all ends the solve at once, so a
// cancel lands within one linear solve instead of at the next iteration boundary.
struct Cancelled {};

// Variables x (3#V), #V sphere equalities, #F orientation inequalities; exact Hessians.
class SphereNlp : public Ipopt::TNLP {
public:
  SphereNlp(const MatX3d& X0, const MatX3i& F, const MatX3d& P, const Eigen::VectorXd& eps, Progress& progress)
      : X0_(X0), F_(F), P_(P), eps_(eps), progress_(progress) {
    nV_ = static_cast<int>(X0.rows());
    nF_ = static_cast<int>(F.rows());
    buildHessianStructure();
  }

  IpoptSphereResult result;

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac, Index& nnz_h, IndexStyleEnum& style) override {
    n = 3 * nV_;
    m = nV_ + nF_;
    nnz_jac = 3 * nV_ + 9 * nF_;
    nnz_h = static_cast<Index>(3 * nV_ + 6 * edgeBase_.size());
    style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Index n, Number* xl, Number* xu, Index m, Number* gl, Number* gu) override {
    for (Index i = 0; i < n; ++i) {
      xl[i] = -2e19;
      xu[i] = 2e19;
    }
    for (int v = 0; v < nV_; ++v) gl[v] = gu[v] = 1.0;
    for (int f = 0; f < nF_; ++f) {
      gl[nV_ + f] = eps_[f];
      gu[nV_ + f] = 2e19;
    }
    return true;
  }

  bool get_starting_point(Index n, bool init_x, Number* x, bool init_z, Number*, Number*, Index, bool init_lambda,
                          Number*) override {
    if (init_z || init_lambda) return false;
    for (int v = 0; v < nV_; ++v)
      for (int k = 0; k < 3; ++k) x[3 * v + k] = X0_(v, k);
    return init_x;
  }

  bool eval_f(Index, const Number* x, bool, Number& obj) override {
    poll();
    obj = 0;
    for (int v = 0; v < nV_; ++v) obj -= P_(v, 0) * x[3 * v] + P_(v, 1) * x[3 * v + 1] + P_(v, 2) * x[3 * v + 2];
    return true;
  }

  bool eval_grad_f(Index, const Number*, bool, Number* g) override {
    poll();
    for (int v = 0; v < nV_; ++v)
      for (int k = 0; k < 3; ++k) g[3 * v + k] = -P_(v, k);
    return true;
  }

  bool eval_g(Index, const Number* x, bool, Index, Number* g) override {
    poll();
    for (int v = 0; v < nV_; ++v) g[v] = dot(x + 3 * v, x + 3 * v);
    for (int f = 0; f < nF_; ++f) {
      const Number *a = x + 3 * F_(f, 0), *b = x + 3 * F_(f, 1), *c = x + 3 * F_(f, 2);
      Number bc[3];
      cross(b, c, bc);
      g[nV_ + f] = dot(a, bc);
    }
    return true;
  }

  bool eval_jac_g(Index, const Number* x, bool, Index, Index, Index* iRow, Index* jCol, Number* values) override {
    poll();
    Index at = 0;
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
      return true;
    }
    for (int v = 0; v < nV_; ++v)
      for (int k = 0; k < 3; ++k) values[at++] = 2 * x[3 * v + k];
    for (int f = 0; f < nF_; ++f) {
      const Number* p[3] = {x + 3 * F_(f, 0), x + 3 * F_(f, 1), x + 3 * F_(f, 2)};
      for (int j = 0; j < 3; ++j) {
        Number d[3];
        cross(p[(j + 1) % 3], p[(j + 2) % 3], d);  // ∂det/∂p_j
        for (int k = 0; k < 3; ++k) values[at++] = d[k];
      }
    }
    return true;
  }

  bool eval_h(Index, const Number* x, bool, Number obj_factor, Index, const Number* lambda, bool, Index,
              Index* iRow, Index* jCol, Number* values) override {
    poll();
    (void)obj_factor;  // the objective is linear
    const Index nDiag = 3 * nV_;
    if (!values) {
      for (Index i = 0; i < nDiag; ++i) iRow[i] = jCol[i] = i;
      for (const auto& [key, base] : edgeBase_) {
        const int hi = static_cast<int>(key >> 32), lo = static_cast<int>(key & 0xffffffffu);
        int at = base;
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j < 3; ++j)
            if (i != j) {
              iRow[at] = 3 * hi + i;
              jCol[at] = 3 * lo + j;
              ++at;
            }
      }
      return true;
    }
    const Index total = nDiag + 6 * static_cast<Index>(edgeBase_.size());
    for (Index i = 0; i < total; ++i) values[i] = 0;
    for (int v = 0; v < nV_; ++v)
      for (int k = 0; k < 3; ++k) values[3 * v + k] = 2 * lambda[v];
    for (int f = 0; f < nF_; ++f) {
      const Number l = lambda[nV_ + f];
      if (l == 0) continue;
      for (int j = 0; j < 3; ++j) {
        // Block ∂²det/∂p_j ∂p_{j+1} = M(p_{j+2}).
        const int a = F_(f, j), b = F_(f, (j + 1) % 3), c = F_(f, (j + 2) % 3);
        Number M[3][3];
        epsilonBlock(x + 3 * c, M);
        const int hi = std::max(a, b), lo = std::min(a, b);
        const int base = edgeBase_.at(key(hi, lo));
        // Entries are stored for (hi comp i, lo comp j), i != j, in row-major order skipping i == j.
        for (int i = 0; i < 3; ++i)
          for (int k = 0; k < 3; ++k) {
            if (i == k) continue;
            const Number val = a == hi ? M[i][k] : M[k][i];  // ∂²/∂hi_i ∂lo_k
            values[base + slot(i, k)] += l * val;
          }
      }
    }
    return true;
  }

  bool intermediate_callback(Ipopt::AlgorithmMode, Index iter, Number, Number, Number, Number, Number, Number, Number,
                             Number, Index, const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    result.iterations = iter;
    progress_.report(std::min(0.99, iter / 200.0), "optimising the map (Ipopt)");
    poll();
    return true;
  }

  void finalize_solution(Ipopt::SolverReturn status, Index, const Number* x, const Number*, const Number*, Index,
                         const Number*, const Number*, Number, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {
    result.X.resize(nV_, 3);
    for (int v = 0; v < nV_; ++v)
      for (int k = 0; k < 3; ++k) result.X(v, k) = x[3 * v + k];
    result.converged = status == Ipopt::SUCCESS || status == Ipopt::STOP_AT_ACCEPTABLE_POINT;
    result.message = ipoptStatusText(static_cast<int>(status));
  }

private:
  static std::uint64_t key(int hi, int lo) { return (static_cast<std::uint64_t>(hi) << 32) | static_cast<std::uint32_t>(lo); }
  static int slot(int i, int k) { return i * 2 + (k > i ? k - 1 : k); }
  void poll() {
    if (progress_.cancelled()) {
      result.cancelled = true;
      throw Cancelled{};
    }
  }

  void buildHessianStructure() {
    int next = 3 * nV_;
    for (int f = 0; f < nF_; ++f)
      for (int j = 0; j < 3; ++j) {
        const int a = F_(f, j), b = F_(f, (j + 1) % 3);
        const auto k = key(std::max(a, b), std::min(a, b));
        if (edgeBase_.emplace(k, next).second) next += 6;
      }
  }

  const MatX3d& X0_;
  const MatX3i& F_;
  const MatX3d& P_;
  const Eigen::VectorXd& eps_;
  Progress& progress_;
  int nV_ = 0, nF_ = 0;
  std::unordered_map<std::uint64_t, int> edgeBase_;
};

} // namespace

std::string ipoptStatusText(int solverReturn) {
  switch (static_cast<Ipopt::SolverReturn>(solverReturn)) {
  case Ipopt::SUCCESS: return "converged";
  case Ipopt::STOP_AT_ACCEPTABLE_POINT: return "converged to an acceptable point";
  case Ipopt::MAXITER_EXCEEDED: return "iteration limit reached before convergence";
  case Ipopt::CPUTIME_EXCEEDED: return "CPU time limit reached before convergence";
  case Ipopt::USER_REQUESTED_STOP: return "cancelled";
  case Ipopt::LOCAL_INFEASIBILITY: return "converged to a point of local infeasibility";
  case Ipopt::RESTORATION_FAILURE: return "the restoration phase failed";
  default: return "stopped without convergence (status " + std::to_string(solverReturn) + ")";
  }
}

IpoptSphereResult ipoptThesisMap(const MatX3d& X0, const MatX3i& F, const MatX3d& P, const Eigen::VectorXd& eps, int maxIterations,
                                 Progress& progress) {
  Ipopt::SmartPtr<SphereNlp> nlp = new SphereNlp(X0, F, P, eps, progress);
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->Options()->SetIntegerValue("print_level", 0);
  app->Options()->SetStringValue("sb", "yes");
  app->Options()->SetIntegerValue("max_iter", maxIterations);
  app->Options()->SetNumericValue("tol", 1e-8);
  app->Options()->SetStringValue("mu_strategy", "adaptive");
  app->Options()->SetStringValue("hessian_approximation", "exact");
  IpoptSphereResult out;
  if (app->Initialize() != Ipopt::Solve_Succeeded) {
    out.X = X0;
    out.message = "Ipopt could not be initialised";
    return out;
  }
  app->OptimizeTNLP(Ipopt::GetRawPtr(nlp));
  out = nlp->result;
  if (out.cancelled) {
    out.X = X0;
    out.converged = false;
    out.message = "cancelled";
    return out;
  }
  if (out.X.rows() != X0.rows()) {
    out.X = X0;
    out.converged = false;
  }
  normaliseRows(out.X);
  out.objective = sphereObjective(out.X, P);
  return out;
}

} // namespace spheremorph::core

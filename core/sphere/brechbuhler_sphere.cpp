// Brechbühler's formulation (thesis eq. 2.1–2.3) solved by Ipopt with exact, scaled derivatives.
#include "core/sphere/ipopt_sphere.h"

#include "core/common/ipopt_solve.h"
#include "core/mesh/edge_key.h"
#include "core/sphere/sphere_geometry.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>
#include <unordered_map>

namespace spheremorph::core {

namespace {

using Mat9 = Eigen::Matrix<double, 9, 9>;
using Vec9 = Eigen::Matrix<double, 9, 1>;

// Per face, for the points p = (a, b, c) (9 values): N = det[a b c], D = 1 + a·b + b·c + c·a,
// their gradients, and the spherical area 2·atan2(N, D) (Van Oosterom–Strackee).
struct FaceTerms {
  double N = 0, D = 0;
  Vec9 dN, dD;
};

FaceTerms faceTerms(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  FaceTerms t;
  t.N = a.dot(b.cross(c));
  t.D = 1 + a.dot(b) + b.dot(c) + c.dot(a);
  t.dN << b.cross(c), c.cross(a), a.cross(b);
  t.dD << b + c, c + a, a + b;
  return t;
}

// ∂²N: the off-diagonal blocks ∂²N/∂p_j∂p_{j+1} = [p_{j+2}]_ε (ε_ikl p_l), diagonal blocks zero.
// ∂²D: identity off-diagonal blocks.
void addSecondDerivatives(const Eigen::Vector3d* p, double wN, double wD, Mat9& H) {
  for (int j = 0; j < 3; ++j) {
    const int k = (j + 1) % 3;
    const Eigen::Vector3d& c = p[(j + 2) % 3];
    Eigen::Matrix3d M;
    M << 0, c.z(), -c.y(), -c.z(), 0, c.x(), c.y(), -c.x(), 0;
    const Eigen::Matrix3d B = wN * M + wD * Eigen::Matrix3d::Identity();
    H.block<3, 3>(3 * j, 3 * k) += B;
    H.block<3, 3>(3 * k, 3 * j) += B.transpose();
  }
}

constexpr double kObjScale = 1.0 / (8 * M_PI);  // Σ over face edges of |e|² is about 3·4π·(2/√3) on a uniform map

class BrechbuhlerNlp : public IpoptProblem {
public:
  // Area band [areaLo, areaHi] (in units of 4π/#F) and orientation bounds det_f >= detLo_f·ε.
  BrechbuhlerNlp(int nV, const MatX3i& F, double eps, double areaLo, double areaHi, const Eigen::VectorXd& detLo)
      : F_(F), eps_(eps), areaLo_(areaLo), areaHi_(areaHi), detLo_(detLo) {
    nV_ = nV;
    nF_ = static_cast<int>(F.rows());
    areaScale_ = nF_ / (4.0 * M_PI);
    int next = 6 * nV_;
    for (int f = 0; f < nF_; ++f)
      for (int j = 0; j < 3; ++j) {
        const int a = F_(f, j), b = F_(f, (j + 1) % 3);
        if (edgeBase_.emplace(directedEdgeKey(std::max(a, b), std::min(a, b)), next).second) next += 9;
      }
    nnzH_ = next;
  }

  // Weight of the objective (the band stages before the last only look for feasibility).
  void setObjectiveWeight(double w) { objScale_ = w * kObjScale; }

  // Variables: 3#V coordinates. Rows: #V sphere equalities |x|² = 1 (eq. 2.1), #F scaled areas
  // #F/(4π)·area_f in [1 − tol, 1 + tol] (eq. 2.2 relaxed to a band), #F scaled orientations
  // det_f/ε ≥ 1 (the angle bounds).
  void sizes(int& m, int& nnz_jac, int& nnz_h) const override {
    m = nV_ + 2 * nF_;
    nnz_jac = 3 * nV_ + 18 * nF_;
    nnz_h = nnzH_;
  }

  // Nothing in eq. 2.1–2.3 fixes a rotation of the sphere, so the reduced Hessian is singular in
  // three directions and Ipopt's inertia correction and steps degenerate. The caller rotates the
  // start so that vertex F(0,0) is at +z and F(0,1) has y = 0, and fixes x, y of the first, y of
  // the second.
  void bounds(double* xl, double* xu, double* gl, double* gu) const override {
    // x and y only: fixing z as well would leave that vertex's sphere row without a variable,
    // a rank-deficient Jacobian.
    for (int k = 0; k < 2; ++k) xl[3 * F_(0, 0) + k] = xu[3 * F_(0, 0) + k] = 0.0;
    xl[3 * F_(0, 1) + 1] = xu[3 * F_(0, 1) + 1] = 0.0;
    for (int v = 0; v < nV_; ++v) gl[v] = gu[v] = 1.0;
    for (int f = 0; f < nF_; ++f) {
      gl[nV_ + f] = areaLo_;
      gu[nV_ + f] = areaHi_;
      gl[nV_ + nF_ + f] = detLo_[f];
      gu[nV_ + nF_ + f] = 2e19;
    }
  }

  // Eq. 2.3, max Σ_f Σ_edges cos(s), as min Σ_f Σ_edges |x_a − x_b|² (= Σ 2 − 2cos(s) on the
  // sphere): the same problem on the feasible set, but convex and bounded below off the sphere,
  // where −Σ x_a·x_b rewards Newton steps that leave it. Scaled by kObjScale to keep it O(1).
  double objective(const double* x) const override {
    double obj = 0;
    for (int f = 0; f < nF_; ++f)
      for (int k = 0; k < 3; ++k) {
        const int a = F_(f, k), b = F_(f, (k + 1) % 3);
        obj += dotAt(x, a, a) + dotAt(x, b, b) - 2 * dotAt(x, a, b);
      }
    return obj * objScale_;
  }

  void gradient(const double* x, double* g) const override {
    std::fill(g, g + 3 * nV_, 0.0);
    for (int f = 0; f < nF_; ++f)
      for (int k = 0; k < 3; ++k) {
        const int a = F_(f, k), b = F_(f, (k + 1) % 3);
        for (int d = 0; d < 3; ++d) {
          const double diff = 2 * objScale_ * (x[3 * a + d] - x[3 * b + d]);
          g[3 * a + d] += diff;
          g[3 * b + d] -= diff;
        }
      }
  }

  void constraints(const double* x, double* g) const override {
    for (int v = 0; v < nV_; ++v) g[v] = dotAt(x, v, v);
    for (int f = 0; f < nF_; ++f) {
      const FaceTerms t = terms(x, f);
      g[nV_ + f] = areaScale_ * 2 * std::atan2(t.N, t.D);
      g[nV_ + nF_ + f] = t.N / eps_;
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
      for (int set = 0; set < 2; ++set)
        for (int f = 0; f < nF_; ++f)
          for (int j = 0; j < 3; ++j)
            for (int k = 0; k < 3; ++k, ++at) {
              iRow[at] = nV_ + set * nF_ + f;
              jCol[at] = 3 * F_(f, j) + k;
            }
      return;
    }
    for (int v = 0; v < nV_; ++v)
      for (int k = 0; k < 3; ++k) values[at++] = 2 * x[3 * v + k];
    double* area = values + at;
    double* det = values + at + 9 * nF_;
    for (int f = 0; f < nF_; ++f) {
      const FaceTerms t = terms(x, f);
      const double r2 = t.N * t.N + t.D * t.D;
      const Vec9 dArea = (2 * areaScale_ / r2) * (t.D * t.dN - t.N * t.dD);
      for (int i = 0; i < 9; ++i) {
        area[9 * f + i] = dArea[i];
        det[9 * f + i] = t.dN[i] / eps_;
      }
    }
  }

  void hessian(const double* x, double obj_factor, const double* lambda, int* iRow, int* jCol,
               double* values) const override {
    if (!values) {
      for (int v = 0; v < nV_; ++v) {
        int at = 6 * v;
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j <= i; ++j, ++at) {
            iRow[at] = 3 * v + i;
            jCol[at] = 3 * v + j;
          }
      }
      for (const auto& [k, base] : edgeBase_) {
        const int hi = edgeKeyFirst(k), lo = edgeKeySecond(k);
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j < 3; ++j) {
            iRow[base + 3 * i + j] = 3 * hi + i;
            jCol[base + 3 * i + j] = 3 * lo + j;
          }
      }
      return;
    }
    std::fill(values, values + nnzH_, 0.0);
    for (int v = 0; v < nV_; ++v) {
      int at = 6 * v;
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j <= i; ++j, ++at) values[at] = i == j ? 2 * lambda[v] : 0.0;
    }
    for (int f = 0; f < nF_; ++f) {
      const Eigen::Vector3d p[3] = {point(x, F_(f, 0)), point(x, F_(f, 1)), point(x, F_(f, 2))};
      const FaceTerms t = faceTerms(p[0], p[1], p[2]);
      const double la = lambda[nV_ + f] * 2 * areaScale_, ld = lambda[nV_ + nF_ + f] / eps_;
      // Hessian of atan2(N, D): (D ∂²N − N ∂²D)/r² − sym(u wᵀ), u = D∇N − N∇D, w = 2(N∇N + D∇D)/r⁴.
      const double r2 = t.N * t.N + t.D * t.D;
      const Vec9 u = t.D * t.dN - t.N * t.dD;
      const Vec9 w = (2.0 / (r2 * r2)) * (t.N * t.dN + t.D * t.dD);
      Mat9 H = -(0.5 * la) * (u * w.transpose() + w * u.transpose());
      addSecondDerivatives(p, la * t.D / r2 + ld, -la * t.N / r2, H);
      // The objective: 2·kObjScale·[I −I; −I I] for each edge.
      const double o = 2 * objScale_ * obj_factor;
      for (int j = 0; j < 3; ++j) {
        const int k = (j + 1) % 3;
        for (int d = 0; d < 3; ++d) {
          H(3 * j + d, 3 * k + d) -= o;
          H(3 * k + d, 3 * j + d) -= o;
          H(3 * j + d, 3 * j + d) += o;
          H(3 * k + d, 3 * k + d) += o;
        }
      }
      for (int j = 0; j < 3; ++j) {
        const int vj = F_(f, j);
        int at = 6 * vj;
        for (int i = 0; i < 3; ++i)
          for (int l = 0; l <= i; ++l, ++at) values[at] += H(3 * j + i, 3 * j + l);
        const int k = (j + 1) % 3, vk = F_(f, k);
        // The edge block (hi, lo) appears twice in the face's 9x9 matrix; take it once.
        const int hiL = vj > vk ? j : k, loL = vj > vk ? k : j;
        const int base = edgeBase_.at(directedEdgeKey(std::max(vj, vk), std::min(vj, vk)));
        for (int i = 0; i < 3; ++i)
          for (int l = 0; l < 3; ++l) values[base + 3 * i + l] += H(3 * hiL + i, 3 * loL + l);
      }
    }
  }

private:
  static Eigen::Vector3d point(const double* x, int v) { return {x[3 * v], x[3 * v + 1], x[3 * v + 2]}; }
  static double dotAt(const double* x, int a, int b) {
    return x[3 * a] * x[3 * b] + x[3 * a + 1] * x[3 * b + 1] + x[3 * a + 2] * x[3 * b + 2];
  }
  FaceTerms terms(const double* x, int f) const {
    return faceTerms(point(x, F_(f, 0)), point(x, F_(f, 1)), point(x, F_(f, 2)));
  }

  const MatX3i& F_;
  double eps_, areaLo_, areaHi_;
  double objScale_ = kObjScale;
  const Eigen::VectorXd& detLo_;
  int nV_ = 0, nF_ = 0, nnzH_ = 0;
  double areaScale_ = 1;
  std::unordered_map<std::uint64_t, int> edgeBase_;
};

} // namespace

IpoptSphereResult ipoptBrechbuhlerMap(const MatX3d& X0, const MatX3i& F, const BrechbuhlerSettings& s,
                                      Progress& progress) {
  const int nF = static_cast<int>(F.rows());
  const double unit = 4.0 * M_PI / nF;
  IpoptSphereResult out;
  out.X = X0;
  normaliseRows(out.X);
  // The rotation that puts vertex F(0,0) at +z and F(0,1) in the half-plane y = 0, x > 0.
  Eigen::Matrix3d R;
  {
    const Eigen::Vector3d z = rowOf(out.X, F(0, 0));
    const Eigen::Vector3d x = (rowOf(out.X, F(0, 1)) - z.dot(rowOf(out.X, F(0, 1))) * z).normalized();
    R.row(0) = x.transpose();
    R.row(1) = z.cross(x).transpose();
    R.row(2) = z.transpose();
    out.X = out.X * R.transpose();
    out.X.row(F(0, 0)) = Eigen::RowVector3d(0, 0, 1);
    out.X(F(0, 1), 1) = 0.0;
  }
  // Continuation on the band: a start far from equal areas (a fold-free start has areas from
  // 0.01 to 10 times the mean) is far outside a narrow band and Ipopt then crawls; so each stage
  // narrows the band by the factor bandShrink beyond the extreme areas of its start, down to
  // [1 − tol, 1 + tol].
  const double loEnd = 1.0 - s.areaTolerance, hiEnd = 1.0 + s.areaTolerance;
  double lo = 0, hi = 0;
  Eigen::VectorXd detLo(nF);
  int stage = 0;
  for (;; ++stage) {
    double aMin = std::numeric_limits<double>::infinity(), aMax = 0;
    for (int f = 0; f < nF; ++f) {
      const Eigen::Vector3d a = rowOf(out.X, F(f, 0)), b = rowOf(out.X, F(f, 1)), c = rowOf(out.X, F(f, 2));
      const double area = sphericalTriangleArea(a, b, c) / unit;
      aMin = std::min(aMin, area);
      aMax = std::max(aMax, area);
      detLo[f] = std::min(1.0, 0.5 * tripleProduct(a, b, c) / s.epsilon);
    }
    lo = std::min(loEnd, aMin * s.bandShrink);
    hi = std::max(hiEnd, aMax / s.bandShrink);
    if (stage >= s.maxStages) {
      lo = loEnd;
      hi = hiEnd;
    }
    const bool final = lo == loEnd && hi == hiEnd;
    BrechbuhlerNlp nlp(static_cast<int>(X0.rows()), F, s.epsilon, lo, hi, detLo);
    if (!final) nlp.setObjectiveWeight(s.stageObjectiveWeight);
    IpoptOptions options;
    options.printLevel = s.printLevel;
    options.maxIterations = std::max(1, s.maxIterations - out.iterations);
    options.tolerance = final ? s.tolerance : 1e-2;
    // Monotone barrier decrease from a small start: the adaptive rule, tried first, let mu climb
    // back to 1e3 and the final stage did not converge in 400 iterations on cactus.
    options.muStrategy = "monotone";
    options.numbers = {{"mu_init", 1e-3}};
    if (s.derivativeTest && stage == 0) options.strings = {{"derivative_test", "second-order"}};
    options.stage = "Brechbühler optimisation (Ipopt)";
    options.progressIterations = 300;
    const IpoptSolveResult r =
        solveIpopt(nlp, Eigen::Map<const Eigen::VectorXd>(out.X.data(), out.X.size()), options, progress);
    if (!r.initialised) {
      out.message = "Ipopt could not be initialised";
      out.converged = false;
      return out;
    }
    out.iterations += r.iterations;
    if (r.cancelled) {
      out.X = X0;
      out.converged = false;
      out.cancelled = true;
      out.message = "cancelled";
      return out;
    }
    if (r.x.size() != X0.size()) {
      out.converged = false;
      out.message = "Ipopt stopped with status " + std::to_string(r.status);
      break;
    }
    out.X = Eigen::Map<const MatX3d>(r.x.data(), X0.rows(), 3);
    out.converged = r.converged;
    out.message = r.message;
    if (!r.converged || final) break;
  }
  out.X = out.X * R;  // back to the frame of the start
  normaliseRows(out.X);
  std::ostringstream os;
  os << out.message << " after " << stage + 1 << " band stages, final band [" << lo << ", " << hi << "]";
  out.message = os.str();
  out.objective = 0;
  for (int f = 0; f < nF; ++f)
    for (int k = 0; k < 3; ++k) out.objective += out.X.row(F(f, k)).dot(out.X.row(F(f, (k + 1) % 3)));
  return out;
}

} // namespace spheremorph::core

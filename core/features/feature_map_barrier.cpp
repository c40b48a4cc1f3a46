#include "core/features/feature_map_barrier.h"

#include "core/common/parallel_for.h"
#include "core/common/supernodal_cholesky.h"
#include "core/sphere/sphere_geometry.h"
#include "core/mesh/edge_key.h"

#include <Eigen/SparseCore>

#include <algorithm>
#include <array>
#include <ctime>
#include <cmath>
#include <unordered_map>

namespace spheremorph::core {

namespace {

using Vec3 = Eigen::Vector3d;
using Mat2 = Eigen::Matrix2d;
using Mat23 = Eigen::Matrix<double, 2, 3>;
using SpMat = Eigen::SparseMatrix<double>;

// CPU seconds used by the calling thread, so the time limit does not shrink on a loaded machine;
// Ipopt's limit is CPU time too.
double threadCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// The barrier problem at one weight mu over the fixed sparsity pattern of the tangent Hessian:
// 2 unknowns per vertex, a 2x2 block per vertex and per edge (faces only couple edge endpoints).
class BarrierNewton {
public:
  BarrierNewton(const FeatureMapProblem& p, int nv, int threads) : p_(p), nv_(nv), threads_(threads) {
    const auto& edges = *p.edges;
    for (std::size_t e = 0; e < edges.size(); ++e)
      edgeOf_[undirectedEdgeKey(edges[e].first, edges[e].second)] = static_cast<int>(e);
    faceEdges_.resize(p.F->rows());
    for (Eigen::Index f = 0; f < p.F->rows(); ++f)
      for (int k = 0; k < 3; ++k) faceEdges_[f][k] = edgeOf_.at(undirectedEdgeKey((*p.F)(f, k), (*p.F)(f, (k + 1) % 3)));
    // Lower-triangle pattern and where each block entry lives in the value array.
    std::vector<Eigen::Triplet<double>> trip;
    trip.reserve(3 * nv + 4 * edges.size());
    for (int v = 0; v < nv; ++v) {
      trip.emplace_back(2 * v, 2 * v, 1.0);
      trip.emplace_back(2 * v + 1, 2 * v, 1.0);
      trip.emplace_back(2 * v + 1, 2 * v + 1, 1.0);
    }
    for (const auto& [a, b] : edges) {
      const int hi = std::max(a, b), lo = std::min(a, b);
      for (int r = 0; r < 2; ++r)
        for (int c = 0; c < 2; ++c) trip.emplace_back(2 * hi + r, 2 * lo + c, 1.0);
    }
    H_.resize(2 * nv, 2 * nv);
    H_.setFromTriplets(trip.begin(), trip.end());
    H_.makeCompressed();
    auto at = [&](int row, int col) {
      const int* begin = H_.innerIndexPtr() + H_.outerIndexPtr()[col];
      const int* end = H_.innerIndexPtr() + H_.outerIndexPtr()[col + 1];
      return static_cast<int>(std::lower_bound(begin, end, row) - H_.innerIndexPtr());
    };
    diagAt_.resize(nv);
    for (int v = 0; v < nv; ++v) diagAt_[v] = {at(2 * v, 2 * v), at(2 * v + 1, 2 * v), at(2 * v + 1, 2 * v + 1)};
    edgeAt_.resize(edges.size());
    for (std::size_t e = 0; e < edges.size(); ++e) {
      const int hi = std::max(edges[e].first, edges[e].second), lo = std::min(edges[e].first, edges[e].second);
      for (int r = 0; r < 2; ++r)
        for (int c = 0; c < 2; ++c) edgeAt_[e][2 * r + c] = at(2 * hi + r, 2 * lo + c);
    }
    chol_.analyzePattern(H_, nullProgress(), FillOrdering::NestedDissection);  // one analysis, many factorisations
    D_.resize(nv);
    E_.resize(edges.size());
    T_.resize(nv);
    G_.resize(nv, 3);
    GL_.resize(nv, 3);
  }

  // Slacks of every constraint at X; false when one is not strictly positive.
  bool slacks(const MatX3d& X, std::vector<double>& s) const {
    const auto& edges = *p_.edges;
    const Eigen::Index nf = p_.F->rows();
    s.resize(2 * edges.size() + nf);
    for (std::size_t e = 0; e < edges.size(); ++e) {
      const double d = X.row(edges[e].first).dot(X.row(edges[e].second));
      s[2 * e] = p_.edgeLo[e] > -1 ? d - p_.edgeLo[e] : 1.0;
      s[2 * e + 1] = p_.edgeHi[e] < 1 ? p_.edgeHi[e] - d : 1.0;
      if (!(s[2 * e] > 0) || !(s[2 * e + 1] > 0)) return false;
    }
    for (Eigen::Index f = 0; f < nf; ++f) {
      const Vec3 a = X.row((*p_.F)(f, 0)), b = X.row((*p_.F)(f, 1)), c = X.row((*p_.F)(f, 2));
      const double q = p_.detScale[f] * a.dot(b.cross(c)) - p_.detLo;
      s[2 * edges.size() + f] = q;
      if (!(q > 0)) return false;
    }
    return true;
  }

  // Builds the tangent gradient g of the barrier function at weight mu and the primal–dual Hessian
  // of the Lagrangian (multipliers lam, one per slack) at X (slacks s).
  void assemble(const MatX3d& X, const std::vector<double>& s, const std::vector<double>& lam, double mu,
                Eigen::VectorXd& g) {
    const auto& edges = *p_.edges;
    const MatX3i& F = *p_.F;
    for (int v = 0; v < nv_; ++v) {
      T_[v] = tangentBasis(X.row(v).transpose());
      D_[v].setZero();
    }
    for (auto& e : E_) e.setZero();
    G_.setZero();
    GL_.setZero();
    for (const auto& [v, t] : p_.targets) {
      G_.row(v) -= t.transpose();
      GL_.row(v) -= t.transpose();
    }
    // Edges, d = x_i·x_j: slacks d − lo and hi − d.
    for (std::size_t e = 0; e < edges.size(); ++e) {
      const int i = edges[e].first, j = edges[e].second;
      double gb = 0, gl = 0, w = 0;  // barrier and Lagrangian coefficients of ∇d, weight of ∇d∇dᵀ
      if (p_.edgeLo[e] > -1) {
        gb -= mu / s[2 * e];
        gl -= lam[2 * e];
        w += lam[2 * e] / s[2 * e];
      }
      if (p_.edgeHi[e] < 1) {
        gb += mu / s[2 * e + 1];
        gl += lam[2 * e + 1];
        w += lam[2 * e + 1] / s[2 * e + 1];
      }
      const Vec3 xi = X.row(i).transpose(), xj = X.row(j).transpose();
      G_.row(i) += gb * xj.transpose();
      G_.row(j) += gb * xi.transpose();
      GL_.row(i) += gl * xj.transpose();
      GL_.row(j) += gl * xi.transpose();
      const Eigen::Vector2d ti = T_[i] * xj, tj = T_[j] * xi;
      D_[i] += w * ti * ti.transpose();
      D_[j] += w * tj * tj.transpose();
      addOff(static_cast<int>(e), i, j, w * ti * tj.transpose() + gl * T_[i] * T_[j].transpose());
    }
    // Faces, slack q = detScale · det[a b c] − detLo.
    const std::size_t ne = edges.size();
    for (Eigen::Index f = 0; f < F.rows(); ++f) {
      const double sl = s[2 * ne + f], l = lam[2 * ne + f], sc = p_.detScale[f];
      const double gb = -mu / sl, gl = -l, w = l / sl;
      const int v[3] = {F(f, 0), F(f, 1), F(f, 2)};
      const Vec3 x[3] = {X.row(v[0]).transpose(), X.row(v[1]).transpose(), X.row(v[2]).transpose()};
      Vec3 grad[3];
      Eigen::Vector2d tg[3];
      for (int k = 0; k < 3; ++k) {
        grad[k] = sc * x[(k + 1) % 3].cross(x[(k + 2) % 3]);
        G_.row(v[k]) += gb * grad[k].transpose();
        GL_.row(v[k]) += gl * grad[k].transpose();
        tg[k] = T_[v[k]] * grad[k];
        D_[v[k]] += w * tg[k] * tg[k].transpose();
      }
      // ∂²det/∂x_{k+1}∂x_k = [x_{k+2}]× (rows: x_{k+1}).
      for (int k = 0; k < 3; ++k) {
        const int r = (k + 1) % 3, c = k, z = (k + 2) % 3;
        Mat2 cross;
        for (int pr = 0; pr < 2; ++pr)
          for (int pc = 0; pc < 2; ++pc)
            cross(pr, pc) = T_[v[r]].row(pr).dot(x[z].cross(T_[v[c]].row(pc).transpose()));
        addOff(faceEdges_[f][k], v[r], v[c], w * tg[r] * tg[c].transpose() + (gl * sc) * cross);
      }
    }
    g.resize(2 * nv_);
    for (int v = 0; v < nv_; ++v) {
      g.segment<2>(2 * v) = T_[v] * G_.row(v).transpose();
      const double curvature = X.row(v).dot(GL_.row(v));  // Riemannian correction of the sphere
      D_[v].diagonal().array() -= curvature;
    }
  }

  // The first-order change of every slack along the tangent step d (same layout as slacks()).
  void slackChange(const MatX3d& X, const Eigen::VectorXd& d, std::vector<double>& ds) const {
    const auto& edges = *p_.edges;
    const MatX3i& F = *p_.F;
    MatX3d D(nv_, 3);
    for (int v = 0; v < nv_; ++v) D.row(v) = (T_[v].transpose() * d.segment<2>(2 * v)).transpose();
    ds.resize(2 * edges.size() + F.rows());
    for (std::size_t e = 0; e < edges.size(); ++e) {
      const int i = edges[e].first, j = edges[e].second;
      const double dd = X.row(i).dot(D.row(j)) + X.row(j).dot(D.row(i));
      ds[2 * e] = dd;
      ds[2 * e + 1] = -dd;
    }
    for (Eigen::Index f = 0; f < F.rows(); ++f) {
      const Vec3 a = X.row(F(f, 0)), b = X.row(F(f, 1)), c = X.row(F(f, 2));
      ds[2 * edges.size() + f] = p_.detScale[f] * (D.row(F(f, 0)).dot(b.cross(c)) + D.row(F(f, 1)).dot(c.cross(a)) +
                                                   D.row(F(f, 2)).dot(a.cross(b)));
    }
  }

  // Solves (H + shift·I) d = −g, raising the shift until the matrix is positive definite.
  bool solve(const Eigen::VectorXd& g, Eigen::VectorXd& d) {
    double* val = H_.valuePtr();
    double meanDiag = 0;
    for (int v = 0; v < nv_; ++v) meanDiag += std::abs(D_[v](0, 0)) + std::abs(D_[v](1, 1));
    meanDiag = std::max(meanDiag / (2.0 * nv_), 1e-300);
    for (std::size_t e = 0; e < E_.size(); ++e)
      for (int k = 0; k < 4; ++k) val[edgeAt_[e][k]] = E_[e](k / 2, k % 2);
    for (int attempt = 0; attempt < 40; ++attempt) {
      for (int v = 0; v < nv_; ++v) {
        const double add = shift_ * meanDiag;
        val[diagAt_[v][0]] = D_[v](0, 0) + add;
        val[diagAt_[v][1]] = D_[v](1, 0);
        val[diagAt_[v][2]] = D_[v](1, 1) + add;
      }
      bool factored = false;
      ++factorizations_;
      if (chol_.factorize(H_, threads_)) {
        d = chol_.solve(-g);
        factored = true;
      }
      if (factored && d.allFinite()) {
        shift_ = shift_ > 1e-12 ? shift_ / 4 : 0;
        return true;
      }
      shift_ = std::max(1e-10, shift_ * 10);
    }
    return false;
  }

  // The point reached by the step alpha·d from X.
  void retract(const MatX3d& X, const Eigen::VectorXd& d, double alpha, MatX3d& Y) const {
    for (int v = 0; v < nv_; ++v) {
      const Vec3 y = X.row(v).transpose() + alpha * (T_[v].transpose() * d.segment<2>(2 * v));
      Y.row(v) = y.normalized().transpose();
    }
  }

  // Φ(Y) − Φ(X) at weight mu, summed term by term for accuracy (slacks sx at X, sy at Y).
  double change(const MatX3d& X, const MatX3d& Y, const std::vector<double>& sx, const std::vector<double>& sy,
                double mu) const {
    double obj = 0, bar = 0;
    for (const auto& [v, t] : p_.targets) obj += t.dot(X.row(v).transpose() - Y.row(v).transpose());
    for (std::size_t k = 0; k < sx.size(); ++k) bar += std::log1p((sy[k] - sx[k]) / sx[k]);
    return obj - mu * bar;
  }


private:
  // Adds block M (rows: u's tangent coordinates, columns: w's) of edge e = {u, w}.
  void addOff(int e, int u, int w, const Mat2& M) {
    if (u > w) E_[e] += M;
    else E_[e] += M.transpose();
  }

  const FeatureMapProblem& p_;
  int nv_;
  int threads_;
  std::unordered_map<std::uint64_t, int> edgeOf_;
  std::vector<std::array<int, 3>> faceEdges_;
  SpMat H_;
  std::vector<std::array<int, 3>> diagAt_;
  std::vector<std::array<int, 4>> edgeAt_;
  SupernodalCholesky chol_;
  std::vector<Mat2> D_, E_;
  std::vector<Mat23> T_;
  MatX3d G_, GL_;  // #V x 3 Euclidean gradients of the barrier function and of the Lagrangian
  double shift_ = 0;

public:
  int factorizations_ = 0;  // Cholesky factorisations so far, failed ones included
};

} // namespace

double featureMapObjective(const FeatureMapProblem& p, const MatX3d& X) {
  double obj = 0;
  for (const auto& [v, t] : p.targets) obj += 1.0 - t.dot(X.row(v).transpose());
  return obj;
}

FeatureBarrierResult solveFeatureMapBarrier(const FeatureMapProblem& problem, const MatX3d& start,
                                            const FeatureBarrierSettings& settings, Progress& progress) {
  FeatureBarrierResult r;
  r.X = start;
  const int nv = static_cast<int>(start.rows());
  BarrierNewton newton(problem, nv, settings.threads > 0 ? settings.threads : parallelThreads());
  std::vector<double> s, sTrial, ds;
  if (!newton.slacks(r.X, s)) {
    r.feasibleStart = false;
    r.objective = featureMapObjective(problem, r.X);
    return r;
  }
  // Slots of absent bounds (edges whose band reaches 0 or 180 degrees) keep slack 1 and multiplier 0.
  const std::size_t ne = problem.edges->size();
  std::vector<char> present(s.size(), 1);
  for (std::size_t e = 0; e < ne; ++e) {
    present[2 * e] = problem.edgeLo[e] > -1;
    present[2 * e + 1] = problem.edgeHi[e] < 1;
  }
  const FeatureBarrierSettings& st = settings;
  double mu = st.muStart;
  std::vector<double> lam(s.size());
  for (std::size_t k = 0; k < s.size(); ++k) lam[k] = present[k] ? mu / s[k] : 0.0;
  MatX3d Y(nv, 3);
  Eigen::VectorXd g, d;
  const double decades = std::max(1.0, std::log10(st.muStart / st.muEnd));
  const double cpu0 = threadCpuSeconds();
  auto elapsed = [&] { return threadCpuSeconds() - cpu0; };
  double stageStartObjective = featureMapObjective(problem, r.X), previousGain = 0, peakGain = 0;
  while (r.newtonSteps < st.maxNewton) {
    ++r.stages;
    bool centred = false, moved = false;  // moved: the stage accepted a step
    for (int it = 0; it < st.newtonPerStage && r.newtonSteps < st.maxNewton; ++it) {
      progress.report(std::clamp(std::log10(st.muStart / mu) / decades, 0.0, 1.0), "feature map: optimising");
      if (progress.cancelled()) {
        r.cancelled = true;
        break;
      }
      if (st.maxSeconds > 0 && elapsed() > st.maxSeconds) {
        r.timedOut = true;
        break;
      }
      newton.assemble(r.X, s, lam, mu, g);
      if (!newton.solve(g, d)) break;
      ++r.newtonSteps;
      const double slope = g.dot(d);  // −(Newton decrement)²
      if (-slope / mu < st.centring) {
        centred = true;
        break;
      }
      double alpha = 1;
      bool accepted = false;
      for (int trial = 0; trial < 60; ++trial, alpha *= 0.5) {
        if (progress.cancelled()) break;
        newton.retract(r.X, d, alpha, Y);
        if (!newton.slacks(Y, sTrial)) continue;
        if (newton.change(r.X, Y, s, sTrial, mu) <= 1e-4 * alpha * slope) {
          accepted = true;
          break;
        }
      }
      if (!accepted) {
        centred = -slope / mu < 1.0;  // no progress possible in double precision: close enough
        break;
      }
      // Multipliers: the Newton step of lam·s = mu, kept positive (fraction to the boundary).
      newton.slackChange(r.X, d, ds);
      double alphaL = 1;
      for (std::size_t k = 0; k < s.size(); ++k) {
        if (!present[k]) continue;
        ds[k] = (mu - lam[k] * s[k] - lam[k] * alpha * ds[k]) / s[k];
        if (ds[k] < 0) alphaL = std::min(alphaL, -0.99 * lam[k] / ds[k]);
      }
      r.X.swap(Y);
      s.swap(sTrial);
      moved = true;
      for (std::size_t k = 0; k < s.size(); ++k) {
        if (!present[k]) continue;
        const double l = lam[k] + alphaL * ds[k], c = mu / s[k];
        lam[k] = std::clamp(l, c / st.dualSafeguard, c * st.dualSafeguard);
      }
    }
    if (r.cancelled || r.timedOut) break;
    r.finalMu = mu;
    if (mu <= st.muEnd * (1 + 1e-12)) {
      r.converged = centred;
      break;
    }
    // Stop once a whole stage no longer improves the pairs meaningfully: on the tail of the path the
    // gain per stage falls off geometrically, so what the remaining weights could still gain is
    // smaller still. Only after the stages that did the work (early stages gain little, or even lose,
    // while the barrier dominates; a stage that took no step says nothing) and while gains are falling.
    const double objective = featureMapObjective(problem, r.X);
    const double gain = (stageStartObjective - objective) / std::max(objective, 1e-300);
    peakGain = std::max(peakGain, gain);
    if (st.stallTolerance > 0 && moved && peakGain >= 10 * st.stallTolerance && gain >= 0 &&
        gain < st.stallTolerance && gain < previousGain) {
      r.converged = true;
      r.stalled = true;
      break;
    }
    stageStartObjective = objective;
    if (moved) previousGain = gain;
    mu = std::max(st.muEnd, st.muFactor * mu);
  }
  r.objective = featureMapObjective(problem, r.X);
  r.factorizations = newton.factorizations_;
  progress.report(1.0, "feature map: optimising");
  return r;
}

} // namespace spheremorph::core

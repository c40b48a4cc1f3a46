#include "core/features/low_distortion_map.h"

#include "core/common/parallel_for.h"
#include "core/common/supernodal_cholesky.h"
#include "core/features/coarse_sphere_basis.h"
#include "core/features/low_distortion_coarse_to_fine.h"
#include "core/sphere/sphere_geometry.h"
#include "core/features/symmetric_dirichlet.h"
#include "core/merge/sphere_predicates.h"
#include "core/sphere/certify.h"
#include "core/sphere/sphere_locator.h"

#include <Eigen/SparseCore>
#include <Eigen/SVD>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>

namespace spheremorph::core {

namespace {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Mat23 = Eigen::Matrix<double, 2, 3>;
using SpMat = Eigen::SparseMatrix<double>;
using Clock = std::chrono::steady_clock;
constexpr double kInf = std::numeric_limits<double>::infinity();

// The fixed parts of the energy: B's rest triangles, A's map, the pulled pairs and their weight.
struct Problem {
  const MatX3d& VA;
  const SphereLocator& locA;
  const MatX3i& FB;
  std::vector<RestTriangle> rest;           // #FB, B scaled to A's area
  std::vector<double> weight;               // #FB area shares (sum 1)
  std::vector<std::pair<int, Vec3>> pull;   // (B vertex, target on A's sphere) under the penalty
  double kappa = 0;                         // penalty weight
  double mu = 0;                            // log-barrier weight
  std::vector<RestTriangle> sphereRest;     // #FB, B scaled to the sphere's area 4π
  double lambda = 0;                        // weight of B's own map's symmetric Dirichlet energy (a barrier)
  double inter = 1;                         // weight of the inter-surface energy (0 while the pairs are pulled)
  int threads = 1;                          // of the parallel loops
};

// An iterate: B's sphere points, where each falls on A and the energy there.
struct State {
  MatX3d X;
  std::vector<int> hint;  // #VB: A's face containing each row of X
  double energy = kInf;
};

// Places every point of `s` on A (walking from the previous faces) and evaluates the energy;
// infinite when a spherical triangle is not positively oriented (double arithmetic; the result is
// certified exactly at the end) or an image triangle is degenerate. Parallel over vertices and
// faces; the sum runs in face order, so the value does not depend on the thread count.
double evaluate(const Problem& pb, State& s) {
  const int nv = static_cast<int>(s.X.rows()), nf = static_cast<int>(pb.FB.rows());
  std::vector<Vec3> P(nv);
  parallelFor(nv, pb.threads, [&](int v, int) {
    const Vec3 u = s.X.row(v);
    s.hint[v] = pb.locA.locate(u, s.hint[v]);
    if (pb.inter > 0) P[v] = surfacePoint(pb.locA, pb.VA, u, s.hint[v]).p;
  });
  std::vector<double> term(nf);
  parallelFor(nf, pb.threads, [&](int f, int) {
    const int a = pb.FB(f, 0), b = pb.FB(f, 1), c = pb.FB(f, 2);
    const Vec3 xa = s.X.row(a), xb = s.X.row(b), xc = s.X.row(c);
    const double det = xa.dot(xb.cross(xc));
    if (!(det > 0)) {
      term[f] = kInf;
      return;
    }
    const double between = pb.inter > 0 ? pb.inter * symmetricDirichlet(pb.rest[f], P[a], P[b], P[c]) : 0.0;
    const double own = pb.lambda > 0 ? pb.lambda * sphereSymmetricDirichletTerm(pb.sphereRest[f], xa, xb, xc, false).value : 0.0;
    term[f] = pb.weight[f] * (between - pb.mu * std::log(det) + own);
  });
  double e = 0;
  for (double t : term) e += t;
  for (const auto& [v, t] : pb.pull) e += pb.kappa * (Vec3(s.X.row(v)) - t).squaredNorm();
  return s.energy = std::isfinite(e) ? e : kInf;
}

// The factorisation of a pass's fine Newton systems, analysed for the free set `var` (their
// pattern depends on it alone): the phases between which no pair is set reuse the analysis.
struct FineFactor {
  SupernodalCholesky chol;
  std::vector<int> var;  // empty: not analysed
};

// Newton's method on the free vertices with a sparsity pattern fixed for the phase.
class NewtonPhase {
public:
  NewtonPhase(const Problem& pb, const std::vector<int>& var, FineFactor& fine) : pb_(pb), var_(var), fine_(fine) {
    nfree_ = static_cast<int>(std::count_if(var.begin(), var.end(), [](int i) { return i >= 0; }));
    buildPattern();
  }

  // One damped Newton step from s (evaluated), line-searched to stay fold-free and lower the energy
  // (Armijo); false when no step of the 40 tried lowered it (converged or stuck) or on cancel.
  // With `coarse`, the step is the Newton step within the span of its hat functions (the reduced
  // system Pᵀ H P, P = coarseProlongation): a smooth move of whole regions.
  bool step(State& s, Progress& progress, double maxStep, const CoarseSphereBasis* coarse = nullptr) {
    Eigen::VectorXd g;
    std::vector<Mat23> T;
    assemble(s, g, T);
    Eigen::VectorXd d;
    if (coarse) {
      const SpMat P = coarseProlongation(*coarse, var_, nfree_, T);
      const SpMat full = H_.selfadjointView<Eigen::Lower>();
      SpMat identity(P.cols(), P.cols());
      identity.setIdentity();  // a coarse vertex no fine vertex sees still gets its diagonal
      const SpMat reduced = SpMat(P.transpose() * full * P + 0.0 * identity).triangularView<Eigen::Lower>();
      Eigen::VectorXd dc;
      coarseChol_.analyzePattern(reduced);
      if (!solve(reduced, coarseChol_, P.transpose() * g, dc)) return false;
      d = P * dc;
    } else {
      if (fine_.var != var_) {
        // Nested dissection: one analysis serves every fine step of the pass's phases.
        fine_.var.clear();
        if (!fine_.chol.analyzePattern(H_, progress, FillOrdering::NestedDissection)) return false;
        fine_.var = var_;
      }
      if (!solve(H_, fine_.chol, g, d)) return false;
    }
    double alpha = 1;
    for (Eigen::Index v = 0; v < s.X.rows(); ++v)
      if (var_[v] >= 0) alpha = std::min(alpha, maxStep / std::max(1e-300, d.segment<2>(2 * var_[v]).norm()));
    const double slope = g.dot(d);
    if (!(slope < 0)) return false;
    State trial = s;
    for (int k = 0; k < 40 && !progress.cancelled(); ++k, alpha *= 0.5) {
      for (Eigen::Index v = 0; v < s.X.rows(); ++v)
        if (var_[v] >= 0) trial.X.row(v) = (Vec3(s.X.row(v)) + T[v].transpose() * d.segment<2>(2 * var_[v]) * alpha).normalized();
      trial.hint = s.hint;
      if (evaluate(pb_, trial) <= s.energy + 1e-4 * alpha * slope) {
        s = std::move(trial);
        damping_ = k == 0 ? std::max(1e-8, damping_ / 3) : std::min(1e6, damping_ * (k > 2 ? 10 : 2));
        return true;
      }
    }
    return false;
  }

private:
  // Calls entry(i, j, row, col) for every entry face f adds to the lower triangle of H: corners i,
  // j (0..2) of f, both free, and (row, col) its place (tangent unknowns 2 per free vertex), in
  // the same order every time.
  template <typename Entry>
  void forEachEntry(int f, Entry&& entry) const {
    int vi[3];
    for (int i = 0; i < 3; ++i) vi[i] = var_[pb_.FB(f, i)];
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        if (vi[i] < 0 || vi[j] < 0 || vi[i] < vi[j]) continue;
        for (int r = 0; r < 2; ++r)
          for (int c = 0; c < 2; ++c)
            if (vi[i] > vi[j] || c <= r) entry(2 * i + r, 2 * j + c, 2 * vi[i] + r, 2 * vi[j] + c);
      }
  }

  // The lower triangle's pattern (the same for every step of the phase: the diagonal blocks of the
  // free vertices and the faces' entries) and where each face's entries go in its values.
  void buildPattern() {
    const int nf = static_cast<int>(pb_.FB.rows());
    std::vector<Eigen::Triplet<double>> trip;
    for (int v = 0; v < nfree_; ++v)
      for (int r = 0; r < 2; ++r)
        for (int c = 0; c <= r; ++c) trip.emplace_back(2 * v + r, 2 * v + c, 0.0);
    for (int f = 0; f < nf; ++f) forEachEntry(f, [&](int, int, int row, int col) { trip.emplace_back(row, col, 0.0); });
    H_.resize(2 * nfree_, 2 * nfree_);
    H_.setFromTriplets(trip.begin(), trip.end());
    H_.makeCompressed();
    auto slot = [&](int row, int col) {
      const int* begin = H_.innerIndexPtr() + H_.outerIndexPtr()[col];
      const int* end = H_.innerIndexPtr() + H_.outerIndexPtr()[col + 1];
      return static_cast<int>(std::lower_bound(begin, end, row) - H_.innerIndexPtr());
    };
    slots_.clear();
    slots_.reserve(trip.size() - 3 * static_cast<std::size_t>(nfree_));
    for (int f = 0; f < nf; ++f) forEachEntry(f, [&](int, int, int row, int col) { slots_.push_back(slot(row, col)); });
    diagonal_.resize(2 * nfree_);
    for (int i = 0; i < 2 * nfree_; ++i) diagonal_[i] = slot(i, i);
  }

  // The lower triangle of the Gauss–Newton Hessian in tangent coordinates (2 per free vertex, the
  // pattern's values overwritten), the gradient g and the tangent bases T at s. The faces' terms
  // are computed in parallel and summed in face order (thread-count independent).
  void assemble(const State& s, Eigen::VectorXd& g, std::vector<Mat23>& T) {
    const int nv = static_cast<int>(var_.size()), nf = static_cast<int>(pb_.FB.rows());
    T.resize(nv);
    g.setZero(2 * nfree_);
    std::vector<Eigen::Matrix<double, 3, 2>> K(nv);
    std::vector<Vec3> P(nv);
    parallelFor(nv, pb_.threads, [&](int v, int) {
      T[v] = tangentBasis(s.X.row(v).transpose());
      const MappedPoint sp = surfacePoint(pb_.locA, pb_.VA, s.X.row(v).transpose(), s.hint[v]);
      P[v] = sp.p;
      K[v] = sp.dp * T[v].transpose();
    });
    terms_.resize(nf);
    parallelFor(nf, pb_.threads, [&](int f, int) { terms_[f] = faceTerm(f, s, T, K, P); });
    double* value = H_.valuePtr();
    std::fill(value, value + H_.nonZeros(), 0.0);
    const int* slot = slots_.data();
    for (int f = 0; f < nf; ++f) {
      const FaceTerm& t = terms_[f];
      for (int i = 0; i < 3; ++i)
        if (const int vi = var_[pb_.FB(f, i)]; vi >= 0) g.segment<2>(2 * vi) += t.g.segment<2>(2 * i);
      forEachEntry(f, [&](int i, int j, int, int) { value[*slot++] += t.H(i, j); });
    }
    for (const auto& [v, t] : pb_.pull)
      if (var_[v] >= 0) {
        g.segment<2>(2 * var_[v]) += T[v] * (2 * pb_.kappa * (Vec3(s.X.row(v)) - t));
        for (int r = 0; r < 2; ++r) value[diagonal_[2 * var_[v] + r]] += 2 * pb_.kappa;
      }
  }

  // One face's gradient and Hessian in its corners' tangent coordinates.
  struct FaceTerm {
    Eigen::Matrix<double, 6, 1> g = Eigen::Matrix<double, 6, 1>::Zero();
    Eigen::Matrix<double, 6, 6> H = Eigen::Matrix<double, 6, 6>::Zero();
  };

  // Face f's terms: symmetric Dirichlet through A's map (Gauss–Newton: K = dp/du in tangent
  // coordinates), the log barrier, and the symmetric Dirichlet energy of the map itself.
  FaceTerm faceTerm(int f, const State& s, const std::vector<Mat23>& T, const std::vector<Eigen::Matrix<double, 3, 2>>& K,
                    const std::vector<Vec3>& P) const {
    int corner[3];
    Vec3 x[3];
    for (int i = 0; i < 3; ++i) {
      corner[i] = pb_.FB(f, i);
      x[i] = s.X.row(corner[i]);
    }
    const double w = pb_.weight[f];
    SymmetricDirichletTerm sd;
    sd.gradient.setZero();
    sd.hessian.setZero();
    if (pb_.inter > 0) {
      sd = symmetricDirichletTerm(pb_.rest[f], P[corner[0]], P[corner[1]], P[corner[2]]);
      sd.gradient *= pb_.inter;
      sd.hessian *= pb_.inter;
    }
    const double det = x[0].dot(x[1].cross(x[2]));
    Eigen::Matrix<double, 6, 1> gb;
    for (int i = 0; i < 3; ++i) gb.segment<2>(2 * i) = T[corner[i]] * x[(i + 1) % 3].cross(x[(i + 2) % 3]);
    // Where the map's own energy only regularises (small weight), its cheaper Hessian suffices.
    const SymmetricDirichletTerm ss = sphereSymmetricDirichletTerm(pb_.sphereRest[f], x[0], x[1], x[2], true, pb_.lambda < 0.5);
    FaceTerm t;
    t.H = (w * pb_.mu / (det * det)) * gb * gb.transpose();
    for (int i = 0; i < 3; ++i) {
      const Mat23& Ti = T[corner[i]];
      t.g.segment<2>(2 * i) = w * (K[corner[i]].transpose() * sd.gradient.segment<3>(3 * i) - (pb_.mu / det) * gb.segment<2>(2 * i) +
                                   pb_.lambda * Ti * ss.gradient.segment<3>(3 * i));
      for (int j = 0; j < 3; ++j)
        t.H.block<2, 2>(2 * i, 2 * j) += w * (K[corner[i]].transpose() * sd.hessian.block<3, 3>(3 * i, 3 * j) * K[corner[j]] +
                                              pb_.lambda * Ti * ss.hessian.block<3, 3>(3 * i, 3 * j) * T[corner[j]].transpose());
    }
    return t;
  }

  // Solves (H + damping·diag H) d = −g (Levenberg–Marquardt: the damping grows after steps that
  // had to be cut and shrinks after full ones), shifting further until the factorisation succeeds.
  // H: the lower triangle; chol: analysed for its pattern.
  bool solve(const SpMat& H, SupernodalCholesky& chol, const Eigen::VectorXd& g, Eigen::VectorXd& d) const {
    const double scale = H.diagonal().cwiseAbs().mean() + 1e-300;
    for (double shift = 1e-10; shift < 1e2; shift *= 100) {
      SpMat A = H;
      for (int i = 0; i < A.rows(); ++i) A.coeffRef(i, i) += damping_ * A.coeffRef(i, i) + shift * scale;
      if (chol.factorize(A, pb_.threads)) {
        d = chol.solve(-g);
        if (d.allFinite()) return true;
      }
    }
    return false;
  }

  const Problem& pb_;
  const std::vector<int>& var_;
  FineFactor& fine_;
  int nfree_ = 0;
  double damping_ = 1e-3;
  SpMat H_;                       // the lower triangle, its pattern fixed for the phase
  std::vector<int> slots_;        // per face, in forEachEntry() order: where each entry goes in H_'s values
  std::vector<int> diagonal_;     // where each diagonal entry is in H_'s values
  std::vector<FaceTerm> terms_;   // the faces' terms of the last assembly (kept: no reallocation per step)
  SupernodalCholesky coarseChol_;
};

// The enabled pairs as (B vertex, A vertex, index); `why` names the first pair (by its row, from
// 1) with an index out of range or a vertex paired twice, and `used` is then incomplete.
std::vector<std::array<int, 3>> usablePairs(const FeaturePairs& pairs, Eigen::Index nva, Eigen::Index nvb,
                                            std::string& why) {
  std::vector<std::array<int, 3>> used;
  std::vector<int> ofA(nva, -1), ofB(nvb, -1);
  for (int i = 0; i < static_cast<int>(pairs.pairs.size()); ++i) {
    const FeaturePair& p = pairs.pairs[i];
    if (!p.enabled) continue;
    std::ostringstream out;
    if (p.a < 0 || p.a >= nva || p.b < 0 || p.b >= nvb)
      out << "pair " << i + 1 << " (" << p.a << ", " << p.b << "): vertex index out of range (A has " << nva
          << " vertices, B " << nvb << ")";
    else if (ofA[p.a] >= 0 || ofB[p.b] >= 0)
      out << "pair " << i + 1 << " (" << p.a << ", " << p.b << "): its " << (ofA[p.a] >= 0 ? "A" : "B")
          << " vertex is already paired by pair " << (ofA[p.a] >= 0 ? ofA[p.a] : ofB[p.b]) + 1;
    why = out.str();
    if (!why.empty()) return used;
    ofA[p.a] = ofB[p.b] = i;
    used.push_back({p.b, p.a, i});
  }
  return used;
}

// The rotation about the origin that best moves B's paired points onto their targets (Kabsch).
Mat3 pairRotation(const MatX3d& X, const MatX3d& SA, const std::vector<std::array<int, 3>>& used) {
  Mat3 C = Mat3::Zero();
  for (const auto& u : used) C += Vec3(SA.row(u[1])) * X.row(u[0]);
  if (used.size() < 3) return Mat3::Identity();
  Eigen::JacobiSVD<Mat3> svd(C, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Mat3 D = Mat3::Identity();
  D(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0 ? -1 : 1;
  return svd.matrixU() * D * svd.matrixV().transpose();
}

// Sets every pulled pair exactly onto its target where all of its B triangles stay positively
// oriented (exact predicate); such pairs leave the penalty and their vertices are fixed.
void snapPairs(Problem& pb, State& s, std::vector<int>& var, const std::vector<std::vector<int>>& facesOf) {
  std::vector<std::pair<int, Vec3>> still;
  for (const auto& [v, t] : pb.pull) {
    const Vec3 old = s.X.row(v);
    s.X.row(v) = t;
    bool ok = true;
    for (int f : facesOf[v])
      ok = ok && sphereOrientation(s.X.row(pb.FB(f, 0)).data(), s.X.row(pb.FB(f, 1)).data(), s.X.row(pb.FB(f, 2)).data()) > 0;
    if (ok) {
      var[v] = -1;
    } else {
      s.X.row(v) = old;
      still.emplace_back(v, t);
    }
  }
  pb.pull = std::move(still);
  int next = 0;
  for (int& i : var)
    if (i >= 0) i = next++;
}

// The angle (radians) between two directions, accurate near 0 and π.
double angleBetween(const Vec3& a, const Vec3& b) { return std::atan2(a.cross(b).norm(), a.dot(b)); }

// The largest angle (radians) between a pulled vertex and its target.
double worstPull(const Problem& pb, const State& s) {
  double worst = 0;
  for (const auto& [v, t] : pb.pull) worst = std::max(worst, angleBetween(s.X.row(v), t));
  return worst;
}

// What one pass achieved: the moving side's map and its energy.
struct SidePass {
  Status status = Status::Ok;
  MatX3d sphere;
  double energyStart = 0, energyEnd = 0;
  int iterations = 0;
  int coarsePulls = 0;  // pull phases taken up again by coarse steps
};

// The energy's fixed parts for B's faces against A (whose map locA locates points), B scaled to A's area.
Problem makeProblem(const MatX3d& VA, const MatX3i& FA, const SphereLocator& locA, const MatX3d& VB, const MatX3i& FB,
                    const LowDistortionMapOptions& options) {
  Problem pb{VA, locA, FB, {}, {}, {}, 0, options.barrierWeight, {}, options.sphereWeight, 1,
             options.threads > 0 ? options.threads : parallelThreads()};
  const double scale = std::sqrt(faceAreas(VA, FA).sum() / faceAreas(VB, FB).sum());
  double total = 0;
  for (Eigen::Index f = 0; f < FB.rows(); ++f) {
    pb.rest.push_back(restTriangle(scale * VB.row(FB(f, 0)).transpose(), scale * VB.row(FB(f, 1)).transpose(),
                                   scale * VB.row(FB(f, 2)).transpose()));
    total += pb.rest.back().area;
  }
  for (const auto& rt : pb.rest) pb.weight.push_back(rt.area / total);
  const double toSphere = std::sqrt(4 * M_PI / total) * scale;
  for (Eigen::Index f = 0; f < FB.rows(); ++f)
    pb.sphereRest.push_back(restTriangle(toSphere * VB.row(FB(f, 0)).transpose(), toSphere * VB.row(FB(f, 1)).transpose(),
                                         toSphere * VB.row(FB(f, 2)).transpose()));
  return pb;
}

// The iterate at sphere points X turned by R, each located on A.
State startState(const MatX3d& X, const Mat3& R, const SphereLocator& locA) {
  State s;
  s.X = X * R.transpose();
  s.hint.assign(s.X.rows(), 0);
  // Rows of a model are usually in a spatially coherent order: each walk starts where the last ended.
  for (Eigen::Index v = 0; v < s.X.rows(); ++v) s.hint[v] = locA.locate(s.X.row(v).transpose(), v ? s.hint[v - 1] : 0);
  return s;
}

// How a pass runs: whether B's own map is first relaxed by its own energy even without pairs to
// pull, and how many Newton steps the inter-surface relaxation gets (0: none).
struct PassPlan {
  bool ownPhase = true;
  int relaxIterations = 0;
};

// One pass: moves B's map (start map startB) so that its faces map onto A (whose map stays) with
// least symmetric Dirichlet energy; used: (B vertex, A vertex, pair index).
SidePass optimiseSide(const MatX3d& VA, const MatX3i& FA, const MatX3d& sphereA, const MatX3d& VB, const MatX3i& FB,
                      const MatX3d& startB, const std::vector<std::array<int, 3>>& used,
                      const LowDistortionMapOptions& options, const PassPlan& plan, Progress& progress,
                      Clock::time_point deadline) {
  SidePass r;
  const SphereLocator locA(sphereA, FA);
  Problem pb = makeProblem(VA, FA, locA, VB, FB, options);
  State s = startState(startB, pairRotation(startB, sphereA, used), locA);
  std::vector<std::vector<int>> facesOf(VB.rows());
  for (Eigen::Index f = 0; f < FB.rows(); ++f)
    for (int k = 0; k < 3; ++k) facesOf[FB(f, k)].push_back(static_cast<int>(f));
  for (const auto& u : used) pb.pull.emplace_back(u[0], Vec3(sphereA.row(u[1])));
  std::vector<int> var(VB.rows());
  for (int v = 0; v < VB.rows(); ++v) var[v] = v;
  r.energyStart = evaluate(pb, s);
  snapPairs(pb, s, var, facesOf);  // pairs already met (the second pass) are fixed at once
  std::vector<double> weights = options.pullWeights;
  if (pb.pull.empty()) weights.assign(plan.ownPhase ? 1 : 0, 0.0);
  weights.push_back(weights.empty() ? 0.0 : weights.back());  // the free phase keeps the last pull on unmet pairs
  const int phases = static_cast<int>(weights.size());
  FineFactor fine;
  for (int phase = 0; phase < phases && !progress.cancelled(); ++phase) {
    const bool last = phase == phases - 1;
    if (last) snapPairs(pb, s, var, facesOf);
    pb.kappa = weights[phase];
    pb.inter = last ? 1.0 : 0.0;  // pull on the map alone (well posed, strongly barriered), then relax
    pb.lambda = last ? options.sphereWeight : 1.0;
    evaluate(pb, s);
    NewtonPhase newton(pb, var, fine);
    std::vector<int> pinned;
    for (int v = 0; v < static_cast<int>(var.size()); ++v)
      if (var[v] < 0) pinned.push_back(v);
    // Newton steps within each coarse basis of `levels` (0: free steps), over [from, to) of the phase's progress.
    auto runLevels = [&](const std::vector<int>& levels, int maxFine, double from, double to) {
      for (std::size_t level = 0; level < levels.size(); ++level) {
        const bool fine = levels[level] == 0;
        const CoarseSphereBasis basis = fine ? CoarseSphereBasis{} : makeCoarseSphereBasis(s.X, pinned, levels[level]);
        const int maxIt = fine ? maxFine : options.coarseIterations;
        for (int it = 0; it < maxIt && !progress.cancelled() && Clock::now() < deadline; ++it) {
          const double within = from + (to - from) * (level + static_cast<double>(it) / maxIt) / levels.size();
          progress.report((phase + within) / phases, "low-distortion map");
          const double before = s.energy;
          ++r.iterations;
          if (!newton.step(s, progress, options.maxStepRad, fine ? nullptr : &basis)) break;
          if (before - s.energy < options.tolerance * std::abs(before)) break;
        }
      }
    };
    // The relaxation runs coarse to fine: Newton steps within each coarse basis, then free ones.
    // A pull takes free steps only, unless they leave it unfinished (below): coarse steps in
    // every pull measured worse, camel -> bear_bis mean distortion 4.93 -> 7.20.
    std::vector<int> coarseThenFine = options.coarseLevels;
    coarseThenFine.push_back(0);
    const bool relaxing = last && plan.relaxIterations > 0;
    const bool pullAgain = !last && !pb.pull.empty();
    runLevels(relaxing ? coarseThenFine : std::vector<int>{0}, last ? plan.relaxIterations : options.pullIterations, 0,
              pullAgain ? 0.5 : 1);
    // A pull that free steps leave unfinished (a pair still over a step apart: on a fine mesh a
    // vertex crosses few rings before its neighbours must move along, homer x16 -> man x4 left
    // pairs 64 degrees apart) is taken up again from coarse moves of whole regions.
    if (pullAgain && worstPull(pb, s) > options.maxStepRad) {
      ++r.coarsePulls;
      runLevels(coarseThenFine, options.pullIterations, 0.5, 1);
    }
    if (last && !pb.pull.empty()) snapPairs(pb, s, var, facesOf);
  }
  if (progress.cancelled()) r.status = Status::Cancelled;
  pb.pull.clear();
  pb.kappa = 0;
  r.energyEnd = evaluate(pb, s);
  r.sphere = std::move(s.X);
  return r;
}

} // namespace

double interSurfaceEnergy(const MatX3d& VA, const MatX3i& FA, const MatX3d& sphereA, const MatX3d& VB,
                          const MatX3i& FB, const MatX3d& sphereB) {
  double e = 0;
  for (int side = 0; side < 2; ++side) {
    const bool bOnA = side == 0;
    const SphereLocator loc(bOnA ? sphereA : sphereB, bOnA ? FA : FB);
    Problem pb = bOnA ? makeProblem(VA, FA, loc, VB, FB, {}) : makeProblem(VB, FB, loc, VA, FA, {});
    pb.mu = pb.lambda = 0;
    State s = startState(bOnA ? sphereB : sphereA, Mat3::Identity(), loc);
    e += evaluate(pb, s);
  }
  return e;
}

LowDistortionMapResult computeLowDistortionMap(const MatX3d& VA, const MatX3i& FA, const MatX3d& sphereA,
                                               const MatX3d& VB, const MatX3i& FB, const MatX3d& startB,
                                               const FeaturePairs& pairs, const LowDistortionMapOptions& options,
                                               Progress& progress) {
  const auto t0 = Clock::now();
  const auto deadline = t0 + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(
                                 options.maxSeconds > 0 ? options.maxSeconds : 1e9));
  LowDistortionMapResult r;
  const auto used = usablePairs(pairs, VA.rows(), VB.rows(), r.message);
  if (!r.message.empty()) {
    r.status = Status::BadInput;
    return r;
  }
  r.pairsUsed = static_cast<int>(used.size());
  if (coarseMeshLevel(options, VA.rows(), VB.rows()) > 0)
    return coarseToFineLowDistortionMap(VA, FA, sphereA, VB, FB, startB, pairs, options, progress);
  r.sphereA = sphereA;
  r.sphere = startB;
  // A's first pass holds only the manual pairs (releaseAutomaticPairs), and its last one as well
  // with releaseInLastPass; its other passes hold them all.
  std::vector<std::array<int, 3>> swapped, swappedManual;
  for (const auto& u : used) {
    swapped.push_back({u[1], u[0], u[2]});
    if (pairs.pairs[u[2]].origin == PairOrigin::Manual) swappedManual.push_back(swapped.back());
  }
  const bool letGoLast = options.releaseAutomaticPairs && options.releaseInLastPass;
  auto heldByA = [&](int pass) -> const std::vector<std::array<int, 3>>& {
    const bool letGo = pass < 0 ? options.releaseAutomaticPairs : letGoLast && pass == options.passes - 1;
    return letGo ? swappedManual : swapped;
  };
  // First A's map is relaxed by its own energy (B's is in its first pass): two maps that each
  // spread their surface evenly are far closer to each other than two maps made independently.
  // Then passes alternate: B's faces measured against A (B's map moves), then A's against B (A's
  // moves), so that both surfaces' areas weigh the distortion.
  const int steps = options.passes + 1;
  for (int pass = -1; pass < options.passes && r.status == Status::Ok; ++pass) {
    SubProgress sub(progress, static_cast<double>(pass + 1) / steps, static_cast<double>(pass + 2) / steps);
    const bool moveB = pass >= 0 && pass % 2 == 0;
    const PassPlan plan{pass <= 0, pass < 0 ? 0 : options.relaxIterations};
    SidePass side = moveB ? optimiseSide(VA, FA, r.sphereA, VB, FB, r.sphere, used, options, plan, sub, deadline)
                          : optimiseSide(VB, FB, r.sphere, VA, FA, r.sphereA, heldByA(pass), options, plan, sub, deadline);
    r.status = side.status;
    r.iterations += side.iterations;
    r.coarsePulls += side.coarsePulls;
    if (pass == 0) r.energyStart = side.energyStart;  // the inter-surface energy B's map starts from
    r.energyEnd = side.energyEnd;
    (moveB ? r.sphere : r.sphereA) = std::move(side.sphere);
  }
  if (r.status == Status::Cancelled) {
    r.message = "cancelled";
    return r;
  }
  for (const MatX3d* map : {&r.sphereA, &r.sphere}) {
    const SphereCertificate cert = certifySphereMap(*map, map == &r.sphere ? FB : FA);
    r.flipped += cert.flipped;
    r.degenerate += cert.degenerate + (cert.degree == 1 ? 0 : 1);
  }
  r.pairAngleRad.assign(pairs.pairs.size(), std::numeric_limits<double>::quiet_NaN());
  for (const auto& u : used) {
    r.pairAngleRad[u[2]] = angleBetween(r.sphereA.row(u[1]), r.sphere.row(u[0]));
    const bool held = !letGoLast || pairs.pairs[u[2]].origin == PairOrigin::Manual;
    if (held && r.pairAngleRad[u[2]] > 1e-9)
    r.unmet.push_back({u[2], r.pairAngleRad[u[2]] * 180 / M_PI,
                         "its B vertex cannot reach its partner without folding B's triangles around it"});
  }
  r.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  if (r.flipped > 0 || r.degenerate > 0) {
    r.status = Status::Failed;
    r.message = "the optimised maps are not fold-free (" + std::to_string(r.flipped) + " flipped, " +
                std::to_string(r.degenerate) + " degenerate triangles)";
  }
  return r;
}

} // namespace spheremorph::core

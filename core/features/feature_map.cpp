#include "core/features/feature_map.h"

#include "core/features/alignment.h"
#include "core/features/vertex_graph.h"
#include "core/sphere/certify.h"

#include <IpIpoptApplication.hpp>
#include <IpTNLP.hpp>

#include <Eigen/Geometry>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <unistd.h>
#include <sstream>

namespace spheremorph::core {

double angleDeg(const Eigen::Vector3d& u, const Eigen::Vector3d& v) {
  return std::atan2(u.cross(v).norm(), u.dot(v)) * 180.0 / M_PI;
}

const char* featureMapSolverName(FeatureMapSolver solver) {
  return solver == FeatureMapSolver::Ipopt ? "ipopt" : "barrier";
}

bool parseFeatureMapSolver(const std::string& name, FeatureMapSolver& out) {
  for (auto s : {FeatureMapSolver::Barrier, FeatureMapSolver::Ipopt})
    if (name == featureMapSolverName(s)) {
      out = s;
      return true;
    }
  return false;
}

namespace {

using Ipopt::Index;
using Ipopt::Number;

// The NLP of §3.2.4 over x = (v_0, ..., v_{n-1}) stacked, 3n variables.
class FeatureMapNlp : public Ipopt::TNLP {
public:
  FeatureMapNlp(const MatX3i& F, const std::vector<std::pair<int, int>>& edges, const MatX3d& start,
                std::vector<double> edgeLo, std::vector<double> edgeHi, std::vector<double> detScale, double detLo,
                std::vector<std::pair<int, Eigen::Vector3d>> targets, int maxIterations, Progress& progress)
      : F_(F), edges_(edges), start_(start), edgeLo_(std::move(edgeLo)), edgeHi_(std::move(edgeHi)),
        detScale_(std::move(detScale)), detLo_(detLo), targets_(std::move(targets)), maxIter_(maxIterations),
        progress_(progress) {}

  MatX3d solution;
  bool cancelled = false;
  int iterations = 0;

  bool get_nlp_info(Index& n, Index& m, Index& nnzJ, Index& nnzH, IndexStyleEnum& style) override {
    const Index nv = static_cast<Index>(start_.rows()), ne = static_cast<Index>(edges_.size()),
                nf = static_cast<Index>(F_.rows());
    n = 3 * nv;
    m = nv + ne + nf;
    nnzJ = 3 * nv + 6 * ne + 9 * nf;
    nnzH = 3 * nv + 3 * ne + 18 * nf;
    style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Index n, Number* xl, Number* xu, Index m, Number* gl, Number* gu) override {
    for (Index i = 0; i < n; ++i) {
      xl[i] = -2e19;
      xu[i] = 2e19;
    }
    const Index nv = static_cast<Index>(start_.rows()), ne = static_cast<Index>(edges_.size());
    for (Index v = 0; v < nv; ++v) gl[v] = gu[v] = 1.0;
    for (Index e = 0; e < ne; ++e) {
      gl[nv + e] = edgeLo_[e];
      gu[nv + e] = edgeHi_[e];
    }
    for (Index f = 0; f < static_cast<Index>(F_.rows()); ++f) {
      gl[nv + ne + f] = detLo_;
      gu[nv + ne + f] = 2e19;
    }
    return true;
  }

  bool get_starting_point(Index n, bool initX, Number* x, bool initZ, Number*, Number*, Index, bool initLambda,
                          Number*) override {
    if (initZ || initLambda) return false;
    for (Index v = 0; v < static_cast<Index>(start_.rows()); ++v)
      for (int k = 0; k < 3; ++k) x[3 * v + k] = start_(v, k);
    return true;
  }

  bool eval_f(Index, const Number* x, bool, Number& obj) override {
    obj = 0;
    for (const auto& [v, a] : targets_) obj += 1.0 - (a.x() * x[3 * v] + a.y() * x[3 * v + 1] + a.z() * x[3 * v + 2]);
    return true;
  }

  bool eval_grad_f(Index n, const Number*, bool, Number* g) override {
    std::fill(g, g + n, 0.0);
    for (const auto& [v, a] : targets_)
      for (int k = 0; k < 3; ++k) g[3 * v + k] -= a(k);
    return true;
  }

  bool eval_g(Index, const Number* x, bool, Index, Number* g) override {
    const Index nv = static_cast<Index>(start_.rows()), ne = static_cast<Index>(edges_.size());
    for (Index v = 0; v < nv; ++v) g[v] = vec(x, v).squaredNorm();
    for (Index e = 0; e < ne; ++e) g[nv + e] = vec(x, edges_[e].first).dot(vec(x, edges_[e].second));
    for (Index f = 0; f < static_cast<Index>(F_.rows()); ++f)
      g[nv + ne + f] = detScale_[f] * vec(x, F_(f, 0)).dot(vec(x, F_(f, 1)).cross(vec(x, F_(f, 2))));
    return true;
  }

  bool eval_jac_g(Index, const Number* x, bool, Index, Index, Index* row, Index* col, Number* val) override {
    const Index nv = static_cast<Index>(start_.rows()), ne = static_cast<Index>(edges_.size());
    Index k = 0;
    if (!val) {
      for (Index v = 0; v < nv; ++v)
        for (int c = 0; c < 3; ++c, ++k) {
          row[k] = v;
          col[k] = 3 * v + c;
        }
      for (Index e = 0; e < ne; ++e)
        for (int end = 0; end < 2; ++end)
          for (int c = 0; c < 3; ++c, ++k) {
            row[k] = nv + e;
            col[k] = 3 * (end ? edges_[e].second : edges_[e].first) + c;
          }
      for (Index f = 0; f < static_cast<Index>(F_.rows()); ++f)
        for (int corner = 0; corner < 3; ++corner)
          for (int c = 0; c < 3; ++c, ++k) {
            row[k] = nv + ne + f;
            col[k] = 3 * F_(f, corner) + c;
          }
      return true;
    }
    for (Index v = 0; v < nv; ++v)
      for (int c = 0; c < 3; ++c) val[k++] = 2.0 * x[3 * v + c];
    for (Index e = 0; e < ne; ++e) {
      for (int c = 0; c < 3; ++c) val[k++] = x[3 * edges_[e].second + c];
      for (int c = 0; c < 3; ++c) val[k++] = x[3 * edges_[e].first + c];
    }
    for (Index f = 0; f < static_cast<Index>(F_.rows()); ++f) {
      const Eigen::Vector3d a = vec(x, F_(f, 0)), b = vec(x, F_(f, 1)), c = vec(x, F_(f, 2));
      const double sc = detScale_[f];
      const Eigen::Vector3d da = sc * b.cross(c), db = sc * c.cross(a), dc = sc * a.cross(b);
      for (int i = 0; i < 3; ++i) val[k++] = da(i);
      for (int i = 0; i < 3; ++i) val[k++] = db(i);
      for (int i = 0; i < 3; ++i) val[k++] = dc(i);
    }
    return true;
  }

  bool eval_h(Index, const Number* x, bool, Number sigma, Index, const Number* lambda, bool, Index, Index* row,
              Index* col, Number* val) override {
    const Index nv = static_cast<Index>(start_.rows()), ne = static_cast<Index>(edges_.size());
    Index k = 0;
    // Lower triangle. Norms: 2λ on the diagonal; edges: λ on the diagonal of the (i, j) block;
    // det[a b c]: block (u, w) of the pair (u, w, z) cyclic has entries eps_ijk z_k (i != j).
    static const int cyc[3][3] = {{0, 1, 2}, {1, 2, 0}, {2, 0, 1}};
    if (!val) {
      for (Index v = 0; v < nv; ++v)
        for (int c = 0; c < 3; ++c, ++k) row[k] = col[k] = 3 * v + c;
      for (Index e = 0; e < ne; ++e) {
        const int hi = std::max(edges_[e].first, edges_[e].second), lo = std::min(edges_[e].first, edges_[e].second);
        for (int c = 0; c < 3; ++c, ++k) {
          row[k] = 3 * hi + c;
          col[k] = 3 * lo + c;
        }
      }
      for (Index f = 0; f < static_cast<Index>(F_.rows()); ++f)
        for (const auto& cy : cyc) {
          const int u = F_(f, cy[0]), w = F_(f, cy[1]);
          for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) {
              if (i == j) continue;
              if (u > w) {
                row[k] = 3 * u + i;
                col[k] = 3 * w + j;
              } else {
                row[k] = 3 * w + j;
                col[k] = 3 * u + i;
              }
              ++k;
            }
        }
      return true;
    }
    (void)sigma;  // the objective is linear
    for (Index v = 0; v < nv; ++v)
      for (int c = 0; c < 3; ++c) val[k++] = 2.0 * lambda[v];
    for (Index e = 0; e < ne; ++e)
      for (int c = 0; c < 3; ++c) val[k++] = lambda[nv + e];
    for (Index f = 0; f < static_cast<Index>(F_.rows()); ++f) {
      const double l = lambda[nv + ne + f] * detScale_[f];
      for (const auto& cy : cyc) {
        const Eigen::Vector3d z = vec(x, F_(f, cy[2]));
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j < 3; ++j) {
            if (i == j) continue;
            const int kk = 3 - i - j;  // the remaining axis
            const double eps = ((j - i + 3) % 3 == 1) ? 1.0 : -1.0;  // eps_{i j kk}
            val[k++] = l * eps * z(kk);
          }
      }
    }
    return true;
  }

  void finalize_solution(Ipopt::SolverReturn, Index, const Number* x, const Number*, const Number*, Index,
                         const Number*, const Number*, Number, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {
    solution.resize(start_.rows(), 3);
    for (Index v = 0; v < static_cast<Index>(start_.rows()); ++v) solution.row(v) = vec(x, v).transpose();
  }

  bool intermediate_callback(Ipopt::AlgorithmMode, Index iter, Number, Number, Number, Number, Number, Number, Number,
                             Number, Index, const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    iterations = iter;
    progress_.report(std::min(1.0, static_cast<double>(iter) / std::max(maxIter_, 1)), "feature map: optimising");
    if (progress_.cancelled()) {
      cancelled = true;
      return false;
    }
    return true;
  }

private:
  static Eigen::Vector3d vec(const Number* x, Index v) { return {x[3 * v], x[3 * v + 1], x[3 * v + 2]}; }

  const MatX3i& F_;
  const std::vector<std::pair<int, int>>& edges_;
  const MatX3d& start_;
  std::vector<double> edgeLo_, edgeHi_, detScale_;
  double detLo_;
  std::vector<std::pair<int, Eigen::Vector3d>> targets_;
  int maxIter_;
  Progress& progress_;
};

} // namespace

FeatureMapResult computeFeatureMap(const MatX3i& FB, const MatX3d& sphereB, const MatX3d& sphereA,
                                   const FeaturePairs& pairs, const FeatureMapOptions& options, Progress& progress) {
  const auto t0 = std::chrono::steady_clock::now();
  FeatureMapResult r;
  r.sphere = sphereB;
  const int nv = static_cast<int>(sphereB.rows());
  auto finish = [&](Status s, const std::string& msg) {
    r.status = s;
    r.message = msg;
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return r;
  };
  if (nv == 0 || FB.rows() == 0) return finish(Status::BadInput, "the feature map needs B's sphere map and faces");
  if (options.epsilonDeg <= 0 || !std::isfinite(options.epsilonDeg))
    return finish(Status::BadInput, "epsilon must be a positive number of degrees");

  // Enabled pairs with valid vertices, and their angles on the input maps.
  std::vector<int> used;
  r.afterDeg.assign(pairs.pairs.size(), std::nan(""));
  for (std::size_t i = 0; i < pairs.pairs.size(); ++i) {
    const FeaturePair& p = pairs.pairs[i];
    if (!p.enabled) continue;
    if (p.a < 0 || p.a >= sphereA.rows() || p.b < 0 || p.b >= nv)
      return finish(Status::BadInput, "pair " + std::to_string(i + 1) + " (" + std::to_string(p.a) + ", " +
                                          std::to_string(p.b) + ") refers to a vertex that does not exist");
    used.push_back(static_cast<int>(i));
  }
  r.pairsUsed = static_cast<int>(used.size());
  auto measure = [&](const MatX3d& S, double& mean, double& mx, bool store) {
    mean = mx = 0;
    for (int i : used) {
      const FeaturePair& p = pairs.pairs[i];
      const double d = angleDeg(sphereA.row(p.a).transpose(), S.row(p.b).transpose());
      mean += d;
      mx = std::max(mx, d);
      if (store) r.afterDeg[i] = d;
    }
    if (!used.empty()) mean /= used.size();
  };
  measure(sphereB, r.meanBeforeDeg, r.maxBeforeDeg, false);
  const SphereCertificate inCert = certifySphereMap(sphereB, FB);
  if (inCert.flipped || inCert.degenerate)
    return finish(Status::BadInput, "B's sphere map is not fold-free (" + std::to_string(inCert.flipped) +
                                        " flipped faces): compute a valid map first");
  if (used.empty()) {
    measure(sphereB, r.meanAfterDeg, r.maxAfterDeg, true);
    r.meanStartDeg = r.meanAfterDeg;
    r.maxStartDeg = r.maxAfterDeg;
    r.converged = true;
    r.minDet = inCert.minDet;
    return finish(Status::Ok, "no enabled pairs: B's map is unchanged");
  }

  // A free first step: the rotation that best carries B's paired points onto A's.
  MatX3d start = sphereB;
  if (options.preRotate) {
    MatX3d from(used.size(), 3), to(used.size(), 3);
    for (std::size_t k = 0; k < used.size(); ++k) {
      from.row(k) = sphereB.row(pairs.pairs[used[k]].b);
      to.row(k) = sphereA.row(pairs.pairs[used[k]].a);
    }
    Eigen::Matrix3d R;
    if (used.size() == 1) {
      R = Eigen::Quaterniond::FromTwoVectors(from.row(0).transpose(), to.row(0).transpose()).toRotationMatrix();
    } else {
      // Rotation about the origin (no translation on the sphere): Kabsch with centres at 0.
      Eigen::Matrix3d S = to.transpose() * from;
      Eigen::JacobiSVD<Eigen::Matrix3d> svd(S, Eigen::ComputeFullU | Eigen::ComputeFullV);
      Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
      if ((svd.matrixU() * svd.matrixV().transpose()).determinant() < 0) D(2, 2) = -1;
      R = svd.matrixU() * D * svd.matrixV().transpose();
    }
    MatX3d rotated = (sphereB * R.transpose()).rowwise().normalized();
    const SphereCertificate c = certifySphereMap(rotated, FB);
    if (!c.flipped && !c.degenerate) start = rotated;
  }
  r.sphere = start;
  measure(start, r.meanStartDeg, r.maxStartDeg, false);

  // Constraint data from B's own map.
  const VertexGraph g = buildVertexGraph(sphereB, FB);
  // A hair inside epsilon, so the renormalised result still honours it after Ipopt's tolerances.
  const double eps = options.epsilonDeg * (1.0 - 1e-4) * M_PI / 180.0;
  std::vector<double> lo(g.edges.size()), hi(g.edges.size());
  for (std::size_t e = 0; e < g.edges.size(); ++e) {
    const double th = angleDeg(sphereB.row(g.edges[e].first).transpose(), sphereB.row(g.edges[e].second).transpose()) * M_PI / 180.0;
    lo[e] = std::cos(std::min(M_PI, th + eps));
    hi[e] = std::cos(std::max(0.0, th - eps));
  }
  // Orientation constraints are scaled by each face's initial det (they span many orders of
  // magnitude on real maps): det[a b c] / det0 >= minDetFraction.
  std::vector<double> detScale(FB.rows());
  for (Eigen::Index f = 0; f < FB.rows(); ++f) {
    const Eigen::Vector3d a = sphereB.row(FB(f, 0)), b = sphereB.row(FB(f, 1)), c = sphereB.row(FB(f, 2));
    detScale[f] = 1.0 / a.dot(b.cross(c));
  }
  std::vector<std::pair<int, Eigen::Vector3d>> targets;
  for (int i : used) targets.emplace_back(pairs.pairs[i].b, sphereA.row(pairs.pairs[i].a).transpose().normalized());

  FeatureMapProblem problem;
  problem.F = &FB;
  problem.edges = &g.edges;
  problem.edgeLo = lo;
  problem.edgeHi = hi;
  problem.detScale = detScale;
  problem.detLo = options.minDetFraction;
  problem.targets = targets;
  r.solver = options.solver;

  MatX3d solution;
  std::string notConverged;
  if (options.solver == FeatureMapSolver::Barrier && !options.derivativeTest) {
    FeatureBarrierSettings bs = options.barrier;
    bs.maxSeconds = options.maxSeconds;
    progress.report(0.0, "feature map: optimising");
    const FeatureBarrierResult br = solveFeatureMapBarrier(problem, start, bs, progress);
    r.iterations = br.newtonSteps;
    if (br.cancelled) {
      r.sphere = sphereB;
      return finish(Status::Cancelled, "cancelled");
    }
    if (!br.feasibleStart) return finish(Status::Failed, "the start of the feature map violates its own constraints");
    r.converged = br.converged;
    if (!r.converged)
      notConverged = br.timedOut ? " (stopped at the time limit before converging)" : " (stopped before converging)";
    solution = br.X;
  } else {
    Ipopt::SmartPtr<FeatureMapNlp> nlp =
        new FeatureMapNlp(FB, g.edges, start, lo, hi, detScale, options.minDetFraction, targets, options.maxIterations, progress);
    Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
    app->Options()->SetIntegerValue("print_level", options.derivativeTest ? 4 : 0);
    app->Options()->SetStringValue("sb", "yes");
    app->Options()->SetIntegerValue("max_iter", options.maxIterations);
    app->Options()->SetNumericValue("tol", options.tolerance);
    app->Options()->SetNumericValue("acceptable_tol", 1e-4);
    if (options.maxSeconds > 0) app->Options()->SetNumericValue("max_cpu_time", options.maxSeconds);  // Ipopt 3.11 has no wall-time limit
    if (options.verbose) app->Options()->SetIntegerValue("print_level", 5);
    app->Options()->SetNumericValue("constr_viol_tol", 1e-9);
    app->Options()->SetStringValue("mu_strategy", "adaptive");
    app->Options()->SetStringValue("hessian_approximation", "exact");
    const std::string derivativeLog =
        (std::filesystem::temp_directory_path() / ("spheremorph-derivative-test-" + std::to_string(::getpid()) + ".txt")).string();
    if (options.derivativeTest) {
      app->Options()->SetStringValue("derivative_test", "second-order");
      app->Options()->SetNumericValue("derivative_test_tol", 1e-4);  // Ipopt's default relative tolerance
      app->Options()->SetStringValue("derivative_test_print_all", "no");
      app->Options()->SetIntegerValue("max_iter", 0);
      app->Options()->SetStringValue("output_file", derivativeLog);
      app->Options()->SetIntegerValue("file_print_level", 4);
    }
    if (app->Initialize() != Ipopt::Solve_Succeeded) return finish(Status::Failed, "Ipopt could not be initialised");
    progress.report(0.0, "feature map: optimising");
    const Ipopt::ApplicationReturnStatus st = app->OptimizeTNLP(nlp);
    r.iterations = nlp->iterations;
    if (nlp->cancelled) {
      r.sphere = sphereB;
      return finish(Status::Cancelled, "cancelled");
    }
    r.converged = st == Ipopt::Solve_Succeeded || st == Ipopt::Solved_To_Acceptable_Level;
    if (options.derivativeTest) {
      app->Jnlst()->FlushBuffer();
      std::ifstream in(derivativeLog);
      std::stringstream text;
      text << in.rdbuf();
      r.derivativeTestPassed = text.str().find("No errors detected by derivative checker") != std::string::npos;
      std::filesystem::remove(derivativeLog);
      r.sphere = start;
      measure(start, r.meanAfterDeg, r.maxAfterDeg, true);
      return finish(Status::Ok, "derivative test run");
    }
    if (!r.converged) notConverged = " (Ipopt stopped before converging, status " + std::to_string(static_cast<int>(st)) + ")";
    solution = nlp->solution;
  }

  MatX3d result = solution.rows() == nv ? MatX3d(solution.rowwise().normalized()) : start;
  const SphereCertificate cert = certifySphereMap(result, FB);
  if (cert.flipped || cert.degenerate || !result.allFinite()) {
    // Never hand on a folded map: keep the (valid) rotated start.
    r.sphere = start;
    const SphereCertificate c0 = certifySphereMap(start, FB);
    r.flipped = c0.flipped;
    r.degenerate = c0.degenerate;
    r.minDet = c0.minDet;
    measure(start, r.meanAfterDeg, r.maxAfterDeg, true);
    return finish(Status::Failed, "the optimised map has " + std::to_string(cert.flipped) + " flipped and " +
                                      std::to_string(cert.degenerate) + " degenerate faces; kept B's rotated map");
  }
  r.sphere = result;
  r.flipped = cert.flipped;
  r.degenerate = cert.degenerate;
  r.minDet = cert.minDet;
  for (std::size_t e = 0; e < g.edges.size(); ++e) {
    const auto [a, b] = g.edges[e];
    const double before = angleDeg(sphereB.row(a).transpose(), sphereB.row(b).transpose());
    const double after = angleDeg(result.row(a).transpose(), result.row(b).transpose());
    r.maxEdgeChangeDeg = std::max(r.maxEdgeChangeDeg, std::abs(after - before));
  }
  measure(result, r.meanAfterDeg, r.maxAfterDeg, true);
  r.objective = featureMapObjective(problem, result);
  for (int i : used)
    if (pairs.pairs[i].origin == PairOrigin::Manual && r.afterDeg[i] > options.reachDeg) r.unreachable.push_back(i);

  std::ostringstream msg;
  msg.precision(3);
  msg << "paired points " << r.meanBeforeDeg << "° -> " << r.meanAfterDeg << "° apart on average (max " << r.maxAfterDeg
      << "°), " << r.iterations << (options.solver == FeatureMapSolver::Ipopt ? " Ipopt iterations" : " barrier Newton steps")
      << notConverged;
  if (!r.unreachable.empty()) {
    msg << "; " << r.unreachable.size() << " manual pair(s) end more than " << options.reachDeg
        << "° apart: epsilon " << options.epsilonDeg
        << "° does not allow enough distortion to bring them closer (raise epsilon, or check the pairs)";
  }
  return finish(Status::Ok, msg.str());
}

} // namespace spheremorph::core

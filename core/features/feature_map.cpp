#include "core/features/feature_map.h"

#include "core/common/ipopt_solve.h"
#include "core/features/alignment.h"
#include "core/features/vertex_graph.h"
#include "core/sphere/certify.h"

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

// The NLP of §3.2.4 over x = (v_0, ..., v_{n-1}) stacked, 3n variables.
class FeatureMapNlp : public IpoptProblem {
public:
  FeatureMapNlp(int nv, const MatX3i& F, const std::vector<std::pair<int, int>>& edges, std::vector<double> edgeLo,
                std::vector<double> edgeHi, std::vector<double> detScale, double detLo,
                std::vector<std::pair<int, Eigen::Vector3d>> targets)
      : nv_(nv), F_(F), edges_(edges), edgeLo_(std::move(edgeLo)), edgeHi_(std::move(edgeHi)),
        detScale_(std::move(detScale)), detLo_(detLo), targets_(std::move(targets)) {}

  void sizes(int& m, int& nnzJ, int& nnzH) const override {
    const int nv = nv_, ne = static_cast<int>(edges_.size()), nf = static_cast<int>(F_.rows());
    m = nv + ne + nf;
    nnzJ = 3 * nv + 6 * ne + 9 * nf;
    nnzH = 3 * nv + 3 * ne + 18 * nf;
  }

  void bounds(double*, double*, double* gl, double* gu) const override {
    const int nv = nv_, ne = static_cast<int>(edges_.size());
    for (int v = 0; v < nv; ++v) gl[v] = gu[v] = 1.0;
    for (int e = 0; e < ne; ++e) {
      gl[nv + e] = edgeLo_[e];
      gu[nv + e] = edgeHi_[e];
    }
    for (int f = 0; f < static_cast<int>(F_.rows()); ++f) {
      gl[nv + ne + f] = detLo_;
      gu[nv + ne + f] = 2e19;
    }
  }

  double objective(const double* x) const override {
    double obj = 0;
    for (const auto& [v, a] : targets_) obj += 1.0 - (a.x() * x[3 * v] + a.y() * x[3 * v + 1] + a.z() * x[3 * v + 2]);
    return obj;
  }

  void gradient(const double*, double* g) const override {
    std::fill(g, g + 3 * nv_, 0.0);
    for (const auto& [v, a] : targets_)
      for (int k = 0; k < 3; ++k) g[3 * v + k] -= a(k);
  }

  void constraints(const double* x, double* g) const override {
    const int nv = nv_, ne = static_cast<int>(edges_.size());
    for (int v = 0; v < nv; ++v) g[v] = vec(x, v).squaredNorm();
    for (int e = 0; e < ne; ++e) g[nv + e] = vec(x, edges_[e].first).dot(vec(x, edges_[e].second));
    for (int f = 0; f < static_cast<int>(F_.rows()); ++f)
      g[nv + ne + f] = detScale_[f] * vec(x, F_(f, 0)).dot(vec(x, F_(f, 1)).cross(vec(x, F_(f, 2))));
  }

  void jacobian(const double* x, int* row, int* col, double* val) const override {
    const int nv = nv_, ne = static_cast<int>(edges_.size());
    int k = 0;
    if (!val) {
      for (int v = 0; v < nv; ++v)
        for (int c = 0; c < 3; ++c, ++k) {
          row[k] = v;
          col[k] = 3 * v + c;
        }
      for (int e = 0; e < ne; ++e)
        for (int end = 0; end < 2; ++end)
          for (int c = 0; c < 3; ++c, ++k) {
            row[k] = nv + e;
            col[k] = 3 * (end ? edges_[e].second : edges_[e].first) + c;
          }
      for (int f = 0; f < static_cast<int>(F_.rows()); ++f)
        for (int corner = 0; corner < 3; ++corner)
          for (int c = 0; c < 3; ++c, ++k) {
            row[k] = nv + ne + f;
            col[k] = 3 * F_(f, corner) + c;
          }
      return;
    }
    for (int v = 0; v < nv; ++v)
      for (int c = 0; c < 3; ++c) val[k++] = 2.0 * x[3 * v + c];
    for (int e = 0; e < ne; ++e) {
      for (int c = 0; c < 3; ++c) val[k++] = x[3 * edges_[e].second + c];
      for (int c = 0; c < 3; ++c) val[k++] = x[3 * edges_[e].first + c];
    }
    for (int f = 0; f < static_cast<int>(F_.rows()); ++f) {
      const Eigen::Vector3d a = vec(x, F_(f, 0)), b = vec(x, F_(f, 1)), c = vec(x, F_(f, 2));
      const double sc = detScale_[f];
      const Eigen::Vector3d da = sc * b.cross(c), db = sc * c.cross(a), dc = sc * a.cross(b);
      for (int i = 0; i < 3; ++i) val[k++] = da(i);
      for (int i = 0; i < 3; ++i) val[k++] = db(i);
      for (int i = 0; i < 3; ++i) val[k++] = dc(i);
    }
  }

  void hessian(const double* x, double sigma, const double* lambda, int* row, int* col, double* val) const override {
    const int nv = nv_, ne = static_cast<int>(edges_.size());
    int k = 0;
    // Lower triangle. Norms: 2λ on the diagonal; edges: λ on the diagonal of the (i, j) block;
    // det[a b c]: block (u, w) of the pair (u, w, z) cyclic has entries eps_ijk z_k (i != j).
    static const int cyc[3][3] = {{0, 1, 2}, {1, 2, 0}, {2, 0, 1}};
    if (!val) {
      for (int v = 0; v < nv; ++v)
        for (int c = 0; c < 3; ++c, ++k) row[k] = col[k] = 3 * v + c;
      for (int e = 0; e < ne; ++e) {
        const int hi = std::max(edges_[e].first, edges_[e].second), lo = std::min(edges_[e].first, edges_[e].second);
        for (int c = 0; c < 3; ++c, ++k) {
          row[k] = 3 * hi + c;
          col[k] = 3 * lo + c;
        }
      }
      for (int f = 0; f < static_cast<int>(F_.rows()); ++f)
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
      return;
    }
    (void)sigma;  // the objective is linear
    for (int v = 0; v < nv; ++v)
      for (int c = 0; c < 3; ++c) val[k++] = 2.0 * lambda[v];
    for (int e = 0; e < ne; ++e)
      for (int c = 0; c < 3; ++c) val[k++] = lambda[nv + e];
    for (int f = 0; f < static_cast<int>(F_.rows()); ++f) {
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
  }

private:
  static Eigen::Vector3d vec(const double* x, int v) { return {x[3 * v], x[3 * v + 1], x[3 * v + 2]}; }

  int nv_;
  const MatX3i& F_;
  const std::vector<std::pair<int, int>>& edges_;
  std::vector<double> edgeLo_, edgeHi_, detScale_;
  double detLo_;
  std::vector<std::pair<int, Eigen::Vector3d>> targets_;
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
  progress.report(0.0, "feature map: optimising");
  if (options.solver == FeatureMapSolver::Barrier && !options.derivativeTest) {
    FeatureBarrierSettings bs = options.barrier;
    bs.maxSeconds = options.maxSeconds;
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
    const FeatureMapNlp nlp(nv, FB, g.edges, lo, hi, detScale, options.minDetFraction, targets);
    IpoptOptions ipopt;
    ipopt.maxIterations = options.derivativeTest ? 0 : options.maxIterations;
    ipopt.tolerance = options.tolerance;
    ipopt.printLevel = options.verbose ? 5 : options.derivativeTest ? 4 : 0;
    ipopt.numbers = {{"acceptable_tol", 1e-4}, {"constr_viol_tol", 1e-9}};
    if (options.maxSeconds > 0) ipopt.numbers.emplace_back("max_cpu_time", options.maxSeconds);  // Ipopt 3.11 has no wall-time limit
    const std::string derivativeLog =
        (std::filesystem::temp_directory_path() / ("spheremorph-derivative-test-" + std::to_string(::getpid()) + ".txt")).string();
    if (options.derivativeTest) {
      ipopt.numbers.emplace_back("derivative_test_tol", 1e-4);  // Ipopt's default relative tolerance
      ipopt.strings = {{"derivative_test", "second-order"},
                       {"derivative_test_print_all", "no"},
                       {"output_file", derivativeLog}};
      ipopt.integers = {{"file_print_level", 4}};
    }
    ipopt.stage = "feature map: optimising";
    ipopt.progressIterations = std::max(options.maxIterations, 1);
    ipopt.progressCap = 1.0;
    ipopt.cancelInEvaluations = false;
    const IpoptSolveResult run =
        solveIpopt(nlp, Eigen::Map<const Eigen::VectorXd>(start.data(), start.size()), ipopt, progress);
    if (!run.initialised) return finish(Status::Failed, "Ipopt could not be initialised");
    r.iterations = run.iterations;
    if (run.cancelled) {
      r.sphere = sphereB;
      return finish(Status::Cancelled, "cancelled");
    }
    r.converged = run.converged;
    if (options.derivativeTest) {
      std::ifstream in(derivativeLog);
      std::stringstream text;
      text << in.rdbuf();
      r.derivativeTestPassed = text.str().find("No errors detected by derivative checker") != std::string::npos;
      std::filesystem::remove(derivativeLog);
      r.sphere = start;
      measure(start, r.meanAfterDeg, r.maxAfterDeg, true);
      return finish(Status::Ok, "derivative test run");
    }
    if (!r.converged) notConverged = " (Ipopt stopped before converging, status " + std::to_string(run.status) + ")";
    if (run.x.size() == start.size()) solution = Eigen::Map<const MatX3d>(run.x.data(), nv, 3);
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

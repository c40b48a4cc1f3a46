#include "core/sphere/initial_maps.h"

#include "core/mesh/connectivity.h"
#include "core/sphere/sphere_geometry.h"

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include <cmath>
#include <sstream>

namespace spheremorph::core {

namespace {

// The two vertices farthest apart, by repeated farthest-point sweeps (exact diameters cost
// O(#V²); four sweeps find it or a pair within a few per cent on the sample meshes).
std::pair<int, int> farthestPair(const MatX3d& V) {
  int a = 0, b = 0;
  double best = -1;
  int from = 0;
  for (int round = 0; round < 4; ++round) {
    Eigen::Index far = 0;
    const double d = (V.rowwise() - V.row(from)).rowwise().squaredNorm().maxCoeff(&far);
    if (d > best) {
      best = d;
      a = from;
      b = static_cast<int>(far);
    }
    from = static_cast<int>(far);
  }
  return {a, b};
}

using SpMat = Eigen::SparseMatrix<double>;

bool solveSpd(const SpMat& A, const Eigen::VectorXd& b, Eigen::VectorXd& x) {
  Eigen::SimplicialLDLT<SpMat> solver(A);
  if (solver.info() != Eigen::Success) return false;
  x = solver.solve(b);
  return solver.info() == Eigen::Success && x.allFinite();
}

// Latitude and longitude for one choice of the side of the cut path that receives the 2π jump.
bool thermalAngles(const Connectivity& conn, const MatX3d& V, int north, int south, bool westIsCcw,
                   Eigen::VectorXd& theta, Eigen::VectorXd& phi) {
  const int nV = static_cast<int>(V.rows());
  std::vector<int> unknown(nV, -1);
  int n = 0;
  for (int v = 0; v < nV; ++v)
    if (v != north && v != south) unknown[v] = n++;
  std::vector<std::vector<int>> rings(nV);
  for (int v = 0; v < nV; ++v) rings[v] = conn.oneRing(v);

  // Algorithm 1: a_vv = #neighbours, a_vw = -1 for non-pole neighbours, b_v = π per south neighbour.
  std::vector<Eigen::Triplet<double>> t;
  Eigen::VectorXd b = Eigen::VectorXd::Zero(n);
  for (int v = 0; v < nV; ++v) {
    if (unknown[v] < 0) continue;
    t.emplace_back(unknown[v], unknown[v], static_cast<double>(rings[v].size()));
    for (int w : rings[v]) {
      if (unknown[w] >= 0) t.emplace_back(unknown[v], unknown[w], -1.0);
      else if (w == south) b[unknown[v]] += M_PI;
    }
  }
  if (n == 0) return false;  // nothing between the poles
  SpMat A(n, n);
  A.setFromTriplets(t.begin(), t.end());
  Eigen::VectorXd th;
  if (!solveSpd(A, b, th)) return false;
  theta.resize(nV);
  for (int v = 0; v < nV; ++v) theta[v] = v == north ? 0.0 : v == south ? M_PI : th[unknown[v]];

  // Algorithm 2: poles leave the system (their neighbours lose one from the diagonal), one entry
  // pins the free constant, and the steepest-ascent path from pole to pole carries the 2π jump.
  t.clear();
  for (int v = 0; v < nV; ++v) {
    if (unknown[v] < 0) continue;
    int diag = 0;
    for (int w : rings[v])
      if (unknown[w] >= 0) {
        ++diag;
        t.emplace_back(unknown[v], unknown[w], -1.0);
      }
    t.emplace_back(unknown[v], unknown[v], diag + (unknown[v] == 0 ? 2.0 : 0.0));
  }
  SpMat B(n, n);
  B.setFromTriplets(t.begin(), t.end());
  std::vector<int> path;
  std::vector<char> onPath(nV, 0);
  int here = -1;
  double best = -1;
  for (int w : rings[north])
    if (w != south && theta[w] > best) {
      best = theta[w];
      here = w;
    }
  if (here < 0) return false;
  path.push_back(north);
  while (here != south && static_cast<int>(path.size()) <= nV) {
    path.push_back(here);
    onPath[here] = 1;
    int next = -1;
    double m = -1;
    for (int w : rings[here])
      if (theta[w] > m) {
        m = theta[w];
        next = w;
      }
    if (next < 0 || theta[next] <= theta[here]) return false;  // no ascent: not harmonic enough
    here = next;
  }
  if (here != south) return false;
  path.push_back(south);
  onPath[north] = onPath[south] = 1;
  Eigen::VectorXd c = Eigen::VectorXd::Zero(n);
  for (std::size_t i = 1; i + 1 < path.size(); ++i) {
    const int v = path[i], prev = path[i - 1], next = path[i + 1];
    const auto& ring = rings[v];
    const int m = static_cast<int>(ring.size());
    const int ip = static_cast<int>(std::find(ring.begin(), ring.end(), prev) - ring.begin());
    const int in = static_cast<int>(std::find(ring.begin(), ring.end(), next) - ring.begin());
    const int step = westIsCcw ? 1 : m - 1;
    for (int j = (ip + step) % m; j != in; j = (j + step) % m) {
      const int w = ring[j];
      if (onPath[w]) continue;
      c[unknown[w]] += 2 * M_PI;
      c[unknown[v]] -= 2 * M_PI;
    }
  }
  Eigen::VectorXd ph;
  if (!solveSpd(B, c, ph)) return false;
  phi = Eigen::VectorXd::Zero(nV);
  for (int v = 0; v < nV; ++v)
    if (unknown[v] >= 0) phi[v] = ph[unknown[v]];
  return true;
}

MatX3d anglesToSphere(const Eigen::VectorXd& theta, const Eigen::VectorXd& phi) {
  MatX3d X(theta.size(), 3);
  for (Eigen::Index v = 0; v < theta.size(); ++v)
    X.row(v) << std::sin(theta[v]) * std::cos(phi[v]), std::sin(theta[v]) * std::sin(phi[v]), std::cos(theta[v]);
  return X;
}

int countNegative(const MatX3d& X, const MatX3i& F) {
  int neg = 0;
  for (int f = 0; f < F.rows(); ++f)
    if (tripleProduct(rowOf(X, F(f, 0)), rowOf(X, F(f, 1)), rowOf(X, F(f, 2))) <= 0) ++neg;
  return neg;
}

} // namespace

InitialMap thermalInitialMap(const MatX3i& F, const MatX3d& V, int maxIterations, Progress& progress) {
  InitialMap m;
  const int nV = static_cast<int>(V.rows());
  const Connectivity conn = buildConnectivity(F, nV);
  const auto [north, south] = farthestPair(V);
  Eigen::VectorXd theta, phi;
  MatX3d X;
  int negative = -1;
  for (bool west : {true, false}) {
    if (!thermalAngles(conn, V, north, south, west, theta, phi)) continue;
    MatX3d Y = anglesToSphere(theta, phi);
    const int neg = countNegative(Y, F);
    if (negative < 0 || neg < negative) {
      negative = neg;
      X = std::move(Y);
    }
    if (2 * neg < F.rows()) break;
  }
  progress.report(0.5, "thermal map");
  if (negative < 0) {
    m.message = "the thermal latitude/longitude systems could not be solved";
    return m;
  }
  if (negative == 0) {
    m = laplaceSmoothing(F, std::move(X), 0, progress);  // only the fold / degeneracy checks
    return m;
  }
  // Folds: try to unfold them with the thesis's smoothing, then report.
  InitialMap s = laplaceSmoothing(F, std::move(X), maxIterations, progress);
  if (!s.ok && !s.cancelled) {
    std::ostringstream os;
    os << "the thermal map had " << negative << " folded triangles and smoothing did not repair it: " << s.message;
    s.message = os.str();
  }
  return s;
}

} // namespace spheremorph::core

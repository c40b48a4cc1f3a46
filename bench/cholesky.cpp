// Benchmark of the sparse Cholesky factorisations (issue 15 item 4): our multifrontal
// core/common/supernodal_cholesky against CHOLMOD's supernodal LLᵀ (Eigen's CholmodSupernodalLLT,
// Debian libsuitesparse-dev) and Eigen's SimplicialLDLT, on the systems Spheremorph solves:
//  - "path": the pinned graph Laplacian of the morph path's Poisson solves (one unknown per vertex);
//  - "map": the 2 x 2-block pattern of the feature and low-distortion maps' Newton steps (two
//    tangent unknowns per vertex, coupled; values: Laplacian ⊗ [1 0.1; 0.1 1] plus a diagonal
//    shift, SPD like theirs).
// Ours runs with both fill orderings: approximate minimum degree ("amd") and METIS nested
// dissection ("nd").
// For each mesh and system: analysis once, then the median of 5 factorisations and of 5 solves,
// and the relative residual |Ax − b| / |b|. Usage: bench_cholesky [--threads N] [MESH ...]
#include "core/common/supernodal_cholesky.h"
#include "core/io/load_mesh.h"

#include <Eigen/CholmodSupport>
#include <Eigen/SparseCholesky>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

using namespace spheremorph::core;
using SpMat = Eigen::SparseMatrix<double>;
using Clock = std::chrono::steady_clock;

namespace {

double seconds(const std::function<void()>& f) {
  const auto t0 = Clock::now();
  f();
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

double median5(const std::function<void()>& f) {
  std::vector<double> t;
  for (int i = 0; i < 5; ++i) t.push_back(seconds(f));
  std::sort(t.begin(), t.end());
  return t[2];
}

// The full symmetric matrix of a system with `block` unknowns per vertex (vertex 0 pinned when
// pin): the graph Laplacian of F, each entry times the block×block matrix with 1 on its diagonal
// and 0.1 elsewhere, plus shift on the diagonal.
SpMat systemMatrix(const MatX3i& F, int nV, int block, bool pin, double shift) {
  std::vector<Eigen::Triplet<double>> trip;
  const int off = pin ? 1 : 0;
  auto add = [&](int i, int j, double v) {
    if (i < off || j < off) return;
    for (int b = 0; b < block; ++b)
      for (int c = 0; c < block; ++c) trip.emplace_back(block * (i - off) + b, block * (j - off) + c, b == c ? v : 0.1 * v);
  };
  for (Eigen::Index f = 0; f < F.rows(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int i = F(f, k), j = F(f, (k + 1) % 3);
      add(i, i, 1.0);
      add(j, j, 1.0);
      add(i, j, -1.0);
      add(j, i, -1.0);
    }
  const int n = block * (nV - off);
  for (int i = 0; i < n; ++i) trip.emplace_back(i, i, shift);
  SpMat A(n, n);
  A.setFromTriplets(trip.begin(), trip.end());
  A.makeCompressed();
  return A;
}

void run(const std::string& mesh, const std::string& system, const SpMat& A, int threads) {
  const SpMat lower = A.triangularView<Eigen::Lower>();
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(A.rows(), -1.0, 1.0);
  auto residual = [&](const Eigen::VectorXd& x) { return (A * x - b).norm() / b.norm(); };
  auto row = [&](const char* solver, double analyse, double factor, double solve, double res) {
    std::printf("%-10s %-5s %8lld %-22s %9.3f %9.3f %9.4f %9.1e\n", mesh.c_str(), system.c_str(),
                static_cast<long long>(A.rows()), solver, analyse, factor, solve, res);
  };
  // Analysis once, then the median of 5 factorisations and of 5 solves, for any of them.
  auto measure = [&](const std::string& solver, auto& c, auto&& analyse, auto&& factorize) {
    const double a = seconds([&] { analyse(c); });
    const double f = median5([&] { factorize(c); });
    Eigen::VectorXd x;
    const double s = median5([&] { x = c.solve(b); });
    row(solver.c_str(), a, f, s, residual(x));
  };
  auto analyse = [&](auto& c) { c.analyzePattern(lower); };
  auto factorize = [&](auto& c) { c.factorize(lower); };
  for (FillOrdering ordering : {FillOrdering::MinimumDegree, FillOrdering::NestedDissection}) {
    SupernodalCholesky ours;
    const std::string name = std::string(ordering == FillOrdering::NestedDissection ? "ours nd" : "ours amd") + " x" +
                             std::to_string(threads);
    measure(name, ours, [&](auto& c) { c.analyzePattern(lower, nullProgress(), ordering); },
            [&](auto& c) { c.factorize(lower, threads); });
    std::printf("%-10s %-5s %8s   (factor entries %lld, %d supernodes)\n", "", "", "",
                static_cast<long long>(ours.factorEntries()), ours.supernodeCount());
  }
  Eigen::CholmodSupernodalLLT<SpMat, Eigen::Lower> cholmod;
  measure("cholmod supernodal", cholmod, analyse, factorize);
  Eigen::SimplicialLDLT<SpMat, Eigen::Lower> simplicial;
  measure("eigen simplicial ldlt", simplicial, analyse, factorize);
  std::fflush(stdout);
}

} // namespace

int main(int argc, char** argv) {
  int threads = 2;
  std::vector<std::string> meshes;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--threads" && i + 1 < argc) threads = std::stoi(argv[++i]);
    else meshes.push_back(a);
  }
  if (meshes.empty()) meshes = {"camel", "armadillo", "bunny00"};
  std::printf("%-10s %-5s %8s %-22s %9s %9s %9s %9s\n", "mesh", "sys", "n", "solver", "analyse_s", "factor_s",
              "solve_s", "residual");
  for (const auto& m : meshes) {
    const std::string path = m.find('/') == std::string::npos ? std::string(SPHEREMORPH_DATA_DIR) + "/" + m + ".off" : m;
    const Mesh mesh = loadMesh(path).mesh;
    run(m, "path", systemMatrix(mesh.F, mesh.vertexCount(), 1, true, 0.0), threads);
    run(m, "map", systemMatrix(mesh.F, mesh.vertexCount(), 2, false, 1e-3), threads);
  }
  return 0;
}

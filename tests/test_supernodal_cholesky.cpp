// The supernodal Cholesky factorisation against Eigen's simplicial one: same solutions on grid and
// mesh matrices, indefinite matrices refused, the pattern reused with new values.
#include "core/common/supernodal_cholesky.h"
#include "support/test_support.h"

#include <Eigen/SparseCholesky>

#include <QtTest>

#include <random>

using namespace spheremorph;
using namespace spheremorph::core;

namespace {

using SpMat = Eigen::SparseMatrix<double>;

// Lower triangle of a matrix with 2 unknowns per node and a random symmetric 2x2 block per node and
// per edge; the diagonal blocks are `diagonal` plus the row's absolute sum (strictly diagonally
// dominant, hence positive definite, when diagonal > 0).
SpMat blockMatrix(int nodes, const std::vector<std::pair<int, int>>& edges, double diagonal, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<Eigen::Triplet<double>> t;
  std::vector<double> rowSum(2 * nodes, 0.0);
  for (const auto& [a, b] : edges)
    for (int r = 0; r < 2; ++r)
      for (int c = 0; c < 2; ++c) {
        const double v = u(rng);
        const int i = 2 * std::max(a, b) + r, j = 2 * std::min(a, b) + c;
        t.emplace_back(i, j, v);
        rowSum[i] += std::abs(v);
        rowSum[j] += std::abs(v);
      }
  for (int v = 0; v < nodes; ++v) {
    const double off = 0.5 * u(rng);
    t.emplace_back(2 * v + 1, 2 * v, off);
    rowSum[2 * v] += std::abs(off);
    rowSum[2 * v + 1] += std::abs(off);
  }
  for (int i = 0; i < 2 * nodes; ++i) t.emplace_back(i, i, rowSum[i] + diagonal);
  SpMat A(2 * nodes, 2 * nodes);
  A.setFromTriplets(t.begin(), t.end());
  A.makeCompressed();
  return A;
}

// The edges of a w x h grid graph.
std::vector<std::pair<int, int>> gridEdges(int w, int h) {
  std::vector<std::pair<int, int>> e;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      if (x + 1 < w) e.emplace_back(y * w + x, y * w + x + 1);
      if (y + 1 < h) e.emplace_back(y * w + x, (y + 1) * w + x);
    }
  return e;
}

// The undirected edges of a mesh.
std::vector<std::pair<int, int>> meshEdges(const Mesh& m) {
  std::vector<std::pair<int, int>> e;
  for (Eigen::Index f = 0; f < m.F.rows(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int a = m.F(f, k), b = m.F(f, (k + 1) % 3);
      if (a < b) e.emplace_back(a, b);
    }
  return e;
}

// Relative residual of x as a solution of A x = b (A given by its lower triangle).
double residual(const SpMat& lower, const Eigen::VectorXd& x, const Eigen::VectorXd& b) {
  const Eigen::VectorXd Ax = lower.selfadjointView<Eigen::Lower>() * x;
  return (Ax - b).norm() / b.norm();
}

// Factorises with both solvers (ours in either order) and compares the solutions of one
// right-hand side.
void compareWithSimplicial(const SpMat& A, const char* what) {
  for (FillOrdering ordering : {FillOrdering::MinimumDegree, FillOrdering::NestedDissection}) {
  SupernodalCholesky chol;
  QVERIFY(chol.analyzePattern(A, nullProgress(), ordering));
  QVERIFY2(chol.factorize(A), what);
  Eigen::SimplicialLLT<SpMat, Eigen::Lower> ref(A);
  QCOMPARE(ref.info(), Eigen::Success);
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(A.rows(), -1.0, 2.0);
  const Eigen::VectorXd x = chol.solve(b), xr = ref.solve(b);
  qInfo("%s, %s: n %d, %d supernodes, %lld factor entries, residual %.2e, difference to simplicial %.2e", what,
        ordering == FillOrdering::MinimumDegree ? "minimum degree" : "nested dissection", static_cast<int>(A.rows()), chol.supernodeCount(), static_cast<long long>(chol.factorEntries()),
        residual(A, x, b), (x - xr).norm() / xr.norm());
  QVERIFY(residual(A, x, b) < 1e-12);
  QVERIFY((x - xr).norm() < 1e-10 * xr.norm());
  // Independent subtrees on several threads give the very same factor.
  for (int threads : {2, 3}) {
    QVERIFY(chol.factorize(A, threads));
    QCOMPARE((chol.solve(b) - x).cwiseAbs().maxCoeff(), 0.0);
  }
  }
}

} // namespace

class TestSupernodalCholesky : public QObject {
  Q_OBJECT

private slots:
  void solvesLikeSimplicialOnGrids() {
    compareWithSimplicial(blockMatrix(1, {}, 1.0, 1), "one node");
    compareWithSimplicial(blockMatrix(7, {}, 1.0, 2), "no edges");
    compareWithSimplicial(blockMatrix(60 * 40, gridEdges(60, 40), 1e-3, 3), "grid 60x40");
  }

  void solvesLikeSimplicialOnMeshes() {
    // The pattern of the feature map's Hessian: a 2x2 block per vertex and per edge of a real mesh.
    const Mesh cow = test::loadSample("cow.off");
    compareWithSimplicial(blockMatrix(static_cast<int>(cow.V.rows()), meshEdges(cow), 1e-6, 4), "cow");
  }

  // A matrix of whole 2 x 2 blocks is ordered by its blocks, whether stored in both triangles (the
  // sphere map's Newton systems) or in the lower one (the maps' Newton systems, whose diagonal
  // blocks then lose their upper entry): both storages get the same order, hence the same factor
  // size, with about the fill of the scalar order of the same matrix.
  void blockMatricesAreOrderedByBlocks() {
    const Mesh cow = test::loadSample("cow.off");
    const SpMat lower = blockMatrix(static_cast<int>(cow.V.rows()), meshEdges(cow), 1e-6, 4);
    SpMat full = SpMat(lower.selfadjointView<Eigen::Lower>());
    full.makeCompressed();
    compareWithSimplicial(full, "cow, both triangles");
    // The same pattern with one diagonal block's off-diagonal entry left out: no longer whole
    // blocks, so ordered as a scalar matrix.
    SpMat scalarLower = lower;
    scalarLower.coeffRef(1, 0) = 0.0;
    scalarLower.prune(0.0, 0.0);
    scalarLower.makeCompressed();
    QVERIFY(scalarLower.nonZeros() == lower.nonZeros() - 1);
    for (FillOrdering ordering : {FillOrdering::MinimumDegree, FillOrdering::NestedDissection}) {
      SupernodalCholesky fromLower, fromFull, scalar;
      QVERIFY(fromLower.analyzePattern(lower, nullProgress(), ordering));
      QVERIFY(fromFull.analyzePattern(full, nullProgress(), ordering));
      QVERIFY(scalar.analyzePattern(scalarLower, nullProgress(), ordering));
      qInfo("factor entries: block order %lld (lower), %lld (both triangles), scalar order %lld",
            static_cast<long long>(fromLower.factorEntries()), static_cast<long long>(fromFull.factorEntries()),
            static_cast<long long>(scalar.factorEntries()));
      QCOMPARE(fromLower.factorEntries(), fromFull.factorEntries());
      QCOMPARE(fromLower.supernodeCount(), fromFull.supernodeCount());
      QVERIFY(fromLower.factorEntries() < 1.25 * static_cast<double>(scalar.factorEntries()));
    }
  }

  // A cancel stops the analysis; the object then refuses to factorise until analysed again.
  void cancelledAnalysisCannotFactorise() {
    const SpMat A = blockMatrix(30 * 30, gridEdges(30, 30), 1.0, 8);
    FlagProgress stop;
    stop.cancel();
    SupernodalCholesky chol;
    QVERIFY(!chol.analyzePattern(A, stop));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, chol.factorize(A));
    QVERIFY(chol.analyzePattern(A));
    QVERIFY(chol.factorize(A));
  }

  void refusesIndefiniteMatricesAndReusesThePattern() {
    const SpMat spd = blockMatrix(30 * 30, gridEdges(30, 30), 1.0, 5);
    SpMat indefinite = spd;
    // A negative pivot late in the order: the matrix minus a multiple of one unit vector.
    indefinite.coeffRef(900, 900) = -1.0;
    SupernodalCholesky chol;
    chol.analyzePattern(spd);
    QVERIFY(!chol.factorize(indefinite));
    QVERIFY(!chol.factorize(indefinite, 2));
    Eigen::SimplicialLLT<SpMat, Eigen::Lower> ref(indefinite);
    QVERIFY(ref.info() != Eigen::Success);
    // The same pattern factorises again once the values are positive definite.
    QVERIFY(chol.factorize(spd));
    const Eigen::VectorXd b = Eigen::VectorXd::Ones(spd.rows());
    QVERIFY(residual(spd, chol.solve(b), b) < 1e-12);
    // New values in the same pattern give the new solution.
    SpMat scaled = spd * 3.0;
    QVERIFY(chol.factorize(scaled));
    QVERIFY(residual(scaled, chol.solve(b), b) < 1e-12);
  }

  void explicitZerosAndUpperEntriesAreHandled() {
    // Stored zeros stay in the pattern (values arrive later); entries above the diagonal are ignored.
    SpMat A = blockMatrix(20 * 20, gridEdges(20, 20), 1.0, 6);
    SpMat withZero = A;
    withZero.coeffRef(5, 3) = 0.0;
    SupernodalCholesky chol;
    chol.analyzePattern(withZero);
    QVERIFY(chol.factorize(withZero));
    const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(A.rows(), 0.5, 1.5);
    QVERIFY(residual(withZero, chol.solve(b), b) < 1e-12);
    SpMat full = SpMat(A.selfadjointView<Eigen::Lower>());
    full.makeCompressed();
    SupernodalCholesky fromFull;
    fromFull.analyzePattern(full);
    QVERIFY(fromFull.factorize(full));
    QVERIFY(residual(A, fromFull.solve(b), b) < 1e-12);
  }

  void emptyMatrixIsTrivial() {
    SpMat empty(0, 0);
    empty.makeCompressed();
    SupernodalCholesky chol;
    chol.analyzePattern(empty);
    QVERIFY(chol.factorize(empty));
    QVERIFY(chol.factorize(empty, 2));
    QCOMPARE(chol.solve(Eigen::VectorXd()).size(), Eigen::Index(0));
    QCOMPARE(chol.supernodeCount(), 0);
  }

  void rejectsAnotherPattern() {
    SupernodalCholesky chol;
    chol.analyzePattern(blockMatrix(10, gridEdges(5, 2), 1.0, 7));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, chol.factorize(blockMatrix(12, gridEdges(6, 2), 1.0, 7)));
    QVERIFY(chol.factorize(blockMatrix(10, gridEdges(5, 2), 1.0, 7)));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, (void)chol.solve(Eigen::VectorXd::Ones(7)));
    SpMat notCompressed = blockMatrix(10, gridEdges(5, 2), 1.0, 7);
    notCompressed.coeffRef(0, 0) += 1;
    notCompressed.reserve(Eigen::VectorXi::Constant(notCompressed.cols(), 2));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, chol.analyzePattern(notCompressed));
  }
};

QTEST_APPLESS_MAIN(TestSupernodalCholesky)
#include "test_supernodal_cholesky.moc"

#pragma once
// A supernodal sparse Cholesky factorisation for solvers that factorise one sparsity pattern many
// times (the Newton steps of the feature-constrained map). Multifrontal: the columns are ordered by
// approximate minimum degree or nested dissection, grouped into relaxed supernodes, and each
// supernode is factorised as a dense block with Eigen's blocked kernels, which run several times
// faster than the column-by-column updates of Eigen's simplicial factorisations on the same fill.
// Kept rather than CHOLMOD because it is faster where it counts, the repeated factorisation
// (bench_cholesky, 2026-12-17, 2 threads, median of 5; seconds for analysis / factorisation):
//   bunny00, 2 x 2-block map system (n = 75,412): ours 0.22 / 0.022, CHOLMOD supernodal LLᵀ (Eigen's
//   CholmodSupernodalLLT over OpenBLAS, 1 or 2 BLAS threads alike) 0.05 / 0.19, Eigen
//   SimplicialLDLT 0.05 / 0.075; path Laplacian (n = 37,705): 0.06 / 0.011, 0.03 / 0.10, 0.03 / 0.036;
//   armadillo and camel in the same ratios. Solves take the same time in all three (8 ms on
//   the map system). Since 2026-12-21 our analysis no longer lists L's rows column by column and
//   orders block systems by their blocks: bunny00's map system 0.205 -> 0.057 s, its path
//   Laplacian 0.059 -> 0.030 s (CHOLMOD 0.046 and 0.025 s in the same run).
#include "core/common/progress.h"

#include <Eigen/SparseCore>

#include <cstdint>
#include <vector>

namespace spheremorph::core {

// How analyzePattern() orders the columns to limit the fill. Nested dissection (METIS) costs
// more to compute and pays where one analysis serves many factorisations: on the 2 x 2-block
// Newton systems of homer and man refined to 630k / 560k faces it cut L's entries 91M -> 65M and
// 58M -> 50M, a factorisation 5.8 s -> 1.9 s and 2.7 s -> 1.0 s, for 2.2 and 1.8 s more analysis
// (2026-12-22, 2 threads, the coupled block system bench_cholesky builds; docs/benchmarks.md).
// For one factorisation of a path Laplacian of 4.5M vertices minimum degree wins: 13 + 20 s
// against 55 + 8 s.
enum class FillOrdering { MinimumDegree, NestedDissection };

// Factorises symmetric positive definite matrices given by their lower triangle (n x n, compressed
// column storage). analyzePattern() once, then factorize() for each new set of values.
class SupernodalCholesky {
public:
  using SpMat = Eigen::SparseMatrix<double>;

  // Orders the columns, finds the supernodes and their row patterns for the pattern of `lower`
  // (only its lower triangle is read; the matrix must be compressed). The column counts come from
  // the rows' subtrees of the elimination tree and the rows from the supernodal tree, so the rows
  // of L are never listed column by column. Polls `progress` between its parts: false when
  // cancelled, and the object cannot factorise until analysed again.
  bool analyzePattern(const SpMat& lower, const Progress& progress = nullProgress(),
                      FillOrdering ordering = FillOrdering::MinimumDegree);

  // Factorises `lower`, which must have the analysed pattern. False when a pivot is not positive
  // (the matrix is not numerically positive definite); the previous factor is then unusable.
  // Independent subtrees run on up to `threads` threads; the factor does not depend on how many.
  bool factorize(const SpMat& lower, int threads = 1);

  // Solves A x = b with the last successful factorisation. b: n entries (else std::invalid_argument).
  [[nodiscard]] Eigen::VectorXd solve(const Eigen::VectorXd& b) const;

  // Entries stored in the factor L (the explicit zeros of relaxed supernodes included).
  [[nodiscard]] std::int64_t factorEntries() const { return factorSize_; }

  // Number of supernodes.
  [[nodiscard]] int supernodeCount() const { return static_cast<int>(first_.size()) - 1; }

private:
  // The rows of every supernode (rows_, offset_) from the strict lower pattern by column
  // (columnStart, rowIndex, in the factor's order) and the column counts; false when a supernode's
  // rows below do not number its last column's count (a broken analysis).
  bool supernodeRows(const std::vector<int>& columnStart, const std::vector<int>& rowIndex, const std::vector<int>& count);
  // Where the rows below each supernode lie in its parent's rows (relative_).
  void relativeRows(int n);
  // Where each stored entry of A's lower triangle goes in values_ (target_).
  void entryTargets(const SpMat& A, const std::vector<int>& supernodeOf);
  // Assembles supernode s from A's entries and its children's updates, factorises its columns and
  // leaves its own update; false when a pivot is not positive.
  bool factorizeSupernode(int s);

  int n_ = 0;
  std::vector<int> newIndex_;            // n: position of each original column in the factor's order
  std::vector<int> first_;               // #S + 1: first column of each supernode (then n)
  std::vector<std::vector<int>> rows_;   // #S: row pattern (own columns first, then the rows below)
  std::vector<std::int64_t> offset_;     // #S: start of each supernode's dense rows x cols block in values_
  std::vector<int> parent_;              // #S: supernode receiving the update (-1: a root)
  std::vector<std::vector<int>> children_;   // #S: supernodes whose updates it receives
  std::vector<std::vector<int>> relative_;   // #S: position in the parent's rows of each row below
  std::vector<std::int64_t> target_;     // nnz of the lower triangle: where each entry goes in values_
  std::vector<double> values_;           // the dense supernode blocks of L, column-major
  std::int64_t factorSize_ = 0;          // entries of values_ (allocated by factorize())
  std::vector<std::vector<double>> update_;  // #S: the pending update (Schur complement) of each supernode
};

} // namespace spheremorph::core

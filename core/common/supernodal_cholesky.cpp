#include "core/common/supernodal_cholesky.h"

#include <Eigen/Cholesky>
#include <Eigen/OrderingMethods>
#include <metis.h>

#include <algorithm>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <stdexcept>
#include <system_error>
#include <thread>

namespace spheremorph::core {

namespace {

using Lists = std::vector<std::vector<int>>;

// A pattern in compressed form: the entries of list j are index[start[j] .. start[j + 1]).
struct Compressed {
  std::vector<int> start, index;
  [[nodiscard]] const int* begin(int j) const { return index.data() + start[j]; }
  [[nodiscard]] const int* end(int j) const { return index.data() + start[j + 1]; }
};

// The values value[e] gathered into lists by key[e] (0 <= key < n), in their given order.
Compressed gather(int n, const std::vector<int>& key, const std::vector<int>& value) {
  Compressed c;
  c.start.assign(n + 1, 0);
  for (int k : key) ++c.start[k + 1];
  for (int j = 0; j < n; ++j) c.start[j + 1] += c.start[j];
  c.index.resize(value.size());
  std::vector<int> fill(c.start.begin(), c.start.end() - 1);
  for (std::size_t e = 0; e < key.size(); ++e) c.index[fill[key[e]]++] = value[e];
  return c;
}

// The strictly lower pattern of P A Pᵀ by column (for each new column j, the rows i > j) and by
// row (for each new row i, the columns j < i), unsorted. newIndex: the new position of each original
// index. Each unordered pair is read once, from A's lower triangle.
struct LowerPattern {
  Compressed byColumn, byRow;
};

LowerPattern permutedLower(const Eigen::SparseMatrix<double>& A, const std::vector<int>& newIndex) {
  std::vector<int> col, row;
  for (int j = 0; j < A.outerSize(); ++j)
    for (Eigen::SparseMatrix<double>::InnerIterator it(A, j); it; ++it) {
      if (it.row() <= j) continue;
      const int a = newIndex[it.row()], b = newIndex[j];
      col.push_back(std::min(a, b));
      row.push_back(std::max(a, b));
    }
  const int n = static_cast<int>(A.cols());
  return {gather(n, col, row), gather(n, row, col)};
}

// Whether column `col` of A (entries from..to) holds exactly rows 2r and 2r + 1 of each block row r
// in `blocks` (sorted), less the upper part of the diagonal block where A is a lower triangle.
bool holdsWholeBlocks(const int* inner, int from, int to, int col, const std::vector<int>& blocks) {
  int k = from;
  for (int r : blocks)
    for (int i = 2 * r; i < 2 * r + 2; ++i) {
      if (k < to && inner[k] == i) ++k;
      else if (!(i < col && r == col / 2)) return false;
    }
  return k == to;
}

// The pattern of the 2 x 2 blocks of A when every column pair (2v, 2v + 1) holds whole blocks
// (rows 2i and 2i + 1 together in both columns; in a lower triangle the diagonal block's lower
// part): the systems of tangent-plane unknowns. Empty otherwise.
Eigen::SparseMatrix<double> blockPattern(const Eigen::SparseMatrix<double>& A) {
  const int n = static_cast<int>(A.cols());
  if (n < 2 || n % 2) return {};
  const int* outer = A.outerIndexPtr();
  const int* inner = A.innerIndexPtr();
  std::vector<int> start{0}, index, blocks;
  for (int v = 0; v < n / 2; ++v) {
    const int a = outer[2 * v], b = outer[2 * v + 1], e = outer[2 * v + 2];
    blocks.clear();
    for (int k = a; k < e; ++k) blocks.push_back(inner[k] / 2);
    std::sort(blocks.begin(), blocks.end());
    blocks.erase(std::unique(blocks.begin(), blocks.end()), blocks.end());
    if (!holdsWholeBlocks(inner, a, b, 2 * v, blocks) || !holdsWholeBlocks(inner, b, e, 2 * v + 1, blocks)) return {};
    index.insert(index.end(), blocks.begin(), blocks.end());
    start.push_back(static_cast<int>(index.size()));
  }
  std::vector<double> ones(index.size(), 1.0);
  Eigen::SparseMatrix<double> B(n / 2, n / 2);
  B = Eigen::Map<const Eigen::SparseMatrix<double>>(n / 2, n / 2, static_cast<Eigen::Index>(index.size()), start.data(),
                                                     index.data(), ones.data());
  return B;
}

// METIS nested dissection of the symmetric pattern of P (P + Pᵀ, diagonal dropped): the old index
// of each new position, or empty when METIS fails. The seed is fixed: the same pattern always
// gets the same order.
std::vector<int> nestedDissection(const Eigen::SparseMatrix<double>& P) {
  const int n = static_cast<int>(P.cols());
  const Eigen::SparseMatrix<double> S = P + Eigen::SparseMatrix<double>(P.transpose());  // each edge once per column
  std::vector<idx_t> xadj{0}, adjncy;
  adjncy.reserve(static_cast<std::size_t>(S.nonZeros()));
  for (int j = 0; j < n; ++j) {
    for (Eigen::SparseMatrix<double>::InnerIterator it(S, j); it; ++it)
      if (it.row() != j) adjncy.push_back(static_cast<idx_t>(it.row()));
    xadj.push_back(static_cast<idx_t>(adjncy.size()));
  }
  idx_t nv = n;
  idx_t options[METIS_NOPTIONS];
  METIS_SetDefaultOptions(options);
  options[METIS_OPTION_SEED] = 1;
  std::vector<idx_t> perm(n), iperm(n);
  if (n == 0 || METIS_NodeND(&nv, xadj.data(), adjncy.data(), nullptr, options, perm.data(), iperm.data()) != METIS_OK)
    return {};
  return {perm.begin(), perm.end()};
}

// The old index of each new position under `ordering` (of A + Aᵀ; nested dissection falls back
// to minimum degree where METIS fails).
std::vector<int> fillOrder(const Eigen::SparseMatrix<double>& A, FillOrdering ordering) {
  std::vector<int> perm;
  if (ordering == FillOrdering::NestedDissection) perm = nestedDissection(A);
  if (perm.empty()) {
    Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> inverse;
    Eigen::AMDOrdering<int> amd;
    amd(A, inverse);
    perm.assign(inverse.indices().data(), inverse.indices().data() + inverse.size());
  }
  return perm;
}

// A fill-reducing order of A: the new position of each column. A matrix of 2 x 2 blocks is
// ordered by its blocks, each block's two columns kept together: a graph a quarter the size (the
// sphere map's Newton system of man refined to 560k faces: 0.24–0.36 s of AMD before).
std::vector<int> fillReducingOrder(const Eigen::SparseMatrix<double>& A, FillOrdering ordering) {
  const int n = static_cast<int>(A.cols());
  const Eigen::SparseMatrix<double> blocks = blockPattern(A);
  std::vector<int> order(n);
  if (blocks.cols() > 0) {
    const std::vector<int> perm = fillOrder(blocks, ordering);
    for (int k = 0; k < n / 2; ++k)
      for (int r = 0; r < 2; ++r) order[2 * perm[k] + r] = 2 * k + r;
  } else {
    const std::vector<int> perm = fillOrder(A, ordering);
    for (int k = 0; k < n; ++k) order[perm[k]] = k;
  }
  return order;
}

// The elimination tree of the pattern (Liu's algorithm with path compression): parent of each
// column, -1 for roots.
std::vector<int> eliminationTree(const LowerPattern& p) {
  const int n = static_cast<int>(p.byRow.start.size()) - 1;
  std::vector<int> parent(n, -1), ancestor(n, -1);
  for (int i = 0; i < n; ++i)
    for (const int* j = p.byRow.begin(i); j != p.byRow.end(i); ++j) {
      int r = *j;
      while (ancestor[r] != -1 && ancestor[r] != i) {
        const int next = ancestor[r];
        ancestor[r] = i;
        r = next;
      }
      if (ancestor[r] == -1) {
        ancestor[r] = i;
        parent[r] = i;
      }
    }
  return parent;
}

// The number of entries of L below the diagonal in each column: row i of L is the union of the
// paths up the elimination tree from the columns of row i of A, stopping at i (its row subtree).
std::vector<int> columnCounts(const LowerPattern& p, const std::vector<int>& parent) {
  const int n = static_cast<int>(parent.size());
  std::vector<int> count(n, 0), mark(n, -1);
  for (int i = 0; i < n; ++i) {
    mark[i] = i;
    for (const int* k = p.byRow.begin(i); k != p.byRow.end(i); ++k)
      for (int j = *k; mark[j] != i; j = parent[j]) {
        ++count[j];
        mark[j] = i;
      }
  }
  return count;
}

// The children of every node of a forest given by its parents, in increasing order.
Lists childLists(const std::vector<int>& parent) {
  Lists children(parent.size());
  for (std::size_t j = 0; j < parent.size(); ++j)
    if (parent[j] >= 0) children[parent[j]].push_back(static_cast<int>(j));
  return children;
}

// A postorder of the forest: rank of each node (children before their parent, subtrees contiguous).
std::vector<int> postorderRank(const std::vector<int>& parent) {
  const int n = static_cast<int>(parent.size());
  const Lists children = childLists(parent);
  std::vector<int> rank(n, -1), stack;
  std::vector<std::size_t> next(n, 0);
  int count = 0;
  for (int root = 0; root < n; ++root) {
    if (parent[root] != -1) continue;
    stack.push_back(root);
    while (!stack.empty()) {
      const int v = stack.back();
      if (next[v] < children[v].size()) {
        stack.push_back(children[v][next[v]++]);
      } else {
        rank[v] = count++;
        stack.pop_back();
      }
    }
  }
  return rank;
}

// A supernode under construction: columns [first, last) and the true nonzeros of L in them.
struct Range {
  int first, last;
  std::int64_t nonZeros;
};

// Entries a supernode of k columns and m rows stores (its lower trapezoid).
std::int64_t trapezoid(std::int64_t k, std::int64_t m) { return k * m - k * (k - 1) / 2; }

} // namespace

bool SupernodalCholesky::analyzePattern(const SpMat& A, const Progress& progress, FillOrdering ordering) {
  if (A.rows() != A.cols()) throw std::invalid_argument("SupernodalCholesky: the matrix is not square");
  if (!A.isCompressed()) throw std::invalid_argument("SupernodalCholesky: the matrix is not compressed");
  n_ = -1;  // unusable until the analysis is complete
  const int n = static_cast<int>(A.rows());
  // Fill-reducing order (of the pattern of A + Aᵀ), then a postorder of its elimination tree, which
  // keeps the fill and makes every subtree a contiguous range of columns. A postorder is a
  // topological order of the tree, so the tree is the same one, relabelled.
  const std::vector<int> order = fillReducingOrder(A, ordering);
  if (progress.cancelled()) return false;
  const std::vector<int> orderTree = eliminationTree(permutedLower(A, order));
  const std::vector<int> rank = postorderRank(orderTree);
  newIndex_.assign(n, 0);
  std::vector<int> etree(n, -1), childCount(n, 0);
  for (int v = 0; v < n; ++v) newIndex_[v] = rank[order[v]];
  for (int j = 0; j < n; ++j)
    if (orderTree[j] >= 0) ++childCount[etree[rank[j]] = rank[orderTree[j]]];
  if (progress.cancelled()) return false;
  const LowerPattern pattern = permutedLower(A, newIndex_);
  const std::vector<int> count = columnCounts(pattern, etree);
  if (progress.cancelled()) return false;

  // Fundamental supernodes (chains whose patterns nest exactly), merged with their last child while
  // the explicit zeros that adds stay few (relaxed amalgamation, with CHOLMOD's usual limits):
  // larger dense blocks run at the speed of the dense kernels.
  std::vector<Range> ranges;
  for (int j = 0; j < n; ++j) {
    const std::int64_t nz = static_cast<std::int64_t>(count[j]) + 1;
    if (j > 0 && etree[j - 1] == j && childCount[j] == 1 && count[j - 1] == count[j] + 1) {
      ranges.back().last = j + 1;
      ranges.back().nonZeros += nz;
    } else {
      ranges.push_back({j, j + 1, nz});
    }
  }
  std::vector<Range> merged;
  for (const Range& r : ranges) {
    merged.push_back(r);
    while (merged.size() >= 2) {
      Range& child = merged[merged.size() - 2];
      const Range& top = merged.back();
      const int up = etree[child.last - 1];
      if (up < top.first || up >= top.last) break;
      const std::int64_t k = top.last - child.first;
      const std::int64_t stored = trapezoid(k, k + static_cast<std::int64_t>(count[top.last - 1]));
      const double zeros = static_cast<double>(stored - child.nonZeros - top.nonZeros) / static_cast<double>(stored);
      if (!(k <= 4 || (k <= 16 && zeros < 0.8) || (k <= 48 && zeros < 0.1) || zeros < 0.05)) break;
      child.last = top.last;
      child.nonZeros += top.nonZeros;
      merged.pop_back();
    }
  }

  const int S = static_cast<int>(merged.size());
  first_.resize(S + 1);
  std::vector<int> supernodeOf(n);
  for (int s = 0; s < S; ++s) {
    first_[s] = merged[s].first;
    for (int j = merged[s].first; j < merged[s].last; ++j) supernodeOf[j] = s;
  }
  first_[S] = n;
  parent_.assign(S, -1);
  for (int s = 0; s < S; ++s)
    if (etree[first_[s + 1] - 1] >= 0) parent_[s] = supernodeOf[etree[first_[s + 1] - 1]];
  children_ = childLists(parent_);
  if (!supernodeRows(pattern.byColumn.start, pattern.byColumn.index, count))
    throw std::logic_error("SupernodalCholesky: a supernode's rows miss its column count");
  if (progress.cancelled()) return false;
  relativeRows(n);
  entryTargets(A, supernodeOf);
  update_.assign(S, {});
  n_ = n;
  return !progress.cancelled();
}

bool SupernodalCholesky::supernodeRows(const std::vector<int>& columnStart, const std::vector<int>& rowIndex,
                                       const std::vector<int>& count) {
  const int S = supernodeCount(), n = first_[S];
  // Own columns first, then the rows below the last one: the union of A's entries in its
  // columns and of its children's rows below (children come first in the postorder).
  rows_.assign(S, {});
  offset_.assign(S, 0);
  std::vector<int> mark(n, -1);
  std::int64_t total = 0;
  for (int s = 0; s < S; ++s) {
    const int first = first_[s], end = first_[s + 1];
    std::vector<int>& rows = rows_[s];
    for (int j = first; j < end; ++j) rows.push_back(j);
    auto add = [&](int i) {
      if (i >= end && mark[i] != s) {
        mark[i] = s;
        rows.push_back(i);
      }
    };
    for (int j = first; j < end; ++j)
      for (int e = columnStart[j]; e < columnStart[j + 1]; ++e) add(rowIndex[e]);
    for (int c : children_[s])
      for (std::size_t i = first_[c + 1] - first_[c]; i < rows_[c].size(); ++i) add(rows_[c][i]);
    std::sort(rows.begin() + (end - first), rows.end());
    if (static_cast<int>(rows.size()) - (end - first) != count[end - 1]) return false;
    offset_[s] = total;
    total += static_cast<std::int64_t>(rows.size()) * (end - first);
  }
  factorSize_ = total;
  values_.clear();
  return true;
}

void SupernodalCholesky::relativeRows(int n) {
  // Where each row below a supernode lands in its parent's rows (a subset of them: the rows below a
  // column of L appear in the pattern of its parent in the elimination tree).
  const int S = supernodeCount();
  relative_.assign(S, {});
  std::vector<int> position(n, -1);
  for (int p = 0; p < S; ++p) {
    for (std::size_t i = 0; i < rows_[p].size(); ++i) position[rows_[p][i]] = static_cast<int>(i);
    for (int c : children_[p]) {
      const int k = first_[c + 1] - first_[c];
      for (std::size_t i = k; i < rows_[c].size(); ++i) {
        const int at = position[rows_[c][i]];
        if (at < 0 || rows_[p][at] != rows_[c][i])
          throw std::logic_error("SupernodalCholesky: a child's rows are not in its parent's pattern");
        relative_[c].push_back(at);
      }
    }
    for (int row : rows_[p]) position[row] = -1;
  }
}

void SupernodalCholesky::entryTargets(const SpMat& A, const std::vector<int>& supernodeOf) {
  // Where each stored entry of the lower triangle of A goes in the dense blocks: the entries
  // gathered by supernode, each found through the positions of that supernode's rows.
  target_.assign(A.nonZeros(), -1);
  const int* outer = A.outerIndexPtr();
  const int* inner = A.innerIndexPtr();
  std::vector<int> key, entry, columnOf(A.nonZeros());
  for (int j = 0; j < static_cast<int>(A.cols()); ++j)
    for (int k = outer[j]; k < outer[j + 1]; ++k) {
      columnOf[k] = j;
      if (inner[k] < j) continue;
      key.push_back(supernodeOf[std::min(newIndex_[inner[k]], newIndex_[j])]);
      entry.push_back(k);
    }
  const int S = supernodeCount();
  const Compressed bySupernode = gather(S, key, entry);
  std::vector<int> position(A.rows(), -1);
  for (int s = 0; s < S; ++s) {
    const std::vector<int>& rs = rows_[s];
    for (std::size_t i = 0; i < rs.size(); ++i) position[rs[i]] = static_cast<int>(i);
    for (const int* k = bySupernode.begin(s); k != bySupernode.end(s); ++k) {
      const int a = newIndex_[inner[*k]], b = newIndex_[columnOf[*k]];
      const int col = std::min(a, b), row = std::max(a, b);
      target_[*k] = offset_[s] + static_cast<std::int64_t>(col - first_[s]) * static_cast<std::int64_t>(rs.size()) + position[row];
    }
    for (int row : rs) position[row] = -1;
  }
}

bool SupernodalCholesky::factorize(const SpMat& A, int threads) {
  if (A.rows() != n_ || A.nonZeros() != static_cast<Eigen::Index>(target_.size()))
    throw std::invalid_argument("SupernodalCholesky: the matrix does not have the analysed pattern");
  // (Allocated here rather than in the analysis: the first touch of a large factor's pages costs
  // as much as the rest of the analysis, and a fill is needed anyway.)
  values_.assign(static_cast<std::size_t>(factorSize_), 0.0);
  const double* a = A.valuePtr();
  for (std::size_t k = 0; k < target_.size(); ++k)
    if (target_[k] >= 0) values_[target_[k]] += a[k];
  const int S = supernodeCount();
  if (threads <= 1 || S < 2) {
    for (int s = 0; s < S; ++s)
      if (!factorizeSupernode(s)) return false;
    return true;
  }
  // A supernode is ready once all its children are done; ready ones are taken newest first (depth
  // first, so the pending updates stay few). Each runs on one thread and sums its children's
  // updates in a fixed order, so the factor is the same for any number of threads.
  std::vector<int> pending(S);
  std::vector<int> ready;
  for (int s = 0; s < S; ++s) {
    pending[s] = static_cast<int>(children_[s].size());
    if (pending[s] == 0) ready.push_back(s);
  }
  std::mutex mutex;
  std::condition_variable wake;
  int finished = 0;
  bool failed = false;
  std::mutex errorMutex;
  std::exception_ptr error;
  auto work = [&] {
    std::unique_lock<std::mutex> lock(mutex);
    for (;;) {
      wake.wait(lock, [&] { return failed || finished == S || !ready.empty(); });
      if (failed || finished == S) return;
      const int s = ready.back();
      ready.pop_back();
      lock.unlock();
      bool ok = false;
      try {
        ok = factorizeSupernode(s);
      } catch (...) {  // out of memory: handed to the caller after the join
        const std::lock_guard<std::mutex> guard(errorMutex);
        if (!error) error = std::current_exception();
      }
      lock.lock();
      ++finished;
      if (!ok) failed = true;
      else if (parent_[s] >= 0 && --pending[parent_[s]] == 0) ready.push_back(parent_[s]);
      wake.notify_all();
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) {
    try {
      pool.emplace_back(work);
    } catch (const std::system_error&) {
      break;  // fewer threads: the caller does the rest
    }
  }
  work();
  for (std::thread& t : pool) t.join();
  if (error) std::rethrow_exception(error);
  return !failed;
}

bool SupernodalCholesky::factorizeSupernode(int s) {
  const int k = first_[s + 1] - first_[s];
  const int m = static_cast<int>(rows_[s].size()), mb = m - k;
  Eigen::Map<Eigen::MatrixXd> L(values_.data() + offset_[s], m, k);
  std::vector<double>& U = update_[s];
  U.assign(static_cast<std::size_t>(mb) * mb, 0.0);
  // Extend-add of the children's updates into this front: columns of L, or this update.
  for (int c : children_[s]) {
    std::vector<double>& Uc = update_[c];
    const std::vector<int>& rel = relative_[c];
    const int mc = static_cast<int>(rel.size());
    for (int jj = 0; jj < mc; ++jj) {
      const int lj = rel[jj];
      const double* src = Uc.data() + static_cast<std::size_t>(jj) * mc;
      double* dst = lj < k ? L.data() + static_cast<std::size_t>(lj) * m
                           : U.data() + static_cast<std::size_t>(lj - k) * mb - k;
      for (int ii = jj; ii < mc; ++ii) dst[rel[ii]] += src[ii];
    }
    std::vector<double>().swap(Uc);
  }
  Eigen::Ref<Eigen::MatrixXd> L11 = L.topRows(k);
  const Eigen::LLT<Eigen::Ref<Eigen::MatrixXd>> llt(L11);
  if (llt.info() != Eigen::Success) return false;
  if (mb == 0) return true;
  auto L21 = L.bottomRows(mb);
  L11.triangularView<Eigen::Lower>().transpose().solveInPlace<Eigen::OnTheRight>(L21);
  Eigen::Map<Eigen::MatrixXd>(U.data(), mb, mb).selfadjointView<Eigen::Lower>().rankUpdate(L21, -1.0);
  return true;
}

Eigen::VectorXd SupernodalCholesky::solve(const Eigen::VectorXd& b) const {
  if (b.size() != n_) throw std::invalid_argument("SupernodalCholesky: the right-hand side has the wrong size");
  Eigen::VectorXd y(n_);
  for (int i = 0; i < n_; ++i) y[newIndex_[i]] = b[i];
  const int S = supernodeCount();
  Eigen::VectorXd t;
  for (int s = 0; s < S; ++s) {  // L y = P b
    const int k = first_[s + 1] - first_[s];
    const int m = static_cast<int>(rows_[s].size()), mb = m - k;
    const Eigen::Map<const Eigen::MatrixXd> L(values_.data() + offset_[s], m, k);
    auto x = y.segment(first_[s], k);
    L.topRows(k).triangularView<Eigen::Lower>().solveInPlace(x);
    if (mb == 0) continue;
    t.noalias() = L.bottomRows(mb) * x;
    for (int i = 0; i < mb; ++i) y[rows_[s][k + i]] -= t[i];
  }
  for (int s = S - 1; s >= 0; --s) {  // Lᵀ z = y
    const int k = first_[s + 1] - first_[s];
    const int m = static_cast<int>(rows_[s].size()), mb = m - k;
    const Eigen::Map<const Eigen::MatrixXd> L(values_.data() + offset_[s], m, k);
    auto x = y.segment(first_[s], k);
    if (mb > 0) {
      t.resize(mb);
      for (int i = 0; i < mb; ++i) t[i] = y[rows_[s][k + i]];
      x.noalias() -= L.bottomRows(mb).transpose() * t;
    }
    L.topRows(k).triangularView<Eigen::Lower>().transpose().solveInPlace(x);
  }
  Eigen::VectorXd out(n_);
  for (int i = 0; i < n_; ++i) out[i] = y[newIndex_[i]];
  return out;
}

} // namespace spheremorph::core

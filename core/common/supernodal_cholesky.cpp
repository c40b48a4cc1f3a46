#include "core/common/supernodal_cholesky.h"

#include <Eigen/Cholesky>
#include <Eigen/OrderingMethods>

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

// The strictly lower pattern of P A Pᵀ by column: for each new column j, the rows i > j
// (sorted, without duplicates). newIndex: the new position of each original index.
Lists permutedLowerColumns(const Eigen::SparseMatrix<double>& A, const std::vector<int>& newIndex) {
  Lists cols(A.cols());
  for (int j = 0; j < A.outerSize(); ++j)
    for (Eigen::SparseMatrix<double>::InnerIterator it(A, j); it; ++it) {
      if (it.row() <= j) continue;
      const int a = newIndex[it.row()], b = newIndex[j];
      cols[std::min(a, b)].push_back(std::max(a, b));
    }
  for (auto& c : cols) {
    std::sort(c.begin(), c.end());
    c.erase(std::unique(c.begin(), c.end()), c.end());
  }
  return cols;
}

// The elimination tree of the pattern (Liu's algorithm with path compression): parent of each
// column, -1 for roots.
std::vector<int> eliminationTree(const Lists& cols) {
  const int n = static_cast<int>(cols.size());
  Lists rowEntries(n);  // for each row i, the columns j < i with an entry (i, j)
  for (int j = 0; j < n; ++j)
    for (int i : cols[j]) rowEntries[i].push_back(j);
  std::vector<int> parent(n, -1), ancestor(n, -1);
  for (int i = 0; i < n; ++i)
    for (int j : rowEntries[i]) {
      int r = j;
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

void SupernodalCholesky::analyzePattern(const SpMat& A) {
  if (A.rows() != A.cols()) throw std::invalid_argument("SupernodalCholesky: the matrix is not square");
  if (!A.isCompressed()) throw std::invalid_argument("SupernodalCholesky: the matrix is not compressed");
  n_ = static_cast<int>(A.rows());
  const int n = n_;
  // Fill-reducing order (of the pattern of A + Aᵀ), then a postorder of its elimination tree, which
  // keeps the fill and makes every subtree a contiguous range of columns.
  Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> inverse;
  Eigen::AMDOrdering<int> amd;
  amd(A, inverse);
  newIndex_.assign(n, 0);
  for (int k = 0; k < n; ++k) newIndex_[inverse.indices()[k]] = k;
  const std::vector<int> rank = postorderRank(eliminationTree(permutedLowerColumns(A, newIndex_)));
  for (int& i : newIndex_) i = rank[i];
  const Lists cols = permutedLowerColumns(A, newIndex_);
  const std::vector<int> etree = eliminationTree(cols);
  const Lists etreeChildren = childLists(etree);

  // Row pattern of every column of L below the diagonal: its own entries and its children's rows.
  Lists pattern(n);
  std::vector<int> mark(n, -1);
  for (int j = 0; j < n; ++j) {
    std::vector<int>& p = pattern[j];
    mark[j] = j;
    auto add = [&](int i) {
      if (mark[i] != j) {
        mark[i] = j;
        p.push_back(i);
      }
    };
    for (int i : cols[j]) add(i);
    for (int c : etreeChildren[j])
      for (int i : pattern[c]) add(i);
    std::sort(p.begin(), p.end());
  }

  // Fundamental supernodes (chains whose patterns nest exactly), merged with their last child while
  // the explicit zeros that adds stay few (relaxed amalgamation, with CHOLMOD's usual limits):
  // larger dense blocks run at the speed of the dense kernels.
  std::vector<Range> ranges;
  for (int j = 0; j < n; ++j) {
    const std::int64_t nz = static_cast<std::int64_t>(pattern[j].size()) + 1;
    if (j > 0 && etree[j - 1] == j && etreeChildren[j].size() == 1 && pattern[j - 1].size() == pattern[j].size() + 1) {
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
      const std::int64_t stored = trapezoid(k, k + static_cast<std::int64_t>(pattern[top.last - 1].size()));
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
  rows_.assign(S, {});
  offset_.assign(S, 0);
  parent_.assign(S, -1);
  std::int64_t total = 0;
  for (int s = 0; s < S; ++s) {
    const Range& r = merged[s];
    first_[s] = r.first;
    for (int j = r.first; j < r.last; ++j) {
      supernodeOf[j] = s;
      rows_[s].push_back(j);
    }
    const std::vector<int>& below = pattern[r.last - 1];
    rows_[s].insert(rows_[s].end(), below.begin(), below.end());
    offset_[s] = total;
    total += static_cast<std::int64_t>(rows_[s].size()) * (r.last - r.first);
  }
  first_[S] = n;
  for (int s = 0; s < S; ++s) {
    const int k = first_[s + 1] - first_[s];
    if (static_cast<int>(rows_[s].size()) > k) parent_[s] = supernodeOf[rows_[s][k]];
  }
  children_ = childLists(parent_);

  // Where each row below a supernode lands in its parent's rows (a subset of them: the rows below a
  // column of L appear in the pattern of its parent in the elimination tree).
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

  // Where each stored entry of the lower triangle of A goes in the dense blocks.
  target_.assign(A.nonZeros(), -1);
  const int* outer = A.outerIndexPtr();
  const int* inner = A.innerIndexPtr();
  for (int j = 0; j < n; ++j)
    for (int k = outer[j]; k < outer[j + 1]; ++k) {
      if (inner[k] < j) continue;
      const int a = newIndex_[inner[k]], b = newIndex_[j];
      const int col = std::min(a, b), row = std::max(a, b);
      const int s = supernodeOf[col];
      const std::vector<int>& rs = rows_[s];
      const auto localRow = std::lower_bound(rs.begin(), rs.end(), row) - rs.begin();
      target_[k] = offset_[s] + static_cast<std::int64_t>(col - first_[s]) * static_cast<std::int64_t>(rs.size()) + localRow;
    }
  values_.assign(total, 0.0);
  update_.assign(S, {});
}

bool SupernodalCholesky::factorize(const SpMat& A, int threads) {
  if (A.rows() != n_ || A.nonZeros() != static_cast<Eigen::Index>(target_.size()))
    throw std::invalid_argument("SupernodalCholesky: the matrix does not have the analysed pattern");
  std::fill(values_.begin(), values_.end(), 0.0);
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

#include "core/features/vertex_graph.h"

#include <algorithm>
#include <limits>
#include <queue>

namespace spheremorph::core {

VertexGraph buildVertexGraph(const MatX3d& V, const MatX3i& F) {
  VertexGraph g;
  const int n = static_cast<int>(V.rows());
  g.edges.reserve(static_cast<std::size_t>(F.rows()) * 3);
  for (Eigen::Index f = 0; f < F.rows(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int a = F(f, k), b = F(f, (k + 1) % 3);
      g.edges.emplace_back(std::min(a, b), std::max(a, b));
    }
  std::sort(g.edges.begin(), g.edges.end());
  g.edges.erase(std::unique(g.edges.begin(), g.edges.end()), g.edges.end());
  g.offset.assign(n + 1, 0);
  for (const auto& [a, b] : g.edges) {
    ++g.offset[a + 1];
    ++g.offset[b + 1];
  }
  for (int v = 0; v < n; ++v) g.offset[v + 1] += g.offset[v];
  g.nbr.resize(g.offset[n]);
  g.length.resize(g.offset[n]);
  std::vector<int> fill(g.offset.begin(), g.offset.end() - 1);
  for (const auto& [a, b] : g.edges) {
    const double len = (V.row(a) - V.row(b)).norm();
    g.nbr[fill[a]] = b;
    g.length[fill[a]++] = len;
    g.nbr[fill[b]] = a;
    g.length[fill[b]++] = len;
  }
  return g;
}

Eigen::VectorXd vertexAreas(const MatX3d& V, const MatX3i& F) {
  Eigen::VectorXd area = Eigen::VectorXd::Zero(V.rows());
  const Eigen::VectorXd fa = faceAreas(V, F);
  for (Eigen::Index f = 0; f < F.rows(); ++f)
    for (int k = 0; k < 3; ++k) area(F(f, k)) += fa(f) / 3.0;
  return area;
}

std::vector<double> edgeGeodesics(const VertexGraph& graph, int source, const std::vector<int>& targets) {
  const int n = graph.vertexCount();
  std::vector<double> dist(n, std::numeric_limits<double>::infinity());
  std::vector<char> isTarget(n, 0);
  int remaining = 0;
  for (int t : targets)
    if (t >= 0 && t < n && !isTarget[t]) {
      isTarget[t] = 1;
      ++remaining;
    }
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> heap;
  dist[source] = 0;
  heap.emplace(0.0, source);
  std::vector<char> done(n, 0);
  while (!heap.empty()) {
    const auto [d, v] = heap.top();
    heap.pop();
    if (done[v]) continue;
    done[v] = 1;
    if (isTarget[v] && --remaining == 0 && !targets.empty()) break;
    for (int i = graph.offset[v]; i < graph.offset[v + 1]; ++i) {
      const int u = graph.nbr[i];
      const double nd = d + graph.length[i];
      if (nd < dist[u]) {
        dist[u] = nd;
        heap.emplace(nd, u);
      }
    }
  }
  return dist;
}

} // namespace spheremorph::core

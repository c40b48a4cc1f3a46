#include "core/mesh/connectivity.h"

#include "core/common/status.h"

#include <algorithm>
#include <cstdint>
#include <utility>
#include <vector>

namespace spheremorph::core {


Connectivity buildConnectivity(const MatX3i& F, int vertexCount) {
  Connectivity c;
  c.F = F;
  const int nh = static_cast<int>(F.rows()) * 3;
  c.twin.assign(nh, -1);
  c.edgeOf.assign(nh, -1);
  c.outgoing.assign(vertexCount, -1);

  // Twins by gathering the half-edges by their smaller end vertex (a counting sort), then
  // sorting each short group by the larger end: a hash map took 1.6 s of the 4.5 s that
  // validating a 1.2M-face mesh cost, one sort of all half-edges 0.35 s. An edge must have one
  // half-edge (a boundary) or two of opposite directions.
  std::vector<int> start(static_cast<std::size_t>(vertexCount) + 1, 0);
  for (int h = 0; h < nh; ++h) {
    const int a = c.from(h), b = c.to(h);
    if (a < 0 || b < 0 || a >= vertexCount || b >= vertexCount)
      throw Error(Status::BadInput, "a face refers to a vertex that does not exist");
    ++start[std::min(a, b) + 1];
  }
  for (int v = 0; v < vertexCount; ++v) start[v + 1] += start[v];
  std::vector<std::pair<int, int>> byEdge(nh);  // (larger end, half-edge), grouped by the smaller end
  {
    std::vector<int> fill(start.begin(), start.end() - 1);
    for (int h = 0; h < nh; ++h) {
      const int a = c.from(h), b = c.to(h);
      byEdge[fill[std::min(a, b)]++] = {std::max(a, b), h};
    }
  }
  for (int v = 0; v < vertexCount; ++v) std::sort(byEdge.begin() + start[v], byEdge.begin() + start[v + 1]);
  for (int v = 0; v < vertexCount; ++v)
    for (int i = start[v]; i < start[v + 1];) {
      int j = i + 1;
      while (j < start[v + 1] && byEdge[j].first == byEdge[i].first) ++j;
      const int h = byEdge[i].second;
      if (j - i > 2 || (j - i == 2 && c.from(h) == c.from(byEdge[i + 1].second)))
        throw Error(Status::BadInput,
                    "an edge is used twice in the same direction (non-manifold edge or inconsistent orientation)");
      if (j - i == 2) {
        c.twin[h] = byEdge[i + 1].second;
        c.twin[byEdge[i + 1].second] = h;
      }
      i = j;
    }
  for (int h = 0; h < nh; ++h) {
    if (c.edgeOf[h] >= 0) continue;
    const int e = static_cast<int>(c.edgeHalfEdge.size());
    c.edgeHalfEdge.push_back(h);
    c.edgeOf[h] = e;
    if (c.twin[h] >= 0) c.edgeOf[c.twin[h]] = e;
  }
  // One outgoing half-edge per vertex; on a boundary, the fan's first one (no twin: nothing
  // rotates ccw onto it, since rotateCcw(g) = twin[prev(g)]) so that a ccw walk covers the fan.
  for (int h = 0; h < nh; ++h) {
    const int v = c.from(h);
    if (c.outgoing[v] < 0) c.outgoing[v] = h;
    if (c.twin[h] < 0) c.outgoing[v] = h;  // fan start: cw neighbour missing
  }
  // Manifold vertex check: the fan walked from outgoing[v] must reach every face around v.
  std::vector<int> degree(vertexCount, 0);
  for (int h = 0; h < nh; ++h) ++degree[c.from(h)];
  for (int v = 0; v < vertexCount; ++v) {
    if (c.outgoing[v] < 0) continue;
    int count = 0;
    int h = c.outgoing[v];
    do {
      ++count;
      h = c.rotateCcw(h);
    } while (h >= 0 && h != c.outgoing[v] && count <= degree[v]);
    if (count != degree[v])
      throw Error(Status::BadInput, "vertex " + std::to_string(v) +
                                        " is non-manifold (its faces form more than one fan)");
  }
  return c;
}

std::vector<int> Connectivity::oneRing(int v) const {
  std::vector<int> ring;
  const int start = outgoing[v];
  if (start < 0) return ring;
  for (int h = start;;) {
    ring.push_back(to(h));
    const int next = rotateCcw(h);
    if (next < 0) {
      ring.push_back(from(prev(h)));  // open fan: add the last spoke
      break;
    }
    if (next == start) break;
    h = next;
  }
  return ring;
}

} // namespace spheremorph::core

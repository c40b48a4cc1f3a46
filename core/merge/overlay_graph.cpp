#include "core/merge/overlay_graph.h"

#include "core/merge/sphere_predicates.h"

#include <algorithm>
#include <cstdint>
#include <numeric>

namespace spheremorph::core {

namespace {

// A direction leaving a merged vertex along an edge of one map.
struct Dir {
  int nbr;   // merged vertex at the other end of the piece
  int face;  // that map's face in the wedge between this direction and the next counter-clockwise
  int far;   // the map's vertex at the far end of the whole edge (for predicates)
};

// One map's side of the overlay: its walk, and the merged vertices along each of its edges.
struct Side {
  const Connectivity& C;
  const MatX3d& S;
  const EdgeWalks& W;
  std::vector<int> chain;     // merged vertex of every walk event (layout of W.events)
  std::vector<int> toMerged;  // merged vertex of every vertex of the map

  // Merged vertex at position pos along edge e (walk direction); -1 is the start, count the end.
  int at(int e, int pos) const {
    if (pos < 0) return toMerged[C.from(W.walked[e])];
    if (pos >= W.eventCount[e]) return toMerged[C.to(W.walked[e])];
    return chain[W.eventOffset[e] + pos];
  }
  const double* point(int v) const { return S.data() + 3 * static_cast<Eigen::Index>(v); }

  // The full counter-clockwise fan of directions around the map's vertex v.
  void fan(int v, std::vector<Dir>& out) const {
    out.clear();
    const int h0 = C.outgoing[v];
    int h = h0;
    do {
      const int e = C.edgeOf[h];
      const int nbr = W.walked[e] == h ? at(e, 0) : at(e, W.eventCount[e] - 1);
      out.push_back({nbr, Connectivity::face(h), C.to(h)});
      h = C.rotateCcw(h);
    } while (h != h0);
  }
  // The two directions along edge e at position pos: forward first.
  void along(int e, int pos, std::vector<Dir>& out) const {
    out.clear();
    const int w = W.walked[e];
    out.push_back({at(e, pos + 1), Connectivity::face(w), C.to(w)});
    out.push_back({at(e, pos - 1), Connectivity::face(C.twin[w]), C.from(w)});
  }
};

// Position of a secondary direction in the primary fan: inside wedge i, or along direction i.
struct Slot {
  int wedge;
  bool onRay;
  bool operator!=(const Slot& o) const { return wedge != o.wedge || onRay != o.onRay; }
};

// Where the direction from `center` towards x falls in the fan (center -> fan[i]); the fan's
// wedges are all narrower than a half-turn, so exactly one i has o_i >= 0 > o_{i+1}.
bool classify(const double* center, const std::vector<const double*>& fan, const double* x, Slot& slot) {
  const int n = static_cast<int>(fan.size());
  int first = sphereOrientation(center, fan[0], x);
  int o = first;
  for (int i = 0; i < n; ++i) {
    const int on = i + 1 < n ? sphereOrientation(center, fan[i + 1], x) : first;
    if (o >= 0 && on < 0) {
      slot = {i, o == 0};
      return true;
    }
    o = on;
  }
  return false;
}

struct RotEntry {
  int nbr, faceA, faceB;
};

// Reusable buffers of mergeFans() (one merged vertex after another, no allocation).
struct MergeScratch {
  std::vector<int> ray, order;
  std::vector<std::pair<int, int>> seq;
};

// Merges the secondary fan S into the primary fan P (both counter-clockwise) given each S
// direction's slot in P; labels every resulting wedge with its face of A and of B.
bool mergeFans(const std::vector<Dir>& P, const std::vector<Dir>& S, const std::vector<Slot>& slots,
               bool primaryIsA, std::vector<RotEntry>& out, int& sharedPieces, MergeScratch& scratch,
               std::string& error) {
  const int np = static_cast<int>(P.size()), ns = static_cast<int>(S.size());
  // Start S's cyclic order where its slot changes, so that the directions of each wedge come
  // out contiguous and counter-clockwise.
  int j0 = 0;
  if (ns > 1) {
    j0 = -1;
    for (int j = 0; j < ns; ++j)
      if (slots[j] != slots[(j + ns - 1) % ns]) {
        j0 = j;
        break;
      }
    if (j0 < 0) {
      error = "all directions of one map fell into one wedge of the other";
      return false;
    }
  }
  std::vector<int>& ray = scratch.ray;
  std::vector<int>& order = scratch.order;
  ray.assign(np, -1);
  order.clear();
  for (int k = 0; k < ns; ++k) {
    const int j = (j0 + k) % ns;
    if (slots[j].onRay) {
      if (ray[slots[j].wedge] >= 0) {
        error = "two edges of one map leave a vertex in the same direction";
        return false;
      }
      ray[slots[j].wedge] = j;
    } else {
      order.push_back(j);
    }
  }
  // Entries as (primary index or -1, secondary index or -1).
  std::vector<std::pair<int, int>>& seq = scratch.seq;
  seq.clear();
  for (int i = 0; i < np; ++i) {
    if (ray[i] >= 0) {
      if (S[ray[i]].nbr != P[i].nbr) {
        error = "collinear edges of A and B disagree on their next merged vertex";
        return false;
      }
      ++sharedPieces;
    }
    seq.emplace_back(i, ray[i]);
    for (int j : order)
      if (slots[j].wedge == i) seq.emplace_back(-1, j);
  }
  // Secondary face of every wedge: the wedge after the last secondary direction seen.
  int sFace = -1;
  for (auto it = seq.rbegin(); it != seq.rend() && sFace < 0; ++it)
    if (it->second >= 0) sFace = S[it->second].face;
  int pFace = P[np - 1].face;
  out.clear();
  for (const auto& [pi, sj] : seq) {
    if (pi >= 0) pFace = P[pi].face;
    if (sj >= 0) sFace = S[sj].face;
    const int nbr = pi >= 0 ? P[pi].nbr : S[sj].nbr;
    out.push_back(primaryIsA ? RotEntry{nbr, pFace, sFace} : RotEntry{nbr, sFace, pFace});
  }
  return true;
}


} // namespace

OverlayGraph buildOverlayGraph(const Connectivity& CA, const MatX3d& SA, const EdgeWalks& WA,
                               const Connectivity& CB, const MatX3d& SB, const EdgeWalks& WB,
                               const Progress& progress) {
  OverlayGraph g;
  const int nA = CA.vertexCount(), nB = CB.vertexCount();
  Side A{CA, SA, WA, std::vector<int>(WA.events.size(), -1), {}};
  Side B{CB, SB, WB, std::vector<int>(WB.events.size(), -1), {}};
  auto fail = [&](const std::string& what) {
    g.error = what;
    return g;
  };

  // Merged vertices: A's vertices, then B's vertices not shared with A, then the crossings.
  int nM = nA;
  g.origin.assign(nA, MergedVertexOrigin::AVertex);
  g.aVertex.resize(nA);
  for (int a = 0; a < nA; ++a) g.aVertex[a] = a;
  g.bVertex.assign(nA, -1);
  A.toMerged = g.aVertex;
  B.toMerged.assign(nB, -1);
  for (int b = 0; b < nB; ++b) {
    const SphereLocation& loc = WB.location[b];
    if (loc.kind == SphereLocation::Vertex) {
      const int a = loc.index;
      if (WA.location[a].kind != SphereLocation::Vertex || WA.location[a].index != b)
        return fail("vertex " + std::to_string(b) + " of B lies on vertex " + std::to_string(a) +
                    " of A, but not the other way round");
      B.toMerged[b] = a;
      g.origin[a] = MergedVertexOrigin::SharedVertex;
      g.bVertex[a] = b;
      ++g.sharedVertices;
    } else {
      B.toMerged[b] = nM++;
      g.origin.push_back(MergedVertexOrigin::BVertex);
      g.aVertex.push_back(-1);
      g.bVertex.push_back(b);
    }
  }
  for (int a = 0; a < nA; ++a)
    if (WA.location[a].kind == SphereLocation::Vertex && g.bVertex[a] < 0)
      return fail("vertex " + std::to_string(a) + " of A lies on a vertex of B, but not the other way round");
  g.bToMerged = B.toMerged;
  g.aEdge.assign(nM, -1);
  g.bEdge.assign(nM, -1);
  std::vector<int> aPos(nM, -1), bPos(nM, -1);

  // Crossings and B-vertices along A's edges, in walk order.
  std::vector<int> crossingEdgeB;  // per crossing (merged id - first crossing id): B's edge
  const int firstCrossing = nM;
  for (int e = 0; e < CA.edgeCount(); ++e) {
    for (int k = 0; k < WA.eventCount[e]; ++k) {
      const int idx = WA.eventOffset[e] + k;
      const WalkEvent& ev = WA.events[idx];
      int m;
      if (ev.kind == WalkEvent::Cross) {
        m = nM++;
        g.origin.push_back(MergedVertexOrigin::Intersection);
        g.aVertex.push_back(-1);
        g.bVertex.push_back(-1);
        g.aEdge.push_back(e);
        g.bEdge.push_back(-1);
        aPos.push_back(k);
        bPos.push_back(-1);
        crossingEdgeB.push_back(CB.edgeOf[ev.index]);
        ++g.intersections;
      } else {
        m = B.toMerged[ev.index];
        const SphereLocation& loc = WB.location[ev.index];
        if (loc.kind != SphereLocation::Edge || CA.edgeOf[loc.index] != e || g.aEdge[m] >= 0)
          return fail("the walk of A met vertex " + std::to_string(ev.index) +
                      " of B inside an edge, but B's walk located it elsewhere");
        g.aEdge[m] = e;
        aPos[m] = k;
        ++g.bVerticesOnAEdges;
      }
      A.chain[idx] = m;
    }
  }
  // The same crossings and A-vertices along B's edges. Crossings are matched to A's per A edge
  // through a mark on B's edges (linear time, no hashing).
  std::vector<int> byA(CA.edgeCount() + 1, 0);  // B's crossing events bucketed by A's edge
  for (const WalkEvent& ev : WB.events)
    if (ev.kind == WalkEvent::Cross) ++byA[CA.edgeOf[ev.index] + 1];
  std::partial_sum(byA.begin(), byA.end(), byA.begin());
  std::vector<int> bucketB(byA.back()), bucketEdge(byA.back()), fillA(byA.begin(), byA.end() - 1);
  for (int e = 0; e < CB.edgeCount(); ++e) {
    for (int k = 0; k < WB.eventCount[e]; ++k) {
      const int idx = WB.eventOffset[e] + k;
      const WalkEvent& ev = WB.events[idx];
      if (ev.kind == WalkEvent::Cross) {
        const int slot = fillA[CA.edgeOf[ev.index]]++;
        bucketB[slot] = idx;
        bucketEdge[slot] = e;
        continue;
      }
      const int m = ev.index;  // A's vertex ids are merged ids
      const SphereLocation& loc = WA.location[m];
      if (loc.kind != SphereLocation::Edge || CB.edgeOf[loc.index] != e || g.bEdge[m] >= 0)
        return fail("the walk of B met vertex " + std::to_string(m) +
                    " of A inside an edge, but A's walk located it elsewhere");
      g.bEdge[m] = e;
      bPos[m] = k;
      ++g.aVerticesOnBEdges;
      B.chain[idx] = m;
    }
  }
  int crossingsFromB = 0;
  std::vector<int> mark(CB.edgeCount(), -1);
  for (int e = 0; e < CA.edgeCount(); ++e) {
    if (byA[e] == byA[e + 1] && WA.eventCount[e] == 0) continue;
    for (int k = 0; k < WA.eventCount[e]; ++k) {
      const int m = A.chain[WA.eventOffset[e] + k];
      if (WA.events[WA.eventOffset[e] + k].kind != WalkEvent::Cross) continue;
      int& slot = mark[crossingEdgeB[m - firstCrossing]];
      if (slot >= 0) return fail("an edge of A crosses the same edge of B twice");
      slot = m;
    }
    for (int i = byA[e]; i < byA[e + 1]; ++i) {
      const int m = mark[bucketEdge[i]];
      if (m < 0 || g.bEdge[m] >= 0)
        return fail("the walks of A over B and of B over A found different intersections");
      const int idx = bucketB[i];
      const int ge = bucketEdge[i];
      g.bEdge[m] = ge;
      bPos[m] = idx - WB.eventOffset[ge];
      B.chain[idx] = m;
      ++crossingsFromB;
    }
    for (int k = 0; k < WA.eventCount[e]; ++k)
      if (WA.events[WA.eventOffset[e] + k].kind == WalkEvent::Cross)
        mark[crossingEdgeB[A.chain[WA.eventOffset[e] + k] - firstCrossing]] = -1;
  }
  if (crossingsFromB != g.intersections)
    return fail("the walks found " + std::to_string(g.intersections) + " and " + std::to_string(crossingsFromB) +
                " intersections");
  for (int a = 0; a < nA; ++a)
    if (WA.location[a].kind == SphereLocation::Edge && g.bEdge[a] < 0)
      return fail("vertex " + std::to_string(a) + " of A lies on an edge of B that never met it");
  for (int b = 0; b < nB; ++b)
    if (WB.location[b].kind == SphereLocation::Edge && g.aEdge[B.toMerged[b]] < 0)
      return fail("vertex " + std::to_string(b) + " of B lies on an edge of A that never met it");
  g.vertexCount = nM;

  // Cyclic order of the pieces around every merged vertex, with each wedge's faces of A and B.
  std::vector<int> rotStart(nM + 1, 0);
  std::vector<RotEntry> rot;
  rot.reserve(static_cast<std::size_t>(CA.faceCount() + CB.faceCount()) * 3 + 4 * g.intersections);
  std::vector<Dir> da, db;
  std::vector<Slot> slots;
  std::vector<RotEntry> merged;
  MergeScratch scratch;
  std::vector<const double*> fanPts;
  for (int v = 0; v < nM; ++v) {
    if ((v & 4095) == 0 && progress.cancelled()) {
      g.cancelled = true;
      return g;
    }
    rotStart[v] = static_cast<int>(rot.size());
    const int a = g.aVertex[v], b = g.bVertex[v];
    if (a >= 0) A.fan(a, da);
    else if (g.aEdge[v] >= 0) A.along(g.aEdge[v], aPos[v], da);
    else da.clear();
    if (b >= 0) B.fan(b, db);
    else if (g.bEdge[v] >= 0) B.along(g.bEdge[v], bPos[v], db);
    else db.clear();
    if (da.empty() || db.empty()) {
      const bool onlyA = db.empty();
      const std::vector<Dir>& d = onlyA ? da : db;
      const SphereLocation& loc = onlyA ? WA.location[a] : WB.location[b];
      if (d.empty() || loc.kind != SphereLocation::Face) return fail("merged vertex " + std::to_string(v) + " has no edges");
      for (const Dir& x : d) rot.push_back(onlyA ? RotEntry{x.nbr, x.face, loc.index} : RotEntry{x.nbr, loc.index, x.face});
      continue;
    }
    bool primaryIsA = true;
    slots.assign(a >= 0 || g.origin[v] == MergedVertexOrigin::Intersection ? db.size() : da.size(), Slot{0, false});
    if (g.origin[v] == MergedVertexOrigin::Intersection) {
      // b1 (the start of B's walked edge) left of A's walked edge: ccw order a2, b1, a1, b2.
      const int wa = WA.walked[g.aEdge[v]], wb = WB.walked[g.bEdge[v]];
      const int s = sphereOrientation(A.point(CA.from(wa)), A.point(CA.to(wa)), B.point(CB.from(wb)));
      if (s == 0) return fail("a crossing whose edges are collinear");
      slots[0] = {s > 0 ? 1 : 0, false};  // towards b2
      slots[1] = {s > 0 ? 0 : 1, false};  // towards b1
    } else if (a >= 0) {
      fanPts.clear();
      for (const Dir& x : da) fanPts.push_back(A.point(x.far));
      for (std::size_t j = 0; j < db.size(); ++j)
        if (!classify(A.point(a), fanPts, B.point(db[j].far), slots[j]))
          return fail("an edge of B leaves vertex " + std::to_string(a) + " of A in no wedge");
    } else {
      primaryIsA = false;
      fanPts.clear();
      for (const Dir& x : db) fanPts.push_back(B.point(x.far));
      for (std::size_t j = 0; j < da.size(); ++j)
        if (!classify(B.point(b), fanPts, A.point(da[j].far), slots[j]))
          return fail("an edge of A leaves vertex " + std::to_string(b) + " of B in no wedge");
    }
    if (!mergeFans(primaryIsA ? da : db, primaryIsA ? db : da, slots, primaryIsA, merged, g.sharedEdgePieces, scratch, g.error))
      return fail(g.error + " (at merged vertex " + std::to_string(v) + ")");
    rot.insert(rot.end(), merged.begin(), merged.end());
  }
  rotStart[nM] = static_cast<int>(rot.size());
  const int ns = rotStart[nM];

  // The reverse of every piece.
  std::vector<int> owner(ns), twin(ns, -1);
  for (int v = 0; v < nM; ++v)
    for (int s = rotStart[v]; s < rotStart[v + 1]; ++s) owner[s] = v;
  for (int s = 0; s < ns; ++s) {
    const int v = owner[s], w = rot[s].nbr;
    if (w == v || w < 0 || w >= nM) return fail("an edge piece starts and ends at merged vertex " + std::to_string(v));
    for (int t = rotStart[w]; t < rotStart[w + 1]; ++t)
      if (rot[t].nbr == v) {
        twin[s] = t;
        break;
      }
    if (twin[s] < 0) return fail("the edge piece " + std::to_string(v) + "-" + std::to_string(w) + " has no reverse");
  }
  for (int v = 0; v < nM; ++v)
    for (int s = rotStart[v]; s < rotStart[v + 1]; ++s)
      for (int t = s + 1; t < rotStart[v + 1]; ++t)
        if (rot[s].nbr == rot[t].nbr) return fail("two edge pieces join the same two merged vertices");

  // Faces: follow each piece by the next one clockwise from its reverse; fan-triangulate.
  std::vector<char> seen(ns, 0);
  std::vector<int> corners;
  std::vector<int> tris;
  tris.reserve(static_cast<std::size_t>(ns) * 2);
  for (int s0 = 0; s0 < ns; ++s0) {
    if (seen[s0]) continue;
    corners.clear();
    int s = s0;
    do {
      if (seen[s] || static_cast<int>(corners.size()) > ns) return fail("an overlay face does not close");
      seen[s] = 1;
      if (rot[s].faceA != rot[s0].faceA || rot[s].faceB != rot[s0].faceB)
        return fail("an overlay face lies in two faces of " + std::string(rot[s].faceA != rot[s0].faceA ? "A" : "B"));
      corners.push_back(owner[s]);
      const int w = rot[s].nbr, t = twin[s];
      const int deg = rotStart[w + 1] - rotStart[w];
      s = rotStart[w] + (t - rotStart[w] + deg - 1) % deg;
    } while (s != s0);
    const int k = static_cast<int>(corners.size());
    if (k < 3) return fail("an overlay face has only " + std::to_string(k) + " corners");
    ++g.overlayFaces;
    g.largestPolygon = std::max(g.largestPolygon, k);
    for (int i = 1; i + 1 < k; ++i) {
      tris.insert(tris.end(), {corners[0], corners[i], corners[i + 1]});
      g.faceA.push_back(rot[s0].faceA);
      g.faceB.push_back(rot[s0].faceB);
    }
  }
  const long long euler = static_cast<long long>(nM) - ns / 2 + g.overlayFaces;
  if (euler != 2) return fail("the overlay graph has Euler characteristic " + std::to_string(euler) + " instead of 2");
  g.F.resize(static_cast<Eigen::Index>(tris.size() / 3), 3);
  for (std::size_t i = 0; i < tris.size(); ++i) g.F(static_cast<Eigen::Index>(i / 3), static_cast<Eigen::Index>(i % 3)) = tris[i];
  return g;
}

} // namespace spheremorph::core

#include "core/merge/overlay_walk.h"

#include "core/merge/sphere_predicates.h"

#include <algorithm>

namespace spheremorph::core {

namespace {

class Walker {
public:
  Walker(const Connectivity& P, const MatX3d& SP, const Connectivity& Q, const MatX3d& SQ)
      : P_(P), SP_(SP), Q_(Q), SQ_(SQ) {}

  const double* p(int v) const { return SP_.data() + 3 * static_cast<Eigen::Index>(v); }
  const double* q(int v) const { return SQ_.data() + 3 * static_cast<Eigen::Index>(v); }

  // Classifies x against the closed face f of Q; false when x lies outside it.
  bool inClosedFace(int f, const double* x, SphereLocation& loc) const {
    int e[3];
    for (int i = 0; i < 3; ++i) {
      e[i] = sphereOrientation(q(Q_.F(f, i)), q(Q_.F(f, (i + 1) % 3)), x);
      if (e[i] < 0) return false;
    }
    const int zeros = (e[0] == 0) + (e[1] == 0) + (e[2] == 0);
    if (zeros == 0) {
      loc = {SphereLocation::Face, f};
    } else if (zeros == 1) {
      const int i = e[0] == 0 ? 0 : (e[1] == 0 ? 1 : 2);
      loc = {SphereLocation::Edge, 3 * f + i};
    } else {
      // Two edges through x: x is the vertex opposite the remaining edge k (c_k -> c_k+1).
      const int k = e[0] != 0 ? 0 : (e[1] != 0 ? 1 : 2);
      loc = {SphereLocation::Vertex, Q_.F(f, (k + 2) % 3)};
    }
    return true;
  }

  // Finds x by scanning Q's faces (used once, for the first vertex).
  bool locateByScan(const double* x, SphereLocation& loc) const {
    for (int f = 0; f < Q_.faceCount(); ++f)
      if (inClosedFace(f, x, loc)) return true;
    return false;
  }

  // Walks the arc from P-vertex u (located at `start`) to P-vertex w, appending what it meets in
  // the arc's interior to `events` and returning w's location in `end`.
  bool walk(int u, int w, SphereLocation start, std::vector<WalkEvent>& events, SphereLocation& end,
            long long& steps, std::string& error) const {
    const double* U = p(u);
    const double* W = p(w);
    enum class State { InFace, AtVertex, Along } state = State::InFace;
    int cur = start.index;
    switch (start.kind) {
      case SphereLocation::Face: state = State::InFace; break;
      case SphereLocation::Vertex: state = State::AtVertex; break;
      case SphereLocation::Edge: {
        const int h = start.index;
        const int o = sphereOrientation(q(Q_.from(h)), q(Q_.to(h)), W);
        if (o > 0) {
          state = State::InFace;
          cur = Connectivity::face(h);
        } else if (o < 0) {
          state = State::InFace;
          cur = Connectivity::face(Q_.twin[h]);
        } else {
          // The arc runs along this edge: towards to(h) when W is on its side of u.
          const double* c = q(third(h));
          const bool forward = sphereOrientation(U, c, q(Q_.to(h))) == sphereOrientation(U, c, W);
          state = State::Along;
          cur = forward ? h : Q_.twin[h];
        }
        break;
      }
    }
    const long long limit = static_cast<long long>(Q_.faceCount()) + Q_.vertexCount() + 16;
    for (long long k = 0; k < limit; ++k) {
      ++steps;
      if (state == State::InFace) {
        const int f = cur;
        if (inClosedFace(f, W, end)) return true;
        int s[3];
        for (int i = 0; i < 3; ++i) s[i] = sphereOrientation(U, W, q(Q_.F(f, i)));
        bool moved = false;
        for (int i = 0; i < 3 && !moved; ++i) {
          if (s[i] < 0 && s[(i + 1) % 3] > 0) {  // leaves through the interior of edge i
            const int h = 3 * f + i;
            events.push_back({WalkEvent::Cross, h});
            cur = Connectivity::face(Q_.twin[h]);
            moved = true;
          }
        }
        for (int i = 0; i < 3 && !moved; ++i) {
          if (s[i] == 0 && s[(i + 1) % 3] > 0 && s[(i + 2) % 3] < 0) {  // leaves through vertex i
            const int v = Q_.F(f, i);
            events.push_back({WalkEvent::ThroughVertex, v});
            state = State::AtVertex;
            cur = v;
            moved = true;
          }
        }
        if (!moved) return fail(error, u, w, "found no exit from a face");
      } else if (state == State::AtVertex) {
        // Which wedge (or which edge) of the fan around cur the arc leaves through.
        const double* C = q(cur);
        const int h0 = Q_.outgoing[cur];
        int h = h0;
        int o = sphereOrientation(C, q(Q_.to(h)), W);
        bool moved = false;
        int guard = 0;
        do {
          const int hn = Q_.rotateCcw(h);
          const int on = sphereOrientation(C, q(Q_.to(hn)), W);
          if (o >= 0 && on < 0) {
            if (o == 0) {
              state = State::Along;
              cur = h;
            } else {
              state = State::InFace;
              cur = Connectivity::face(h);
            }
            moved = true;
            break;
          }
          h = hn;
          o = on;
        } while (h != h0 && ++guard < 1 << 20);
        if (!moved) return fail(error, u, w, "found no wedge around a vertex");
      } else {
        const int h = cur;
        const int q2 = Q_.to(h);
        const double* c = q(third(h));
        const int t = sphereOrientation(q(q2), c, W);
        if (t == 0) {
          end = {SphereLocation::Vertex, q2};
          return true;
        }
        if (t == sphereOrientation(q(q2), c, q(Q_.from(h)))) {
          end = {SphereLocation::Edge, h};
          return true;
        }
        events.push_back({WalkEvent::ThroughVertex, q2});
        state = State::AtVertex;
        cur = q2;
      }
    }
    return fail(error, u, w, "did not reach its end");
  }

private:
  // The vertex of face(h) that is not on h.
  int third(int h) const { return Q_.F(h / 3, (h % 3 + 2) % 3); }

  static bool fail(std::string& error, int u, int w, const char* what) {
    error = "the walk along edge " + std::to_string(u) + "-" + std::to_string(w) + " " + what +
            " (the sphere maps are not valid embeddings)";
    return false;
  }

  const Connectivity& P_;
  const MatX3d& SP_;
  const Connectivity& Q_;
  const MatX3d& SQ_;
};

bool sameLocation(const Connectivity& Q, const SphereLocation& a, const SphereLocation& b) {
  if (a.kind != b.kind) return false;
  if (a.kind == SphereLocation::Edge) return Q.edgeOf[a.index] == Q.edgeOf[b.index];
  return a.index == b.index;
}

} // namespace

EdgeWalks walkEdges(const Connectivity& P, const MatX3d& SP, const Connectivity& Q, const MatX3d& SQ,
                    const Progress& progress) {
  EdgeWalks out;
  const int nv = P.vertexCount();
  const int ne = P.edgeCount();
  out.location.assign(nv, {});
  out.walked.assign(ne, -1);
  out.eventOffset.assign(ne, 0);
  out.eventCount.assign(ne, 0);
  out.events.reserve(static_cast<std::size_t>(ne) * 2);
  if (nv == 0) return out;
  Walker walker(P, SP, Q, SQ);
  std::vector<char> located(nv, 0);
  if (!walker.locateByScan(walker.p(0), out.location[0])) {
    out.error = "vertex 0 lies in no face of the other map (its sphere map is not a covering)";
    return out;
  }
  located[0] = 1;
  std::vector<int> queue{0};
  queue.reserve(nv);
  long long walkedEdges = 0;
  for (std::size_t qi = 0; qi < queue.size(); ++qi) {
    const int u = queue[qi];
    const int h0 = P.outgoing[u];
    if (h0 < 0) continue;
    int h = h0;
    do {
      const int e = P.edgeOf[h];
      if (out.walked[e] < 0) {
        if ((++walkedEdges & 1023) == 0 && progress.cancelled()) {
          out.cancelled = true;
          return out;
        }
        out.walked[e] = h;
        out.eventOffset[e] = static_cast<int>(out.events.size());
        const int w = P.to(h);
        SphereLocation end;
        if (!walker.walk(u, w, out.location[u], out.events, end, out.steps, out.error)) return out;
        out.eventCount[e] = static_cast<int>(out.events.size()) - out.eventOffset[e];
        if (!located[w]) {
          located[w] = 1;
          out.location[w] = end;
          queue.push_back(w);
        } else if (!sameLocation(Q, out.location[w], end)) {
          out.error = "vertex " + std::to_string(w) + " was located in two different places of the other map";
          return out;
        }
      }
      h = P.rotateCcw(h);
    } while (h >= 0 && h != h0);
  }
  if (static_cast<int>(queue.size()) != nv) out.error = "the mesh has more than one component";
  return out;
}

} // namespace spheremorph::core

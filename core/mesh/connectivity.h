#pragma once
// Half-edge connectivity built on demand from a face matrix (geometry stays in Mesh).
#include "core/mesh/mesh.h"

#include <vector>

namespace spheremorph::core {

// Half-edge connectivity of an oriented manifold triangle mesh. Half-edge h = 3*f + k runs
// from F(f,k) to F(f,(k+1)%3); its face is h/3. Built by buildConnectivity().
struct Connectivity {
  MatX3i F;                      // F: #F x 3, a copy of the faces it was built from
  std::vector<int> twin;         // 3#F: the opposite half-edge, or -1 on a boundary
  std::vector<int> outgoing;     // #V: one half-edge leaving each vertex (a boundary one if the
                                 //     vertex is on a boundary), -1 for isolated vertices
  std::vector<int> edgeOf;       // 3#F: index of the undirected edge of each half-edge
  std::vector<int> edgeHalfEdge; // #E: one half-edge of each undirected edge

  [[nodiscard]] static int face(int h) { return h / 3; }
  [[nodiscard]] static int next(int h) { return 3 * (h / 3) + (h % 3 + 1) % 3; }
  [[nodiscard]] static int prev(int h) { return 3 * (h / 3) + (h % 3 + 2) % 3; }
  [[nodiscard]] int from(int h) const { return F(h / 3, h % 3); }
  [[nodiscard]] int to(int h) const { return F(h / 3, (h % 3 + 1) % 3); }
  [[nodiscard]] int vertexCount() const { return static_cast<int>(outgoing.size()); }
  [[nodiscard]] int faceCount() const { return static_cast<int>(F.rows()); }
  [[nodiscard]] int edgeCount() const { return static_cast<int>(edgeHalfEdge.size()); }
  // The next half-edge leaving from(h), counter-clockwise around it; -1 at a boundary.
  [[nodiscard]] int rotateCcw(int h) const { return twin[prev(h)]; }
  // Neighbouring vertices of v in counter-clockwise order (closed meshes: the full ring).
  [[nodiscard]] std::vector<int> oneRing(int v) const;
};

// Builds connectivity for faces F over `vertexCount` vertices. Throws Error(BadInput) when an
// edge is shared by more than two faces, or by two faces of opposite orientation, or when a
// vertex is non-manifold (its faces form more than one fan).
Connectivity buildConnectivity(const MatX3i& F, int vertexCount);

} // namespace spheremorph::core

#pragma once
// The topological edge walk of thesis Algorithm 3 (after Kent et al.): every spherical edge of one
// map is traced across the faces of the other, so intersections come out in their order along the
// edge at a cost of O(E + I). Degenerate contacts (a vertex on a vertex or on an edge, an edge
// running along an edge) are reported as such, decided by exact orientation predicates.
#include "core/common/progress.h"
#include "core/mesh/connectivity.h"
#include "core/mesh/mesh.h"

#include <cstdint>
#include <string>
#include <vector>

namespace spheremorph::core {

// Where a point of one map lies in the other map: inside a face, in the interior of an edge
// (given by one of its half-edges) or exactly at a vertex.
struct SphereLocation {
  enum Kind : std::uint8_t { Face, Edge, Vertex };
  Kind kind = Face;
  int index = -1;  // face, half-edge or vertex of the other map
};

// One thing met in the interior of a walked edge, in walk order.
struct WalkEvent {
  enum Kind : std::uint8_t { Cross, ThroughVertex };
  Kind kind = Cross;
  int index = -1;  // Cross: the half-edge of Q crossed (of the face the walk left); ThroughVertex: Q's vertex
};

// The result of walking every edge of P over Q.
struct EdgeWalks {
  std::vector<SphereLocation> location;  // #V_P: where each vertex of P lies in Q's map
  std::vector<int> walked;               // #E_P: the half-edge of P each edge was walked along
  std::vector<int> eventOffset;          // #E_P: first event of each edge in `events`
  std::vector<int> eventCount;           // #E_P: number of events of each edge
  std::vector<WalkEvent> events;         // all events, grouped per edge, in walk order
  long long steps = 0;                   // faces and vertices of Q visited (the O(E + I) work)
  bool cancelled = false;
  std::string error;                     // non-empty when the walk found the maps inconsistent
};

// Walks every edge of P (sphere positions SP, #V_P x 3) across Q (SQ) by Algorithm 3: the first
// vertex of P is located by a scan of Q's faces, every other vertex by the walk that reaches it.
// Both maps must be valid spherical triangulations (all faces positively oriented, covering once).
EdgeWalks walkEdges(const Connectivity& P, const MatX3d& SP, const Connectivity& Q, const MatX3d& SQ,
                    const Progress& progress);

} // namespace spheremorph::core

#pragma once
// A mesh simplified on its fold-free sphere map, and a moved coarse map carried back to every
// vertex (issues 13 and 17: the low-distortion map solved on a few thousand vertices first).
#include "core/common/progress.h"
#include "core/mesh/mesh.h"

#include <utility>
#include <vector>

namespace spheremorph::core {

// One half-edge collapse v -> u, undone in place by the refinement.
struct SphereCollapse {
  int v = -1, u = -1;
  int slotsBegin = 0, slotsEnd = 0;  // range in SphereHierarchy::slots: the faces where v became u
  int removed[2] = {-1, -1};         // the two faces that vanished
};

// A coarse level of a mesh whose sphere map stayed fold-free through every collapse.
struct SphereHierarchy {
  MatX3i coarseF;                    // #Fc x 3 faces, indices into coarseVertices
  std::vector<int> coarseVertices;   // #Vc: the full mesh's vertex of each coarse vertex
  MatX3i levelF;                     // #F x 3 the full mesh's faces after the collapses (full indices)
  std::vector<char> faceAlive;       // #F: whether a face of levelF is in the coarse level
  std::vector<SphereCollapse> collapses;
  std::vector<std::pair<int, int>> slots;  // (face, corner) rewritten by the collapses
  // Where each removed vertex lies on the coarse surface: a row of coarseF (-1 for a coarse
  // vertex) and barycentric coordinates in its corners, tracked through the collapses (MAPS).
  std::vector<int> parameterFace;
  std::vector<Eigen::Vector3d> parameterBary;
};

// Collapses edges of (V, F), shortest on the surface first, until targetVertices are left (or no
// collapse is admissible): a collapse must keep every spherical triangle of `sphere` (#V x 3, a
// fold-free map) positively oriented (exact predicate) and must not remove a vertex in `keep`.
SphereHierarchy simplifyOnSphere(const MatX3d& V, const MatX3i& F, const MatX3d& sphere, const std::vector<int>& keep,
                                 int targetVertices, Progress& progress);

// The rows of M (#V x k) at the coarse vertices.
MatX3d coarseRows(const SphereHierarchy& h, const MatX3d& M);

// A moved coarse map carried back to every vertex.
struct ProlongedSphereMap {
  bool ok = false;
  MatX3d sphere;        // #V x 3 unit rows, every face positively oriented (exact predicate)
  int fallbacks = 0;    // vertices left off their carried points, where those would fold a triangle
};

// Carries a moved coarse map (`moved`, #Vc x 3, fold-free) onto every vertex: each removed vertex
// goes where the moved coarse triangle it lies on puts it (its parameter), re-inserted in reverse
// collapse order; where that would fold a triangle it goes just off the vertex it was collapsed
// into and is then pulled towards its point by barrier steps.
ProlongedSphereMap prolongSphereMap(const SphereHierarchy& h, const MatX3d& moved,
                                    Progress& progress);

} // namespace spheremorph::core

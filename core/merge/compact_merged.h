#pragma once
// A compact merged mesh (issue 17): the exact overlay simplified by edge collapses whose cost is the
// quadric error at both ends, within a two-sided error bound of both models.
#include "core/common/log.h"
#include "core/common/progress.h"
#include "core/common/status.h"
#include "core/merge/merged_mesh.h"
#include "core/mesh/surface_distance.h"

#include <string>

namespace spheremorph::core {

// Settings of compactMergedMesh().
struct CompactOptions {
  double maxError = 0.001;  // the bound E, a fraction of each model's bounding-box diagonal (> 0)
  int threads = 2;          // for the distance measurement
  LogSink log;              // receives one summary line
};

// What one compaction did and what it measured.
struct CompactStats {
  int facesBefore = 0, facesAfter = 0;
  int verticesBefore = 0, verticesAfter = 0;
  int attempts = 0;               // simplifications run (the envelope halves after a measured miss)
  double envelope = 0;            // the envelope of the accepted attempt, a fraction of the diagonal
  TwoSidedDistance onA, onB;      // frame 0 against A, the last frame against B (fractions of each diagonal)
  bool compacted = false;         // false: no attempt kept the bound, the exact overlay is returned
  double simplifySeconds = 0, measureSeconds = 0, seconds = 0;  // the collapses, the distances, in all
};

// The compact merged mesh, or the exact one when no attempt kept the bound.
struct CompactResult {
  Status status = Status::Ok;
  std::string message;
  MergedMesh merged;
  CompactStats stats;
};

// Simplifies the exact overlay `merged` of `a` and `b` (b as merged, i.e. aligned) by half-edge
// collapses (CGAL Surface_mesh_simplification), cheapest first by the sum of the Garland–Heckbert
// quadric errors at A's and at B's positions, each scaled by its model's diagonal. Only merged
// vertices made by edge crossings are removed: every vertex of A and of B stays, with its exact
// positions and attributes, so the pairs and a_vertex_to_merged stay valid; the survivors keep
// all their attributes. A collapse is refused when any face it changes would be degenerate or turn
// against the face of A (of B) it lies over, at either end (exact predicates), would not be
// positively oriented on the sphere (exact), would leave the polyhedral envelope of A or of B
// (CGAL::Polyhedral_envelope, width E times the diagonal), or would move a material boundary.
// Afterwards both ends are measured both ways (surfaceDistance); above E the envelope halves and
// the simplification reruns (three attempts at most), after which the exact overlay is returned
// with compacted = false. The result is checked closed, manifold, Euler 2 like every merged mesh.
CompactResult compactMergedMesh(const MergedMesh& merged, const Mesh& a, const Mesh& b, const CompactOptions& options,
                                Progress& progress = nullProgress());

} // namespace spheremorph::core

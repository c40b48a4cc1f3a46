#pragma once
// Overlaying two spherical maps into the merged topology (thesis §2.3, Algorithm 3).
#include "core/common/log.h"
#include "core/common/progress.h"
#include "core/common/status.h"
#include "core/merge/compact_merged.h"
#include "core/merge/merged_mesh.h"
#include "core/merge/overlay_relaxation.h"
#include "core/mesh/mesh.h"

#include <optional>
#include <string>

namespace spheremorph::core {

// Settings of mergeSphereMaps().
struct MergeOptions {
  LogSink log;          // receives one summary line per stage
  bool parallel = true;  // walk A over B and B over A on two threads
};

// Counts and timings of one merge.
struct MergeStats {
  int intersections = 0;        // proper edge crossings
  int sharedVertices = 0;       // vertices of A exactly at a vertex of B
  int aVerticesOnBEdges = 0;    // vertices of A exactly inside an edge of B
  int bVerticesOnAEdges = 0;    // vertices of B exactly inside an edge of A
  int sharedEdgePieces = 0;     // pieces of edges where an edge of A runs along an edge of B
  int overlayFaces = 0;         // convex spherical polygons before triangulation
  int largestPolygon = 0;       // most corners of an overlay face
  int sphereDegenerateFaces = 0;  // merged faces whose rounded sphere positions are not positively
                                  // oriented (exact test; only near-degenerate inputs produce any)
  long long walkSteps = 0;      // faces and vertices visited by both walks (grows as E_A + E_B + I)
  double walkSeconds = 0, buildSeconds = 0, attributeSeconds = 0, checkSeconds = 0, totalSeconds = 0;
};

// The merged mesh, or a status and a message naming the stage that failed.
struct MergeResult {
  Status status = Status::Ok;
  std::string message;
  MergedMesh merged;
  MergeStats stats;
  std::optional<CompactStats> compaction;  // set when the pipeline compacted the overlay (--max-error)
  std::optional<OverlayRelaxStats> relaxation;  // set when the pipeline relaxed it (--overlay relaxed)
};

// Sets the merged vertices' positions, normals, texture coordinates and tangents on both models
// from their surface points onA and onB (b: B as merged).
void carryAttributes(MergedMesh& m, const Mesh& a, const Mesh& b);

// Overlays the sphere maps of A and B (#V x 3 unit vectors each, valid spherical triangulations)
// and builds the merged mesh: edges are intersected by the topological walk of Algorithm 3, every
// combinatorial decision is an exact orientation predicate, degenerate contacts (shared vertices,
// vertices on edges, collinear edges, identical maps) are merged exactly, the convex overlay faces
// are fan-triangulated, and every merged vertex is projected back onto both original models
// (Figure 2.10). The result is checked (closed, manifold, one component, Euler 2, no degenerate
// face) before it is returned.
MergeResult mergeSphereMaps(const Mesh& a, const MatX3d& sphereA, const Mesh& b, const MatX3d& sphereB,
                            const MergeOptions& options, Progress& progress = nullProgress());

} // namespace spheremorph::core

#pragma once
// The planar graph of two overlaid sphere maps and its faces (thesis §2.3, Figure 2.8 b–c): merged
// vertices, the edge pieces between them, the cyclic order of pieces around every merged vertex,
// and the convex overlay faces traced from it and fan-triangulated.
#include "core/common/progress.h"
#include "core/merge/merged_mesh.h"
#include "core/merge/overlay_walk.h"
#include "core/mesh/connectivity.h"

#include <string>
#include <vector>

namespace spheremorph::core {

// The overlay of A and B as merged vertices and triangles, before geometry is attached.
struct OverlayGraph {
  int vertexCount = 0;                      // merged vertices: #V_A first (same order), then the rest
  std::vector<MergedVertexOrigin> origin;   // #Mv
  std::vector<int> aVertex, bVertex;        // #Mv: the vertex of A / of B it is, or -1
  std::vector<int> aEdge, bEdge;            // #Mv: the edge of A / of B whose interior holds it, or -1
  std::vector<int> bToMerged;               // #V_B
  MatX3i F;                                 // triangles, counter-clockwise on the sphere
  std::vector<int> faceA, faceB;            // per triangle: the face of A / B it lies in
  int intersections = 0, sharedVertices = 0, aVerticesOnBEdges = 0, bVerticesOnAEdges = 0;
  int sharedEdgePieces = 0, overlayFaces = 0, largestPolygon = 0;
  bool cancelled = false;
  std::string error;                        // non-empty when the overlay is inconsistent
};

// Builds the overlay from the two edge walks (A over B and B over A). Every cyclic order is
// decided from the maps' connectivity and exact orientation predicates on the input points only;
// intersections keep the order in which the walks met them.
OverlayGraph buildOverlayGraph(const Connectivity& CA, const MatX3d& SA, const EdgeWalks& WA,
                               const Connectivity& CB, const MatX3d& SB, const EdgeWalks& WB,
                               const Progress& progress);

} // namespace spheremorph::core

#pragma once
// Concavity intensity I(V): distance of each vertex from the convex hull of the solid (thesis §3.2.1,
// Definition 1).
#include "core/common/progress.h"
#include "core/common/status.h"
#include "core/mesh/mesh.h"

#include <string>
#include <vector>

namespace spheremorph::core {

// Options of computeConcavity().
struct ConcavityOptions {
  // Hull vertices get exactly 0; others whose distance is below this fraction of the bounding-box
  // diagonal are also reported as 0 (rounding noise of the plane evaluation).
  double zeroTolerance = 1e-12;
};

// Per-vertex concavity intensity and the convex hull it was measured against.
struct ConcavityResult {
  Status status = Status::Ok;
  std::string message;
  Eigen::VectorXd intensity;      // #V distances from the hull boundary (>= 0, 0 on the hull)
  Eigen::VectorXd normalised;     // #V intensity / bounding-box diagonal (scale-free)
  std::vector<char> onHull;       // #V 1 when the vertex is a vertex of the convex hull
  MatX3d hullV;                   // hull vertices (#H x 3)
  MatX3i hullF;                   // hull triangles, outward (#HF x 3)
  double diagonal = 0;            // bounding-box diagonal of the mesh
  double maxIntensity = 0;
};

// Computes I(V) with CGAL's convex_hull_3: for a point inside a convex polytope the distance to
// the boundary is the smallest distance to a facet's supporting plane.
ConcavityResult computeConcavity(const Mesh& mesh, const ConcavityOptions& options, Progress& progress);

} // namespace spheremorph::core

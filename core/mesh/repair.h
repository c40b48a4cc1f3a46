#pragma once
// Opt-in repair that makes what it can of a mesh closed, oriented and genus-0, reporting each change.
#include "core/common/progress.h"
#include "core/mesh/mesh.h"

#include <string>
#include <vector>

namespace spheremorph::core {

// Which repairs repairMesh() may apply.
struct RepairOptions {
  bool weldVertices = true;        // merge vertices on open edges at exactly the same position
  bool dropDegenerate = true;      // drop faces using a vertex twice or with zero area
  bool dropDuplicates = true;      // drop faces repeating an earlier face's vertex set
  bool dropUnreferenced = true;    // drop vertices no face uses
  bool orientOutward = true;       // orient all faces consistently, enclosing positive volume
  bool keepLargestComponent = false;  // only when asked: drop every component but the largest
  bool fillHoles = true;           // close boundary loops (CGAL hole filling, refinement, fairing)
};

// The repaired mesh and one sentence per change made ("welded 12 vertices").
struct RepairResult {
  Mesh mesh;
  std::vector<std::string> repairs;
};

// Repairs a copy of `mesh`. Attributes (normals, UVs, tangents, materials) follow the vertices
// and faces they belong to; vertices added by hole filling get interpolated attributes.
RepairResult repairMesh(const Mesh& mesh, const RepairOptions& options, Progress& progress = nullProgress());

} // namespace spheremorph::core

#pragma once
// Opt-in repair that makes what it can of a mesh closed, oriented and genus-0, reporting each change.
// The steps are CGAL Polygon Mesh Processing functions, run in this order:
//   1. repair_polygon_soup (faces with a repeated corner, duplicate faces, unused vertices) and,
//      our own, faces whose three corners are collinear;
//   2. orient_polygon_soup (consistent orientation; cuts non-manifold edges and vertices apart);
//   3. polygon_soup_to_polygon_mesh;
//   4. stitch_borders (welds coincident vertices, only along open edges);
//   5. duplicate_non_manifold_vertices;
//   6. keep_largest_connected_components, when asked;
//   7. triangulate_refine_and_fair_hole for every hole, triangulate_hole where fairing fails;
//   8. orient_to_bound_a_volume (outward), last, once the surface is closed (for a surface that
//      intersects itself, which it does not accept, the sign of each component's volume decides).
// Each step is followed by validateMesh() and logged only when it changed something.
//
// Attributes:
// - vertex order: the input vertices that survive keep their relative order and come first (a
//   vertex duplicated at a non-manifold edge or vertex is followed by its copies); vertices added
//   by hole filling come last. Faces likewise keep their order and first corner, new ones last;
//   so a mesh that needs no repair comes back identical.
// - UVs survive on every vertex that came from the input (a welded vertex keeps the UV of the
//   copy that survived); vertices added in a hole get a harmonic interpolation of the UVs around it.
// - normals survive; where a vertex's faces were turned and its normal then points against the
//   surface, it is negated. Vertices added in a hole get area-weighted normals of the surface.
// - tangents are recomputed from UVs and normals (computeTangents) when the input had them.
// - materials: every face keeps its material; a face added in a hole takes the material of the
//   face across the hole's border.
#include "core/common/progress.h"
#include "core/mesh/mesh.h"
#include "core/mesh/validate.h"

#include <string>
#include <vector>

namespace spheremorph::core {

// Which repairs repairMesh() may apply.
struct RepairOptions {
  bool cleanSoup = true;           // drop degenerate and duplicate faces and unused vertices
  bool weldVertices = true;        // stitch open edges whose end points coincide
  bool orientOutward = true;       // orient each closed component to enclose positive volume
  bool keepLargestComponent = false;  // only when asked: drop every component but the largest
  bool fillHoles = true;           // close boundary loops (triangulate, refine and fair)
};

// The repaired mesh and one sentence per change made ("welded 12 coincident vertices").
struct RepairResult {
  Mesh mesh;
  std::vector<std::string> repairs;
  ValidationReport report;         // validateMesh() of `mesh`
};

// Repairs a copy of `mesh` by the steps listed at the top of this header. A mesh with face
// indices out of range or non-finite coordinates is returned unchanged (validation names why).
RepairResult repairMesh(const Mesh& mesh, const RepairOptions& options, Progress& progress = nullProgress());

// What the user could try when a repaired mesh is still not morphable.
struct RepairAdvice {
  std::string text;          // one sentence; "" when the mesh is morphable or nothing is known to help
  bool keepLargest = false;  // repairing again with keepLargestComponent would help
};

// Advice for a mesh repaired with `used` whose validation is `report`.
RepairAdvice repairAdvice(const ValidationReport& report, const RepairOptions& used);

// Whether repair() may make a model with this validation morphable (holes, duplicates, degenerate
// faces, several components); false when it already is, or when only a different model helps (a
// closed, manifold, oriented single surface with handles; a flat sheet; invalid numbers; no faces).
bool repairMayHelp(const ValidationReport& report);

} // namespace spheremorph::core

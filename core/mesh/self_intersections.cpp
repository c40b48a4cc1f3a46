#include "core/mesh/self_intersections.h"

#include "core/mesh/cgal_surface_mesh.h"

#include <CGAL/Polygon_mesh_processing/self_intersections.h>

#include <iterator>
#include <utility>
#include <vector>

namespace spheremorph::core {

std::int64_t countSelfIntersections(const MatX3d& V, const MatX3i& F) {
  const CgalSurfaceMesh sm = toCgalSurfaceMesh(V, F);
  std::vector<std::pair<CgalSurfaceMesh::Face_index, CgalSurfaceMesh::Face_index>> pairs;
  CGAL::Polygon_mesh_processing::self_intersections(sm, std::back_inserter(pairs));
  return static_cast<std::int64_t>(pairs.size());
}

} // namespace spheremorph::core

#include "core/mesh/subdivision.h"

#include "core/mesh/cgal_surface_mesh.h"

#include <CGAL/subdivision_method_3.h>

#include <string>

namespace spheremorph::core {

Mesh loopSubdivision(const Mesh& mesh, int iterations) {
  CgalSurfaceMesh sm = toCgalSurfaceMesh(mesh.V, mesh.F);
  if (iterations > 0)
    CGAL::Subdivision_method_3::Loop_subdivision(sm, CGAL::parameters::number_of_iterations(iterations));
  Mesh out;
  out.V = positionsOfCgalSurfaceMesh(sm);
  out.F = facesOfCgalSurfaceMesh(sm);
  out.name = iterations > 0 ? mesh.name + " (Loop x" + std::to_string(1 << (2 * iterations)) + ")" : mesh.name;
  return out;
}

} // namespace spheremorph::core

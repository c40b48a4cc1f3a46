#pragma once
// Our plain mesh as a CGAL Surface_mesh (Epick), for the .cpp files that call CGAL PMP. Include it
// only from .cpp files: headers stay free of CGAL (STYLE, "CGAL PMP").
#include "core/mesh/mesh.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/iterator.h>

#include <vector>

namespace spheremorph::core {

using CgalKernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using CgalSurfaceMesh = CGAL::Surface_mesh<CgalKernel::Point_3>;

// V: #V x 3 positions, F: #F x 3 faces; vertex i and face f keep their indices.
inline CgalSurfaceMesh toCgalSurfaceMesh(const MatX3d& V, const MatX3i& F) {
  CgalSurfaceMesh sm;
  std::vector<CgalSurfaceMesh::Vertex_index> vertex;
  vertex.reserve(static_cast<std::size_t>(V.rows()));
  for (Eigen::Index i = 0; i < V.rows(); ++i) vertex.push_back(sm.add_vertex(CgalKernel::Point_3(V(i, 0), V(i, 1), V(i, 2))));
  for (Eigen::Index f = 0; f < F.rows(); ++f) sm.add_face(vertex[F(f, 0)], vertex[F(f, 1)], vertex[F(f, 2)]);
  return sm;
}

// The faces of a Surface_mesh without removed elements (#F x 3, CGAL's vertex indices).
inline MatX3i facesOfCgalSurfaceMesh(const CgalSurfaceMesh& sm) {
  MatX3i F(static_cast<Eigen::Index>(sm.number_of_faces()), 3);
  for (auto f : sm.faces()) {
    int k = 0;
    for (auto v : CGAL::vertices_around_face(sm.halfedge(f), sm)) F(static_cast<int>(f.idx()), k++) = static_cast<int>(v.idx());
  }
  return F;
}

// The positions of a Surface_mesh without removed elements (#V x 3).
inline MatX3d positionsOfCgalSurfaceMesh(const CgalSurfaceMesh& sm) {
  MatX3d V(static_cast<Eigen::Index>(sm.number_of_vertices()), 3);
  for (auto v : sm.vertices()) {
    const auto& p = sm.point(v);
    V.row(static_cast<int>(v.idx())) << p.x(), p.y(), p.z();
  }
  return V;
}

} // namespace spheremorph::core

#include "core/mesh/repair.h"

#include "core/common/status.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/triangulate_hole.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <array>
#include <deque>
#include <map>
#include <numeric>
#include <set>
#include <unordered_map>

namespace spheremorph::core {

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using SurfaceMesh = CGAL::Surface_mesh<Kernel::Point_3>;
namespace PMP = CGAL::Polygon_mesh_processing;

std::uint64_t edgeKey(int a, int b) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) | static_cast<std::uint32_t>(b);
}

int findRoot(std::vector<int>& parent, int x) {
  while (parent[static_cast<std::size_t>(x)] != x)
    x = parent[static_cast<std::size_t>(x)] = parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(x)])];
  return x;
}

// Keeps the faces where keep[f] is true, preserving attributes.
void filterFaces(Mesh& m, const std::vector<char>& keep) {
  const Eigen::Index n = std::count(keep.begin(), keep.end(), 1);
  MatX3i F(n, 3);
  Eigen::VectorXi mat(m.faceMaterial.size() == m.F.rows() ? n : 0);
  Eigen::Index j = 0;
  for (Eigen::Index f = 0; f < m.F.rows(); ++f) {
    if (!keep[static_cast<std::size_t>(f)]) continue;
    F.row(j) = m.F.row(f);
    if (mat.size()) mat(j) = m.faceMaterial(f);
    ++j;
  }
  m.F = F;
  m.faceMaterial = mat;
}

// Renumbers vertices by `remap` (old -> new, -1 dropped) into `count` vertices.
void remapVertices(Mesh& m, const std::vector<int>& remap, int count) {
  auto pick = [&](auto& M) {
    if (M.rows() != m.V.rows()) return;
    std::decay_t<decltype(M)> out(count, M.cols());
    for (std::size_t i = 0; i < remap.size(); ++i)
      if (remap[i] >= 0) out.row(remap[i]) = M.row(static_cast<Eigen::Index>(i));
    M = out;
  };
  pick(m.N);
  pick(m.UV);
  pick(m.T);
  pick(m.V);
  for (Eigen::Index f = 0; f < m.F.rows(); ++f)
    for (int k = 0; k < 3; ++k) m.F(f, k) = remap[static_cast<std::size_t>(m.F(f, k))];
}

// Vertex components (union of face vertices); returns the root of each face.
std::vector<int> faceComponents(const Mesh& m) {
  std::vector<int> parent(static_cast<std::size_t>(m.V.rows()));
  std::iota(parent.begin(), parent.end(), 0);
  for (Eigen::Index f = 0; f < m.F.rows(); ++f) {
    const int a = findRoot(parent, m.F(f, 0));
    parent[static_cast<std::size_t>(findRoot(parent, m.F(f, 1)))] = a;
    parent[static_cast<std::size_t>(findRoot(parent, m.F(f, 2)))] = a;
  }
  std::vector<int> comp(static_cast<std::size_t>(m.F.rows()));
  for (Eigen::Index f = 0; f < m.F.rows(); ++f) comp[static_cast<std::size_t>(f)] = findRoot(parent, m.F(f, 0));
  return comp;
}

std::string counted(int n, const char* one, const char* many) { return std::to_string(n) + " " + (n == 1 ? one : many); }

void flipFace(Mesh& m, Eigen::Index f) { std::swap(m.F(f, 1), m.F(f, 2)); }

// Orients faces consistently by a breadth-first walk across two-face edges. Returns the number
// of faces flipped, or -1 when a component cannot be oriented (Möbius-like).
int orientConsistently(Mesh& m) {
  std::unordered_map<std::uint64_t, std::vector<int>> byEdge;
  for (Eigen::Index f = 0; f < m.F.rows(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int a = m.F(f, k), b = m.F(f, (k + 1) % 3);
      byEdge[edgeKey(std::min(a, b), std::max(a, b))].push_back(static_cast<int>(f));
    }
  std::vector<char> visited(static_cast<std::size_t>(m.F.rows()), 0);
  int flipped = 0;
  bool conflict = false;
  auto usesDirected = [&](int f, int a, int b) {
    for (int k = 0; k < 3; ++k)
      if (m.F(f, k) == a && m.F(f, (k + 1) % 3) == b) return true;
    return false;
  };
  for (Eigen::Index seed = 0; seed < m.F.rows(); ++seed) {
    if (visited[static_cast<std::size_t>(seed)]) continue;
    std::deque<int> queue{static_cast<int>(seed)};
    visited[static_cast<std::size_t>(seed)] = 1;
    while (!queue.empty()) {
      const int f = queue.front();
      queue.pop_front();
      for (int k = 0; k < 3; ++k) {
        const int a = m.F(f, k), b = m.F(f, (k + 1) % 3);
        const auto& faces = byEdge[edgeKey(std::min(a, b), std::max(a, b))];
        if (faces.size() != 2) continue;
        const int g = faces[0] == f ? faces[1] : faces[0];
        const bool same = usesDirected(g, a, b);
        if (!visited[static_cast<std::size_t>(g)]) {
          visited[static_cast<std::size_t>(g)] = 1;
          if (same) {
            flipFace(m, g);
            ++flipped;
          }
          queue.push_back(g);
        } else if (same) {
          conflict = true;
        }
      }
    }
  }
  return conflict ? -1 : flipped;
}

struct HoleFill {
  int holes = 0;
  int failed = 0;
  int addedVertices = 0;
  int addedFaces = 0;
  bool ran = false;
};

// Fills every boundary loop with CGAL's triangulate, refine and fair.
HoleFill fillHoles(Mesh& m, Progress& progress) {
  HoleFill result;
  SurfaceMesh sm;
  const int nv = static_cast<int>(m.V.rows());
  std::vector<SurfaceMesh::Vertex_index> vids;
  vids.reserve(static_cast<std::size_t>(nv));
  for (int i = 0; i < nv; ++i) vids.push_back(sm.add_vertex(Kernel::Point_3(m.V(i, 0), m.V(i, 1), m.V(i, 2))));
  std::vector<int> faceOfSm;
  for (Eigen::Index f = 0; f < m.F.rows(); ++f) {
    const auto fi = sm.add_face(vids[static_cast<std::size_t>(m.F(f, 0))], vids[static_cast<std::size_t>(m.F(f, 1))],
                                vids[static_cast<std::size_t>(m.F(f, 2))]);
    if (fi == SurfaceMesh::null_face()) return result;  // not a manifold surface: cannot fill
  }
  result.ran = true;
  std::vector<SurfaceMesh::Halfedge_index> borders;
  std::set<SurfaceMesh::Halfedge_index> seen;
  for (auto h : sm.halfedges()) {
    if (!sm.is_border(h) || seen.count(h)) continue;
    borders.push_back(h);
    for (auto g : CGAL::halfedges_around_face(h, sm)) seen.insert(g);
  }
  const int originalFaces = static_cast<int>(sm.number_of_faces());
  std::vector<int> holeMaterial;
  for (std::size_t i = 0; i < borders.size(); ++i) {
    if (progress.cancelled()) throw Error(Status::Cancelled, "repair cancelled");
    progress.report(static_cast<double>(i) / static_cast<double>(borders.size()), "filling holes");
    const auto adjacent = sm.face(sm.opposite(borders[i]));
    const int material = m.faceMaterial.size() == m.F.rows() && adjacent != SurfaceMesh::null_face()
                             ? m.faceMaterial(static_cast<Eigen::Index>(adjacent.idx()))
                             : -1;
    std::vector<SurfaceMesh::Face_index> newFaces;
    std::vector<SurfaceMesh::Vertex_index> newVerts;
    const auto before = sm.number_of_faces();
    PMP::triangulate_refine_and_fair_hole(sm, borders[i], std::back_inserter(newFaces), std::back_inserter(newVerts));
    if (sm.number_of_faces() == before) {
      ++result.failed;
      continue;
    }
    ++result.holes;
    result.addedVertices += static_cast<int>(newVerts.size());
    for (std::size_t k = 0; k < newFaces.size(); ++k) holeMaterial.push_back(material);
  }
  // Back to matrices: Surface_mesh appends new vertices and faces after the old ones.
  const int total = static_cast<int>(sm.number_of_vertices());
  MatX3d V(total, 3);
  for (auto v : sm.vertices()) {
    const auto& p = sm.point(v);
    V.row(static_cast<Eigen::Index>(v.idx())) << p.x(), p.y(), p.z();
  }
  MatX3i F(static_cast<Eigen::Index>(sm.number_of_faces()), 3);
  for (auto f : sm.faces()) {
    int k = 0;
    for (auto v : CGAL::vertices_around_face(sm.halfedge(f), sm)) F(static_cast<Eigen::Index>(f.idx()), k++) = static_cast<int>(v.idx());
  }
  result.addedFaces = static_cast<int>(F.rows()) - originalFaces;
  if (m.faceMaterial.size() == m.F.rows()) {
    Eigen::VectorXi mat(F.rows());
    mat.head(m.faceMaterial.size()) = m.faceMaterial;
    for (Eigen::Index f = m.faceMaterial.size(); f < F.rows(); ++f) {
      const std::size_t idx = static_cast<std::size_t>(f - m.faceMaterial.size());
      mat(f) = idx < holeMaterial.size() && holeMaterial[idx] >= 0 ? holeMaterial[idx] : 0;
    }
    m.faceMaterial = mat;
  }
  const Eigen::Index oldCount = m.V.rows();
  auto extend = [&](auto& M) {
    if (M.rows() != oldCount || total == oldCount) return;
    std::decay_t<decltype(M)> out(total, M.cols());
    out.topRows(oldCount) = M;
    // New vertices take the attributes of the nearest old vertex (UVs of a filled hole have no
    // true value; this keeps them in the texture's range).
    for (int i = static_cast<int>(oldCount); i < total; ++i) {
      Eigen::Index best = 0;
      (m.V.topRows(oldCount).rowwise() - V.row(i)).rowwise().squaredNorm().minCoeff(&best);
      out.row(i) = M.row(best);
    }
    M = out;
  };
  extend(m.UV);
  const bool hadNormals = m.hasNormals();
  m.T.resize(0, 4);
  m.V = V;
  m.F = F;
  if (hadNormals) m.N = vertexNormals(m.V, m.F);
  return result;
}

} // namespace

RepairResult repairMesh(const Mesh& input, const RepairOptions& options, Progress& progress) {
  RepairResult out;
  Mesh m = input;
  auto& log = out.repairs;

  if (options.weldVertices && m.V.rows() > 0) {
    // Only vertices on open edges are welded: two coincident vertices inside a closed surface
    // are distinct points of it (welding them would pinch the surface into a non-manifold vertex).
    std::unordered_map<std::uint64_t, int> edgeUse;
    for (Eigen::Index f = 0; f < m.F.rows(); ++f)
      for (int k = 0; k < 3; ++k) {
        const int a = m.F(f, k), b = m.F(f, (k + 1) % 3);
        ++edgeUse[edgeKey(std::min(a, b), std::max(a, b))];
      }
    std::vector<char> onBoundary(static_cast<std::size_t>(m.V.rows()), 0);
    for (const auto& [k, n] : edgeUse)
      if (n == 1) onBoundary[k >> 32] = onBoundary[k & 0xffffffffu] = 1;
    std::map<std::array<double, 3>, int> unique;
    std::vector<int> remap(static_cast<std::size_t>(m.V.rows()));
    int count = 0;
    for (Eigen::Index i = 0; i < m.V.rows(); ++i) {
      if (!onBoundary[static_cast<std::size_t>(i)]) {
        remap[static_cast<std::size_t>(i)] = count++;
        continue;
      }
      const std::array<double, 3> key{m.V(i, 0), m.V(i, 1), m.V(i, 2)};
      auto [it, inserted] = unique.emplace(key, count);
      if (inserted) ++count;
      remap[static_cast<std::size_t>(i)] = it->second;
    }
    const int merged = static_cast<int>(m.V.rows()) - count;
    if (merged > 0) {
      remapVertices(m, remap, count);
      log.push_back("welded " + counted(merged, "coincident vertex", "coincident vertices"));
    }
  }
  if (options.dropDegenerate) {
    std::vector<char> keep(static_cast<std::size_t>(m.F.rows()), 1);
    int dropped = 0;
    for (Eigen::Index f = 0; f < m.F.rows(); ++f) {
      const int a = m.F(f, 0), b = m.F(f, 1), c = m.F(f, 2);
      bool bad = a == b || b == c || a == c;
      if (!bad) {
        const auto P = [&](int i) { return Kernel::Point_3(m.V(i, 0), m.V(i, 1), m.V(i, 2)); };
        bad = m.V.row(a).allFinite() && m.V.row(b).allFinite() && m.V.row(c).allFinite() && CGAL::collinear(P(a), P(b), P(c));
      }
      if (bad) {
        keep[static_cast<std::size_t>(f)] = 0;
        ++dropped;
      }
    }
    if (dropped) {
      filterFaces(m, keep);
      log.push_back("dropped " + counted(dropped, "degenerate face", "degenerate faces"));
    }
  }
  if (options.dropDuplicates) {
    std::set<std::array<int, 3>> seen;
    std::vector<char> keep(static_cast<std::size_t>(m.F.rows()), 1);
    int dropped = 0;
    for (Eigen::Index f = 0; f < m.F.rows(); ++f) {
      std::array<int, 3> s{m.F(f, 0), m.F(f, 1), m.F(f, 2)};
      std::sort(s.begin(), s.end());
      if (!seen.insert(s).second) {
        keep[static_cast<std::size_t>(f)] = 0;
        ++dropped;
      }
    }
    if (dropped) {
      filterFaces(m, keep);
      log.push_back("dropped " + counted(dropped, "duplicate face", "duplicate faces"));
    }
  }
  if (options.keepLargestComponent && m.F.rows() > 0) {
    const auto comp = faceComponents(m);
    std::unordered_map<int, int> size;
    for (int c : comp) ++size[c];
    if (size.size() > 1) {
      const int best = std::max_element(size.begin(), size.end(), [](auto& a, auto& b) { return a.second < b.second; })->first;
      std::vector<char> keep(comp.size());
      for (std::size_t f = 0; f < comp.size(); ++f) keep[f] = comp[f] == best;
      filterFaces(m, keep);
      log.push_back("kept the largest of " + std::to_string(size.size()) + " components (" +
                    std::to_string(size[best]) + " faces), dropped the others");
    }
  }
  if (options.dropUnreferenced && m.V.rows() > 0) {
    std::vector<int> remap(static_cast<std::size_t>(m.V.rows()), -1);
    for (Eigen::Index f = 0; f < m.F.rows(); ++f)
      for (int k = 0; k < 3; ++k) remap[static_cast<std::size_t>(m.F(f, k))] = 0;
    int count = 0;
    for (int& r : remap)
      if (r == 0) r = count++;
    const int dropped = static_cast<int>(m.V.rows()) - count;
    if (dropped) {
      remapVertices(m, remap, count);
      log.push_back("dropped " + counted(dropped, "unused vertex", "unused vertices"));
    }
  }
  if (options.orientOutward) {
    const int flipped = orientConsistently(m);
    if (flipped > 0) log.push_back("flipped " + counted(flipped, "face", "faces") + " to orient the surface consistently");
    if (flipped < 0) log.push_back("could not orient the faces consistently (the surface is not orientable)");
  }
  if (options.fillHoles && m.F.rows() > 0) {
    const HoleFill fill = fillHoles(m, progress);
    if (fill.holes)
      log.push_back("filled " + counted(fill.holes, "hole", "holes") + " with " + counted(fill.addedFaces, "face", "faces") + " and " +
                    counted(fill.addedVertices, "new vertex", "new vertices") + " (refined and faired)");
    if (fill.failed) log.push_back("could not fill " + counted(fill.failed, "hole", "holes"));
  }
  if (options.orientOutward && m.F.rows() > 0) {
    const auto comp = faceComponents(m);
    std::unordered_map<int, double> volume;
    for (Eigen::Index f = 0; f < m.F.rows(); ++f) {
      const Eigen::Vector3d a = m.V.row(m.F(f, 0)), b = m.V.row(m.F(f, 1)), c = m.V.row(m.F(f, 2));
      volume[comp[static_cast<std::size_t>(f)]] += a.dot(b.cross(c));
    }
    int flippedComponents = 0;
    for (const auto& [c, vol] : volume)
      if (vol < 0) {
        ++flippedComponents;
        for (Eigen::Index f = 0; f < m.F.rows(); ++f)
          if (comp[static_cast<std::size_t>(f)] == c) flipFace(m, f);
      }
    if (flippedComponents)
      log.push_back("turned " + std::string(flippedComponents == 1 ? "the surface" : std::to_string(flippedComponents) + " components") +
                    " outside in (its faces pointed inward)");
    if (flippedComponents && m.hasNormals()) m.N = -m.N;
  }
  out.mesh = std::move(m);
  return out;
}

} // namespace spheremorph::core

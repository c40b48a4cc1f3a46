#include "core/mesh/validate.h"

#include "core/mesh/edge_key.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <boost/pending/disjoint_sets.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <unordered_map>
#include <unordered_set>

namespace spheremorph::core {

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;

const char* const kFlatProblem = "the surface encloses no volume (it is flat), so its inside and outside cannot be told apart";

std::string plural(int n, const char* one, const char* many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

// True when every referenced vertex lies in one plane (exact predicates): no closing of its holes
// can give such a surface a volume.
bool coplanar(const MatX3d& V, const std::vector<char>& referenced) {
  std::vector<Kernel::Point_3> p;
  for (Eigen::Index i = 0; i < V.rows(); ++i)
    if (referenced[static_cast<std::size_t>(i)]) p.emplace_back(V(i, 0), V(i, 1), V(i, 2));
  std::size_t second = 1, third = 0;
  while (second < p.size() && p[second] == p[0]) ++second;
  for (std::size_t i = second + 1; i < p.size() && third == 0; ++i)
    if (!CGAL::collinear(p[0], p[second], p[i])) third = i;
  if (third == 0) return true;  // all on one line (or fewer than three distinct points)
  return std::all_of(p.begin(), p.end(), [&](const Kernel::Point_3& q) {
    return CGAL::orientation(p[0], p[second], p[third], q) == CGAL::COPLANAR;
  });
}

} // namespace

ValidationReport validateMesh(const Mesh& mesh) {
  ValidationReport r;
  const MatX3d& V = mesh.V;
  const MatX3i& F = mesh.F;
  r.vertices = static_cast<int>(V.rows());
  r.faces = static_cast<int>(F.rows());
  if (r.vertices == 0 || r.faces == 0) {
    r.problems.push_back(r.vertices == 0 ? "the mesh has no vertices" : "the mesh has no faces");
    return r;
  }
  for (Eigen::Index i = 0; i < V.rows(); ++i)
    if (!V.row(i).allFinite()) ++r.invalidCoordinates;

  // Faces with bad indices make everything else meaningless.
  for (Eigen::Index f = 0; f < F.rows(); ++f)
    for (int k = 0; k < 3; ++k)
      if (F(f, k) < 0 || F(f, k) >= r.vertices) {
        r.problems.push_back("face " + std::to_string(f) + " refers to vertex " + std::to_string(F(f, k)) +
                             ", which does not exist");
        return r;
      }

  std::vector<char> referenced(static_cast<std::size_t>(r.vertices), 0);
  // Directed half-edge counts keyed by (from, to).
  std::unordered_map<std::uint64_t, int> directed;
  directed.reserve(static_cast<std::size_t>(F.rows()) * 3);
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    const int a = F(f, 0), b = F(f, 1), c = F(f, 2);
    referenced[static_cast<std::size_t>(a)] = referenced[static_cast<std::size_t>(b)] =
        referenced[static_cast<std::size_t>(c)] = 1;
    // Degenerate: a repeated vertex, or three collinear points (exact predicate).
    if (a == b || b == c || a == c ||
        (V.row(a).allFinite() && V.row(b).allFinite() && V.row(c).allFinite() &&
         CGAL::collinear(Kernel::Point_3(V(a, 0), V(a, 1), V(a, 2)), Kernel::Point_3(V(b, 0), V(b, 1), V(b, 2)),
                         Kernel::Point_3(V(c, 0), V(c, 1), V(c, 2)))))
      ++r.degenerateFaces;
    for (int k = 0; k < 3; ++k) ++directed[directedEdgeKey(F(f, k), F(f, (k + 1) % 3))];
  }
  // Duplicate faces: exact vertex-set comparison.
  {
    std::vector<std::array<int, 3>> sorted(static_cast<std::size_t>(F.rows()));
    for (Eigen::Index f = 0; f < F.rows(); ++f) {
      sorted[static_cast<std::size_t>(f)] = {F(f, 0), F(f, 1), F(f, 2)};
      std::sort(sorted[static_cast<std::size_t>(f)].begin(), sorted[static_cast<std::size_t>(f)].end());
    }
    std::sort(sorted.begin(), sorted.end());
    for (std::size_t i = 1; i < sorted.size(); ++i)
      if (sorted[i] == sorted[i - 1]) ++r.duplicateFaces;
  }
  for (char c : referenced)
    if (!c) ++r.unreferencedVertices;

  // Undirected edges: number of faces and whether both directions are used once.
  std::unordered_map<std::uint64_t, std::pair<int, int>> undirected;  // (a<b) -> (count a->b, count b->a)
  undirected.reserve(directed.size());
  for (const auto& [k, count] : directed) {
    const int a = edgeKeyFirst(k), b = edgeKeySecond(k);
    if (a == b) continue;
    auto& e = undirected[undirectedEdgeKey(a, b)];
    (a < b ? e.first : e.second) += count;
  }
  r.edges = static_cast<int>(undirected.size());
  boost::disjoint_sets_with_storage<> boundary(static_cast<std::size_t>(r.vertices));
  std::vector<char> onBoundary(static_cast<std::size_t>(r.vertices), 0);
  for (const auto& [k, e] : undirected) {
    const int total = e.first + e.second;
    const int a = edgeKeyFirst(k), b = edgeKeySecond(k);
    if (total == 1) {
      ++r.boundaryEdges;
      boundary.union_set(static_cast<std::size_t>(a), static_cast<std::size_t>(b));
      onBoundary[static_cast<std::size_t>(a)] = onBoundary[static_cast<std::size_t>(b)] = 1;
    } else if (total > 2) {
      ++r.nonManifoldEdges;
    } else if (e.first != 1 || e.second != 1) {
      r.consistentlyOriented = false;
    }
  }
  {
    std::unordered_set<std::size_t> loops;
    for (int v = 0; v < r.vertices; ++v)
      if (onBoundary[static_cast<std::size_t>(v)]) loops.insert(boundary.find_set(static_cast<std::size_t>(v)));
    r.boundaryLoops = static_cast<int>(loops.size());
  }

  // Components (faces joined through shared vertices) and non-manifold vertices (several fans).
  boost::disjoint_sets_with_storage<> comp(static_cast<std::size_t>(r.vertices));
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    comp.union_set(static_cast<std::size_t>(F(f, 0)), static_cast<std::size_t>(F(f, 1)));
    comp.union_set(static_cast<std::size_t>(F(f, 0)), static_cast<std::size_t>(F(f, 2)));
  }
  {
    std::unordered_set<std::size_t> roots;
    for (int v = 0; v < r.vertices; ++v)
      if (referenced[static_cast<std::size_t>(v)]) roots.insert(comp.find_set(static_cast<std::size_t>(v)));
    r.components = static_cast<int>(roots.size());
  }
  {
    // For every vertex, union its incident faces that share an edge through it.
    std::vector<int> start(static_cast<std::size_t>(r.vertices) + 1, 0);
    for (Eigen::Index f = 0; f < F.rows(); ++f)
      for (int k = 0; k < 3; ++k) ++start[static_cast<std::size_t>(F(f, k)) + 1];
    std::partial_sum(start.begin(), start.end(), start.begin());
    std::vector<int> incident(static_cast<std::size_t>(start.back()));
    std::vector<int> fill(start.begin(), start.end() - 1);
    for (Eigen::Index f = 0; f < F.rows(); ++f)
      for (int k = 0; k < 3; ++k) incident[static_cast<std::size_t>(fill[static_cast<std::size_t>(F(f, k))]++)] = static_cast<int>(f);
    for (int v = 0; v < r.vertices; ++v) {
      const int b = start[static_cast<std::size_t>(v)], e = start[static_cast<std::size_t>(v) + 1];
      if (e - b <= 1) continue;
      // Map each neighbour vertex (the other end of an edge through v) to the local faces using it.
      std::unordered_map<int, std::vector<int>> byNeighbour;
      for (int i = b; i < e; ++i) {
        const int f = incident[static_cast<std::size_t>(i)];
        for (int k = 0; k < 3; ++k)
          if (F(f, k) != v) byNeighbour[F(f, k)].push_back(i - b);
      }
      boost::disjoint_sets_with_storage<> fans(static_cast<std::size_t>(e - b));
      for (const auto& [nb, list] : byNeighbour)
        for (std::size_t j = 1; j < list.size(); ++j)
          fans.union_set(static_cast<std::size_t>(list[0]), static_cast<std::size_t>(list[j]));
      std::unordered_set<std::size_t> roots;
      for (int i = 0; i < e - b; ++i) roots.insert(fans.find_set(static_cast<std::size_t>(i)));
      if (roots.size() > 1) ++r.nonManifoldVertices;
    }
  }

  const int usedVertices = r.vertices - r.unreferencedVertices;
  r.euler = usedVertices - r.edges + r.faces;
  r.closed = r.boundaryEdges == 0;
  r.manifold = r.nonManifoldEdges == 0 && r.nonManifoldVertices == 0;
  if (r.closed && r.manifold && r.consistentlyOriented && r.components == 1 && r.euler % 2 == 0)
    r.genus = (2 - r.euler) / 2;
  if (r.closed && r.manifold && r.consistentlyOriented && r.invalidCoordinates == 0) {
    const double volume = signedVolume(V, F);
    const double diagonal = (V.colwise().maxCoeff() - V.colwise().minCoeff()).norm();
    // A planar sheet's volume is rounding noise: far below any solid's share of its box.
    r.flat = std::abs(volume) <= 1e-10 * diagonal * diagonal * diagonal;
    r.outward = !r.flat && volume > 0;
  } else if (r.invalidCoordinates == 0) {
    r.flat = coplanar(V, referenced);
  }
  r.genus0 = usedVertices >= 4 && r.closed && r.manifold && r.consistentlyOriented && r.components == 1 && r.genus == 0 &&
             r.invalidCoordinates == 0 && r.degenerateFaces == 0 && r.duplicateFaces == 0;

  // Problems, most serious first.
  auto& p = r.problems;
  if (usedVertices < 4)
    p.push_back("the mesh has only " + plural(usedVertices, "vertex", "vertices") + "; a closed surface needs at least 4");
  if (r.invalidCoordinates) p.push_back(plural(r.invalidCoordinates, "vertex has", "vertices have") + " NaN or infinite coordinates");
  if (r.nonManifoldEdges) p.push_back(plural(r.nonManifoldEdges, "edge is", "edges are") + " shared by more than two faces (non-manifold)");
  if (r.nonManifoldVertices) p.push_back(plural(r.nonManifoldVertices, "vertex joins", "vertices join") + " separate fans of faces (non-manifold)");
  if (r.components > 1) p.push_back("the mesh has " + std::to_string(r.components) + " separate components; only one connected surface can be morphed");
  if (!r.closed) p.push_back("the surface is open: " + plural(r.boundaryLoops, "hole", "holes") + " bounded by " + plural(r.boundaryEdges, "edge", "edges"));
  if (!r.consistentlyOriented) p.push_back("the faces are not consistently oriented");
  if (r.genus > 0)
    p.push_back("the surface has genus " + std::to_string(r.genus) + " (" + (r.genus == 1 ? std::string("one handle") : std::to_string(r.genus) + " handles") +
                "); only genus-0 surfaces can be mapped to the sphere");
  if (r.degenerateFaces) p.push_back(plural(r.degenerateFaces, "face is", "faces are") + " degenerate (repeated vertex or zero area)");
  if (r.duplicateFaces) p.push_back(plural(r.duplicateFaces, "face duplicates", "faces duplicate") + " another face");
  if (r.flat) p.push_back(kFlatProblem);
  else if (r.closed && r.manifold && r.consistentlyOriented && !r.outward) p.push_back("the faces point inward (the mesh is inside out)");
  if (r.unreferencedVertices) p.push_back(plural(r.unreferencedVertices, "vertex is", "vertices are") + " not used by any face");
  return r;
}

std::string morphabilityProblem(const ValidationReport& report) {
  if (report.genus0 && report.outward) return {};
  if (report.genus0 && report.flat) return kFlatProblem;
  if (report.genus0) return "the faces point inward (the mesh is inside out); repair orients them outward";
  return report.problems.empty() ? std::string("the mesh is not a closed genus-0 surface") : report.problems.front();
}

} // namespace spheremorph::core

#include "core/mesh/repair.h"

#include "core/common/status.h"
#include "core/mesh/tangents.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/border.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/manifoldness.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Polygon_mesh_processing/stitch_borders.h>
#include <CGAL/Polygon_mesh_processing/triangulate_hole.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/Euler_operations.h>

#include <Eigen/Sparse>

#include <algorithm>
#include <array>
#include <climits>
#include <map>
#include <set>
#include <tuple>

namespace spheremorph::core {

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using SurfaceMesh = CGAL::Surface_mesh<Point>;
using VertexIndex = SurfaceMesh::Vertex_index;
using FaceIndex = SurfaceMesh::Face_index;
using HalfedgeIndex = SurfaceMesh::Halfedge_index;
namespace PMP = CGAL::Polygon_mesh_processing;

// A soup point remembers the input vertex it came from, so that attributes follow it through
// repair_polygon_soup (which moves points) and orient_polygon_soup (which copies them).
struct SoupPoint {
  Point p;
  int origin = -1;
};
using Polygon = std::vector<std::size_t>;

// Geometric traits for repair_polygon_soup. Points are told apart by their input vertex as well
// as by position, so that it merges no vertices: welding is stitch_borders' job, along open edges
// only (two coincident vertices inside a closed surface are distinct points of it; merging them
// would pinch it). Equality is by position, so a face with two corners at one position still
// counts as having a repeated corner.
struct SoupTraits {
  struct Less_xyz_3 {
    bool operator()(const SoupPoint& a, const SoupPoint& b) const {
      const CGAL::Comparison_result c = CGAL::compare_xyz(a.p, b.p);
      return c == CGAL::SMALLER || (c == CGAL::EQUAL && a.origin < b.origin);
    }
  };
  struct Equal_3 {
    bool operator()(const SoupPoint& a, const SoupPoint& b) const { return a.p == b.p; }
  };
  [[nodiscard]] Less_xyz_3 less_xyz_3_object() const { return {}; }
  [[nodiscard]] Equal_3 equal_3_object() const { return {}; }
};

// Read-only property map from a soup point to its position, for polygon_soup_to_polygon_mesh.
struct SoupPointMap {
  using key_type = SoupPoint;
  using value_type = Point;
  using reference = const Point&;
  using category = boost::readable_property_map_tag;
  friend reference get(const SoupPointMap& /*map*/, const SoupPoint& s) { return s.p; }
};

// Counts what orient_polygon_soup did (the visitor is copied, so it writes through a pointer).
struct OrientationCounts {
  std::set<std::pair<std::size_t, std::size_t>> nonManifoldEdges;
  std::vector<char> reversed;  // per polygon: reversed an odd number of times
  int nonManifoldVertices = 0;
  int duplicated = 0;
};
struct OrientationVisitor : PMP::Default_orientation_visitor {
  OrientationCounts* counts = nullptr;
  void non_manifold_edge(std::size_t a, std::size_t b, std::size_t /*faces*/) {
    counts->nonManifoldEdges.emplace(std::min(a, b), std::max(a, b));
  }
  void non_manifold_vertex(std::size_t /*v*/, std::size_t /*fans*/) { ++counts->nonManifoldVertices; }
  void duplicated_vertex(std::size_t /*from*/, std::size_t /*to*/) { ++counts->duplicated; }
  void polygon_orientation_reversed(std::size_t p) { counts->reversed[p] = static_cast<char>(!counts->reversed[p]); }
};

std::string counted(std::size_t n, const char* one, const char* many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

Point pointOf(const Mesh& m, int v) { return {m.V(v, 0), m.V(v, 1), m.V(v, 2)}; }

// A face with a repeated corner, two corners at one position, or three collinear corners (exact).
bool degenerateFace(const Mesh& m, Eigen::Index f) {
  const int a = m.F(f, 0), b = m.F(f, 1), c = m.F(f, 2);
  return a == b || b == c || a == c || CGAL::collinear(pointOf(m, a), pointOf(m, b), pointOf(m, c));
}

std::array<int, 3> sortedCorners(int a, int b, int c) {
  std::array<int, 3> s{a, b, c};
  std::sort(s.begin(), s.end());
  return s;
}

// The repair in progress: first a polygon soup, from step 3 on a Surface_mesh whose vertices and
// faces carry the input vertex / face they came from (-1: added by hole filling). That bookkeeping,
// and carrying UVs, normals and materials by it, is our own code: PMP's functions move positions
// only.
class Repairer {
public:
  Repairer(const Mesh& input, const RepairOptions& options, Progress& progress, std::vector<std::string>& log)
      : in_(input), options_(options), progress_(progress), log_(log) {}

  Mesh run() {
    makeSoup();
    cleanSoup();
    orientSoup();
    soupToMesh();
    if (options_.weldVertices && report_.boundaryEdges > 0) stitch();
    if (report_.nonManifoldVertices > 0) duplicateNonManifoldVertices();
    if (options_.keepLargestComponent && report_.components > 1) keepLargest();
    if (options_.fillHoles && report_.boundaryLoops > 0) fillHoles();
    if (options_.orientOutward && CGAL::is_closed(sm_) && sm_.number_of_faces() > 0) orientOutward();
    return toOutputMesh();
  }

private:
  // --- re-validation after each step ---
  void revalidateSoup() { report_ = validateMesh(soupAsMesh()); }
  void revalidateMesh() {
    if (sm_.has_garbage()) sm_.collect_garbage();
    report_ = validateMesh(surfaceAsMesh());
  }
  void checkCancel(double fraction, const char* stage) {
    if (progress_.cancelled()) throw Error(Status::Cancelled, "repair cancelled");
    progress_.report(fraction, stage);
  }

  Mesh soupAsMesh() const {
    Mesh m;
    m.V.resize(static_cast<Eigen::Index>(points_.size()), 3);
    for (std::size_t i = 0; i < points_.size(); ++i)
      m.V.row(static_cast<Eigen::Index>(i)) << points_[i].p.x(), points_[i].p.y(), points_[i].p.z();
    m.F.resize(static_cast<Eigen::Index>(polygons_.size()), 3);
    for (std::size_t f = 0; f < polygons_.size(); ++f)
      for (int k = 0; k < 3; ++k) m.F(static_cast<Eigen::Index>(f), k) = static_cast<int>(polygons_[f][static_cast<std::size_t>(k)]);
    return m;
  }
  // Positions and faces of sm_ (garbage collected, so indices are 0..n-1).
  Mesh surfaceAsMesh() const {
    Mesh m;
    m.V.resize(static_cast<Eigen::Index>(sm_.number_of_vertices()), 3);
    for (VertexIndex v : sm_.vertices()) {
      const Point& p = sm_.point(v);
      m.V.row(static_cast<Eigen::Index>(v.idx())) << p.x(), p.y(), p.z();
    }
    m.F.resize(static_cast<Eigen::Index>(sm_.number_of_faces()), 3);
    for (FaceIndex f : sm_.faces()) {
      int k = 0;
      for (VertexIndex v : CGAL::vertices_around_face(sm_.halfedge(f), sm_))
        if (k < 3) m.F(static_cast<Eigen::Index>(f.idx()), k++) = static_cast<int>(v.idx());
    }
    return m;
  }

  // --- the steps ---
  void makeSoup() {
    points_.resize(static_cast<std::size_t>(in_.V.rows()));
    for (Eigen::Index i = 0; i < in_.V.rows(); ++i) points_[static_cast<std::size_t>(i)] = {pointOf(in_, static_cast<int>(i)), static_cast<int>(i)};
    polygons_.resize(static_cast<std::size_t>(in_.F.rows()));
    faceOrigin_.resize(polygons_.size());
    for (Eigen::Index f = 0; f < in_.F.rows(); ++f) {
      polygons_[static_cast<std::size_t>(f)] = {static_cast<std::size_t>(in_.F(f, 0)), static_cast<std::size_t>(in_.F(f, 1)),
                                                static_cast<std::size_t>(in_.F(f, 2))};
      faceOrigin_[static_cast<std::size_t>(f)] = static_cast<int>(f);
    }
  }

  // Step 1: repair_polygon_soup, then our own removal of faces with three collinear corners:
  // repair_polygon_soup removes only repeated corners, and PMP's remove_degenerate_faces is not
  // documented API in CGAL 5.5 (and collapses edges of a mesh rather than dropping soup faces).
  void cleanSoup() {
    checkCancel(0.0, "repairing: cleaning faces");
    if (!options_.cleanSoup) {
      revalidateSoup();
      return;
    }
    PMP::repair_polygon_soup(points_, polygons_, CGAL::parameters::geom_traits(SoupTraits()));
    const auto collinear = [&](const Polygon& p) {
      return CGAL::collinear(points_[p[0]].p, points_[p[1]].p, points_[p[2]].p);
    };
    polygons_.erase(std::remove_if(polygons_.begin(), polygons_.end(), collinear), polygons_.end());
    PMP::remove_isolated_points_in_polygon_soup(points_, polygons_);

    // Which input face each remaining polygon is: no vertex was merged, so its corners' origins
    // are an input face's vertices (the first input face with that vertex set, as duplicates go).
    std::map<std::array<int, 3>, int> faceBySet;
    for (Eigen::Index f = 0; f < in_.F.rows(); ++f)
      faceBySet.emplace(sortedCorners(in_.F(f, 0), in_.F(f, 1), in_.F(f, 2)), static_cast<int>(f));
    faceOrigin_.assign(polygons_.size(), -1);
    std::vector<char> kept(static_cast<std::size_t>(in_.F.rows()), 0);
    for (std::size_t p = 0; p < polygons_.size(); ++p) {
      const auto& poly = polygons_[p];
      const int o = faceBySet.at(sortedCorners(points_[poly[0]].origin, points_[poly[1]].origin, points_[poly[2]].origin));
      faceOrigin_[p] = o;
      kept[static_cast<std::size_t>(o)] = 1;
    }
    std::size_t degenerate = 0, duplicate = 0;
    for (Eigen::Index f = 0; f < in_.F.rows(); ++f)
      if (!kept[static_cast<std::size_t>(f)]) ++(degenerateFace(in_, f) ? degenerate : duplicate);
    const std::size_t unused = static_cast<std::size_t>(in_.V.rows()) - points_.size();
    if (degenerate) log_.push_back("dropped " + counted(degenerate, "degenerate face", "degenerate faces"));
    if (duplicate) log_.push_back("dropped " + counted(duplicate, "duplicate face", "duplicate faces"));
    if (unused) log_.push_back("dropped " + counted(unused, "unused vertex", "unused vertices"));
    revalidateSoup();
  }

  // Step 2: orient_polygon_soup orients every component consistently and duplicates the vertices
  // of non-manifold edges and vertices, so that the soup describes a manifold surface.
  void orientSoup() {
    checkCancel(0.15, "repairing: orienting faces");
    OrientationCounts counts;
    counts.reversed.assign(polygons_.size(), 0);
    OrientationVisitor visitor;
    visitor.counts = &counts;
    PMP::orient_polygon_soup(points_, polygons_, CGAL::parameters::visitor(visitor));
    const auto flipped = static_cast<std::size_t>(std::count(counts.reversed.begin(), counts.reversed.end(), 1));
    if (flipped) log_.push_back("flipped " + counted(flipped, "face", "faces") + " to orient the surface consistently");
    if (counts.duplicated)
      log_.push_back("duplicated " + counted(static_cast<std::size_t>(counts.duplicated), "vertex", "vertices") +
                     " so that the faces form a manifold (" +
                     counted(counts.nonManifoldEdges.size(), "non-manifold edge", "non-manifold edges") + ", " +
                     counted(static_cast<std::size_t>(counts.nonManifoldVertices), "non-manifold vertex", "non-manifold vertices") +
                     ")");
    revalidateSoup();
  }

  // Step 3: polygon_soup_to_polygon_mesh. Vertex i is soup point i and face i soup polygon i
  // (it adds them in order), which is how the origins are attached.
  void soupToMesh() {
    checkCancel(0.25, "repairing: building the surface");
    if (!PMP::is_polygon_soup_a_polygon_mesh(polygons_))
      throw Error(Status::Failed, "repair: the oriented faces do not form a manifold surface (orient_polygon_soup left a "
                                  "non-manifold configuration)");
    PMP::polygon_soup_to_polygon_mesh(points_, polygons_, sm_, CGAL::parameters::point_map(SoupPointMap()));
    vertexOrigin_ = sm_.add_property_map<VertexIndex, int>("v:origin", -1).first;
    faceOriginMap_ = sm_.add_property_map<FaceIndex, int>("f:origin", -1).first;
    holeMaterial_ = sm_.add_property_map<FaceIndex, int>("f:hole_material", -1).first;
    for (VertexIndex v : sm_.vertices()) vertexOrigin_[v] = points_[v.idx()].origin;
    for (FaceIndex f : sm_.faces()) faceOriginMap_[f] = faceOrigin_[f.idx()];
    points_.clear();
    polygons_.clear();
    faceOrigin_.clear();
    revalidateMesh();
  }

  // Step 4: stitch_borders welds open edges whose end points coincide (open edges only).
  void stitch() {
    checkCancel(0.3, "repairing: welding open edges");
    const std::size_t before = sm_.number_of_vertices();
    const std::size_t pairs = PMP::stitch_borders(sm_);
    if (sm_.has_garbage()) sm_.collect_garbage();
    const std::size_t welded = before - sm_.number_of_vertices();
    if (welded)
      log_.push_back("welded " + counted(welded, "coincident vertex", "coincident vertices") + " (stitched " +
                     counted(pairs, "open edge", "open edges") + ")");
    else if (pairs)
      log_.push_back("stitched " + counted(pairs, "open edge", "open edges"));
    revalidateMesh();
  }

  // Step 5: duplicate_non_manifold_vertices gives each fan of faces around a pinched vertex its
  // own copy (stitching can pinch two sheets together at a vertex).
  void duplicateNonManifoldVertices() {
    checkCancel(0.35, "repairing: separating non-manifold vertices");
    std::vector<std::vector<VertexIndex>> groups;
    const std::size_t created =
        PMP::duplicate_non_manifold_vertices(sm_, CGAL::parameters::output_iterator(std::back_inserter(groups)));
    for (const auto& g : groups)
      for (std::size_t k = 1; k < g.size(); ++k) vertexOrigin_[g[k]] = vertexOrigin_[g[0]];
    if (created)
      log_.push_back("separated " + counted(groups.size(), "non-manifold vertex", "non-manifold vertices") + " into " +
                     counted(groups.size() + created, "vertex", "vertices"));
    revalidateMesh();
  }

  // Step 6: keep_largest_connected_components (by number of faces).
  void keepLargest() {
    checkCancel(0.4, "repairing: keeping the largest component");
    const std::size_t removed = PMP::keep_largest_connected_components(sm_, 1);
    if (sm_.has_garbage()) sm_.collect_garbage();
    if (removed)
      log_.push_back("kept the largest of " + std::to_string(removed + 1) + " components (" +
                     counted(sm_.number_of_faces(), "face", "faces") + "), dropped the others");
    revalidateMesh();
  }

  // Step 7: every hole with triangulate_refine_and_fair_hole; where fairing fails, the refined
  // patch is taken out again and the hole gets a plain triangulate_hole.
  void fillHoles() {
    std::vector<HalfedgeIndex> borders;
    PMP::extract_boundary_cycles(sm_, std::back_inserter(borders));
    std::size_t filled = 0, plain = 0, failed = 0, addedFaces = 0, addedVertices = 0;
    for (std::size_t i = 0; i < borders.size(); ++i) {
      checkCancel(0.45 + 0.5 * static_cast<double>(i) / static_cast<double>(borders.size()), "repairing: filling holes");
      const HalfedgeIndex h = borders[i];
      const FaceIndex across = sm_.face(sm_.opposite(h));
      const int material = across == SurfaceMesh::null_face() ? -1 : materialOf(across);
      const VertexIndex anchor = sm_.target(h);
      std::vector<FaceIndex> faces;
      std::vector<VertexIndex> vertices;
      const bool faired =
          std::get<0>(PMP::triangulate_refine_and_fair_hole(sm_, h, std::back_inserter(faces), std::back_inserter(vertices)));
      if (faces.empty()) {
        ++failed;
        continue;
      }
      if (!faired) {
        for (FaceIndex f : faces) CGAL::Euler::remove_face(sm_.halfedge(f), sm_);
        faces.clear();
        vertices.clear();
        HalfedgeIndex again;
        for (HalfedgeIndex g : CGAL::halfedges_around_target(anchor, sm_))
          if (sm_.is_border(g)) again = g;
        if (again != SurfaceMesh::null_halfedge()) PMP::triangulate_hole(sm_, again, std::back_inserter(faces));
        if (faces.empty()) {
          ++failed;
          continue;
        }
        ++plain;
      }
      ++filled;
      addedFaces += faces.size();
      addedVertices += vertices.size();
      // Surface_mesh may recycle removed elements: state the origins of the new ones.
      for (FaceIndex f : faces) {
        holeMaterial_[f] = material;
        faceOriginMap_[f] = -1;
      }
      for (VertexIndex v : vertices) vertexOrigin_[v] = -1;
    }
    if (filled) {
      std::string how = plain == 0         ? " (refined and faired)"
                        : plain == filled ? " (fairing failed: triangulated only)"
                                          : " (refined and faired; " + std::to_string(plain) + " triangulated only, where fairing failed)";
      log_.push_back("filled " + counted(filled, "hole", "holes") + " with " + counted(addedFaces, "face", "faces") + " and " +
                     counted(addedVertices, "new vertex", "new vertices") + how);
    }
    if (failed) log_.push_back("could not fill " + counted(failed, "hole", "holes"));
    revalidateMesh();
  }

  // Step 8: orient_to_bound_a_volume (outward), once the surface is closed. (CGAL 5.5 names it
  // so; later versions call the outward case orient_to_bound_a_positive_volume.) It needs a
  // surface free of self-intersections (its extreme-vertex test asserts otherwise); for one that
  // intersects itself, our own code turns each component whose signed volume is negative, the
  // test validateMesh() makes.
  void orientOutward() {
    checkCancel(0.95, "repairing: orienting outward");
    // A face was turned when its first directed edge no longer belongs to it.
    std::vector<std::pair<VertexIndex, VertexIndex>> firstEdge(sm_.number_of_faces());
    for (FaceIndex f : sm_.faces()) {
      const HalfedgeIndex h = sm_.halfedge(f);
      firstEdge[f.idx()] = {sm_.source(h), sm_.target(h)};
    }
    auto componentOf = sm_.add_property_map<FaceIndex, std::size_t>("f:component", 0).first;
    const std::size_t components = PMP::connected_components(sm_, componentOf);
    if (!PMP::does_self_intersect(sm_)) {
      PMP::orient_to_bound_a_volume(sm_, CGAL::parameters::outward_orientation(true));
    } else {
      std::vector<double> volume(components, 0.0);
      for (FaceIndex f : sm_.faces()) {
        std::array<Point, 3> p;
        int k = 0;
        for (VertexIndex v : CGAL::vertices_around_face(sm_.halfedge(f), sm_))
          if (k < 3) p[static_cast<std::size_t>(k++)] = sm_.point(v);
        volume[componentOf[f]] += CGAL::scalar_product(p[0] - CGAL::ORIGIN, CGAL::cross_product(p[1] - CGAL::ORIGIN, p[2] - CGAL::ORIGIN));
      }
      std::vector<FaceIndex> inward;
      for (FaceIndex f : sm_.faces())
        if (volume[componentOf[f]] < 0) inward.push_back(f);
      PMP::reverse_face_orientations(inward, sm_);
    }
    std::set<std::size_t> turned;
    for (FaceIndex f : sm_.faces()) {
      const auto [h, exists] = CGAL::halfedge(firstEdge[f.idx()].first, firstEdge[f.idx()].second, sm_);
      if (!exists || sm_.face(h) != f) turned.insert(componentOf[f]);
    }
    sm_.remove_property_map(componentOf);
    if (!turned.empty())
      log_.push_back(components == 1 ? std::string("turned the faces outward (they pointed inward)")
                                     : "turned the faces of " + counted(turned.size(), "component", "components") + " of " +
                                           std::to_string(components) + " outward (they pointed inward)");
    revalidateMesh();
  }

  int materialOf(FaceIndex f) const {
    if (in_.faceMaterial.size() != in_.F.rows()) return -1;
    const int o = faceOriginMap_[f];
    return o >= 0 ? in_.faceMaterial(o) : holeMaterial_[f];
  }

  // --- back to a Mesh, in input order, with attributes ---
  Mesh toOutputMesh() const {
    Mesh out;
    out.name = in_.name;
    out.materials = in_.materials;
    const auto key = [](int origin) { return origin < 0 ? INT_MAX : origin; };
    std::vector<VertexIndex> vertices(sm_.vertices().begin(), sm_.vertices().end());
    std::stable_sort(vertices.begin(), vertices.end(),
                     [&](VertexIndex a, VertexIndex b) { return key(vertexOrigin_[a]) < key(vertexOrigin_[b]); });
    std::vector<int> index(sm_.number_of_vertices(), -1);
    out.V.resize(static_cast<Eigen::Index>(vertices.size()), 3);
    for (std::size_t i = 0; i < vertices.size(); ++i) {
      index[vertices[i].idx()] = static_cast<int>(i);
      const Point& p = sm_.point(vertices[i]);
      out.V.row(static_cast<Eigen::Index>(i)) << p.x(), p.y(), p.z();
    }
    std::vector<FaceIndex> faces(sm_.faces().begin(), sm_.faces().end());
    std::stable_sort(faces.begin(), faces.end(),
                     [&](FaceIndex a, FaceIndex b) { return key(faceOriginMap_[a]) < key(faceOriginMap_[b]); });
    out.F.resize(static_cast<Eigen::Index>(faces.size()), 3);
    std::vector<int> turn(faces.size(), 0);  // per face: +1 turned, -1 kept as in the input, 0 new
    const bool hasMaterials = in_.faceMaterial.size() == in_.F.rows();
    if (hasMaterials) out.faceMaterial.resize(static_cast<Eigen::Index>(faces.size()));
    for (std::size_t j = 0; j < faces.size(); ++j) {
      std::array<int, 3> c{};
      int k = 0;
      for (VertexIndex v : CGAL::vertices_around_face(sm_.halfedge(faces[j]), sm_))
        if (k < 3) c[static_cast<std::size_t>(k++)] = index[v.idx()];
      const int o = faceOriginMap_[faces[j]];
      if (o >= 0) {
        // Start at the input face's first corner (by position: a welded corner is another vertex),
        // and note whether the face was turned.
        for (int r = 0; r < 3; ++r)
          if (out.V.row(c[0]) == in_.V.row(in_.F(o, 0))) break;
          else std::rotate(c.begin(), c.begin() + 1, c.end());
        turn[j] = out.V.row(c[1]) != in_.V.row(in_.F(o, 1)) ? 1 : -1;
      }
      out.F.row(static_cast<Eigen::Index>(j)) << c[0], c[1], c[2];
      if (hasMaterials) out.faceMaterial(static_cast<Eigen::Index>(j)) = std::max(0, materialOf(faces[j]));
    }
    std::vector<int> origin(vertices.size());
    for (std::size_t i = 0; i < vertices.size(); ++i) origin[i] = vertexOrigin_[vertices[i]];
    if (in_.hasUV()) out.UV = carryUV(out, origin);
    if (in_.hasNormals()) out.N = carryNormals(out, origin, turn);
    if (in_.hasTangents()) out.T = computeTangents(out.V, out.F, out.N, out.UV);
    return out;
  }

  // Input UVs on input vertices; each added vertex gets the harmonic (uniform-weight) interpolation
  // of its neighbours' UVs, the old vertices fixed. PMP fills holes with geometry only.
  MatX2d carryUV(const Mesh& out, const std::vector<int>& origin) const {
    const Eigen::Index n = out.V.rows();
    MatX2d UV = MatX2d::Zero(n, 2);
    std::vector<int> unknown(static_cast<std::size_t>(n), -1);
    int count = 0;
    for (Eigen::Index i = 0; i < n; ++i)
      if (origin[static_cast<std::size_t>(i)] >= 0) UV.row(i) = in_.UV.row(origin[static_cast<std::size_t>(i)]);
      else unknown[static_cast<std::size_t>(i)] = count++;
    if (count == 0) return UV;
    std::set<std::pair<int, int>> edges;
    for (Eigen::Index f = 0; f < out.F.rows(); ++f)
      for (int k = 0; k < 3; ++k) {
        const int a = out.F(f, k), b = out.F(f, (k + 1) % 3);
        edges.emplace(std::min(a, b), std::max(a, b));
      }
    std::vector<Eigen::Triplet<double>> L;
    Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(count, 2);
    const auto add = [&](int i, int j) {
      const int ui = unknown[static_cast<std::size_t>(i)];
      if (ui < 0) return;
      L.emplace_back(ui, ui, 1.0);
      const int uj = unknown[static_cast<std::size_t>(j)];
      if (uj >= 0) L.emplace_back(ui, uj, -1.0);
      else rhs.row(ui) += UV.row(j);
    };
    for (const auto& [a, b] : edges) {
      add(a, b);
      add(b, a);
    }
    Eigen::SparseMatrix<double> A(count, count);
    A.setFromTriplets(L.begin(), L.end());
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(A);
    if (solver.info() != Eigen::Success) return UV;
    const Eigen::MatrixXd x = solver.solve(rhs);
    for (Eigen::Index i = 0; i < n; ++i)
      if (unknown[static_cast<std::size_t>(i)] >= 0) UV.row(i) = x.row(unknown[static_cast<std::size_t>(i)]);
    return UV;
  }

  // Input normals on input vertices. Where most of a vertex's faces were turned, its normal is
  // negated if it now points against the surface: a model written inside out has normals that
  // follow its faces, a mirrored one has normals that were right all along. Added vertices get
  // the area-weighted normal of the repaired surface.
  MatX3d carryNormals(const Mesh& out, const std::vector<int>& origin, const std::vector<int>& turn) const {
    const MatX3d geometric = vertexNormals(out.V, out.F);
    std::vector<int> vote(static_cast<std::size_t>(out.V.rows()), 0);
    for (Eigen::Index f = 0; f < out.F.rows(); ++f)
      for (int k = 0; k < 3; ++k) vote[static_cast<std::size_t>(out.F(f, k))] += turn[static_cast<std::size_t>(f)];
    MatX3d N(out.V.rows(), 3);
    for (Eigen::Index i = 0; i < out.V.rows(); ++i) {
      const int o = origin[static_cast<std::size_t>(i)];
      if (o < 0) N.row(i) = geometric.row(i);
      else if (vote[static_cast<std::size_t>(i)] > 0 && in_.N.row(o).dot(geometric.row(i)) < 0) N.row(i) = -in_.N.row(o);
      else N.row(i) = in_.N.row(o);
    }
    return N;
  }

  const Mesh& in_;
  const RepairOptions& options_;
  Progress& progress_;
  std::vector<std::string>& log_;
  ValidationReport report_;
  // Steps 1-2: the soup, with the input face of each polygon.
  std::vector<SoupPoint> points_;
  std::vector<Polygon> polygons_;
  std::vector<int> faceOrigin_;
  // Steps 3-8: the surface and what its elements came from.
  SurfaceMesh sm_;
  SurfaceMesh::Property_map<VertexIndex, int> vertexOrigin_;
  SurfaceMesh::Property_map<FaceIndex, int> faceOriginMap_;
  SurfaceMesh::Property_map<FaceIndex, int> holeMaterial_;
};

} // namespace

RepairResult repairMesh(const Mesh& input, const RepairOptions& options, Progress& progress) {
  RepairResult out;
  const ValidationReport before = validateMesh(input);
  bool indicesValid = input.F.size() == 0 || (input.F.minCoeff() >= 0 && input.F.maxCoeff() < input.V.rows());
  if (input.V.rows() == 0 || input.F.rows() == 0 || !indicesValid || before.invalidCoordinates > 0) {
    out.mesh = input;
    out.report = before;
    return out;
  }
  Repairer repairer(input, options, progress, out.repairs);
  out.mesh = repairer.run();
  out.report = validateMesh(out.mesh);
  return out;
}

RepairAdvice repairAdvice(const ValidationReport& r, const RepairOptions& used) {
  if (r.genus0 && r.outward) return {};
  if (r.invalidCoordinates) return {"fix the coordinates in the program that wrote the file"};
  if (r.flat) return {"give the model some thickness in a modelling program"};
  if (r.components > 1 && !used.keepLargestComponent) return {"repair again keeping only the largest component", true};
  if (r.genus > 0) return {"repair cannot remove handles: use a model without them, or close them in a modelling program"};
  if (!r.closed) return {"close the remaining holes in a modelling program"};
  if (!r.manifold) return {"separate the non-manifold parts in a modelling program"};
  if (r.degenerateFaces) return {"remove the zero-area faces in a modelling program"};
  return {};
}

bool repairMayHelp(const ValidationReport& r) {
  if (morphabilityProblem(r).empty() || r.invalidCoordinates > 0 || r.faces == 0 || r.flat) return false;
  // A closed, manifold, oriented single surface with handles stays a torus whatever we do.
  return !(r.closed && r.manifold && r.components == 1 && r.consistentlyOriented && r.genus > 0);
}

} // namespace spheremorph::core

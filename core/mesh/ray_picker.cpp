#include "core/mesh/ray_picker.h"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <Eigen/Geometry>

namespace spheremorph::core {

namespace {
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Triangles = std::vector<K::Triangle_3>;
using Primitive = CGAL::AABB_triangle_primitive<K, Triangles::const_iterator>;
using AabbTree = CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>>;

Eigen::Vector3d toEigen(const K::Point_3& p) { return {p.x(), p.y(), p.z()}; }
} // namespace

struct RayPicker::Tree {
  Triangles triangles;
  AabbTree tree;
};

RayPicker::RayPicker(const std::vector<float>& positions, const std::vector<std::uint32_t>& indices)
    : tree_(std::make_unique<Tree>()) {
  const auto point = [&](std::uint32_t v) {
    const std::size_t i = 3 * static_cast<std::size_t>(v);
    return K::Point_3(positions[i], positions[i + 1], positions[i + 2]);
  };
  tree_->triangles.reserve(indices.size() / 3);
  for (std::size_t f = 0; f + 2 < indices.size(); f += 3)
    tree_->triangles.emplace_back(point(indices[f]), point(indices[f + 1]), point(indices[f + 2]));
  tree_->tree.insert(tree_->triangles.cbegin(), tree_->triangles.cend());
  tree_->tree.build();
}

RayPicker::~RayPicker() = default;

std::optional<RayHit> RayPicker::firstHit(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction) const {
  if (tree_->triangles.empty()) return std::nullopt;
  const K::Ray_3 ray(K::Point_3(origin.x(), origin.y(), origin.z()), K::Vector_3(direction.x(), direction.y(), direction.z()));
  const auto hit = tree_->tree.first_intersection(ray);
  if (!hit) return std::nullopt;
  RayHit r;
  r.triangle = static_cast<int>(hit->second - tree_->triangles.cbegin());
  // A ray in the plane of a triangle meets it in a segment: its nearer end is the hit.
  if (const auto* p = boost::get<K::Point_3>(&hit->first)) r.point = toEigen(*p);
  else if (const auto* s = boost::get<K::Segment_3>(&hit->first))
    r.point = (toEigen(s->source()) - origin).squaredNorm() <= (toEigen(s->target()) - origin).squaredNorm() ? toEigen(s->source()) : toEigen(s->target());
  r.distance = (r.point - origin).dot(direction) / direction.squaredNorm();
  const K::Triangle_3& t = tree_->triangles[static_cast<std::size_t>(r.triangle)];
  const Eigen::Vector3d a = toEigen(t[0]), b = toEigen(t[1]), c = toEigen(t[2]);
  const Eigen::Vector3d n = (b - a).cross(c - a);
  const double area = n.squaredNorm();
  r.barycentric = area > 0 ? Eigen::Vector3d((c - b).cross(r.point - b).dot(n) / area, (a - c).cross(r.point - c).dot(n) / area,
                                             (b - a).cross(r.point - a).dot(n) / area)
                           : Eigen::Vector3d(1, 0, 0);
  return r;
}

} // namespace spheremorph::core

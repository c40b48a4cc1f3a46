#pragma once
// What a ray hits first on a triangle mesh, through CGAL's AABB tree (the viewer's picking, issue 17:
// logarithmic per query instead of a test of every face).
#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

namespace spheremorph::core {

// Where a ray meets a mesh.
struct RayHit {
  int triangle = -1;                // index into the triangles
  double distance = 0;              // along the ray, in units of its direction's length
  Eigen::Vector3d point;            // the hit
  Eigen::Vector3d barycentric;      // of the hit in its triangle (corners 0, 1, 2)
};

// An AABB tree over one mesh's triangles, built once and queried from any thread.
class RayPicker {
public:
  // positions: #n*3 xyz; indices: #t*3 triangle corners (the viewer's buffers, as they are).
  RayPicker(const std::vector<float>& positions, const std::vector<std::uint32_t>& indices);
  ~RayPicker();
  RayPicker(const RayPicker&) = delete;
  RayPicker& operator=(const RayPicker&) = delete;

  // The first triangle the ray from `origin` along `direction` (not zero) meets, or nullopt.
  [[nodiscard]] std::optional<RayHit> firstHit(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction) const;

private:
  struct Tree;
  std::unique_ptr<Tree> tree_;
};

} // namespace spheremorph::core

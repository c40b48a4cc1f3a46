// core::RayPicker: the AABB tree finds the nearest triangle a ray meets, as testing every one does.
#include "core/mesh/ray_picker.h"
#include "support/test_support.h"

#include <QtTest>

#include <Eigen/Geometry>
#include <limits>
#include <random>

using namespace spheremorph::core;

namespace {

// The nearest hit of the ray over all triangles (Möller–Trumbore in double); infinity for a miss.
double nearestByTestingAll(const Mesh& m, const Eigen::Vector3d& o, const Eigen::Vector3d& d) {
  double best = std::numeric_limits<double>::infinity();
  for (Eigen::Index f = 0; f < m.F.rows(); ++f) {
    const Eigen::Vector3d p0 = m.V.row(m.F(f, 0)), e1 = Eigen::Vector3d(m.V.row(m.F(f, 1))) - p0,
                          e2 = Eigen::Vector3d(m.V.row(m.F(f, 2))) - p0, h = d.cross(e2);
    const double det = e1.dot(h);
    if (std::abs(det) < 1e-300) continue;
    const Eigen::Vector3d s = o - p0, q = s.cross(e1);
    const double u = s.dot(h) / det, v = d.dot(q) / det, t = e2.dot(q) / det;
    if (u >= 0 && v >= 0 && u + v <= 1 && t > 0) best = std::min(best, t);
  }
  return best;
}

} // namespace

class TestRayPicker : public QObject {
  Q_OBJECT
private slots:
  void agreesWithTestingEveryTriangle() {
    const Mesh m = spheremorph::test::loadSample("hand.off");
    std::vector<float> positions;
    for (Eigen::Index i = 0; i < m.V.rows(); ++i)
      for (int k = 0; k < 3; ++k) positions.push_back(static_cast<float>(m.V(i, k)));
    std::vector<std::uint32_t> indices;
    for (Eigen::Index f = 0; f < m.F.rows(); ++f)
      for (int k = 0; k < 3; ++k) indices.push_back(static_cast<std::uint32_t>(m.F(f, k)));
    Mesh asFloats = m;  // the picker sees the viewer's float positions
    for (Eigen::Index i = 0; i < m.V.rows(); ++i)
      for (int k = 0; k < 3; ++k) asFloats.V(i, k) = positions[static_cast<std::size_t>(3 * i + k)];
    const RayPicker picker(positions, indices);
    const Eigen::Vector3d center = 0.5 * (m.V.colwise().minCoeff() + m.V.colwise().maxCoeff()).transpose();
    const double radius = boundingBoxDiagonal(m.V);
    std::mt19937 rng(7);
    std::normal_distribution<double> g;
    int hits = 0, misses = 0;
    for (int i = 0; i < 400; ++i) {
      const Eigen::Vector3d from = center + radius * Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
      const Eigen::Vector3d aim = center + 0.3 * radius * Eigen::Vector3d(g(rng), g(rng), g(rng));
      const Eigen::Vector3d dir = aim - from;
      const double expected = nearestByTestingAll(asFloats, from, dir);
      const auto hit = picker.firstHit(from, dir);
      QCOMPARE(hit.has_value(), std::isfinite(expected));
      if (!hit) {
        ++misses;
        continue;
      }
      ++hits;
      QVERIFY(std::abs(hit->distance - expected) <= 1e-9);
      QVERIFY((hit->point - (from + expected * dir)).norm() <= 1e-9 * radius);
      QVERIFY(std::abs(hit->barycentric.sum() - 1) < 1e-9);
      QVERIFY(hit->barycentric.minCoeff() > -1e-9);
    }
    QVERIFY(hits > 50 && misses > 50);
  }

  void emptyMeshMisses() {
    const RayPicker picker({}, {});
    QVERIFY(!picker.firstHit(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX()));
  }
};

QTEST_GUILESS_MAIN(TestRayPicker)
#include "test_ray_picker.moc"

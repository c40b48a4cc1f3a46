// Per-vertex tangents with handedness (issue 15): exact planar cases, a mirrored UV layout, and a
// textured, normal-mapped OBJ (MTL, diffuse PNG, normal PNG) written here and loaded back.
#include "test_support.h"

#include "core/io/load_mesh.h"
#include "core/mesh/primitives.h"
#include "core/mesh/tangents.h"

#include <QImage>
#include <QtTest>

#include <fstream>

using namespace spheremorph;

namespace {

// A unit square in the z = 0 plane, facing +z, with UV = (sign·x, y).
core::Mesh square(double sign) {
  core::Mesh m;
  m.V.resize(4, 3);
  m.V << 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0;
  m.F.resize(2, 3);
  m.F << 0, 1, 2, 0, 2, 3;
  m.UV.resize(4, 2);
  for (int i = 0; i < 4; ++i) m.UV.row(i) << sign * m.V(i, 0), m.V(i, 1);
  return m;
}

} // namespace

class TestTangents : public QObject {
  Q_OBJECT
private slots:
  void planarTangentFollowsU() {
    const core::Mesh m = square(1.0);
    const core::MatX4d T = core::computeTangents(m.V, m.F, {}, m.UV);
    QCOMPARE(T.rows(), Eigen::Index(4));
    for (int i = 0; i < 4; ++i) {
      QVERIFY((T.row(i).head<3>() - Eigen::RowVector3d(1, 0, 0)).norm() < 1e-12);
      QCOMPARE(T(i, 3), 1.0);
    }
  }
  void mirroredUVsFlipHandedness() {
    // u runs against x: the tangent points along -x, and the bitangent (+y) is -(n × t).
    const core::Mesh m = square(-1.0);
    const core::MatX4d T = core::computeTangents(m.V, m.F, {}, m.UV);
    for (int i = 0; i < 4; ++i) {
      QVERIFY((T.row(i).head<3>() - Eigen::RowVector3d(-1, 0, 0)).norm() < 1e-12);
      QCOMPARE(T(i, 3), -1.0);
    }
  }
  void noUVsNoTangents() {
    const core::Mesh m = core::makeOctahedron();
    QCOMPARE(core::computeTangents(m.V, m.F, {}, {}).rows(), Eigen::Index(0));
    QVERIFY(!core::withTangents(m).hasTangents());
  }
  void texturedNormalMappedObjGetsTangents() {
    // An octahedron with a planar projection UV = (x, y)/2 + 1/2: seen from outside, the upper
    // half keeps the UV orientation (w = +1) and the lower half mirrors it (w = -1).
    const std::string dir = test::makeTempDir("tangents");
    QImage diffuse(8, 8, QImage::Format_RGB32), normal(8, 8, QImage::Format_RGB32);
    diffuse.fill(QColor(200, 80, 40));
    normal.fill(QColor(128, 160, 230));  // a tilted tangent-space normal
    QVERIFY(diffuse.save(QString::fromStdString(dir + "/skin.png")));
    QVERIFY(normal.save(QString::fromStdString(dir + "/skin_normal.png")));
    std::ofstream(dir + "/model.mtl") << "newmtl skin\nKd 1 1 1\nmap_Kd skin.png\nmap_Bump skin_normal.png\n";
    const core::Mesh oct = core::makeOctahedron();
    std::ofstream obj(dir + "/model.obj");
    obj << "mtllib model.mtl\n";
    for (Eigen::Index i = 0; i < oct.V.rows(); ++i) obj << "v " << oct.V(i, 0) << ' ' << oct.V(i, 1) << ' ' << oct.V(i, 2) << '\n';
    for (Eigen::Index i = 0; i < oct.V.rows(); ++i) obj << "vt " << 0.5 + 0.5 * oct.V(i, 0) << ' ' << 0.5 + 0.5 * oct.V(i, 1) << '\n';
    for (Eigen::Index i = 0; i < oct.V.rows(); ++i) obj << "vn " << oct.V(i, 0) << ' ' << oct.V(i, 1) << ' ' << oct.V(i, 2) << '\n';
    obj << "usemtl skin\n";
    for (Eigen::Index f = 0; f < oct.F.rows(); ++f) {
      obj << 'f';
      for (int k = 0; k < 3; ++k) obj << ' ' << oct.F(f, k) + 1 << '/' << oct.F(f, k) + 1 << '/' << oct.F(f, k) + 1;
      obj << '\n';
    }
    obj.close();

    const core::LoadResult loaded = core::loadMesh(dir + "/model.obj");
    const core::Mesh& m = loaded.mesh;
    QCOMPARE(m.materials.size(), std::size_t(1));
    QVERIFY(QString::fromStdString(m.materials[0].diffuseTexture).endsWith("skin.png"));
    QVERIFY(QString::fromStdString(m.materials[0].normalMap).endsWith("skin_normal.png"));
    QVERIFY(m.hasUV() && m.hasNormals());
    QVERIFY(m.hasTangents());
    for (Eigen::Index i = 0; i < m.V.rows(); ++i) {
      const Eigen::Vector3d t = m.T.row(i).head<3>().transpose();
      QVERIFY(std::abs(t.norm() - 1) < 1e-12);
      QVERIFY(std::abs(t.dot(m.N.row(i).transpose())) < 1e-12);
      QVERIFY(std::abs(m.T(i, 3)) == 1.0);
      if (m.V(i, 2) > 0.5) {
        QVERIFY((t - Eigen::Vector3d::UnitX()).norm() < 1e-12);  // the symmetric fan's mean: +x
        QCOMPARE(m.T(i, 3), 1.0);
      }
      if (m.V(i, 2) < -0.5) {
        QVERIFY((t - Eigen::Vector3d::UnitX()).norm() < 1e-12);
        QCOMPARE(m.T(i, 3), -1.0);
      }
    }
  }
  void sphereTangentsPointEast() {
    // Spherical UVs on an icosphere: away from the poles and the seam, t follows the longitude.
    core::Mesh m = core::makeIcosphere(3);
    m.N = m.V;
    m.UV.resize(m.V.rows(), 2);
    for (Eigen::Index i = 0; i < m.V.rows(); ++i)
      m.UV.row(i) << std::atan2(m.V(i, 1), m.V(i, 0)) / (2 * M_PI), std::asin(m.V(i, 2)) / M_PI;
    const core::MatX4d T = core::computeTangents(m.V, m.F, m.N, m.UV);
    int checked = 0;
    for (Eigen::Index i = 0; i < m.V.rows(); ++i) {
      const double x = m.V(i, 0), y = m.V(i, 1);
      if (std::abs(m.V(i, 2)) > 0.8 || (x < 0 && std::abs(y) < 0.3)) continue;  // poles, seam at u = ±1/2
      const Eigen::Vector3d east = Eigen::Vector3d(-y, x, 0).normalized();
      QVERIFY2(T.row(i).head<3>().dot(east) > 0.95, qPrintable(QString::number(i)));
      QCOMPARE(T(i, 3), 1.0);
      ++checked;
    }
    QVERIFY(checked > 300);
  }
};

QTEST_GUILESS_MAIN(TestTangents)
#include "test_tangents.moc"

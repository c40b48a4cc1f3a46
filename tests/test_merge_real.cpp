// The merge on real models: CGAL sample meshes mapped to the sphere by computeSphereMap.
#include "test_merge_checks.h"

#include "core/sphere/sphere_map.h"
#include "support/test_support.h"

using namespace spheremorph::core;
using namespace spheremorph::test;

namespace {

struct Mapped {
  Mesh mesh;
  MatX3d sphere;
};

Mapped mapSample(const std::string& name) {
  Mapped m{loadSample(name), {}};
  SphereMapOptions o;
  const SphereMapResult r = computeSphereMap(m.mesh, o);
  if (r.status != Status::Ok) qFatal("sphere map of %s failed: %s", name.c_str(), r.message.c_str());
  m.sphere = r.sphere;
  return m;
}

} // namespace

class TestMergeReal : public QObject {
  Q_OBJECT
private slots:
  void pairs_data() {
    QTest::addColumn<QString>("a");
    QTest::addColumn<QString>("b");
    QTest::addColumn<bool>("bruteForce");
    QTest::newRow("hand+cactus") << "hand.off" << "cactus.off" << true;
    QTest::newRow("cactus+hand") << "cactus.off" << "hand.off" << true;
    QTest::newRow("cow+bull") << "cow.off" << "bull.off" << false;
    QTest::newRow("triceratops+dino") << "triceratops.off" << "dino.off" << false;
    QTest::newRow("blobby+cow") << "blobby.off" << "cow.off" << false;
  }
  void pairs() {
    QFETCH(QString, a);
    QFETCH(QString, b);
    QFETCH(bool, bruteForce);
    const Mapped A = mapSample(a.toStdString()), B = mapSample(b.toStdString());
    const MergeResult r = mergeAndCheck(A.mesh, A.sphere, B.mesh, B.sphere, bruteForce);
    QVERIFY(r.merged.intersections > 0);
    // The merged mesh is much larger than either model (the thesis: 5,600 + 3,924 -> 43,794).
    QVERIFY(r.merged.faceCount() > A.mesh.faceCount() + B.mesh.faceCount());
    qInfo("%s (%d faces) + %s (%d faces): %d merged vertices, %d merged faces, %d intersections, %.3f s",
          qPrintable(a), A.mesh.faceCount(), qPrintable(b), B.mesh.faceCount(), r.merged.vertexCount(),
          r.merged.faceCount(), r.merged.intersections, r.stats.totalSeconds);
  }

  void modelIntoItself() {
    for (const char* name : {"cow.off", "hand.off"}) {
      const Mapped A = mapSample(name);
      const MergeResult r = mergeAndCheck(A.mesh, A.sphere, A.mesh, A.sphere, false);
      QCOMPARE(r.merged.vertexCount(), A.mesh.vertexCount());
      QCOMPARE(r.merged.faceCount(), A.mesh.faceCount());
      QCOMPARE(r.merged.intersections, 0);
      QVERIFY(faceSet(r.merged.F) == faceSet(A.mesh.F));
      QVERIFY(r.merged.VA == A.mesh.V);
      QVERIFY(r.merged.VB == A.mesh.V);
    }
  }
};

QTEST_GUILESS_MAIN(TestMergeReal)
#include "test_merge_real.moc"

// The CPU reference of the morph: V(t) = (1-t)·VA + t·VB with normals, UVs, tangents, materials.
#include "core/merge/merge_maps.h"
#include "core/merge/sphere_samples.h"
#include "core/mesh/primitives.h"
#include "core/morph/interpolate.h"

#include <QtTest>

#include <Eigen/Geometry>

using namespace spheremorph::core;

namespace {

// A: an icosphere of radius 2 with UVs, tangents and two materials; B: a random hull, no extras.
MergeResult sampleMerge() {
  Mesh a = makeIcosphere(2);
  const MatX3d sa = a.V;
  a.V *= 2.0;
  a.UV = a.V.leftCols<2>();
  a.T.resize(a.vertexCount(), 4);
  for (int i = 0; i < a.vertexCount(); ++i) {
    const Eigen::Vector3d n = sa.row(i);
    Eigen::Vector3d t = Eigen::Vector3d::UnitZ().cross(n);
    if (t.norm() < 1e-6) t = Eigen::Vector3d::UnitX();
    a.T.row(i) << t.normalized().transpose(), i % 2 ? -1.0 : 1.0;
  }
  a.materials = {Material{"red", {1, 0, 0}, {}, {}}, Material{"blue", {0, 0, 1}, {}, {}}};
  a.faceMaterial = Eigen::VectorXi::Zero(a.faceCount());
  for (int f = 0; f < a.faceCount(); f += 2) a.faceMaterial(f) = 1;
  const Mesh b = makeRandomSphereHull(250, 3);
  return mergeSphereMaps(a, sa, b, b.V, {});
}

} // namespace

class TestMorphInterpolate : public QObject {
  Q_OBJECT
private slots:
  void endpointsAreTheModels() {
    const MergeResult r = sampleMerge();
    QCOMPARE(r.status, Status::Ok);
    const MergedMesh& m = r.merged;
    const Mesh f0 = interpolateMorph(m, 0.0), f1 = interpolateMorph(m, 1.0);
    QVERIFY(f0.V == m.VA);
    QVERIFY(f1.V == m.VB);
    QVERIFY(f0.F == m.F && f1.F == m.F);
    QVERIFY(f0.N.isApprox(m.NA, 1e-12));
    QVERIFY(f1.N.isApprox(m.NB, 1e-12));
  }

  void midFramesBlendLinearly() {
    const MergeResult r = sampleMerge();
    const MergedMesh& m = r.merged;
    for (double t : {0.25, 0.5, 0.8}) {
      const Mesh f = interpolateMorph(m, t);
      QVERIFY(((1 - t) * m.VA + t * m.VB - f.V).cwiseAbs().maxCoeff() < 1e-14);
      for (Eigen::Index i = 0; i < f.N.rows(); ++i) QVERIFY(std::abs(f.N.row(i).norm() - 1.0) < 1e-12);
      // Normals point between the two models' normals.
      for (Eigen::Index i = 0; i < f.N.rows(); ++i) {
        const Eigen::Vector3d mix = (1 - t) * m.NA.row(i) + t * m.NB.row(i);
        QVERIFY(f.N.row(i).dot(mix.normalized()) > 1 - 1e-12);
      }
      // Only A has UVs and tangents: they are carried unchanged.
      QVERIFY(f.UV == m.UVA);
      QCOMPARE(f.T.rows(), m.TA.rows());
      for (Eigen::Index i = 0; i < f.T.rows(); ++i) QVERIFY(std::abs(f.T.row(i).head<3>().norm() - 1.0) < 1e-12);
    }
  }

  void attributesCarriedFromTheModel() {
    const MergeResult r = sampleMerge();
    const MergedMesh& m = r.merged;
    QCOMPARE(m.UVA.rows(), Eigen::Index(m.vertexCount()));
    QCOMPARE(m.UVB.rows(), Eigen::Index(0));
    // UV = xy of A's position (an affine attribute): interpolation reproduces it exactly.
    QVERIFY((m.UVA - m.VA.leftCols<2>()).cwiseAbs().maxCoeff() < 1e-12);
    // Materials follow A's faces; B has none.
    QCOMPARE(int(m.materialsA.size()), 2);
    for (int f = 0; f < m.faceCount(); ++f) {
      QCOMPARE(m.materialA(f), m.faceA(f) % 2 == 0 ? 1 : 0);
      QCOMPARE(m.materialB(f), -1);
    }
    const Mesh early = interpolateMorph(m, 0.2), late = interpolateMorph(m, 0.7);
    QVERIFY(early.faceMaterial == m.materialA);
    QCOMPARE(int(early.materials.size()), 2);
    QCOMPARE(late.faceMaterial.size(), Eigen::Index(0));
  }
};

QTEST_GUILESS_MAIN(TestMorphInterpolate)
#include "test_morph_interpolate.moc"

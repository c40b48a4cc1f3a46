// Validation and repair on the real CGAL sample meshes and on exact synthetic cases.
#include "test_support.h"

#include "core/common/status.h"
#include "core/mesh/connectivity.h"
#include "core/mesh/primitives.h"
#include "core/mesh/repair.h"
#include "core/mesh/validate.h"

#include <Eigen/Geometry>
#include <QtTest>

using namespace spheremorph;

namespace {
// Every closed genus-0 mesh among the CGAL samples (checked one by one with `spheremorph-cli info`).
const char* kClosedGenus0[] = {
    "armadillo.off", "bear.off", "bear_bis.off", "blob-closed.off", "blobby.off", "bull.off", "bunny00.off",
    "cactus.off", "camel.off", "cheese-box.off", "corner.off", "corner_poly.off", "cow.off", "cross.off",
    "cross_quad.off", "cube-meshed.off", "cube.off", "cube_poly.off", "cube_quad.off", "dino.off",
    "diplodocus.off", "dragknob.off", "ellipsoid.off", "fandisk-box.off", "fandisk.off", "fandisk_large.off",
    "geosphere.off", "hand.off", "handle.off", "hedra.off", "homer.off", "horizons-domain.off",
    "icosahedron.off", "itemb.off", "larger_sphere.off", "man.off", "oblong.off", "octahedron.off", "part.off",
    "prim.off", "pyramid.off", "quint_tris.off", "reference_tetrahedron.off", "retinal.off", "small_cube.off",
    "sphere.off", "sphere966.off", "spool.off", "star.off", "translated-cube.off", "triceratops.off",
    "tripod.off", "u.off", "sphere.ply", "sphere.stl"};
} // namespace

class TestValidate : public QObject {
  Q_OBJECT
private slots:
  void closedGenus0Samples_data() {
    QTest::addColumn<QString>("name");
    for (const char* n : kClosedGenus0) QTest::newRow(n) << QString(n);
  }
  void closedGenus0Samples() {
    QFETCH(QString, name);
    const auto mesh = test::loadSample(name.toStdString());
    const auto r = core::validateMesh(mesh);
    QVERIFY2(r.genus0, qPrintable(QString::fromStdString(core::morphabilityProblem(r))));
    QVERIFY(r.outward);
    QCOMPARE(r.euler, 2);
    QCOMPARE(r.genus, 0);
    QCOMPARE(r.components, 1);
    QVERIFY(core::morphabilityProblem(r).empty());
    // The half-edge structure agrees: every half-edge has a twin.
    const auto c = core::buildConnectivity(mesh.F, mesh.vertexCount());
    QVERIFY(std::all_of(c.twin.begin(), c.twin.end(), [](int t) { return t >= 0; }));
    QCOMPARE(c.edgeCount(), r.edges);
  }
  void genusOfHandledSamples_data() {
    QTest::addColumn<QString>("name");
    QTest::addColumn<int>("genus");
    QTest::newRow("elk") << "elk.off" << 1;
    QTest::newRow("knot") << "knot.off" << 1;
    QTest::newRow("eight") << "eight.off" << 2;
    QTest::newRow("elephant") << "elephant.off" << 3;
    QTest::newRow("3torus") << "3torus.off" << 3;
    QTest::newRow("cheese") << "cheese.off" << 133;
  }
  void genusOfHandledSamples() {
    QFETCH(QString, name);
    QFETCH(int, genus);
    const auto r = core::validateMesh(test::loadSample(name.toStdString()));
    QCOMPARE(r.genus, genus);
    QVERIFY(!r.genus0);
    QVERIFY(QString::fromStdString(core::morphabilityProblem(r)).contains(QString("genus %1").arg(genus)));
  }
  void openSamplesAreRepaired_data() {
    QTest::addColumn<QString>("name");
    for (const char* n : {"mushroom.off", "lion-head.off", "head.off", "blob.off", "cylinder.off", "pig.off"})
      QTest::newRow(n) << QString(n);
  }
  void openSamplesAreRepaired() {
    QFETCH(QString, name);
    const auto mesh = test::loadSample(name.toStdString());
    const auto before = core::validateMesh(mesh);
    QVERIFY(!before.closed);
    QVERIFY(before.boundaryLoops >= 1);
    const auto repaired = core::repairMesh(mesh, core::RepairOptions{});
    const auto after = core::validateMesh(repaired.mesh);
    QVERIFY2(after.genus0 && after.outward, qPrintable(QString::fromStdString(core::morphabilityProblem(after))));
    bool saidFilled = false;
    for (const auto& r : repaired.repairs) saidFilled = saidFilled || r.find("filled") == 0;
    QVERIFY(saidFilled);
    // Original vertices keep their positions and order.
    QVERIFY(repaired.mesh.V.topRows(mesh.vertexCount()) == mesh.V);
  }
  void shuffledOrientationIsRepaired() {
    for (const char* n : {"blobby-shuffled.off", "cube-shuffled.off", "tet-shuffled.off"}) {
      const auto mesh = test::loadSample(n);
      QVERIFY(!core::validateMesh(mesh).consistentlyOriented);
      const auto repaired = core::repairMesh(mesh, core::RepairOptions{});
      const auto after = core::validateMesh(repaired.mesh);
      QVERIFY2(after.genus0 && after.outward, n);
      QVERIFY(!repaired.repairs.empty());
    }
  }
  void insideOutSampleIsFlipped() {
    const auto mesh = test::loadSample("tetrahedron.off");
    const auto r = core::validateMesh(mesh);
    QVERIFY(r.genus0);
    QVERIFY(!r.outward);
    QVERIFY(!core::morphabilityProblem(r).empty());
    const auto repaired = core::repairMesh(mesh, core::RepairOptions{});
    QVERIFY(core::validateMesh(repaired.mesh).outward);
    QCOMPARE(repaired.repairs.size(), std::size_t(1));
  }
  // A closed sheet folded flat (every vertex in one plane) has no inside: it is named as flat,
  // not as inside out, and repair is not offered (it would only turn the faces round).
  void flatSheetIsNamedNotInsideOut() {
    core::Mesh sheet = core::makeOctahedron();
    sheet.V.col(2).setZero();
    sheet.V.col(0) *= 0.7;  // (off the axes, so that the volume is rounding noise, not exactly 0)
    sheet.V = (sheet.V * Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix()).eval();
    const auto r = core::validateMesh(sheet);
    QVERIFY(r.genus0);
    QVERIFY(r.flat);
    QVERIFY(!r.outward);
    const std::string problem = core::morphabilityProblem(r);
    QVERIFY2(problem.find("encloses no volume") != std::string::npos, problem.c_str());
    QVERIFY(!core::repairMayHelp(r));
    QVERIFY(core::repairAdvice(r, {}).text.find("thickness") != std::string::npos);
    // A thin solid is not flat.
    core::Mesh thin = core::makeOctahedron();
    thin.V.col(2) *= 1e-3;
    QVERIFY(!core::validateMesh(thin).flat);
    QVERIFY(core::morphabilityProblem(core::validateMesh(thin)).empty());
  }
  // An open surface whose vertices all lie in one plane (exact predicates) is flat too: filling
  // its holes could only close it flat, so repair is not offered. One out of the plane is not.
  void openFlatSheetIsNotOfferedRepair() {
    core::Mesh quad;
    quad.V = (core::MatX3d(4, 3) << 1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 1, -1).finished();  // all in x + y + z = 1
    quad.F = (core::MatX3i(2, 3) << 0, 1, 2, 1, 0, 3).finished();
    auto r = core::validateMesh(quad);
    QVERIFY(!r.closed);
    QVERIFY(r.flat);
    QVERIFY(!core::repairMayHelp(r));
    QVERIFY(core::repairAdvice(r, {}).text.find("thickness") != std::string::npos);
    core::Mesh triangle = quad;
    triangle.F.conservativeResize(1, 3);
    QVERIFY(!core::repairMayHelp(core::validateMesh(triangle)));

    core::Mesh tent = quad;
    tent.V(3, 2) += 0.25;
    r = core::validateMesh(tent);
    QVERIFY(!r.flat);
    QVERIFY(core::repairMayHelp(r));
  }
  void repairLeavesGoodMeshUntouched() {
    const auto mesh = test::loadSample("cow.off");
    const auto repaired = core::repairMesh(mesh, core::RepairOptions{});
    QVERIFY(repaired.repairs.empty());
    QVERIFY(repaired.mesh.V == mesh.V);
    QVERIFY(repaired.mesh.F == mesh.F);
  }
  void syntheticExactCases() {
    QVERIFY(core::validateMesh(core::makeTetrahedron()).genus0);
    QVERIFY(core::validateMesh(core::makeOctahedron()).genus0);
    const auto ico = core::validateMesh(core::makeIcosphere(3));
    QVERIFY(ico.genus0);
    QCOMPARE(ico.faces, 1280);
    const auto c = core::validateMesh(core::makeCShape(2));
    QVERIFY(c.genus0);
    QVERIFY(c.outward);
    const auto torus = core::validateMesh(core::makeVoxelTorus(2));
    QCOMPARE(torus.genus, 1);
  }
  void elephantWithHolesStaysGenus3() {
    // Filling its 106 holes closes it, but the elephant has three handles: still not morphable.
    const auto repaired = core::repairMesh(test::loadSample("elephant-with-holes.off"), core::RepairOptions{});
    const auto r = core::validateMesh(repaired.mesh);
    QVERIFY(r.closed);
    QCOMPARE(r.genus, 3);
  }
  void connectivityRejectsEdgesUsedTwiceInOneDirection() {
    // Twins pair opposite half-edges; one flipped face (each of its edges then runs the same way
    // as its neighbour's) and a third face on one edge are errors, not silent pairings.
    const core::Mesh sphere = core::makeIcosphere(1);
    const auto c = core::buildConnectivity(sphere.F, sphere.vertexCount());
    for (int h = 0; h < static_cast<int>(c.twin.size()); ++h) {
      QVERIFY(c.twin[h] >= 0 && c.twin[c.twin[h]] == h);
      QCOMPARE(c.from(c.twin[h]), c.to(h));
      QCOMPARE(c.to(c.twin[h]), c.from(h));
    }
    core::MatX3i flipped = sphere.F;
    std::swap(flipped(3, 1), flipped(3, 2));
    QVERIFY_THROWS_EXCEPTION(core::Error, core::buildConnectivity(flipped, sphere.vertexCount()));
    core::MatX3i fin = sphere.F;
    fin.conservativeResize(fin.rows() + 1, 3);
    fin.row(fin.rows() - 1) << sphere.F(0, 1), sphere.F(0, 0), sphere.F(5, 2);
    QVERIFY_THROWS_EXCEPTION(core::Error, core::buildConnectivity(fin, sphere.vertexCount()));
  }
  void openFansHaveTheirWholeRing() {
    // An icosphere without one face: the hole's three vertices have an open fan, whose ccw walk
    // must start at the boundary half-edge to reach every neighbour (and not be called non-manifold).
    const core::Mesh sphere = core::makeIcosphere(1);
    core::MatX3i F = sphere.F;
    F.conservativeResize(F.rows() - 1, 3);
    const auto c = core::buildConnectivity(F, sphere.vertexCount());
    for (int v = 0; v < sphere.vertexCount(); ++v) {
      int degree = 0, boundary = 0;
      for (int h = 0; h < 3 * static_cast<int>(F.rows()); ++h)
        if (c.from(h) == v) {
          ++degree;
          boundary += c.twin[h] < 0;
        }
      QCOMPARE(static_cast<int>(c.oneRing(v).size()), degree + boundary);
    }
  }
};

QTEST_GUILESS_MAIN(TestValidate)
#include "test_validate.moc"

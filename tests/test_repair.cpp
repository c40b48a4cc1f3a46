// Repair on CGAL PMP (issue 15): broken models generated here, each repaired to a morphable mesh
// with the exact log, or refused with the exact remaining problem; attributes survive.
#include "bad_input_corpus.h"
#include "test_support.h"

#include "core/common/status.h"
#include "core/io/load_mesh.h"
#include "core/io/save_mesh.h"
#include "core/mesh/primitives.h"
#include "core/mesh/repair.h"
#include "core/mesh/tangents.h"
#include "core/mesh/validate.h"

#include <QProcess>
#include <QtTest>

#include <cmath>
#include <filesystem>

using namespace spheremorph;
using Log = std::vector<std::string>;

namespace {

// The mesh without the faces listed.
core::Mesh withoutFaces(const core::Mesh& m, const std::vector<int>& drop) {
  core::Mesh out = m;
  out.F.resize(m.F.rows() - static_cast<Eigen::Index>(drop.size()), 3);
  Eigen::Index j = 0;
  for (Eigen::Index f = 0; f < m.F.rows(); ++f)
    if (std::find(drop.begin(), drop.end(), static_cast<int>(f)) == drop.end()) out.F.row(j++) = m.F.row(f);
  return out;
}

// Every face turned (the surface inside out).
core::Mesh insideOut(core::Mesh m) {
  m.F.col(1).swap(m.F.col(2));
  return m;
}

// The two meshes as one (b's vertices after a's), b scaled by `scale` and moved by `offset`.
core::Mesh joined(const core::Mesh& a, const core::Mesh& b, double scale, const Eigen::RowVector3d& offset) {
  core::Mesh out;
  out.V.resize(a.V.rows() + b.V.rows(), 3);
  out.V << a.V, (b.V * scale).rowwise() + offset;
  out.F.resize(a.F.rows() + b.F.rows(), 3);
  out.F << a.F, b.F.array() + static_cast<int>(a.V.rows());
  return out;
}

// The face whose centroid lies farthest from face f's (its holes never touch f's).
int farthestFace(const core::Mesh& m, int f) {
  const auto centroid = [&](Eigen::Index g) {
    return ((m.V.row(m.F(g, 0)) + m.V.row(m.F(g, 1)) + m.V.row(m.F(g, 2))) / 3.0).eval();
  };
  Eigen::Index best = 0;
  double far = -1;
  for (Eigen::Index g = 0; g < m.F.rows(); ++g)
    if (const double d = (centroid(g) - centroid(f)).norm(); d > far) {
      far = d;
      best = g;
    }
  return static_cast<int>(best);
}

// Spherical UVs of points on the unit sphere.
core::MatX2d sphericalUV(const core::MatX3d& V) {
  core::MatX2d UV(V.rows(), 2);
  for (Eigen::Index i = 0; i < V.rows(); ++i)
    UV.row(i) << 0.5 + std::atan2(V(i, 1), V(i, 0)) / (2 * M_PI), 0.5 + std::asin(std::clamp(V(i, 2), -1.0, 1.0)) / M_PI;
  return UV;
}

// A latitude-longitude unit sphere whose seam meridian is split, as exporters write texture seams:
// the vertices at longitude 0 exist twice (u = 0 and u = 1), one pole vertex each. Faces of the
// northern half use material 0, the southern material 1.
core::Mesh seamedSphere(int longitudes, int latitudes) {
  core::Mesh m;
  const int ring = longitudes + 1;
  const int rings = latitudes - 1;
  m.V.resize(ring * rings + 2, 3);
  m.UV.resize(m.V.rows(), 2);
  for (int j = 0; j < rings; ++j)
    for (int i = 0; i < ring; ++i) {
      const double theta = M_PI * (j + 1) / latitudes, phi = 2 * M_PI * i / longitudes;
      const int v = j * ring + i;
      m.V.row(v) << std::sin(theta) * std::cos(i == longitudes ? 0.0 : phi), std::sin(theta) * std::sin(i == longitudes ? 0.0 : phi),
          std::cos(theta);
      m.UV.row(v) << static_cast<double>(i) / longitudes, 1.0 - static_cast<double>(j + 1) / latitudes;
    }
  const int north = ring * rings, south = north + 1;
  m.V.row(north) << 0, 0, 1;
  m.V.row(south) << 0, 0, -1;
  m.UV.row(north) << 0.5, 1.0;
  m.UV.row(south) << 0.5, 0.0;
  std::vector<std::array<int, 3>> faces;
  std::vector<int> material;
  for (int i = 0; i < longitudes; ++i) {
    faces.push_back({north, i, i + 1});
    material.push_back(0);
    faces.push_back({south, (rings - 1) * ring + i + 1, (rings - 1) * ring + i});
    material.push_back(1);
  }
  for (int j = 0; j + 1 < rings; ++j)
    for (int i = 0; i < longitudes; ++i) {
      const int a = j * ring + i, b = a + 1, c = a + ring, d = c + 1;
      faces.push_back({a, c, d});
      faces.push_back({a, d, b});
      material.push_back(2 * (j + 1) < rings ? 0 : 1);
      material.push_back(2 * (j + 1) < rings ? 0 : 1);
    }
  m.F.resize(static_cast<Eigen::Index>(faces.size()), 3);
  m.faceMaterial.resize(m.F.rows());
  for (std::size_t f = 0; f < faces.size(); ++f) {
    m.F.row(static_cast<Eigen::Index>(f)) << faces[f][0], faces[f][1], faces[f][2];
    m.faceMaterial(static_cast<Eigen::Index>(f)) = material[f];
  }
  m.N = m.V;
  m.materials.resize(2);
  m.materials[0].name = "north";
  m.materials[1].name = "south";
  return m;
}

core::RepairOptions keepLargest() {
  core::RepairOptions o;
  o.keepLargestComponent = true;
  return o;
}

bool morphable(const core::RepairResult& r) { return core::morphabilityProblem(r.report).empty(); }

QString joinedLog(const Log& log) {
  QStringList l;
  for (const auto& s : log) l << QString::fromStdString(s);
  return l.join(QStringLiteral(" | "));
}

#define COMPARE_LOG(actual, expected) QVERIFY2((actual) == (expected), qPrintable(QStringLiteral("log: ") + joinedLog(actual)))

} // namespace

class TestRepair : public QObject {
  Q_OBJECT
private slots:
  void openAndInsideOut() {
    // An icosphere turned inside out, with one face missing. Its normals point outward (as a
    // mirrored model's do): after the faces are turned they agree with the surface and stay.
    const core::Mesh sphere = core::makeIcosphere(2);
    core::Mesh broken = withoutFaces(insideOut(sphere), {7});
    broken.N = broken.V;
    broken.UV = sphericalUV(broken.V);
    const auto before = core::validateMesh(broken);
    QVERIFY(!before.closed);
    QVERIFY(before.consistentlyOriented);
    const auto r = core::repairMesh(broken, {});
    COMPARE_LOG(r.repairs, (Log{"filled 1 hole with 1 face and 0 new vertices (refined and faired)",
                                "turned the faces outward (they pointed inward)"}));
    QVERIFY2(morphable(r), core::morphabilityProblem(r.report).c_str());
    QVERIFY(r.report.outward);
    QVERIFY(r.mesh.V == broken.V);    // same vertices, same order
    QVERIFY(r.mesh.N == broken.N);    // the normals already pointed outward
    QVERIFY(r.mesh.UV == broken.UV);
    // Every surviving face is the input face turned, starting at the same corner.
    for (Eigen::Index f = 0; f < broken.F.rows(); ++f) {
      QCOMPARE(r.mesh.F(f, 0), broken.F(f, 0));
      QCOMPARE(r.mesh.F(f, 1), broken.F(f, 2));
    }
    // Normals written with the inverted faces (pointing inward) are turned with them.
    core::Mesh inward = broken;
    inward.N = -broken.V;
    const auto ri = core::repairMesh(inward, {});
    QVERIFY(ri.mesh.N == broken.V);
  }

  void nonManifoldEdgeAndSmallHole() {
    // An icosphere with a hole and a fin: a triangle on an edge far from the hole, so the edge
    // has three faces. orient_polygon_soup cuts the fin off; the hole is filled all the same.
    const core::Mesh sphere = core::makeIcosphere(2);
    const int hole = 3, finEdgeFace = farthestFace(sphere, hole);
    core::Mesh broken = withoutFaces(sphere, {hole});
    const int u = sphere.F(finEdgeFace, 0), v = sphere.F(finEdgeFace, 1);
    broken.V.conservativeResize(broken.V.rows() + 1, 3);
    broken.V.row(broken.V.rows() - 1) = 0.75 * (sphere.V.row(u) + sphere.V.row(v));
    broken.F.conservativeResize(broken.F.rows() + 1, 3);
    broken.F.row(broken.F.rows() - 1) << u, v, static_cast<int>(broken.V.rows() - 1);
    const auto before = core::validateMesh(broken);
    QCOMPARE(before.nonManifoldEdges, 1);
    QCOMPARE(before.boundaryLoops, 2);

    const auto r = core::repairMesh(broken, keepLargest());
    COMPARE_LOG(r.repairs, (Log{"duplicated 2 vertices so that the faces form a manifold (1 non-manifold edge, 2 non-manifold vertices)",
                                "kept the largest of 2 components (319 faces), dropped the others",
                                "filled 1 hole with 1 face and 0 new vertices (refined and faired)"}));
    QVERIFY2(morphable(r), core::morphabilityProblem(r.report).c_str());

    // Without --keep-largest the fin stays, as a component of its own: refused, with the advice.
    const auto kept = core::repairMesh(broken, {});
    QCOMPARE(core::morphabilityProblem(kept.report),
             std::string("the mesh has 2 separate components; only one connected surface can be morphed"));
    const auto advice = core::repairAdvice(kept.report, {});
    QVERIFY(advice.keepLargest);
    QCOMPARE(advice.text, std::string("repair again keeping only the largest component"));
  }

  void threeComponentsWithHoles() {
    // A head with two holes and two eyes apart from it, each with a hole.
    const core::Mesh head = core::makeIcosphere(2), eye = core::makeIcosphere(1);
    const core::Mesh openHead = withoutFaces(head, {0, farthestFace(head, 0)});
    const core::Mesh openEye = withoutFaces(eye, {5});
    const core::Mesh broken = joined(joined(openHead, openEye, 0.2, {2, 0, 0}), openEye, 0.2, {-2, 0, 0});
    QCOMPARE(core::validateMesh(broken).components, 3);
    QCOMPARE(core::validateMesh(broken).boundaryLoops, 4);

    const auto r = core::repairMesh(broken, keepLargest());
    COMPARE_LOG(r.repairs, (Log{"kept the largest of 3 components (318 faces), dropped the others",
                                "filled 2 holes with 2 faces and 0 new vertices (refined and faired)"}));
    QVERIFY2(morphable(r), core::morphabilityProblem(r.report).c_str());
    QCOMPARE(r.mesh.vertexCount(), head.vertexCount());

    const auto refused = core::repairMesh(broken, {});
    COMPARE_LOG(refused.repairs, (Log{"filled 4 holes with 4 faces and 0 new vertices (refined and faired)"}));
    QCOMPARE(core::morphabilityProblem(refused.report),
             std::string("the mesh has 3 separate components; only one connected surface can be morphed"));
    QVERIFY(core::repairAdvice(refused.report, {}).keepLargest);
  }

  void nonManifoldVertex() {
    // Two closed spheres sharing one vertex (the smaller one's first vertex is the larger one's).
    const core::Mesh big = core::makeIcosphere(2), small = core::makeIcosphere(1);
    const Eigen::RowVector3d touch = big.V.row(0);
    core::Mesh broken = joined(big, small, 0.3, touch - 0.3 * small.V.row(0));
    const int shared = static_cast<int>(big.V.rows());  // small's vertex 0, now at big's vertex 0
    for (Eigen::Index f = 0; f < broken.F.rows(); ++f)
      for (int k = 0; k < 3; ++k)
        if (broken.F(f, k) == shared) broken.F(f, k) = 0;
    const auto before = core::validateMesh(broken);
    QCOMPARE(before.nonManifoldVertices, 1);
    QCOMPARE(before.components, 1);  // joined through the vertex

    const auto r = core::repairMesh(broken, keepLargest());
    COMPARE_LOG(r.repairs, (Log{"dropped 1 unused vertex",
                                "duplicated 1 vertex so that the faces form a manifold (0 non-manifold edges, 1 non-manifold vertex)",
                                "kept the largest of 2 components (320 faces), dropped the others"}));
    QVERIFY2(morphable(r), core::morphabilityProblem(r.report).c_str());
    QVERIFY(r.mesh.V == big.V);
    QVERIFY(r.mesh.F == big.F);
  }

  void textureSeams() {
    // The split seam is an open cut through the surface: stitch_borders closes it, each welded
    // vertex keeps one side's UV, every other vertex its own; materials and normals survive and
    // tangents are recomputed.
    core::Mesh seamed = seamedSphere(16, 8);
    seamed.T = core::computeTangents(seamed.V, seamed.F, seamed.N, seamed.UV);
    const auto before = core::validateMesh(seamed);
    QCOMPARE(before.boundaryLoops, 1);
    QCOMPARE(before.boundaryEdges, 16);

    const auto r = core::repairMesh(seamed, {});
    COMPARE_LOG(r.repairs, (Log{"welded 7 coincident vertices (stitched 8 open edges)"}));
    QVERIFY2(morphable(r), core::morphabilityProblem(r.report).c_str());
    QCOMPARE(r.mesh.vertexCount(), seamed.vertexCount() - 7);
    QVERIFY(r.mesh.hasUV() && r.mesh.hasNormals() && r.mesh.hasTangents());
    QCOMPARE(r.mesh.faceMaterial.size(), seamed.faceMaterial.size());
    QVERIFY(r.mesh.faceMaterial == seamed.faceMaterial);
    QCOMPARE(r.mesh.materials.size(), std::size_t(2));
    int seamVertices = 0;
    for (Eigen::Index i = 0; i < r.mesh.V.rows(); ++i) {
      // The input vertex at this position with this UV exists.
      bool found = false;
      for (Eigen::Index j = 0; j < seamed.V.rows() && !found; ++j)
        found = seamed.V.row(j) == r.mesh.V.row(i) && seamed.UV.row(j) == r.mesh.UV.row(i) && seamed.N.row(j) == r.mesh.N.row(i);
      QVERIFY(found);
      if (std::abs(r.mesh.V(i, 1)) < 1e-15 && r.mesh.V(i, 0) > 0) ++seamVertices;
      QVERIFY(std::abs(r.mesh.T.row(i).head<3>().norm() - 1) < 1e-12);
      QVERIFY(std::abs(r.mesh.T.row(i).head<3>().dot(r.mesh.N.row(i))) < 1e-12);
    }
    QCOMPARE(seamVertices, 7);
  }

  void torusKeepsItsGenusMessage() {
    const core::Mesh torus = core::makeVoxelTorus(1);
    const std::string genus = "the surface has genus 1 (one handle); only genus-0 surfaces can be mapped to the sphere";
    const auto closed = core::repairMesh(torus, {});
    QVERIFY(closed.repairs.empty());
    QCOMPARE(core::morphabilityProblem(closed.report), genus);
    QCOMPARE(core::repairAdvice(closed.report, {}).text,
             std::string("repair cannot remove handles: use a model without them, or close them in a modelling program"));
    // With a hole, repair fills it, and the handle remains.
    const auto open = core::repairMesh(withoutFaces(torus, {0}), {});
    COMPARE_LOG(open.repairs, (Log{"filled 1 hole with 1 face and 0 new vertices (refined and faired)"}));
    QCOMPARE(core::morphabilityProblem(open.report), genus);
  }

  void realOpenSampleKeepsVertexOrder() {
    // A real CGAL sample with holes: filled, original vertices first and unchanged.
    const core::Mesh mesh = test::loadSample("mushroom.off");
    const auto r = core::repairMesh(mesh, {});
    QVERIFY2(morphable(r), core::morphabilityProblem(r.report).c_str());
    QVERIFY(r.mesh.V.topRows(mesh.vertexCount()) == mesh.V);
    QVERIFY(r.mesh.F.topRows(mesh.faceCount()) == mesh.F);
  }

  void cliKeepsItsExitCodes() {
    // `info M --repair` exits 2 with the remaining problem and what to try; with --keep-largest
    // it exits 0 and writes a mesh that `info` then accepts as it is.
    const core::Mesh head = core::makeIcosphere(2), eye = core::makeIcosphere(1);
    const core::Mesh broken =
        joined(joined(withoutFaces(head, {0}), withoutFaces(eye, {5}), 0.2, {2, 0, 0}), eye, 0.2, {-2, 0, 0});
    const std::string dir = test::makeTempDir("repair-cli");
    core::saveMesh(broken, dir + "/head.off");
    const auto run = [](const QStringList& args, QString& out, QString& err) {
      QProcess p;
      p.start(SPHEREMORPH_CLI, args);
      if (!p.waitForFinished(60000)) return -1;
      out = QString::fromUtf8(p.readAllStandardOutput());
      err = QString::fromUtf8(p.readAllStandardError());
      return p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -2;
    };
    const QString mesh = QString::fromStdString(dir + "/head.off"), fixed = QString::fromStdString(dir + "/fixed.obj");
    QString out, err;
    QCOMPARE(run({"info", mesh, "--repair"}, out, err), 2);
    QVERIFY2(out.contains("head.off: repaired: filled 2 holes with 2 faces and 0 new vertices (refined and faired)"), qPrintable(out));
    QVERIFY2(err.contains("head.off: the mesh has 3 separate components; only one connected surface can be morphed\n"
                          "head.off: try: repair again keeping only the largest component (--keep-largest)"),
             qPrintable(err));
    QCOMPARE(run({"info", mesh, "--repair", "--keep-largest", "-o", fixed}, out, err), 0);
    QVERIFY2(out.contains("head.off: repaired: kept the largest of 3 components (319 faces), dropped the others\n"
                          "head.off: repaired: filled 1 hole with 1 face and 0 new vertices (refined and faired)\n"),
             qPrintable(out));
    QVERIFY(out.contains("ready to morph"));
    QCOMPARE(run({"info", fixed}, out, err), 0);
    QVERIFY2(out.contains("fixed.obj: closed genus-0 surface, ready to morph"), qPrintable(out + err));
  }

  void corpusThroughRepair() {
    // The fuzz targets' inputs (the hostile-input corpus, the fuzz seeds, CGAL's open and
    // non-manifold samples) on the repair path: nothing throws but a named Error, the report is
    // the repaired mesh's, and repairing a morphable result again changes nothing.
    std::vector<std::string> paths;
    for (const auto& c : test::writeBadInputCorpus(test::makeTempDir("repair-corpus"))) paths.push_back(c.path);
    for (const auto& e : std::filesystem::directory_iterator(std::string(SPHEREMORPH_SOURCE_DIR) + "/tests/fuzz/seeds"))
      paths.push_back(e.path().string());
    for (const char* n : {"hedra_open.off", "elephant-with-holes.off", "head.off", "pig.off", "blob.off", "cylinder.off",
                          "corner_with_hole.off", "double-torus-3-holes.off", "holes.off", "mech-holes-shark.off", "open_cube.off",
                          "triangular_hole.off", "tetrahedron.off", "mesh_with_colors.off", "cube_quad.off"})
      if (std::filesystem::exists(test::samplePath(n))) paths.push_back(test::samplePath(n));
    int repaired = 0, morphableAfter = 0;
    for (const auto& path : paths) {
      core::Mesh mesh;
      try {
        mesh = core::loadMesh(path).mesh;
      } catch (const core::Error&) {
        continue;  // refused by the loader: not repair's business
      }
      for (const bool largest : {false, true}) {
        core::RepairOptions options;
        options.keepLargestComponent = largest;
        const auto r = core::repairMesh(mesh, options);
        const auto again = core::validateMesh(r.mesh);
        QVERIFY2(again.problems == r.report.problems, path.c_str());
        QVERIFY2(r.mesh.hasUV() == mesh.hasUV() && r.mesh.hasNormals() == mesh.hasNormals(), path.c_str());
        if (!morphable(r)) continue;
        ++morphableAfter;
        const auto twice = core::repairMesh(r.mesh, options);
        QVERIFY2(twice.repairs.empty(), qPrintable(QString::fromStdString(path) + ": " + joinedLog(twice.repairs)));
        QVERIFY2(twice.mesh.V == r.mesh.V && twice.mesh.F == r.mesh.F, path.c_str());
      }
      ++repaired;
    }
    qInfo("%d of %d inputs loaded and went through repair; %d repairs gave a morphable mesh", repaired,
          static_cast<int>(paths.size()), morphableAfter);
    QVERIFY(repaired >= 30);
  }

  void selfIntersectingSurfaceIsOrientedByVolume() {
    // Found by fuzz_load_off on the repair path: six faces on an octahedron's vertices, one edge
    // shared by three of them; once cut apart, stitched and filled, the surface intersects itself.
    // orient_to_bound_a_volume requires a surface free of self-intersections (CGAL's assertion
    // fired in the fuzz build); the signed volume decides instead.
    core::Mesh m;
    m.V.resize(6, 3);
    m.V << 0, 1.686, 0, 1.192, 0, -1.192, -1.192, 0, -1.192, -1.192, 0, 1.192, 1.192, 0, 1.192, 0, -1.686, 0;
    m.F.resize(6, 3);
    m.F << 0, 4, 1, 1, 5, 2, 2, 3, 0, 1, 2, 0, 3, 4, 0, 3, 0, 5;
    const auto r = core::repairMesh(m, {});
    QVERIFY(r.report.closed);
    QVERIFY(core::signedVolume(r.mesh.V, r.mesh.F) >= 0);
    QCOMPARE(r.report.outward, core::signedVolume(r.mesh.V, r.mesh.F) > 0);
    qInfo("log: %s; remaining: %s", qPrintable(joinedLog(r.repairs)), core::morphabilityProblem(r.report).c_str());
  }

  void cancelStopsRepair() {
    core::FlagProgress progress;
    progress.cancel();
    bool cancelled = false;
    try {
      core::repairMesh(withoutFaces(core::makeIcosphere(2), {0}), {}, progress);
    } catch (const core::Error& e) {
      cancelled = e.status() == core::Status::Cancelled;
    }
    QVERIFY(cancelled);
  }
};

QTEST_GUILESS_MAIN(TestRepair)
#include "test_repair.moc"

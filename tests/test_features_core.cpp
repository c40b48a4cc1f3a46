// Feature detection and alignment (thesis §3.2.1–3.2.3) on exact synthetic cases and CGAL samples.
#include "core/features/feature_correspondence.h"
#include "core/features/region_colors.h"
#include "core/io/load_mesh.h"
#include "core/mesh/primitives.h"
#include "test_support.h"

#include <Eigen/Geometry>
#include <QtTest>

#include <algorithm>
#include <set>

using namespace spheremorph;
using namespace spheremorph::core;

namespace {

// x -> s R x + t applied to a copy of `m`.
Mesh transformed(const Mesh& m, double s, const Eigen::Matrix3d& R, const Eigen::Vector3d& t) {
  Mesh out = m;
  for (int v = 0; v < m.vertexCount(); ++v) out.V.row(v) = (s * R * m.V.row(v).transpose() + t).transpose();
  return out;
}

} // namespace

class TestFeaturesCore : public QObject {
  Q_OBJECT
private slots:
  void convexMeshHasZeroConcavity() {
    const Mesh ico = makeIcosphere(2);
    const ConcavityResult c = computeConcavity(ico, {}, nullProgress());
    QCOMPARE(c.status, Status::Ok);
    for (int v = 0; v < ico.vertexCount(); ++v) {
      QVERIFY(c.onHull[v]);
      QCOMPARE(c.intensity(v), 0.0);
    }
  }

  void cShapeConcavityIsDistanceToHull() {
    // The C shape is a 3x3 block of unit voxels without the centre and the right-middle cell:
    // its hull is the 3x3x1 box, so a vertex of the notch at (x, y) lies min(x, 3-x, y, 3-y, z, 1-z) deep.
    const Mesh c = makeCShape(2);
    const ConcavityResult r = computeConcavity(c, {}, nullProgress());
    QCOMPARE(r.status, Status::Ok);
    Eigen::Vector3d lo = c.V.colwise().minCoeff(), hi = c.V.colwise().maxCoeff();
    double maxDepth = 0;
    for (int v = 0; v < c.vertexCount(); ++v) {
      const Eigen::Vector3d p = c.V.row(v).transpose();
      double expect = 1e300;
      for (int k = 0; k < 3; ++k) expect = std::min({expect, p(k) - lo(k), hi(k) - p(k)});
      QVERIFY2(std::abs(r.intensity(v) - expect) < 1e-12, qPrintable(QString("vertex %1").arg(v)));
      maxDepth = std::max(maxDepth, expect);
    }
    QVERIFY(maxDepth > 0.4);  // the notch reaches well inside the hull
  }

  void regionsPartitionTheSurface() {
    for (const char* name : {"cow.off", "bull.off", "hand.off", "head.off"}) {
      const Mesh m = test::loadSample(name);
      const FeatureAnalysis a = computeFeatureAnalysis(m, {}, nullProgress());
      QVERIFY2(a.status == Status::Ok, a.message.c_str());
      for (const FeatureRegions* rs : {&a.regions, &a.graph.reducedRegions}) {
        double area = 0;
        int count = 0;
        for (const FeatureRegion& r : rs->regions) {
          area += r.areaFraction;
          count += r.vertexCount;
          QCOMPARE(static_cast<int>(r.vertices.size()), r.vertexCount);
          for (int v : r.vertices) QCOMPARE(rs->label[v], static_cast<int>(&r - rs->regions.data()));
          QVERIFY(std::find(r.vertices.begin(), r.vertices.end(), r.centroidVertex) != r.vertices.end());
        }
        QVERIFY(std::abs(area - 1.0) < 1e-9);
        QCOMPARE(count, m.vertexCount());
      }
      // The reduced graph keeps few regions, each covering a real part of the model, and stays connected.
      const RegionGraph& g = a.graph.reduced;
      QVERIFY2(g.nodes.size() >= 2 && g.nodes.size() <= 16, qPrintable(QString("%1: %2 regions").arg(name).arg(g.nodes.size())));
      for (const RegionNode& n : g.nodes) QVERIFY(n.areaFraction >= 0.03 - 1e-12);
      QVERIFY(g.edges.size() + 1 >= g.nodes.size());
      for (const RegionEdge& e : g.edges) QVERIFY(e.geodesic > 0 && std::isfinite(e.geodesic));
      QVERIFY(a.points.points.size() >= 4);
    }
  }

  void cowCopyIsRecoveredExactly() {
    // Rotate, scale and move a copy of cow: the alignment must find the inverse transform and the
    // automatic pairs must be the identity.
    const Mesh cow = test::loadSample("cow.off");
    const Eigen::Matrix3d R = Eigen::AngleAxisd(2.1, Eigen::Vector3d(0.3, -0.5, 0.8).normalized()).toRotationMatrix();
    const double s = 2.7;
    const Eigen::Vector3d t(5, -3, 11);
    const Mesh copy = transformed(cow, s, R, t);
    const FeatureCorrespondenceResult r = computeFeatureCorrespondence(cow, copy, {}, nullProgress());
    QVERIFY2(r.status == Status::Ok, r.message.c_str());
    Eigen::Matrix4d truth = Eigen::Matrix4d::Identity();
    truth.topLeftCorner<3, 3>() = R.transpose() / s;
    truth.topRightCorner<3, 1>() = -R.transpose() * t / s;
    QVERIFY2((r.bTransform - truth).cwiseAbs().maxCoeff() < 1e-3, qPrintable(QString::number((r.bTransform - truth).norm())));
    QVERIFY(std::abs(r.alignment.scale - 1 / s) < 1e-3 / s);
    QVERIFY(r.alignment.rmsDistance < 1e-6);
    QVERIFY(r.pairs.pairs.size() >= 10);
    for (const FeaturePair& p : r.pairs.pairs) {
      QCOMPARE(p.a, p.b);
      QCOMPARE(p.origin, PairOrigin::Auto);
    }
    QCOMPARE(r.report.at("unmatched_regions_b").get<double>(), 0.0);
    QCOMPARE(r.report.at("unmatched_regions_a").get<double>(), 0.0);
  }

  void upsideDownInputAlignsTheSame() {
    // A flipped copy of bull aligns to cow like bull itself does (the flip is absorbed).
    const Mesh cow = test::loadSample("cow.off"), bull = test::loadSample("bull.off");
    const Eigen::Matrix3d flip = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();
    const Mesh flipped = transformed(bull, 1.0, flip, Eigen::Vector3d(0.2, 0, 0));
    const FeatureCorrespondenceResult r1 = computeFeatureCorrespondence(cow, bull, {}, nullProgress());
    const FeatureCorrespondenceResult r2 = computeFeatureCorrespondence(cow, flipped, {}, nullProgress());
    QVERIFY(r1.status == Status::Ok && r2.status == Status::Ok);
    QVERIFY2(r1.alignment.rmsDistance < 0.08, qPrintable(QString::number(r1.alignment.rmsDistance)));
    // Same placement of bull's vertices in cow's frame.
    double worst = 0;
    for (int v = 0; v < bull.vertexCount(); v += 17) {
      const Eigen::Vector3d p1 = (r1.bTransform * bull.V.row(v).transpose().homogeneous()).head<3>();
      const Eigen::Vector3d p2 = (r2.bTransform * flipped.V.row(v).transpose().homogeneous()).head<3>();
      worst = std::max(worst, (p1 - p2).norm());
    }
    QVERIFY2(worst < 0.02 * boundingBoxDiagonal(cow.V), qPrintable(QString::number(worst)));
  }

  // By default the automatic pairs join the two models' extremities, one to one.
  void defaultPairsJoinExtremities() {
    const Mesh a = test::loadSample("cow.off"), b = test::loadSample("bull.off");
    const FeatureCorrespondenceResult r = computeFeatureCorrespondence(a, b, {}, nullProgress());
    QVERIFY2(r.status == Status::Ok, r.message.c_str());
    QCOMPARE(r.report.at("pairs").at("method").get<std::string>(), std::string("extremities"));
    QVERIFY(!r.report.at("pairs").at("extremities_rejected").get<bool>());
    QVERIFY(r.report.at("pairs").at("extremity_rotation_deg").get<double>() <= ExtremityPairingOptions{}.maxRotationDeg);
    const auto& ta = r.analysisA.extremities.vertices;
    const auto& tb = r.analysisB.extremities.vertices;
    QVERIFY(r.pairs.pairs.size() >= 4);
    std::set<int> usedA, usedB;
    for (const FeaturePair& p : r.pairs.pairs) {
      QCOMPARE(p.origin, PairOrigin::Auto);
      QVERIFY(std::find(ta.begin(), ta.end(), p.a) != ta.end() && std::find(tb.begin(), tb.end(), p.b) != tb.end());
      QVERIFY(usedA.insert(p.a).second && usedB.insert(p.b).second);
    }
  }

  // camel -> bear_bis: the extremity assignment puts the camel's head on the bear's paw, a turn of
  // the whole model against the alignment; the feature points are paired instead, and the report
  // says so.
  void contradictingExtremitiesFallBack() {
    const Mesh a = test::loadSample("camel.off"), b = test::loadSample("bear_bis.off");
    const FeatureCorrespondenceResult r = computeFeatureCorrespondence(a, b, {}, nullProgress());
    QVERIFY2(r.status == Status::Ok, r.message.c_str());
    const Json& pairs = r.report.at("pairs");
    qInfo("extremity pairs turn B by %.1f deg", pairs.at("extremity_rotation_deg").get<double>());
    QVERIFY(pairs.at("extremities_rejected").get<bool>());
    QVERIFY(pairs.at("extremity_rotation_deg").get<double>() > ExtremityPairingOptions{}.maxRotationDeg);
    QCOMPARE(pairs.at("method").get<std::string>(), std::string("feature-points"));
    QVERIFY(!r.pairs.pairs.empty());
    for (const FeaturePair& p : r.pairs.pairs) QVERIFY(p.name != "extremity");
  }

  // bull -> triceratops: the surfaces fit best with the triceratops turned round, its tail at the
  // bull's head, and the pose the right way round scores within 3 % of that. The extremity pairs,
  // found without the alignment, choose between the two: the bull's tail tip (vertex 6193 of the
  // sample) pairs with the triceratops' (2149), and the aligned triceratops' tail lies at the
  // bull's tail, not at its horn (5926).
  void extremityPairsChooseBetweenAmbiguousPoses() {
    const Mesh a = test::loadSample("bull.off"), b = test::loadSample("triceratops.off");
    std::vector<std::string> infos;
    FeatureCorrespondenceOptions o;
    o.log = [&](LogLevel level, const std::string& m) {
      if (level == LogLevel::Info && m.find("alignment follows the extremity pairs") != std::string::npos) infos.push_back(m);
    };
    const FeatureCorrespondenceResult r = computeFeatureCorrespondence(a, b, o, nullProgress());
    QVERIFY2(r.status == Status::Ok, r.message.c_str());
    const Json& al = r.report.at("alignment");
    qInfo("pose turned %.0f deg from the closest surface fit", al.at("pairs_turn_deg").get<double>());
    QVERIFY(al.at("chosen_by_pairs").get<bool>());
    QVERIFY(al.at("ambiguous").get<bool>());
    QVERIFY(al.at("pairs_turn_deg").get<double>() > 90);
    QCOMPARE(infos.size(), std::size_t(1));
    QCOMPARE(r.report.at("pairs").at("method").get<std::string>(), std::string("extremities"));
    QVERIFY(r.pairs.pairs.size() >= 6);
    const auto tail = std::find_if(r.pairs.pairs.begin(), r.pairs.pairs.end(), [](const FeaturePair& p) { return p.a == 6193; });
    QVERIFY(tail != r.pairs.pairs.end());
    QCOMPARE(tail->b, 2149);
    const Eigen::Vector3d bTail = (r.bTransform * b.V.row(2149).transpose().homogeneous()).head<3>();
    QVERIFY((bTail - a.V.row(6193).transpose()).norm() < (bTail - a.V.row(5926).transpose()).norm());
  }

  // A pose turned round that fits the surface almost as well makes the alignment uncertain, and
  // the report and the log say so: hand -> cactus (its runner-up turned ~173° scores within 1.5 %),
  // not cow -> triceratops (19 % apart).
  void ambiguousAlignmentIsReported() {
    const std::pair<const char*, const char*> cases[] = {{"hand.off", "cactus.off"}, {"cow.off", "triceratops.off"}};
    for (const auto& [na, nb] : cases) {
      const Mesh a = test::loadSample(na), b = test::loadSample(nb);
      std::vector<std::string> warnings;
      FeatureCorrespondenceOptions o;
      o.log = [&](LogLevel level, const std::string& m) {
        if (level == LogLevel::Warning && m.find("alignment is uncertain") != std::string::npos) warnings.push_back(m);
      };
      const FeatureCorrespondenceResult r = computeFeatureCorrespondence(a, b, o, nullProgress());
      QVERIFY2(r.status == Status::Ok, r.message.c_str());
      const Json& al = r.report.at("alignment");
      const double ratio = al.at("runner_up_score").get<double>() / al.at("score").get<double>();
      const double turn = al.at("runner_up_turn_deg").get<double>();
      qInfo("%s -> %s: runner-up %.4f x the chosen score, turned %.0f deg", na, nb, ratio, turn);
      QVERIFY(ratio >= 1.0 && turn > 20);
      const bool expected = std::string(na) == "hand.off";
      QCOMPARE(al.at("ambiguous").get<bool>(), expected);
      QCOMPARE(r.alignment.ambiguous, expected && turn >= 90 && ratio <= AlignmentOptions{}.ambiguityRatio);
      QCOMPARE(warnings.size(), std::size_t(expected ? 1 : 0));
    }
  }

  // The thesis's pairing (§3.2.3): feature points inside matched regions, one to one.
  void realPairsHavePairsInMatchedRegions() {
    const std::pair<const char*, const char*> cases[] = {{"cow.off", "bull.off"}, {"cow.off", "triceratops.off"}, {"camel.off", "elephant.off"}, {"head.off", "mannequin-devil.off"}};
    for (const auto& [na, nb] : cases) {
      const Mesh a = test::loadSample(na), b = test::loadSample(nb);
      FeatureCorrespondenceOptions thesis;
      thesis.pairMethod = AutoPairMethod::FeaturePoints;
      const FeatureCorrespondenceResult r = computeFeatureCorrespondence(a, b, thesis, nullProgress());
      QVERIFY2(r.status == Status::Ok, r.message.c_str());
      QVERIFY2(r.pairs.pairs.size() >= 3, qPrintable(QString("%1/%2: %3").arg(na, nb, r.message.c_str())));
      std::set<int> usedA, usedB;
      const FeatureRegions& ra = r.analysisA.graph.reducedRegions;
      const FeatureRegions& rb = r.analysisB.graph.reducedRegions;
      for (const FeaturePair& p : r.pairs.pairs) {
        QVERIFY(usedA.insert(p.a).second && usedB.insert(p.b).second);  // one to one
        QCOMPARE(r.alignment.matching.matchOfB[rb.label[p.b]], ra.label[p.a]);  // inside matched regions
      }
      QVERIFY(r.report.at("matched_regions").get<double>() >= 2);
    }
  }

  void regionColoursAreDistinctAndWritten() {
    std::set<std::array<unsigned char, 3>> colours;
    for (int i = 0; i < 24; ++i) colours.insert(regionColour(i));
    QCOMPARE(static_cast<int>(colours.size()), 24);
    const Mesh cow = test::loadSample("cow.off");
    const FeatureAnalysis a = computeFeatureAnalysis(cow, {}, nullProgress());
    const std::string path = test::makeTempDir("features-ply") + "/regions.ply";
    saveColouredPly(cow, regionVertexColours(a.graph.reducedRegions), path);
    const LoadResult back = loadMesh(path);
    QCOMPARE(back.mesh.vertexCount(), cow.vertexCount());
    QCOMPARE(back.mesh.faceCount(), cow.faceCount());
  }

  void cancelStopsTheAnalysis() {
    FlagProgress p;
    p.cancel();
    const FeatureAnalysis a = computeFeatureAnalysis(test::loadSample("cow.off"), {}, p);
    QCOMPARE(a.status, Status::Cancelled);
  }
};

QTEST_GUILESS_MAIN(TestFeaturesCore)
#include "test_features_core.moc"

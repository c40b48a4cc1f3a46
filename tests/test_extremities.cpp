// Extremities (core/features/extremities) and their pairing (core/features/extremity_pairs): on a
// sphere with five bumps the tips are the bumps' tops; on models with a known true map (remeshed,
// bent and twisted: core/mesh/ground_truth) every pair lands on its true partner.
#include "core/features/extremity_pairs.h"
#include "core/mesh/ground_truth.h"
#include "core/mesh/primitives.h"
#include "support/test_support.h"

#include <QtTest>

#include <cmath>

using namespace spheremorph::core;

namespace {

// Directions and heights of the bumps: symmetric about y = 0, the last two alike and told apart
// only by handedness.
const std::vector<std::pair<Eigen::Vector3d, double>>& bumps() {
  static const std::vector<std::pair<Eigen::Vector3d, double>> b = {
      {Eigen::Vector3d(0, 0, 1), 1.4},  {Eigen::Vector3d(1, 0, -0.3), 1.1}, {Eigen::Vector3d(-1, 0, -0.3), 0.9},
      {Eigen::Vector3d(0, 1, -0.4), 0.7}, {Eigen::Vector3d(0, -1, -0.4), 0.7}};
  return b;
}

// An icosphere with the bumps raised along their directions.
Mesh bumpySphere() {
  Mesh m = makeIcosphere(5);
  for (Eigen::Index v = 0; v < m.V.rows(); ++v) {
    const Eigen::Vector3d p = m.V.row(v).transpose().normalized();
    double r = 1.0;
    for (const auto& [dir, height] : bumps()) {
      const double angle = std::acos(std::clamp(p.dot(dir.normalized()), -1.0, 1.0));
      r += height * std::exp(-angle * angle / (2 * 0.18 * 0.18));
    }
    m.V.row(v) = (r * p).transpose();
  }
  return m;
}

// The largest distance between a pair's B vertex's true source and its A vertex, / √area(A).
double worstPairError(const Mesh& a, const GroundTruthPair& truth, const FeaturePairs& pairs) {
  const double scale = std::sqrt(faceAreas(a.V, a.F).sum());
  double worst = 0;
  for (const FeaturePair& p : pairs.pairs)
    worst = std::max(worst, (truth.source(a, p.b) - a.V.row(p.a).transpose()).norm() / scale);
  return worst;
}

} // namespace

class TestExtremities : public QObject {
  Q_OBJECT
private slots:
  void bumpsAreTheTips() {
    const Mesh m = bumpySphere();
    const Extremities e = findExtremities(m);
    QCOMPARE(static_cast<int>(e.vertices.size()), static_cast<int>(bumps().size()));
    for (const auto& [dir, height] : bumps()) {
      double best = 1e9;
      for (int v : e.vertices) best = std::min(best, std::acos(std::clamp(m.V.row(v).normalized().dot(dir.normalized().transpose()), -1.0, 1.0)));
      QVERIFY2(best < 0.05, qPrintable(QString("no tip within 0.05 rad of a bump: %1").arg(best)));
    }
    for (double p : e.persistence) QVERIFY(p >= ExtremityOptions{}.minPersistence && p <= 1.0);
    for (std::size_t i = 0; i < e.vertices.size(); ++i) QCOMPARE(e.geodesic[i][i], 0.0);
  }

  // A ball's average geodesic distance varies only by the triangulation's rounding: no tips.
  void aBallHasNoTips() { QVERIFY(findExtremities(makeIcosphere(4)).vertices.empty()); }

  void bumpsPairWithTheirTruth() {
    const Mesh a = bumpySphere();
    const GroundTruthPair truth = makeGroundTruthPair(a);
    const FeaturePairs pairs = pairExtremities(a, findExtremities(a), truth.b, findExtremities(truth.b));
    QCOMPARE(static_cast<int>(pairs.pairs.size()), static_cast<int>(bumps().size()));
    const double worst = worstPairError(a, truth, pairs);
    qInfo("bumps: worst pair %.4f of sqrt(area)", worst);
    QVERIFY(worst < 0.05);
    for (const FeaturePair& p : pairs.pairs) QCOMPARE(p.origin, PairOrigin::Auto);
  }

  // B is A's mirror image (y -> -y, faces turned to face out): the same shape, so the right pairs
  // put each tip of A on the B tip at the same place. The index-for-index mirror map has exactly
  // the same geodesic distances; only the handedness rules it out.
  void handednessKeepsLeftFromRight() {
    const Mesh a = bumpySphere();
    Mesh b = a;
    b.V.col(1) *= -1.0;
    b.F.col(1).swap(b.F.col(2));
    const FeaturePairs pairs = pairExtremities(a, findExtremities(a), b, findExtremities(b));
    QCOMPARE(static_cast<int>(pairs.pairs.size()), static_cast<int>(bumps().size()));
    for (const FeaturePair& p : pairs.pairs)
      QVERIFY2((a.V.row(p.a) - b.V.row(p.b)).norm() < 0.15,  // a bump's top may fall on either of two vertices
               qPrintable(QString("A %1 (%2 %3 %4) paired with B %5 (%6 %7 %8)").arg(p.a).arg(a.V(p.a, 0)).arg(a.V(p.a, 1)).arg(a.V(p.a, 2)).arg(p.b).arg(b.V(p.b, 0)).arg(b.V(p.b, 1)).arg(b.V(p.b, 2))));
    ExtremityPairingOptions blind;
    blind.minOrientation = 2.0;  // no triple counts
    int swapped = 0;
    for (const FeaturePair& p : pairExtremities(a, findExtremities(a), b, findExtremities(b), blind).pairs)
      swapped += (a.V.row(p.a) - b.V.row(p.b)).norm() > 0.15;
    qInfo("without handedness %d of the pairs are mirrored", swapped);
  }

  void realModelsPairWithTheirTruth() {
    for (const char* name : {"cow.off", "dino.off"}) {
      const Mesh a = spheremorph::test::loadSample(name);
      const GroundTruthPair truth = makeGroundTruthPair(a);
      const Extremities ea = findExtremities(a), eb = findExtremities(truth.b);
      const FeaturePairs pairs = pairExtremities(a, ea, truth.b, eb);
      const double worst = worstPairError(a, truth, pairs);
      qInfo("%s: %zu and %zu tips, %zu pairs, worst %.4f of sqrt(area)", name, ea.vertices.size(), eb.vertices.size(),
            pairs.pairs.size(), worst);
      QVERIFY(pairs.pairs.size() >= 6);
      QVERIFY(worst < 0.05);
    }
  }
};

QTEST_GUILESS_MAIN(TestExtremities)
#include "test_extremities.moc"

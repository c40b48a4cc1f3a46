// The as-rigid-as-possible morph path: exact ends, rigid motions reproduced, the long way round
// kept, fewer flipped faces than the linear path on a real pair, cancel and bad input.
#include "core/common/progress.h"
#include "core/merge/merge_maps.h"
#include "core/mesh/primitives.h"
#include "core/morph/frame_quality.h"
#include "core/morph/interpolate.h"
#include "core/morph/map_distortion.h"
#include "core/morph/morph_path.h"
#include "core/pipeline/pipeline.h"
#include "core/sphere/sphere_map.h"
#include "support/test_support.h"

#include <QtTest>

#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <atomic>
#include <chrono>
#include <cmath>
#include <thread>

using namespace spheremorph::core;
using namespace spheremorph::test;

namespace {

constexpr double kPi = 3.14159265358979323846;

// A merged mesh whose two ends share the connectivity of `mesh`: A is the mesh, B its vertices
// moved by `move`.
template <typename Move>
MergedMesh selfMerged(const Mesh& mesh, Move move) {
  MergedMesh m;
  m.F = mesh.F;
  m.VA = mesh.V;
  m.VB = mesh.V;
  for (Eigen::Index i = 0; i < m.VB.rows(); ++i) m.VB.row(i) = move(Eigen::Vector3d(mesh.V.row(i))).transpose();
  m.NA = vertexNormals(m.VA, m.F);
  m.NB = vertexNormals(m.VB, m.F);
  return m;
}

// The rotation R and the residual max |R·(A − cA) + cX − X| / diag of the best rigid fit of A onto X.
double rigidFitResidual(const MatX3d& A, const MatX3d& X, Eigen::Matrix3d& R) {
  const Eigen::RowVector3d ca = A.colwise().mean(), cx = X.colwise().mean();
  const MatX3d a = A.rowwise() - ca, x = X.rowwise() - cx;
  const Eigen::Matrix3d H = a.transpose() * x;
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(H, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
  if ((svd.matrixV() * svd.matrixU().transpose()).determinant() < 0) D(2, 2) = -1;
  R = svd.matrixV() * D * svd.matrixU().transpose();
  return ((a * R.transpose()) - x).rowwise().norm().maxCoeff() / boundingBoxDiagonal(A);
}

MergedMesh mergedSamples(const std::string& a, const std::string& b, const SphereMapOptions& options = {}) {
  const Mesh A = loadSample(a), B = loadSample(b);
  const SphereMapResult sa = computeSphereMap(A, options), sb = computeSphereMap(B, options);
  if (sa.status != Status::Ok || sb.status != Status::Ok) qFatal("sphere maps of %s / %s failed", a.c_str(), b.c_str());
  const MergeResult r = mergeSphereMaps(A, sa.sphere, B, sb.sphere, {});
  if (r.status != Status::Ok) qFatal("merge of %s / %s failed: %s", a.c_str(), b.c_str(), r.message.c_str());
  return r.merged;
}

// The merged mesh the pipeline makes of two samples with its defaults (features, low-distortion map).
MergedMesh pipelineMerged(const Mesh& a, const Mesh& b) {
  PipelineInputs in;
  in.models[0] = pipelineModel(std::make_shared<const Mesh>(a));
  in.models[1] = pipelineModel(std::make_shared<const Mesh>(b));
  in.options.sameMeshByIndex = false;  // a model into itself too goes through the two sphere maps
  Pipeline p(in, std::make_shared<PipelineStore>());
  const PipelineOutcome o = p.run(StageId::Merge, nullProgress());
  if (o.status != Status::Ok) qFatal("pipeline of %s / %s failed: %s", a.name.c_str(), b.name.c_str(), o.message.c_str());
  return p.merge(nullProgress())->merged;
}

// Share of all faces that are flipped at positions X (faceFlipped, as measureFrame counts them)
// among those whose turn angle is at most `limit`.
double flippedWithin(const MergedMesh& m, const MatX3d& X, const Eigen::VectorXd& turn, double limit) {
  int count = 0;
  for (Eigen::Index f = 0; f < m.F.rows(); ++f)
    if (turn(f) <= limit && faceFlipped(m.VA, m.VB, X, m.F, f)) ++count;
  return static_cast<double>(count) / static_cast<double>(m.F.rows());
}

// The smallest height of face f at positions V (twice its area over its longest edge).
double faceHeight(const MatX3d& V, const MatX3i& F, Eigen::Index f) {
  const Eigen::Vector3d a = V.row(F(f, 0)), b = V.row(F(f, 1)), c = V.row(F(f, 2));
  const double longest = std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()});
  return longest > 0 ? (b - a).cross(c - a).norm() / longest : 0.0;
}

std::shared_ptr<const MorphPath> buildOrFail(const MergedMesh& m, MorphPathStats* stats = nullptr) {
  const MorphPathResult r = buildMorphPath(m);
  if (r.status != Status::Ok) qFatal("morph path failed: %s", r.message.c_str());
  if (stats) *stats = r.stats;
  return r.path;
}

} // namespace

class TestMorphPath : public QObject {
  Q_OBJECT
private slots:
  // Frame 0 is A and the last frame B to 1e-9 of the diagonal, on a real pair.
  void endsAreExact() {
    const MergedMesh m = mergedSamples("cow.off", "bull.off");
    MorphPathStats stats;
    const auto path = buildOrFail(m, &stats);
    const double diag = boundingBoxDiagonal(m.VB);
    const double e0 = (path->positions(0.0) - m.VA).rowwise().norm().maxCoeff() / boundingBoxDiagonal(m.VA);
    const double e1 = (path->positions(1.0) - m.VB).rowwise().norm().maxCoeff() / diag;
    qInfo("cow -> bull: %d merged faces, rigid %d, following %d, condition ~%.3g, ends %.2e / %.2e", m.faceCount(),
          stats.rigidFaces, stats.followingFaces, stats.conditionEstimate, e0, e1);
    QVERIFY(e0 <= 1e-9);
    QVERIFY(e1 <= 1e-9);
    QVERIFY(stats.endResidual <= 1e-9);
    QVERIFY(stats.conditionEstimate > 1 && std::isfinite(stats.conditionEstimate));
    // Normals at the ends are the models' own.
    QVERIFY((path->normals(0.0) - m.NA).cwiseAbs().maxCoeff() < 1e-9);
    QVERIFY((path->normals(1.0) - m.NB).cwiseAbs().maxCoeff() < 1e-9);
  }

  // A copy of A turned 180° about an axis (and moved): every in-between is A turned about that one
  // axis, all faces the same way, by t·180°.
  void halfTurnIsARotation() {
    const Mesh cow = loadSample("cow.off");
    const Eigen::Vector3d axis = Eigen::Vector3d(1, 2, 0.5).normalized();
    const Eigen::Matrix3d half = Eigen::AngleAxisd(kPi, axis).toRotationMatrix();
    const MergedMesh m = selfMerged(cow, [&](const Eigen::Vector3d& p) { return Eigen::Vector3d(half * p + Eigen::Vector3d(0.3, -0.2, 1.0)); });
    const auto path = buildOrFail(m);
    double firstSign = 0;
    for (double t : {0.25, 0.5, 0.75}) {
      Eigen::Matrix3d R;
      const double residual = rigidFitResidual(m.VA, path->positions(t), R);
      const Eigen::AngleAxisd turn(R);
      const double sign = turn.axis().dot(axis) > 0 ? 1.0 : -1.0;
      if (firstSign == 0) firstSign = sign;
      qInfo("t = %.2f: rigid residual %.2e, turned %.4f deg about the axis (sign %+.0f)", t, residual,
            turn.angle() * 180 / kPi, sign);
      QVERIFY(residual < 1e-6);
      QVERIFY(std::abs(std::abs(turn.axis().dot(axis)) - 1.0) < 1e-6);
      QVERIFY(std::abs(turn.angle() - t * kPi) < 1e-6);
      QCOMPARE(sign, firstSign);
    }
  }

  // A long body twisted by 200° from one end to the other: the far end turns the long way round
  // (+200°, not −160°), with its neighbours.
  void longWayRoundIsKept() {
    Mesh body = makeIcosphere(4);
    body.V.col(2) *= 4.0;
    const double total = 200.0 * kPi / 180.0;
    auto twist = [&](double z, double amount) { return amount * total * (z + 4.0) / 8.0; };
    const MergedMesh m = selfMerged(body, [&](const Eigen::Vector3d& p) {
      return Eigen::Vector3d(Eigen::AngleAxisd(twist(p.z(), 1.0), Eigen::Vector3d::UnitZ()) * p);
    });
    MorphPathStats stats;
    const auto path = buildOrFail(m, &stats);
    // The report names the part turned over half a turn: about the faces beyond z = 3.2, where
    // the twist passes 180° (each face's own rotation adds the twist's shear, so the border moves).
    const Eigen::VectorXd area = faceAreas(m.VA, m.F);
    double beyond = 0;
    for (Eigen::Index f = 0; f < m.F.rows(); ++f)
      if ((m.VA(m.F(f, 0), 2) + m.VA(m.F(f, 1), 2) + m.VA(m.F(f, 2), 2)) / 3.0 > 3.2) beyond += area(f);
    beyond /= area.sum();
    qInfo("over half a turn: %.4f of the area (beyond z = 3.2: %.4f)", stats.overHalfTurnArea, beyond);
    QVERIFY(stats.overHalfTurnArea > 0.5 * beyond && stats.overHalfTurnArea < 1.5 * beyond);
    // ... as one part: the far end, turned about its own axis (z stays), by the twist and its shear.
    QVERIFY(!stats.turnedPatches.empty());
    const TurnedPatch& end = stats.turnedPatches.front();
    qInfo("turned part: %.4f of the area, %d faces, up to %.1f deg, centre z %.3f", end.area, end.faces, end.maxTurnDeg,
          end.centroidA.z());
    QVERIFY(end.area > 0.9 * stats.overHalfTurnArea && end.area <= stats.overHalfTurnArea + 1e-12);
    QVERIFY(end.centroidA.z() > 3.0);
    QVERIFY(std::abs(end.centroidB.z() - end.centroidA.z()) < 1e-9);
    QVERIFY(end.maxTurnDeg > 180 && end.maxTurnDeg < 240);
    const MatX3d mid = path->solvedPositions(0.5);
    // Vertices near the far end (z > 3.5, off the axis) turn by about +100° at t = 0.5.
    int checked = 0;
    for (Eigen::Index i = 0; i < m.VA.rows(); ++i) {
      const Eigen::Vector3d a = m.VA.row(i), x = mid.row(i);
      if (a.z() < 3.5 || a.head<2>().norm() < 0.2) continue;
      const double angle = std::atan2(a.x() * x.y() - a.y() * x.x(), a.x() * x.x() + a.y() * x.y());
      const double expected = twist(a.z(), 0.5);
      QVERIFY2(std::abs(angle - expected) < 10.0 * kPi / 180.0,
               qPrintable(QString("vertex %1 turned %2 deg, expected %3").arg(i).arg(angle * 180 / kPi).arg(expected * 180 / kPi)));
      ++checked;
    }
    QVERIFY(checked >= 10);
    const FrameQuality q = measureFrame(m.VA, m.VB, mid, m.F, 0.5);
    qInfo("twist at t = 0.5: flipped %.4f %%, volume ratio %.4f, edge stretch p99 %.4f", 100 * q.flipped, q.volumeRatio,
          q.edgeStretchP99);
    const FrameQuality linear = measureFrame(m.VA, m.VB, interpolateMorph(m, 0.5).V, m.F, 0.5);
    qInfo("linear at t = 0.5: volume ratio %.4f", linear.volumeRatio);
    QCOMPARE(q.flipped, 0.0);
    QVERIFY(std::abs(q.volumeRatio - 1.0) < 0.1);
    QVERIFY(std::abs(q.volumeRatio - 1.0) < 0.5 * std::abs(linear.volumeRatio - 1.0));
  }

  // A long body whose upper half bends by 90°: the rigid path's solve (before the volume is held)
  // keeps the volume and the edge lengths far better than the straight lines, which cut the corner. (The geometric stretch
  // gives the bend's stretched and squeezed sides a little less than their linear blend: 0.6 /
  // 1.2 / 1.2 % of the volume at t = 0.25 / 0.5 / 0.75, measured, where the linear stretch of the
  // previous path lost 0.4 % and the straight lines lose 8–11 %.)
  void bendKeepsVolume() {
    Mesh body = makeIcosphere(4);
    body.V.col(2) *= 4.0;
    const MergedMesh m = selfMerged(body, [](const Eigen::Vector3d& p) {
      const double a = std::max(0.0, p.z()) / 4.0 * kPi / 2;
      return Eigen::Vector3d(Eigen::AngleAxisd(a, Eigen::Vector3d::UnitY()) * p);
    });
    const auto path = buildOrFail(m);
    for (double t : {0.25, 0.5, 0.75}) {
      const FrameQuality rigid = measureFrame(m.VA, m.VB, path->solvedPositions(t), m.F, t);
      const FrameQuality linear = measureFrame(m.VA, m.VB, interpolateMorph(m, t).V, m.F, t);
      qInfo("t = %.2f: volume ratio rigid %.4f / linear %.4f, edge stretch p99 %.4f / %.4f", t, rigid.volumeRatio,
            linear.volumeRatio, rigid.edgeStretchP99, linear.edgeStretchP99);
      QCOMPARE(rigid.flipped, 0.0);
      QVERIFY(std::abs(rigid.volumeRatio - 1.0) < 0.015);
      QVERIFY(linear.volumeRatio < 0.95);
      QVERIFY(rigid.edgeStretchP99 < 0.6 * linear.edgeStretchP99);
    }
  }

  // On a real pair as the pipeline maps it by default (cow -> bull, automatic extremity pairs, the
  // low-distortion map, the relaxed overlay), the rigid path folds far fewer faces than the
  // straight lines, which pass every face the map turns by more than a right angle within the
  // surface through zero area. The map turns the cow's tail and a hind leg by most of a turn (up
  // to 342°; why is not settled, docs/benchmarks.md): the path turns those faces over on the way,
  // as it must, and a band of them faces against both ends around t = 0.5.
  // So the bound of half the linear figure is on the faces the path turns by at most half a turn,
  // the ones its solve answers for. Measured (t = 0.25 / 0.5 / 0.75): flipped 0.08 / 0.67 / 0.08 %
  // in all, of which 0.036 / 0.035 / 0.026 % within half a turn (the 0.2 % holds there),
  // against 0.61 / 1.22 / 0.45 % for the straight lines (sphere maps of 2026-12-21, later; with
  // the previous ones 0.07 / 0.49 / 0.09 % in all).
  // The solve alone swells the frames (volume ratio 1.058 / 1.080 / 1.060; the sanitizer build
  // maps the same since the low-distortion map has no time limit); the held volume is exact, by a
  // scale about the centroid that leaves every face's orientation as solved. Collapsed faces are
  // printed, not bounded (0.06 % against 1.68 % at t = 0.5).
  void realPairFoldsLessThanLinear() {
    const MergedMesh m = pipelineMerged(loadSample("cow.off"), loadSample("bull.off"));
    MorphPathStats stats;
    const auto path = buildOrFail(m, &stats);
    const Eigen::VectorXd turn = path->turnAngles();
    qInfo("over half a turn: %.2f %% of the area", 100 * stats.overHalfTurnArea);
    // The parts turned over are reported largest first, each beyond half a turn, together no more
    // than the area over half a turn.
    double parts = 0;
    for (std::size_t i = 0; i < stats.turnedPatches.size(); ++i) {
      const TurnedPatch& p = stats.turnedPatches[i];
      qInfo("turned part %zu: %.2f %% of the area, up to %.0f deg, at A (%.3f, %.3f, %.3f)", i, 100 * p.area, p.maxTurnDeg,
            p.centroidA.x(), p.centroidA.y(), p.centroidA.z());
      QVERIFY(p.area >= 1e-3 && p.maxTurnDeg > 180 && p.faces > 0);
      if (i > 0) QVERIFY(p.area <= stats.turnedPatches[i - 1].area);
      parts += p.area;
    }
    QVERIFY(parts <= stats.overHalfTurnArea + 1e-12);
    for (double t : {0.25, 0.5, 0.75}) {
      const MatX3d held = path->positions(t), solved = path->solvedPositions(t);
      const FrameQuality rigid = measureFrame(m.VA, m.VB, held, m.F, t);
      const double within = flippedWithin(m, held, turn, kPi);
      const FrameQuality unheld = measureFrame(m.VA, m.VB, solved, m.F, t);
      const FrameQuality linear = measureFrame(m.VA, m.VB, interpolateMorph(m, t).V, m.F, t);
      qInfo("t = %.2f: flipped rigid %.4f %% (within half a turn %.4f %%) / linear %.4f %%, volume ratio held %.6f, "
            "solved %.4f, linear %.4f, collapsed %.4f / %.4f",
            t, 100 * rigid.flipped, 100 * within, 100 * linear.flipped, rigid.volumeRatio, unheld.volumeRatio,
            linear.volumeRatio, 100 * rigid.collapsed, 100 * linear.collapsed);
      QVERIFY(within <= 0.5 * linear.flipped);
      QVERIFY(within <= 0.002);
      QVERIFY(rigid.flipped < linear.flipped);
      QVERIFY(std::abs(rigid.volumeRatio - 1.0) < 1e-9);
      QVERIFY(std::abs(unheld.volumeRatio - 1.0) < 0.1);  // the hold corrects the size, not a broken solve
      // The held frame is the solved one scaled about its centroid: same centroid, same shape.
      const Eigen::RowVector3d c = solved.colwise().mean();
      QVERIFY((held.colwise().mean() - c).norm() < 1e-9 * boundingBoxDiagonal(m.VA));
      const double scale = std::cbrt(1.0 / unheld.volumeRatio);
      const MatX3d scaled = (solved.rowwise() - c) * scale;
      QVERIFY(((held.rowwise() - c) - scaled).cwiseAbs().maxCoeff() < 1e-9 * boundingBoxDiagonal(m.VA));
      QCOMPARE(rigid.flipped, unheld.flipped);
    }
  }

  // On a turbulent map (cow -> bull, plain sphere maps without features: neighbouring faces turned
  // every which way) the rigid path still folds fewer faces than the straight lines. The solve
  // alone does not keep the volume there (0.96 / 0.92 / 0.94 measured): per-face rotations that
  // contradict each other round the shape off; the held volume scales that back.
  void turbulentMapFoldsLessThanLinear() {
    const MergedMesh m = mergedSamples("cow.off", "bull.off");
    const auto path = buildOrFail(m);
    for (double t : {0.25, 0.5, 0.75}) {
      const FrameQuality rigid = measureFrame(m.VA, m.VB, path->positions(t), m.F, t);
      const FrameQuality linear = measureFrame(m.VA, m.VB, interpolateMorph(m, t).V, m.F, t);
      qInfo("t = %.2f: flipped rigid %.4f %% / linear %.4f %%, volume ratio %.4f / %.4f", t, 100 * rigid.flipped,
            100 * linear.flipped, rigid.volumeRatio, linear.volumeRatio);
      QVERIFY(rigid.flipped <= 0.4 * linear.flipped);
    }
  }

  // A model morphed into itself by the pipeline through its two sphere maps (--same-mesh map): the
  // two maps differ by rounding, so most of the overlay's faces are tiny slivers between nearly
  // coincident vertices (the median edge is 1e-7 of the longest: edge weights relative to the median
  // made the system singular, and the slivers' rotations, rounding noise, folded half the faces),
  // and the in-betweens stay between the ends. No face folds whose height at both ends exceeds how
  // far its corners move between them. Thinner needles can (their corners move more than their size,
  // and any path near the linear one may fold them): after the low-distortion map's steps went to a
  // nested-dissection order (2026-12-22) the maps ended 7.1e-8 of the diagonal apart instead of
  // 4.2e-8, and one sliver of 10,582 (2.9e-9 long, 2.6e-11 high) folded at t = 0.25, with the
  // departure from the linear path 1e-14; with a block minimum-degree order the same face folded.
  void selfMorphStandsStill() {
    const Mesh ball = makeIcosphere(3);
    const MergedMesh m = pipelineMerged(ball, ball);
    MorphPathStats stats;
    const auto path = buildOrFail(m, &stats);
    QCOMPARE(stats.overHalfTurnArea, 0.0);
    QVERIFY(stats.turnedPatches.empty());
    const double diag = boundingBoxDiagonal(m.VA);
    const double ends = (m.VB - m.VA).rowwise().norm().maxCoeff() / diag;
    for (double t : {0.25, 0.5, 0.75}) {
      const double moved = (path->positions(t) - m.VA).rowwise().norm().maxCoeff() / diag;
      const FrameQuality q = measureFrame(m.VA, m.VB, path->positions(t), m.F, t);
      qInfo("t = %.2f: %d merged faces, largest move %.2e of the diagonal (ends %.2e apart), flipped %.4f %%", t,
            m.faceCount(), moved, ends, 100 * q.flipped);
      QVERIFY(moved <= ends);
      QVERIFY(q.flipped < 1e-3);
      const MatX3d X = path->positions(t);
      int thickFlipped = 0;
      for (Eigen::Index f = 0; f < m.F.rows(); ++f) {
        double motion = 0;
        for (int k = 0; k < 3; ++k) motion = std::max(motion, (m.VB.row(m.F(f, k)) - m.VA.row(m.F(f, k))).norm());
        if (faceFlipped(m.VA, m.VB, X, m.F, f) && faceHeight(m.VA, m.F, f) > motion && faceHeight(m.VB, m.F, f) > motion)
          ++thickFlipped;
      }
      QCOMPARE(thickFlipped, 0);
    }
  }

  // The same path for one and for two threads.
  void threadCountDoesNotMatter() {
    const MergedMesh m = mergedSamples("hand.off", "cactus.off");
    MorphPathOptions one, two;
    one.threads = 1;
    two.threads = 2;
    const MorphPathResult r1 = buildMorphPath(m, one), r2 = buildMorphPath(m, two);
    QCOMPARE(r1.status, Status::Ok);
    QCOMPARE(r2.status, Status::Ok);
    QVERIFY(r1.path->positions(0.4) == r2.path->positions(0.4));
  }

  // A cancel during the build returns Cancelled, within 0.5 s, with no path.
  void cancelStopsTheBuild() {
    const MergedMesh m = mergedSamples("cow.off", "bull.off");
    for (int delayMs : {0, 20, 80, 200}) {
      FlagProgress progress;
      std::atomic<double> cancelledAt{0};
      const auto start = std::chrono::steady_clock::now();
      std::thread canceller([&] {
        std::this_thread::sleep_for(std::chrono::milliseconds(delayMs));
        cancelledAt = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        progress.cancel();
      });
      const MorphPathResult r = buildMorphPath(m, {}, progress);
      const double end = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      canceller.join();
      if (r.status == Status::Ok) continue;  // finished before the cancel
      QCOMPARE(r.status, Status::Cancelled);
      QVERIFY(r.path == nullptr);
      const double latency = std::max(0.0, end - cancelledAt.load());
      qInfo("cancel after %d ms: stopped %.3f s later", delayMs, latency);
      QVERIFY(withinCancelBound(latency));
    }
  }

  void badInput() {
    const MorphPathResult none = buildMorphPath(MergedMesh{});
    QCOMPARE(none.status, Status::BadInput);
    QVERIFY(none.message.find("merge") != std::string::npos);
    const Mesh tet = makeOctahedron();
    const MergedMesh m = selfMerged(tet, [](const Eigen::Vector3d& p) { return Eigen::Vector3d(2.0 * p); });
    const auto path = buildOrFail(m);
    for (double t : {-0.1, 1.5, std::nan("")}) {
      bool thrown = false;
      try {
        (void)path->positions(t);
      } catch (const Error& e) {
        thrown = e.status() == Status::BadInput && std::string(e.what()).find("[0, 1]") != std::string::npos;
      }
      QVERIFY(thrown);
    }
    // A uniform scale is a stretch with no turn: the solve's in-betweens are scaled copies, by 2^t
    // (the stretch goes geometrically); holding the volume then scales them to the blend of the
    // ends' volumes, (1 − t)·V + t·8V.
    QVERIFY((path->solvedPositions(0.5) - std::sqrt(2.0) * m.VA).cwiseAbs().maxCoeff() < 1e-12);
    QVERIFY((path->positions(0.5) - std::cbrt(4.5) * m.VA).cwiseAbs().maxCoeff() < 1e-12);
  }

  // The figures of ../shared/METRICS.md on cases with known answers.
  void metricsOnKnownCases() {
    MatX3i F(1, 3);
    F << 0, 1, 2;
    MatX3d A(3, 3), B(3, 3);
    A << 0, 0, 0, 1, 0, 0, 0, 1, 0;
    B << 0, 0, 0, 2, 0, 0, 0, 0.5, 0;  // same area, stretched 2x along x and squeezed 2x along y
    const MapDistortion d = measureMapDistortion(A, B, F);
    QVERIFY(std::abs(d.mean - 2.0) < 1e-12);
    QVERIFY(std::abs(d.p95 - 2.0) < 1e-12);
    QCOMPARE(d.areaOver10, 0.0);
    // An isometry (turned and moved) has distortion 1; a uniform scale too (B is scaled to A's area).
    const Mesh oct = makeOctahedron();
    const Eigen::Matrix3d R = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 1, 0).normalized()).toRotationMatrix();
    const MatX3d turned = (oct.V * R.transpose() * 3.0).rowwise() + Eigen::RowVector3d(1, 2, 3);
    QVERIFY(std::abs(measureMapDistortion(oct.V, turned, oct.F).mean - 1.0) < 1e-12);
    // An octahedron whose top vertex is pushed through the bottom one at t = 0.5: the four upper
    // faces point against both ends, and the volume is 2/3 − 4/3 against the expected 4/3.
    MatX3d mid = oct.V;
    for (Eigen::Index i = 0; i < mid.rows(); ++i)
      if (mid(i, 2) > 0.5) mid(i, 2) = -2.0;
    const FrameQuality q = measureFrame(oct.V, oct.V, mid, oct.F, 0.5);
    QCOMPARE(q.flipped, 4.0 / 8.0);
    QVERIFY(std::abs(q.volumeRatio + 0.5) < 1e-12);
    QCOMPARE(q.collapsed, 0.0);
    QCOMPARE(percentile({1, 2, 3, 4, 5}, 0.5), 3.0);
    QCOMPARE(percentile({0, 10}, 0.99), 9.9);
  }
};

QTEST_GUILESS_MAIN(TestMorphPath)
#include "test_morph_path.moc"

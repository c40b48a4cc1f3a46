// Every long stage stops within 0.5 s of a cancel and says Cancelled; a cancelled export leaves
// no half-written file behind.
#include "test_support.h"

#include "core/common/parallel_progress.h"
#include "core/common/progress.h"
#include "core/export/morph_export.h"
#include "core/features/feature_correspondence.h"
#include "core/merge/merge_maps.h"
#include "core/merge/overlay_relaxation.h"
#include "core/sphere/sphere_map.h"

#include <QtTest>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

using namespace spheremorph;
using Clock = std::chrono::steady_clock;

namespace {

// A progress that remembers whether the stage has started reporting.
class WatchedProgress : public core::FlagProgress {
public:
  void report(double, std::string_view) override { reported.store(true); }
  std::atomic<bool> reported{false};
};

// Runs `stage` on a thread, cancels it once it has reported progress and `delay` has passed,
// and returns the seconds from cancel() to the stage's return (negative if it finished first).
double cancelLatency(const std::function<core::Status(core::Progress&)>& stage, std::chrono::milliseconds delay,
                     core::Status& status) {
  WatchedProgress progress;
  std::atomic<bool> done{false};
  Clock::time_point finished;
  std::thread worker([&] {
    status = stage(progress);
    finished = Clock::now();
    done.store(true);
  });
  const auto start = Clock::now();
  while (!progress.reported.load() && !done.load() && Clock::now() - start < std::chrono::seconds(60))
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  std::this_thread::sleep_for(delay);
  const bool finishedEarly = done.load();
  const auto cancelledAt = Clock::now();
  progress.cancel();
  worker.join();
  if (finishedEarly) return -1;
  return std::chrono::duration<double>(finished - cancelledAt).count();
}


// Counts the stage's cancel polls, records the longest time between two of them, and answers
// "cancelled" from poll number `cancelAt` on (never when it is 0).
class PollCounter : public core::Progress {
public:
  explicit PollCounter(int cancelAt = 0) : cancelAt_(cancelAt) {}
  [[nodiscard]] bool cancelled() const override {
    const auto now = Clock::now();
    if (polls_ > 0) longestGap_ = std::max(longestGap_, std::chrono::duration<double>(now - last_).count());
    last_ = now;
    ++polls_;
    return cancelAt_ > 0 && polls_ >= cancelAt_;
  }
  [[nodiscard]] int polls() const { return polls_; }
  [[nodiscard]] double longestGap() const { return longestGap_; }

private:
  int cancelAt_;
  mutable int polls_ = 0;
  mutable double longestGap_ = 0;
  mutable Clock::time_point last_;
};

} // namespace

// Remembers every fraction it is told, from any thread.
class RecordingProgress : public core::FlagProgress {
public:
  void report(double fraction, std::string_view) override {
    const std::lock_guard<std::mutex> lock(mutex);
    fractions.push_back(fraction);
  }
  std::mutex mutex;
  std::vector<double> fractions;
};

class TestCancellation : public QObject {
  Q_OBJECT
private slots:
  // Two stages on two threads share one progress: the parent sees the mean of their fractions,
  // one report at a time, and a cancel of the parent reaches both.
  void parallelProgressReportsTheMeanAndCancels() {
    RecordingProgress parent;
    core::ParallelProgress both(parent, 2);
    auto stage = [&](int i) {
      for (int k = 1; k <= 1000; ++k) both.child(i).report(k / 1000.0, "stage");
    };
    std::thread second(stage, 1);
    stage(0);
    second.join();
    QCOMPARE(parent.fractions.size(), std::size_t(2000));
    QCOMPARE(parent.fractions.back(), 1.0);
    for (double f : parent.fractions) QVERIFY(f > 0 && f <= 1.0);
    both.child(0).report(0.5, "stage");
    QCOMPARE(parent.fractions.back(), 0.75);
    QVERIFY(!both.child(0).cancelled() && !both.child(1).cancelled());
    parent.cancel();
    QVERIFY(both.child(0).cancelled() && both.child(1).cancelled());
  }

  void sphereMap() {
    const core::Mesh mesh = test::loadSample("man.off");
    core::Status status = core::Status::Ok;
    const double latency = cancelLatency(
        [&](core::Progress& p) { return core::computeSphereMap(mesh, {}, p).status; }, std::chrono::milliseconds(300),
        status);
    QVERIFY2(latency >= 0, "the sphere map finished before it could be cancelled");
    QCOMPARE(status, core::Status::Cancelled);
    qInfo("sphere map of man.off: cancelled after %.3f s", latency);
    QVERIFY(test::withinCancelBound(latency));
  }
  void sphereMapPollsAtEveryLevel() {
    // Issue 17: the multi-resolution map polls for a cancel at most 0.5 s apart through all its
    // levels (simplification, every level's sweeps, the fine level), and a cancel at any point of
    // it, early, half-way or late, ends the stage as Cancelled.
    const core::Mesh mesh = test::loadSample("cow.off");
    PollCounter all;
    QCOMPARE(core::computeSphereMap(mesh, {}, all).status, core::Status::Ok);
    qInfo("sphere map of cow: %d polls, longest gap %.3f s", all.polls(), all.longestGap());
    QVERIFY(all.polls() > 100);
    QVERIFY(test::withinCancelBound(all.longestGap()));
    for (double at : {0.02, 0.3, 0.6, 0.95}) {
      PollCounter partial(std::max(1, static_cast<int>(at * all.polls())));
      QCOMPARE(core::computeSphereMap(mesh, {}, partial).status, core::Status::Cancelled);
    }
  }
  void featureCorrespondence() {
    const core::Mesh a = test::loadSample("bunny00.off");
    const core::Mesh b = test::loadSample("armadillo.off");
    core::Status status = core::Status::Ok;
    const double latency = cancelLatency(
        [&](core::Progress& p) { return core::computeFeatureCorrespondence(a, b, {}, p).status; },
        std::chrono::milliseconds(100), status);
    QVERIFY2(latency >= 0, "the feature stage finished before it could be cancelled");
    QCOMPARE(status, core::Status::Cancelled);
    qInfo("features of bunny00 + armadillo: cancelled after %.3f s", latency);
    QVERIFY(test::withinCancelBound(latency));
  }
  void mergeAndExport() {
    const core::Mesh a = test::loadSample("camel.off");
    const core::Mesh b = test::loadSample("bear.off");
    core::SphereMapOptions fast;
    fast.init = core::InitialMapMethod::Progressive;
    fast.solver = core::SphereSolver::None;
    const auto sa = core::computeSphereMap(a, fast);
    const auto sb = core::computeSphereMap(b, fast);
    QCOMPARE(sa.status, core::Status::Ok);
    QCOMPARE(sb.status, core::Status::Ok);

    // A merge asked to stop before it starts does no work.
    core::FlagProgress stopped;
    stopped.cancel();
    QCOMPARE(core::mergeSphereMaps(a, sa.sphere, b, sb.sphere, {}, stopped).status, core::Status::Cancelled);

    // A merge cancelled as soon as it reports (while it walks the edges) stops within 0.5 s.
    core::Status mergeStatus = core::Status::Ok;
    const double mergeLatency = cancelLatency(
        [&](core::Progress& p) { return core::mergeSphereMaps(a, sa.sphere, b, sb.sphere, {}, p).status; },
        std::chrono::milliseconds(0), mergeStatus);
    QVERIFY2(mergeLatency >= 0, "the merge finished before it could be cancelled");
    QCOMPARE(mergeStatus, core::Status::Cancelled);
    qInfo("merge of camel + bear: cancelled after %.3f s", mergeLatency);
    QVERIFY(test::withinCancelBound(mergeLatency));

    const auto merged = core::mergeSphereMaps(a, sa.sphere, b, sb.sphere, {});
    QCOMPARE(merged.status, core::Status::Ok);

    // The overlay's relaxation (on by default) cancelled half-way stops within 0.5 s, with no result.
    core::Status relaxStatus = core::Status::Ok;
    const double relaxLatency = cancelLatency(
        [&](core::Progress& p) {
          const auto r = core::relaxOverlay(merged.merged, a, b, {}, p);
          return r.merged.vertexCount() == 0 ? r.status : core::Status::Failed;
        },
        std::chrono::milliseconds(150), relaxStatus);
    QVERIFY2(relaxLatency >= 0, "the relaxation finished before it could be cancelled");
    QCOMPARE(relaxStatus, core::Status::Cancelled);
    qInfo("relaxation of camel + bear: cancelled after %.3f s", relaxLatency);
    QVERIFY(test::withinCancelBound(relaxLatency));
    const std::string dir = test::makeTempDir("cancel-export");
    core::Status status = core::Status::Ok;
    std::size_t written = 0;
    const double latency = cancelLatency(
        [&](core::Progress& p) {
          const auto r = core::writeMeshFrames(merged.merged, 400, dir, core::FrameFormat::Obj, p);
          written = r.files.size();
          return r.status;
        },
        std::chrono::milliseconds(200), status);
    QVERIFY2(latency >= 0, "the export finished before it could be cancelled");
    QCOMPARE(status, core::Status::Cancelled);
    qInfo("export of 400 frames (%d faces): cancelled after %.3f s, %zu frames written", merged.merged.faceCount(),
          latency, written);
    QVERIFY(test::withinCancelBound(latency));
    QVERIFY(written < 400);
    // Every file in the folder is a complete frame: no temporary or partial file is left.
    std::size_t files = 0;
    for (const auto& e : std::filesystem::directory_iterator(dir)) {
      ++files;
      QVERIFY2(e.path().filename().string().rfind("frame_", 0) == 0, e.path().c_str());
      QCOMPARE(e.path().extension().string(), std::string(".obj"));
    }
    QCOMPARE(files, written);

    // The glTF export polls for a cancel while it encodes; cancelled at its first poll or half-way
    // through, it throws Cancelled and leaves the folder as it was (no file, no temporary).
    const std::string gltfDir = test::makeTempDir("cancel-gltf");
    const std::string gltf = gltfDir + "/morph.gltf";
    PollCounter uncancelled;
    const auto start = Clock::now();
    core::writeGltfMorph(merged.merged, gltf, uncancelled);
    const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
    qInfo("glTF export (%d faces): %.3f s, %d cancel polls, longest gap between polls %.4f s",
          merged.merged.faceCount(), seconds, uncancelled.polls(), uncancelled.longestGap());
    QVERIFY(uncancelled.polls() > 10);
    QVERIFY(test::withinCancelBound(uncancelled.longestGap()));
    std::filesystem::remove(gltf);
    for (const int cancelAt : {1, uncancelled.polls() / 2}) {
      PollCounter cancelling(cancelAt);
      bool threw = false;
      try {
        core::writeGltfMorph(merged.merged, gltf, cancelling);
      } catch (const core::Error& e) {
        threw = e.status() == core::Status::Cancelled;
      }
      QVERIFY2(threw, "a cancelled glTF export must throw Cancelled");
      QCOMPARE(cancelling.polls(), cancelAt);
      QVERIFY(std::filesystem::is_empty(gltfDir));
    }
  }
};

QTEST_GUILESS_MAIN(TestCancellation)
#include "test_cancellation.moc"

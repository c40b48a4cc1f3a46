// GUI tests of the two sphere maps running at once, on real CGAL samples (cactus, hand): both maps
// come from the one parallel stage and equal core::computeSphereMap run serially; the bar shows
// their combined progress; cancelling mid-run stops both promptly and the window never stalls; a
// failure of one map keeps the other's result; the hull-distance, region and feature views show B
// as aligned to A.
#include "gui_test_support.h"
#include "test_support.h"

#include "core/sphere/sphere_map.h"
#include "ui/main_window.h"
#include "ui/mesh_viewer.h"
#include "ui/pipeline_controller.h"
#include "ui/render_data.h"
#include "ui/scene_builder.h"

#include <QElapsedTimer>
#include <QSignalSpy>
#include <QTimer>
#include <QToolButton>
#include <ctime>
#include <map>
#include <sys/syscall.h>
#include <unistd.h>

using namespace spheremorph;
using spheremorph::test::kPipelineTimeoutMs;
using spheremorph::test::measure;
using spheremorph::test::pipelineDone;
using spheremorph::test::sample;

namespace {

// The stage name of the parallel sphere maps (the window runs untranslated here).
const QString kBoth = QStringLiteral("Sphere maps of A and B");

// A progress report the controller emitted, with when it arrived.
struct Report {
  qint64 ms;
  double fraction;
  QString stage;
};

// Per thread of this process: CPU clock ticks used so far (user + system) and nice value, from
// /proc/self/task/*/stat.
// Per thread: CPU ticks and nice, for the threads other than Mesa's llvmpipe rasterisers (the GL
// driver's, at nice 0, busier while the instrumented GUI repaints).
std::map<int, std::pair<long long, int>> threadTicksAndNice() {
  std::map<int, std::pair<long long, int>> out;
  for (const QString& tid : QDir(QStringLiteral("/proc/self/task")).entryList(QDir::Dirs | QDir::NoDotAndDotDot)) {
    QFile f(QStringLiteral("/proc/self/task/%1/stat").arg(tid));
    if (!f.open(QIODevice::ReadOnly)) continue;
    const QString line = QString::fromLatin1(f.readAll());
    if (line.contains(QStringLiteral("(llvmpipe"))) continue;
    // Fields after the command name in parentheses: state is field 3, utime 14, stime 15, nice 19.
    const QStringList fields = line.mid(line.lastIndexOf(QLatin1Char(')')) + 2).split(QLatin1Char(' '));
    if (fields.size() < 17) continue;
    out[tid.toInt()] = {fields[11].toLongLong() + fields[12].toLongLong(), fields[16].toInt()};
  }
  return out;
}

// The worst gap between ticks of a 10 ms timer in the application's event loop over `ms`.
qint64 worstEventLoopGap(int ms, int* ticksOut, qint64* worstAt) {
  QElapsedTimer clock;
  clock.start();
  qint64 last = -1, worst = 0;
  int ticks = 0;
  QTimer tick;
  tick.setInterval(10);
  tick.setTimerType(Qt::PreciseTimer);
  QObject::connect(&tick, &QTimer::timeout, [&] {
    const qint64 now = clock.elapsed();
    if (last >= 0 && now - last > worst) worst = now - last, *worstAt = now;
    last = now;
    ++ticks;
  });
  tick.start();
  QEventLoop loop;
  QTimer::singleShot(ms, &loop, &QEventLoop::quit);
  loop.exec();
  *ticksOut = ticks;
  return worst;
}

} // namespace

class GuiParallelTest : public QObject {
  Q_OBJECT
private slots:
  void initTestCase();
  void bothMapsComeFromOneParallelStage();
  void parallelMapsEqualSerialOnes();
  void progressIsCombinedAndThrottled();
  void analysisViewsShowBAligned();
  void cancelStopsBothMapsAndWindowStaysResponsive();
  void failureOfOneMapKeepsTheOther();
  void cleanupTestCase() {
    spheremorph::test::keepGlDriverForLeakReport();
    window_.reset();
  }

private:
  std::unique_ptr<ui::MainWindow> window_;
  QStringList started_;           // stages in the order they started during the first run
  std::vector<Report> reports_;   // progress reports during the first run
  qint64 bothStart_ = -1, bothEnd_ = -1;  // when the parallel stage started and finished (ms)
};

void GuiParallelTest::initTestCase() {
  window_ = std::make_unique<ui::MainWindow>();
  QVERIFY(test::showQuietly(*window_));
  ui::PipelineController* c = window_->controller();
  // The thesis's pairs, nearest after the alignment: analysisViewsShowBAligned() checks that the
  // aligned view brings their ends together.
  ui::PipelineOptions options = c->options();
  options.pairMethod = core::AutoPairMethod::FeaturePoints;
  c->setOptions(options);
  QElapsedTimer clock;
  clock.start();
  QString running;
  QMetaObject::Connection a = connect(c, &ui::PipelineController::stageStarted, this, [&](const QString& s) {
    started_ << s;
    running = s;
    if (s == kBoth) bothStart_ = clock.elapsed();
  });
  QMetaObject::Connection b = connect(c, &ui::PipelineController::stageFinished, this, [&](const QString& s) {
    if (s == kBoth) bothEnd_ = clock.elapsed();
  });
  QMetaObject::Connection p = connect(c, &ui::PipelineController::progressChanged, this, [&](double f, const QString& text) {
    if (running == kBoth) reports_.push_back({clock.elapsed(), f, text});
  });
  window_->openModels({sample("cactus.off"), sample("hand.off")});
  QTRY_VERIFY_WITH_TIMEOUT(pipelineDone(*window_), kPipelineTimeoutMs);
  disconnect(a);
  disconnect(b);
  disconnect(p);
  QVERIFY2(c->lastError().isEmpty(), qPrintable(c->lastError()));
  qInfo("stages: %s", qPrintable(started_.join(QStringLiteral(" | "))));
}

void GuiParallelTest::bothMapsComeFromOneParallelStage() {
  // One stage computed both maps; neither was computed on its own.
  QCOMPARE(started_.count(kBoth), 1);
  QVERIFY(!started_.contains(QStringLiteral("Sphere map of A")));
  QVERIFY(!started_.contains(QStringLiteral("Sphere map of B")));
  // With features on, B is mapped as aligned to A: the correspondence ran first.
  QVERIFY(started_.indexOf(QStringLiteral("Feature correspondence")) < started_.indexOf(kBoth));
  QVERIFY(bothStart_ >= 0 && bothEnd_ > bothStart_);
  qInfo("parallel sphere maps took %lld ms", static_cast<long long>(bothEnd_ - bothStart_));
  const ui::PipelineController& c = *window_->controller();
  QVERIFY(c.isCurrent(ui::Stage::SphereA) && c.isCurrent(ui::Stage::SphereB));
  QCOMPARE(c.sphere(0)->map.status, core::Status::Ok);
  QCOMPARE(c.sphere(1)->map.status, core::Status::Ok);
  QCOMPARE(c.sphere(0)->flipped, 0);
  QCOMPARE(c.sphere(1)->flipped, 0);
  QVERIFY(c.sphere(1)->transform == c.correspondence()->bTransform);
}

void GuiParallelTest::parallelMapsEqualSerialOnes() {
  const ui::PipelineController& c = *window_->controller();
  core::SphereMapOptions opts;
  opts.init = c.options().initialMap;
  opts.epsilon = c.options().orientationEpsilon;
  double serialSeconds = 0;
  for (int slot = 0; slot < 2; ++slot) {
    const auto& mesh = c.model(slot)->mesh;
    QElapsedTimer t;
    t.start();
    const core::SphereMapResult serial =
        core::computeSphereMap(core::transformedMesh(mesh, c.sphere(slot)->transform), opts, core::nullProgress());
    serialSeconds += t.elapsed() / 1000.0;
    QCOMPARE(serial.status, core::Status::Ok);
    const core::MatX3d& parallel = c.sphere(slot)->map.sphere;
    QCOMPARE(parallel.rows(), serial.sphere.rows());
    const double diff = (parallel - serial.sphere).cwiseAbs().maxCoeff();
    qInfo("%s: %lld vertices, max |parallel - serial| = %g", mesh.name.c_str(), static_cast<long long>(parallel.rows()), diff);
    QCOMPARE(diff, 0.0);
  }
  qInfo("the two maps one after the other here: %.2f s (parallel stage: %.2f s)", serialSeconds,
        (bothEnd_ - bothStart_) / 1000.0);
}

void GuiParallelTest::progressIsCombinedAndThrottled() {
  QVERIFY(reports_.size() >= 3);
  double previous = -1;
  for (const Report& r : reports_) {
    QVERIFY(r.fraction >= 0.0 && r.fraction <= 1.0);
    QVERIFY2(r.fraction >= previous, qPrintable(QStringLiteral("%1 after %2").arg(r.fraction).arg(previous)));
    previous = r.fraction;
  }
  // The bar is the mean of both maps: it reaches 100% only when the later one is done, not when
  // the first one finishes.
  qint64 firstFull = -1;
  for (const Report& r : reports_)
    if (r.fraction >= 1.0 && firstFull < 0) firstFull = r.ms;
  QVERIFY(firstFull >= 0);
  qInfo("%zu progress reports over %lld ms; 100%% reached %lld ms before the stage ended", reports_.size(),
        static_cast<long long>(bothEnd_ - bothStart_), static_cast<long long>(bothEnd_ - firstFull));
  QVERIFY(bothEnd_ - firstFull < 250);
  // At most one report per 20 ms gets through (and the final one).
  QVERIFY(static_cast<qint64>(reports_.size()) <= (bothEnd_ - bothStart_) / 20 + 2);
}

void GuiParallelTest::analysisViewsShowBAligned() {
  ui::MainWindow& w = *window_;
  const ui::PipelineController& c = *w.controller();
  const auto corr = c.correspondence();
  QVERIFY(corr && corr->status == core::Status::Ok);
  const Eigen::Matrix4d T = corr->bTransform;
  QVERIFY2(!T.isIdentity(1e-6), "the alignment is the identity: the test would prove nothing");
  ui::MeshViewer* viewer = w.viewer();
  // B's vertices in the analysis views: the aligned ones (core::transformedMesh), scaled into the
  // right half. The feature view is checked last and stays for the pair and pixel checks below.
  const core::Mesh& b = c.model(1)->mesh;
  const core::Mesh aligned = core::transformedMesh(b, T);
  const QMatrix4x4 place = ui::normalisingTransform(aligned.V, QVector3D(1.1f, 0.0f, 0.0f));
  const QMatrix4x4 unalignedPlace = ui::normalisingTransform(b.V, QVector3D(1.1f, 0.0f, 0.0f));
  for (ui::View view : {ui::View::HullDistance, ui::View::Regions, ui::View::Features}) {
    w.setView(view);
    QVERIFY(viewer->hasLayer(ui::modelLayerName(1)));
    double worstHere = 0, movedHere = 0;
    for (int v = 0; v < b.vertexCount(); ++v) {
      const auto shown = viewer->surfaceVertex(ui::modelLayerName(1), v);
      QVERIFY(shown);
      const auto at = [&](const core::MatX3d& V, const QMatrix4x4& m) {
        return m.map(QVector3D(static_cast<float>(V(v, 0)), static_cast<float>(V(v, 1)), static_cast<float>(V(v, 2))));
      };
      worstHere = std::max(worstHere, static_cast<double>((*shown - at(aligned.V, place)).length()));
      movedHere = std::max(movedHere, static_cast<double>((*shown - at(b.V, unalignedPlace)).length()));
    }
    qInfo("%s view, B: max distance %.3g to the aligned vertices, up to %.3g from the unaligned ones",
          qPrintable(ui::viewKey(view)), worstHere, movedHere);
    QVERIFY(worstHere < 1e-5);
    QVERIFY(movedHere > 0.1);
  }
  // The pair lines now join corresponding parts: a pair's two ends sit at about the same place
  // relative to their model's centre (A at -1.1, B at +1.1), much closer than before alignment.
  const core::Mesh& a = c.model(0)->mesh;
  const QMatrix4x4 placeA = ui::normalisingTransform(a.V, QVector3D(-1.1f, 0.0f, 0.0f));
  double alignedGap = 0, unalignedGap = 0;
  int n = 0;
  for (const auto& p : c.pairs()->pairs) {
    if (!p.enabled) continue;
    const QVector3D pa = placeA.map(QVector3D(static_cast<float>(a.V(p.a, 0)), static_cast<float>(a.V(p.a, 1)), static_cast<float>(a.V(p.a, 2)))) +
                         QVector3D(1.1f, 0.0f, 0.0f);
    const QVector3D pb = *viewer->surfaceVertex(ui::modelLayerName(1), p.b) - QVector3D(1.1f, 0.0f, 0.0f);
    const QVector3D ub = unalignedPlace.map(QVector3D(static_cast<float>(b.V(p.b, 0)), static_cast<float>(b.V(p.b, 1)), static_cast<float>(b.V(p.b, 2)))) -
                         QVector3D(1.1f, 0.0f, 0.0f);
    alignedGap += (pa - pb).length();
    unalignedGap += (pa - ub).length();
    ++n;
  }
  QVERIFY(n > 0);
  qInfo("mean distance between a pair's ends relative to their model: %.3f aligned, %.3f unaligned (%d pairs)",
        alignedGap / n, unalignedGap / n, n);
  QVERIFY(alignedGap < 0.75 * unalignedGap);
  // Pixels: both halves of the view show a model.
  const QImage img = viewer->grabFramebuffer();
  test::keepImage(img, QStringLiteral("parallel-features-aligned.png"));
  const QColor bg = ui::MeshViewer::backgroundColor();
  const auto left = measure(img, bg, QRect(0, 0, img.width() / 2, img.height()));
  const auto right = measure(img, bg, QRect(img.width() / 2, 0, img.width() - img.width() / 2, img.height()));
  qInfo("feature view coverage: left %.3f right %.3f", left.coverage(), right.coverage());
  QVERIFY(left.coverage() > 0.02 && right.coverage() > 0.02);
}

void GuiParallelTest::cancelStopsBothMapsAndWindowStaysResponsive() {
  // Two larger models (37.7k and 26k vertices), features off: both maps start right after loading
  // and run for seconds.
  ui::MainWindow w;
  QVERIFY(test::showQuietly(w));
  ui::PipelineController* c = w.controller();
  ui::PipelineOptions options = c->options();
  options.features = false;
  c->setOptions(options);
  QToolButton* cancel = w.findChild<QToolButton*>(QStringLiteral("cancelButton"));
  QVERIFY(cancel);
  QSignalSpy cancelled(c, &ui::PipelineController::stageCancelled);
  QElapsedTimer since;
  QMetaObject::Connection started = connect(c, &ui::PipelineController::stageStarted, this, [&](const QString& s) {
    if (s == kBoth) since.start();
  });
  w.openModels({sample("bunny00.off"), sample("armadillo.off")});
  QTRY_VERIFY_WITH_TIMEOUT(c->isBusy() && c->currentStage() == kBoth, 120000);
  disconnect(started);
  QTest::qWait(300);  // the status bar has shown the stage (a one-time repaint of the window)
  // While both maps run (each with its solver threads) the event loop stays free.
  const double cpu0 = test::cpuSeconds(CLOCK_PROCESS_CPUTIME_ID), guiCpu0 = test::cpuSeconds(CLOCK_THREAD_CPUTIME_ID);
  const auto threadsBefore = threadTicksAndNice();
  int ticks = 0;
  qint64 worstAt = -1;
  const qint64 worst = worstEventLoopGap(600, &ticks, &worstAt);
  // The threads doing the work (both maps and their solvers' threads) run at nice 5 or lower.
  const auto threadsAfter = threadTicksAndNice();
  const int guiTid = static_cast<int>(syscall(SYS_gettid));
  int workers = 0;
  for (const auto& [tid, after] : threadsAfter) {
    const auto before = threadsBefore.find(tid);
    const long long used = after.first - (before == threadsBefore.end() ? 0 : before->second.first);
    if (tid == guiTid || used < 5) continue;  // under 50 ms of CPU in 600 ms: not a worker
    ++workers;
    QVERIFY2(after.second >= 5, qPrintable(QStringLiteral("thread %1 used %2 ticks at nice %3").arg(tid).arg(used).arg(after.second)));
  }
  qInfo("%d busy threads during the parallel maps, all at nice >= 5", workers);
  QVERIFY(workers >= 2);
  const double busyCpu = (test::cpuSeconds(CLOCK_PROCESS_CPUTIME_ID) - cpu0) / 0.6;
  qInfo("worst event-loop gap during the parallel sphere maps: %lld ms (ending at %lld ms) over %d ticks; GUI thread "
        "busy %.0f ms of 600; process CPU %.2f cores",
        static_cast<long long>(worst), static_cast<long long>(worstAt), ticks, 1000.0 * (test::cpuSeconds(CLOCK_THREAD_CPUTIME_ID) - guiCpu0), busyCpu);
  QVERIFY2(c->isBusy() && c->currentStage() == kBoth, "the maps finished before the cancel: nothing was measured");
  QVERIFY(ticks > 30);
  // (A timing bound: asserted in the release build, printed under ASan, test_support.h.)
  QVERIFY2(!test::kTimingBoundsAsserted || worst < 100, qPrintable(QString::number(worst)));
  // Cancel from the status bar: the stage ends (both threads joined) within 0.5 s.
  QVERIFY(cancel->isVisible());
  QElapsedTimer clock;
  clock.start();
  QTest::mouseClick(cancel, Qt::LeftButton);
  QTRY_VERIFY_WITH_TIMEOUT(!cancelled.isEmpty(), 5000);
  const qint64 latency = clock.elapsed();
  qInfo("cancel %lld ms after the maps started took %lld ms", static_cast<long long>(since.elapsed() - latency),
        static_cast<long long>(latency));
  QCOMPARE(cancelled[0][0].toString(), kBoth);
  QVERIFY(test::withinCancelBound(latency / 1000.0));
  QVERIFY(!c->isBusy());
  // Nothing keeps computing: the process is about idle afterwards.
  const double cpu1 = test::cpuSeconds(CLOCK_PROCESS_CPUTIME_ID);
  QTest::qWait(500);
  const double idleCpu = (test::cpuSeconds(CLOCK_PROCESS_CPUTIME_ID) - cpu1) / 0.5;
  qInfo("process CPU after the cancel: %.2f cores (%.2f while mapping)", idleCpu, busyCpu);
  QVERIFY2(idleCpu < 0.3 * busyCpu, qPrintable(QStringLiteral("%1 vs %2").arg(idleCpu).arg(busyCpu)));
  // Neither map was stored.
  QVERIFY(!c->sphere(0) && !c->sphere(1));
  QVERIFY(!c->isCurrent(ui::Stage::SphereA) && !c->isCurrent(ui::Stage::SphereB));
}

void GuiParallelTest::failureOfOneMapKeepsTheOther() {
  // A job of several stages that reports a partial failure: the failure is reported (with the
  // model's name) and what succeeded is still stored.
  ui::MainWindow& w = *window_;
  ui::PipelineController* c = w.controller();
  QSignalSpy failed(c, &ui::PipelineController::stageFailed);
  bool committed = false;
  c->enqueue(QStringLiteral("Two stages"), [&committed](core::Progress&) -> ui::PipelineController::Commit {
    throw ui::PipelineController::PartialFailure("hand.off: the map did not converge", [&committed] { committed = true; },
                                                 {ui::Stage::SphereB});
  });
  QTRY_VERIFY(!failed.isEmpty());
  QCOMPARE(failed[0][1].toString(), QStringLiteral("hand.off: the map did not converge"));
  QVERIFY(committed);
  QVERIFY(c->lastError().contains(QStringLiteral("hand.off: the map did not converge")));
  QTRY_VERIFY(!c->isBusy());
}

SPHEREMORPH_GUI_TEST_MAIN(GuiParallelTest)
#include "gui_test_parallel.moc"

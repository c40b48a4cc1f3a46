// GUI test of a million-face model (issue 17): loading it shows progress, and the window's event
// loop keeps running while the file is read, validated and turned into render data; only the GL
// driver's drawing is left on the GUI thread.
#include "gui_test_support.h"
#include "core/io/load_mesh.h"
#include "core/io/save_mesh.h"
#include "core/mesh/subdivision.h"
#include "ui/main_window.h"
#include "ui/mesh_viewer.h"
#include "ui/pipeline_controller.h"
#include <QElapsedTimer>
#include <QProgressBar>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTimer>

using namespace spheremorph;

namespace {

// Ticks of a 10 ms timer in the application's event loop: the worst gap between two, and the
// worst once the time `viewer` spent drawing (from its paint event to its frameSwapped signal:
// the GL driver's rasterisation, software under xvfb) is taken out.
class GapMeter : public QObject {
public:
  explicit GapMeter(QOpenGLWidget* viewer) {
    clock_.start();
    viewer->installEventFilter(this);
    connect(viewer, &QOpenGLWidget::frameSwapped, this, [this] {
      if (paintStart_ >= 0) painting_ += clock_.elapsed() - paintStart_, worstPaint_ = std::max(worstPaint_, clock_.elapsed() - paintStart_);
      paintStart_ = -1;
    });
    tick_.setInterval(10);
    tick_.setTimerType(Qt::PreciseTimer);
    connect(&tick_, &QTimer::timeout, this, [this] {
      const qint64 now = clock_.elapsed();
      if (last_ >= 0) {
        worst_ = std::max(worst_, now - last_);
        if (now - last_ - painting_ > worstOutsidePaint_) worstOutsidePaint_ = now - last_ - painting_, worstAt_ = now;
      }
      last_ = now;
      painting_ = 0;
    });
    tick_.start();
  }
  bool eventFilter(QObject* watched, QEvent* event) override {
    if (event->type() == QEvent::Paint && paintStart_ < 0) paintStart_ = clock_.elapsed();
    return QObject::eventFilter(watched, event);
  }
  [[nodiscard]] qint64 worst() const { return worst_; }
  [[nodiscard]] qint64 worstOutsidePaint() const { return worstOutsidePaint_; }
  [[nodiscard]] qint64 worstAt() const { return worstAt_; }
  [[nodiscard]] qint64 worstPaint() const { return worstPaint_; }
  [[nodiscard]] qint64 elapsed() const { return clock_.elapsed(); }

private:
  QElapsedTimer clock_;
  QTimer tick_;
  qint64 last_ = -1, worst_ = 0, worstOutsidePaint_ = 0, worstAt_ = 0, paintStart_ = -1, painting_ = 0, worstPaint_ = 0;
};

} // namespace

class GuiLargeModelTest : public QObject {
  Q_OBJECT
private slots:
  void initTestCase() {
    QVERIFY(dir_.isValid());
    // bunny00 after two Loop steps: 1.2M faces (one step, 300k, under the sanitizers).
#if defined(__SANITIZE_ADDRESS__)
    const int steps = 1;
#else
    const int steps = 2;
#endif
    const core::Mesh big = core::loopSubdivision(core::loadMesh(spheremorph::test::samplePath("bunny00.off")).mesh, steps);
    faces_ = static_cast<int>(big.F.rows());
    path_ = dir_.filePath(QStringLiteral("bunny-big.off"));
    core::saveMesh(big, path_.toStdString());
  }

  void loadShowsProgressAndStaysLive() {
    ui::MainWindow w;
    QVERIFY(test::showQuietly(w));
    w.controller()->setAutoRun(false);
    w.setView(ui::View::ModelA);
    auto* bar = w.findChild<QProgressBar*>();
    QVERIFY(bar);
    bool barShown = false;
    qint64 loaded = -1, drawn = -1;
    GapMeter gaps(w.viewer());
    QTimer watch;
    watch.setInterval(20);
    connect(&watch, &QTimer::timeout, [&] { barShown = barShown || bar->isVisible(); });
    watch.start();
    connect(w.controller(), &ui::PipelineController::modelChanged, this, [&] { loaded = gaps.elapsed(); });
    connect(w.viewer(), &QOpenGLWidget::frameSwapped, this, [&] {
      if (loaded >= 0 && drawn < 0) drawn = gaps.elapsed();
    });
    w.openModel(0, path_);
    QTRY_VERIFY_WITH_TIMEOUT(drawn >= 0, test::kPipelineTimeoutMs);
    QTest::qWait(300);
    qInfo("%d faces: loaded after %lld ms, drawn after %lld ms; worst event-loop gap %lld ms, %lld ms outside the "
          "viewer's paints (ending at %lld ms; longest paint %lld ms); progress bar shown: %s",
          faces_, loaded, drawn, gaps.worst(), gaps.worstOutsidePaint(), gaps.worstAt(), gaps.worstPaint(),
          barShown ? "yes" : "no");
    // The loader shows its progress: every load here takes well over half a second.
    QVERIFY(loaded > 500 && barShown);
    // Reading, validating, the content key and the render data are the worker's; what is left
    // on the GUI thread apart from drawing is setting the model and its layer. (Like every timing
    // bound, not under the sanitizers: there the window's software composition alone took 222 ms.)
    QVERIFY2(!test::kTimingBoundsAsserted || gaps.worstOutsidePaint() <= 100,
             qPrintable(QString::number(gaps.worstOutsidePaint())));
    // How long the GL driver takes to draw the model once (llvmpipe under xvfb: printed, not bounded).
    QSignalSpy swapped(w.viewer(), &QOpenGLWidget::frameSwapped);
    QElapsedTimer t;
    t.start();
    w.viewer()->update();
    QVERIFY(swapped.wait(60000));
    qInfo("a repaint of the %d faces took %lld ms", faces_, t.elapsed());
  }

  void cleanupTestCase() { spheremorph::test::keepGlDriverForLeakReport(); }

private:
  QTemporaryDir dir_;
  QString path_;
  int faces_ = 0;
};

QTEST_MAIN(GuiLargeModelTest)
#include "gui_test_large_model.moc"

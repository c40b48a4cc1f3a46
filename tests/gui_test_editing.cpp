// GUI tests of editing and keeping work, driving the real window on real CGAL samples (cactus,
// hand): the pair table edits a pair and the feature optimisation reruns and lowers its angular
// error; undo and redo; dragging a pair's end and Shift-clicks in the feature view; cancelling a
// running stage keeps the previous result and the window never stalls; exporting PNG and OBJ
// frames; a saved project reopens to the same morph.
#include "gui_test_support.h"
#include "test_support.h"

#include "core/features/feature_map.h"
#include "ui/export_dialog.h"
#include "ui/frame_exporter.h"
#include "ui/main_window.h"
#include "ui/mesh_viewer.h"
#include "ui/morph_bar.h"
#include "ui/options_panel.h"
#include "ui/pair_drag_tool.h"
#include "ui/pair_panel.h"
#include "ui/pair_table_model.h"
#include "ui/pipeline_controller.h"

#include <QAction>
#include <QCheckBox>
#include <QComboBox>
#include <QLineEdit>
#include <QSpinBox>
#include <QTableView>
#include <QElapsedTimer>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTimer>
#include <QToolButton>
#include <QUndoStack>
#include <atomic>
#include <cmath>
#include <thread>
#include <ctime>

using namespace spheremorph;
using spheremorph::test::kPipelineTimeoutMs;
using spheremorph::test::measure;
using spheremorph::test::pipelineDone;
using spheremorph::test::sample;

namespace {

// The vertex of B whose point on `sphere` lies closest to `angleDeg` degrees from vertex `from`'s.
int vertexAtAngle(const core::MatX3d& sphere, int from, double angleDeg) {
  int best = -1;
  double bestGap = 1e9;
  for (int v = 0; v < sphere.rows(); ++v) {
    const double gap = std::abs(core::angleDeg(sphere.row(from).transpose(), sphere.row(v).transpose()) - angleDeg);
    if (gap < bestGap) bestGap = gap, best = v;
  }
  return best;
}

// The widget point nearest to `target` (on a 4-pixel grid) where the ray hits the model in
// `slot`: where that model lies on screen depends on how the view frames both of them.
std::optional<QPoint> pointOnModel(const ui::MeshViewer& viewer, int slot, QPointF target) {
  std::optional<QPoint> best;
  double bestDistance = 1e18;
  for (int y = 0; y < viewer.height(); y += 4)
    for (int x = 0; x < viewer.width(); x += 4) {
      const double d = std::hypot(x - target.x(), y - target.y());
      if (d < bestDistance && viewer.pickSurface(ui::modelLayerName(slot), QPointF(x, y))) bestDistance = d, best = QPoint(x, y);
    }
  return best;
}

} // namespace

class GuiEditingTest : public QObject {
  Q_OBJECT
private slots:
  void initTestCase();
  void tableShowsPairsWithErrors();
  void editingAPairRerunsAndLowersItsError();
  void undoAndRedoThePairEdit();
  void dragAndShiftClickEditPairsInTheFeatureView();
  void cancelKeepsResultsAndWindowStaysResponsive();
  void exportWritesPngAndObjFrames();
  void savedProjectReopensToTheSameMorph();
  void pairsExportAndImportAsCsv();
  void optionsAreRememberedInSettings();
  void cleanupTestCase() {
    spheremorph::test::keepGlDriverForLeakReport();
    window_.reset();
  }

private:
  std::unique_ptr<ui::MainWindow> window_;
  QTemporaryDir dir_;
};

void GuiEditingTest::initTestCase() {
  QVERIFY(dir_.isValid());
  window_ = std::make_unique<ui::MainWindow>();
  QVERIFY(test::showQuietly(*window_));
  window_->openModels({sample("cactus.off"), sample("hand.off")});
  QTRY_VERIFY_WITH_TIMEOUT(pipelineDone(*window_), kPipelineTimeoutMs);
  QVERIFY2(window_->controller()->lastError().isEmpty(), qPrintable(window_->controller()->lastError()));
  const auto fm = window_->controller()->featureMap();
  QVERIFY(fm);
  qInfo("feature map: %s", fm->message.c_str());
}

void GuiEditingTest::tableShowsPairsWithErrors() {
  ui::MainWindow& w = *window_;
  const ui::PairTableModel& model = *w.pairModel();
  QVERIFY(w.controller()->pairs());
  QCOMPARE(model.rowCount(), static_cast<int>(w.controller()->pairs()->pairs.size()));
  QVERIFY(model.rowCount() > 0);
  QCOMPARE(model.columnCount(), static_cast<int>(ui::PairTableModel::ColumnCount));
  // The error column is the angle between the pair's points on the two maps the merge used; the
  // low-distortion map makes every manual pair exact (automatic ones only guide it).
  const auto pairs = *w.controller()->pairs();
  const auto errors = ui::pairErrorsDeg(pairs, w.controller()->featureMap()->sphereA, w.controller()->featureMap()->sphereB);
  double mean = 0;
  for (int row = 0; row < model.rowCount(); ++row) mean += model.errorDeg(row) / model.rowCount();
  qInfo("table mean %.3g degrees", mean);
  QVERIFY(w.controller()->featureMap()->lowDistortionUsed);
  for (int row = 0; row < model.rowCount(); ++row)
    if (pairs.pairs[static_cast<std::size_t>(row)].origin == core::PairOrigin::Manual) QVERIFY(model.errorDeg(row) <= 1e-7);
  for (int row = 0; row < model.rowCount(); ++row) {
    QVERIFY(std::isfinite(model.errorDeg(row)));
    QCOMPARE(model.errorDeg(row), errors[static_cast<std::size_t>(row)]);
    QCOMPARE(model.data(model.index(row, ui::PairTableModel::ColumnA), Qt::DisplayRole).toInt(), pairs.pairs[static_cast<std::size_t>(row)].a);
  }
  // Selecting a row highlights that pair in the feature view.
  w.setView(ui::View::Features);
  w.pairPanel()->table()->selectRow(0);
  QVERIFY(w.viewer()->hasLayer(QStringLiteral("selected pair")));
  test::keepImage(w.grab().toImage(), QStringLiteral("editing-window-features.png"));
}

void GuiEditingTest::editingAPairRerunsAndLowersItsError() {
  ui::MainWindow& w = *window_;
  ui::PairTableModel& model = *w.pairModel();
  const core::FeaturePairs before = *w.controller()->pairs();
  const auto oldMap = w.controller()->featureMap();
  // Move pair 1's B end to a vertex 25° away on B's optimised map: a pair the optimisation has
  // not seen, far apart on the spheres.
  const int newB = vertexAtAngle(oldMap->sphereB, before.pairs[0].b, 25.0);
  QVERIFY(newB >= 0 && newB != before.pairs[0].b);
  QSignalSpy started(w.controller(), &ui::PipelineController::stageStarted);
  QVERIFY(model.setData(model.index(0, ui::PairTableModel::ColumnB), newB, Qt::EditRole));
  QCOMPARE(w.controller()->pairs()->pairs[0].b, newB);
  QCOMPARE(w.controller()->pairs()->pairs[0].origin, core::PairOrigin::Manual);
  QCOMPARE(w.undoStack()->count(), 1);
  QCOMPARE(w.undoStack()->undoText(), QStringLiteral("Edit pair 1"));
  // Out-of-range indices are refused without an edit.
  QVERIFY(!model.setData(model.index(0, ui::PairTableModel::ColumnB), w.controller()->model(1)->mesh.vertexCount(), Qt::EditRole));
  QCOMPARE(w.undoStack()->count(), 1);
  // The error before the rerun: the new pair on the maps the merge used so far.
  const double errorBefore = core::angleDeg(oldMap->sphereA.row(before.pairs[0].a).transpose(),
                                            oldMap->sphereB.row(newB).transpose());
  QTRY_VERIFY_WITH_TIMEOUT(pipelineDone(w), kPipelineTimeoutMs);
  QVERIFY(w.controller()->featureMap() != oldMap);  // the optimisation reran
  bool featureStageRan = false;
  for (const auto& args : started) featureStageRan = featureStageRan || args[0].toString().contains(QStringLiteral("Inter-surface"));
  QVERIFY(featureStageRan);
  const double errorAfter = model.errorDeg(0);
  qInfo("edited pair: %.2f° before the rerun, %.2f° after", errorBefore, errorAfter);
  // The edited pair lands exactly (1e-9 rad), on maps still certified fold-free.
  QVERIFY2(errorBefore > 1.0 && errorAfter <= 1e-9 * 180 / M_PI, qPrintable(QStringLiteral("%1 -> %2").arg(errorBefore).arg(errorAfter)));
  QCOMPARE(w.controller()->featureMap()->lowDistortion.flipped, 0);
  QCOMPARE(w.controller()->featureMap()->lowDistortion.degenerate, 0);
}

void GuiEditingTest::undoAndRedoThePairEdit() {
  ui::MainWindow& w = *window_;
  const core::FeaturePairs edited = *w.controller()->pairs();
  QAction* undo = w.findChild<QAction*>(QStringLiteral("actionUndo"));
  QAction* redo = w.findChild<QAction*>(QStringLiteral("actionRedo"));
  QVERIFY(undo && redo);
  QCOMPARE(undo->shortcut(), QKeySequence(QKeySequence::Undo));
  QVERIFY(redo->shortcuts().contains(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z)));
  undo->trigger();
  QVERIFY(w.controller()->pairs()->pairs[0].b != edited.pairs[0].b);
  QCOMPARE(w.pairModel()->pairs(), *w.controller()->pairs());  // the table follows
  redo->trigger();
  QCOMPARE(*w.controller()->pairs(), edited);
  undo->trigger();
  QTRY_VERIFY_WITH_TIMEOUT(pipelineDone(w), kPipelineTimeoutMs);
  QVERIFY(undo->isEnabled() == false && redo->isEnabled());
}

void GuiEditingTest::dragAndShiftClickEditPairsInTheFeatureView() {
  ui::MainWindow& w = *window_;
  w.setView(ui::View::Features);
  ui::MeshViewer* viewer = w.viewer();
  QTRY_VERIFY(viewer->hasLayer(ui::modelLayerName(1)));
  const core::FeaturePairs before = *w.controller()->pairs();
  const int undoIndex = w.undoStack()->index();
  // Find a visible B end (a front-facing point the ray hits on model B near its vertex).
  int pair = -1;
  QPointF from;
  for (int i = 0; i < static_cast<int>(before.pairs.size()) && pair < 0; ++i)
    if (const auto at = w.pairTool()->endPosition(i, 1); at && viewer->rect().contains(at->toPoint()))
      if (const auto hit = viewer->pickSurface(ui::modelLayerName(1), *at); hit && (hit->world - *viewer->surfaceVertex(ui::modelLayerName(1), before.pairs[static_cast<std::size_t>(i)].b)).length() < 0.05f)
        pair = i, from = *at;
  QVERIFY2(pair >= 0, "no pair end of B is visible");
  // Drag it 25 pixels towards the point of B nearest the middle of B's half of the view: it
  // follows the vertex under the cursor.
  const auto nearMiddleB = pointOnModel(*viewer, 1, QPointF(viewer->width() * 0.75, viewer->height() * 0.5));
  QVERIFY(nearMiddleB);
  const QPointF middleB = *nearMiddleB;
  const QPointF to = from + 25.0 * (middleB - from) / std::max(1.0, std::hypot(middleB.x() - from.x(), middleB.y() - from.y()));
  const auto target = viewer->pickSurface(ui::modelLayerName(1), to);
  QVERIFY2(target, "the drag target is not on model B");
  QTest::mousePress(viewer, Qt::LeftButton, Qt::NoModifier, from.toPoint());
  QTest::mouseMove(viewer, ((from + to) / 2).toPoint());
  QTest::mouseMove(viewer, to.toPoint());
  QTest::mouseRelease(viewer, Qt::LeftButton, Qt::NoModifier, to.toPoint());
  const auto pickedAtRelease = viewer->pickSurface(ui::modelLayerName(1), to.toPoint());
  QVERIFY(pickedAtRelease);
  QCOMPARE(w.undoStack()->index(), undoIndex + 1);
  QCOMPARE(w.controller()->pairs()->pairs[static_cast<std::size_t>(pair)].b, pickedAtRelease->vertex);
  QCOMPARE(w.controller()->pairs()->pairs[static_cast<std::size_t>(pair)].a, before.pairs[static_cast<std::size_t>(pair)].a);
  QCOMPARE(w.pairModel()->pairs(), *w.controller()->pairs());
  // Shift-click on A, then on B, adds a manual pair of the vertices under the cursor.
  const auto nearMiddleA = pointOnModel(*viewer, 0, QPointF(viewer->width() * 0.25, viewer->height() * 0.5));
  QVERIFY(nearMiddleA);
  const QPoint onA = *nearMiddleA, onB = *nearMiddleB;
  const auto hitA = viewer->pickSurface(ui::modelLayerName(0), onA), hitB = viewer->pickSurface(ui::modelLayerName(1), onB);
  QVERIFY(hitA && hitB);
  QTest::mouseClick(viewer, Qt::LeftButton, Qt::ShiftModifier, onA);
  QTest::mouseClick(viewer, Qt::LeftButton, Qt::ShiftModifier, onB);
  const auto& after = w.controller()->pairs()->pairs;
  QCOMPARE(after.size(), before.pairs.size() + 1);
  QCOMPARE(after.back().a, hitA->vertex);
  QCOMPARE(after.back().b, hitB->vertex);
  QCOMPARE(after.back().origin, core::PairOrigin::Manual);
  QCOMPARE(w.undoStack()->index(), undoIndex + 2);
  // Both edits undo back to the pairs we started with.
  w.undoStack()->undo();
  w.undoStack()->undo();
  QCOMPARE(*w.controller()->pairs(), before);
  QTRY_VERIFY_WITH_TIMEOUT(pipelineDone(w), kPipelineTimeoutMs);
}

void GuiEditingTest::cancelKeepsResultsAndWindowStaysResponsive() {
  ui::MainWindow& w = *window_;
  const auto morph = w.controller()->morph();
  const auto featureMap = w.controller()->featureMap();
  QToolButton* cancel = w.findChild<QToolButton*>(QStringLiteral("cancelButton"));
  QVERIFY(cancel);
  QSignalSpy cancelled(w.controller(), &ui::PipelineController::stageCancelled);

  // 1. A 30-second stage that keeps both cores busy (two threads, reporting progress as real
  // stages do) must leave the event loop free: a 10 ms timer never waits more than 100 ms.
  std::atomic<bool> running{false};
  w.controller()->enqueue(QStringLiteral("Thirty-second stage"), [&running](core::Progress& progress) -> ui::PipelineController::Commit {
    running = true;
    auto spin = [&progress] {
      QElapsedTimer t;
      t.start();
      volatile double x = 1.0;
      while (t.elapsed() < 30000 && !progress.cancelled()) {
        for (int i = 0; i < 20000; ++i) x = x * 1.0000001 + 1e-9;
        progress.report(static_cast<double>(t.elapsed()) / 30000.0, "spinning");
      }
    };
    std::thread helper(spin);
    spin();
    helper.join();
    running = false;
    if (progress.cancelled()) throw core::Error(core::Status::Cancelled, "cancelled");
    return {};
  });
  QTRY_VERIFY(running.load());
  QTest::qWait(300);  // the status bar has shown the stage (a one-time repaint of the window)
  // Gaps between consecutive ticks of a 10 ms timer, in the application's own event loop
  // (QTest::qWait would poll and sleep instead of waiting in it).
  QElapsedTimer clock;
  clock.start();
  qint64 last = -1, worst = 0;
  int ticks = 0;
  QTimer tick;
  tick.setInterval(10);
  tick.setTimerType(Qt::PreciseTimer);
  connect(&tick, &QTimer::timeout, [&] {
    const qint64 now = clock.elapsed();
    if (last >= 0) worst = std::max(worst, now - last);
    last = now;
    ++ticks;
  });
  const double cpuStart = test::cpuSeconds(CLOCK_THREAD_CPUTIME_ID);
  tick.start();
  {
    QEventLoop loop;
    QTimer::singleShot(4000, &loop, &QEventLoop::quit);
    loop.exec();
  }
  tick.stop();
  qInfo("worst event-loop gap during a stage using both cores: %lld ms over %d ticks (GUI thread busy %.0f ms of 4000)",
        static_cast<long long>(worst), ticks, 1000.0 * (test::cpuSeconds(CLOCK_THREAD_CPUTIME_ID) - cpuStart));
  QVERIFY(ticks > 100);
  QVERIFY(running.load() && w.controller()->isBusy());  // the measurement saw the stage running
  // Asserted in the release build; under ASan the gap measures the instrumentation (test_support.h).
  QVERIFY2(!test::kTimingBoundsAsserted || worst < 100, qPrintable(QString::number(worst)));
  // Cancel from the status bar: it stops within 0.5 s and nothing is replaced.
  QVERIFY(cancel->isVisible());
  clock.restart();
  QTest::mouseClick(cancel, Qt::LeftButton);
  QTRY_VERIFY_WITH_TIMEOUT(!cancelled.isEmpty(), 5000);
  qInfo("cancel took %lld ms", static_cast<long long>(clock.elapsed()));
  QVERIFY(test::withinCancelBound(clock.elapsed() / 1000.0));
  QTRY_VERIFY(!running.load());
  QCOMPARE(w.controller()->morph(), morph);

  // 2. A real stage: switching to the thesis's map reruns the inter-surface map; cancel it mid-run.
  ui::PipelineOptions options = w.controller()->options();
  const ui::PipelineOptions original = options;
  options.map = core::InterSurfaceMethod::Thesis;
  cancelled.clear();
  // The click lands 20 ms into the stage (on these small models the whole map takes ~0.1 s, so a
  // later click could find the next stage running instead).
  bool clicked = false;
  const QMetaObject::Connection onStart =
      connect(w.controller(), &ui::PipelineController::stageStarted, this, [&](const QString& stage) {
        if (clicked || !stage.contains(QStringLiteral("Inter-surface"))) return;
        clicked = true;
        QTimer::singleShot(20, this, [&] {
          clock.restart();
          QTest::mouseClick(cancel, Qt::LeftButton);
        });
      });
  w.controller()->setOptions(options);
  QTRY_VERIFY_WITH_TIMEOUT(!cancelled.isEmpty() || (clicked && !w.controller()->isBusy()), 5000);
  disconnect(onStart);
  QVERIFY(clicked);
  qInfo("feature map: cancel took %lld ms", static_cast<long long>(clock.elapsed()));
  if (!cancelled.isEmpty()) {
    QVERIFY(test::withinCancelBound(clock.elapsed() / 1000.0));
    const QString stage = cancelled.first().at(0).toString();
    if (stage.contains(QStringLiteral("Inter-surface"))) {
      QCOMPARE(w.controller()->featureMap(), featureMap);  // the previous results stay
      QCOMPARE(w.controller()->morph(), morph);
    } else {
      qInfo("the feature map finished before the click; the cancel stopped \"%s\"", qPrintable(stage));
    }
  }
  QVERIFY(!w.viewer()->layerNames().isEmpty());
  // Back to the original map: the morph is recomputed for it.
  w.controller()->setOptions(original);
  w.controller()->resume();
  QTRY_VERIFY_WITH_TIMEOUT(pipelineDone(w), kPipelineTimeoutMs);
}

void GuiEditingTest::exportWritesPngAndObjFrames() {
  ui::MainWindow& w = *window_;
  ui::ExportRequest request;
  request.folder = dir_.filePath(QStringLiteral("frames"));
  request.frames = 10;
  request.png = true;
  request.size = QSize(320, 240);
  request.meshes = true;
  request.meshFormat = core::FrameFormat::Obj;
  QSignalSpy finished(&w, &ui::MainWindow::exportFinished);
  QVERIFY(w.exportMorph(request));
  QTRY_VERIFY_WITH_TIMEOUT(!finished.isEmpty(), 120000);
  QVERIFY2(finished[0][0].toBool(), qPrintable(finished[0][1].toString()));
  const QDir out(request.folder);
  QCOMPARE(out.entryList({QStringLiteral("frame_*.png")}, QDir::Files).size(), 10);
  QCOMPARE(out.entryList({QStringLiteral("frame_*.obj")}, QDir::Files).size(), 10);
  QVERIFY(out.entryList({QStringLiteral("*.tmp*"), QStringLiteral(".*")}, QDir::Files | QDir::Hidden).isEmpty());
  const QImage first(out.filePath(ui::pngFrameName(0))), last(out.filePath(ui::pngFrameName(9)));
  QCOMPARE(first.size(), QSize(320, 240));
  const auto s = measure(first, ui::MeshViewer::backgroundColor());
  QVERIFY2(s.coverage() > 0.03 && s.meanLuma > 40, qPrintable(QString::number(s.coverage())));
  QVERIFY(test::differingFraction(first, last) > 0.02);  // A at frame 0, B at frame 9
  test::keepImage(first, QStringLiteral("export-frame-0.png"));

  // The same through File → Export morph and its dialog: 3 PLY frames and the glTF file.
  const QString folder = dir_.filePath(QStringLiteral("dialog"));
  bool dialogSeen = false;
  QTimer::singleShot(0, &w, [&] {
    auto* dialog = qobject_cast<ui::ExportDialog*>(QApplication::activeModalWidget());
    if (!dialog) return;
    dialogSeen = true;
    dialog->findChild<QLineEdit*>(QStringLiteral("exportFolder"))->setText(folder);
    dialog->findChild<QSpinBox*>(QStringLiteral("exportFrames"))->setValue(3);
    dialog->findChild<QCheckBox*>(QStringLiteral("exportPng"))->setChecked(false);
    dialog->findChild<QComboBox*>(QStringLiteral("exportMeshes"))->setCurrentIndex(2);  // PLY
    dialog->findChild<QCheckBox*>(QStringLiteral("exportGltf"))->setChecked(true);
    dialog->accept();
  });
  finished.clear();
  w.findChild<QAction*>(QStringLiteral("actionExport"))->trigger();
  QVERIFY(dialogSeen);
  QTRY_VERIFY_WITH_TIMEOUT(!finished.isEmpty(), 120000);
  QVERIFY2(finished[0][0].toBool(), qPrintable(finished[0][1].toString()));
  QCOMPARE(QDir(folder).entryList({QStringLiteral("frame_*.ply")}, QDir::Files).size(), 3);
  QVERIFY(QFileInfo(QDir(folder).filePath(QStringLiteral("morph.glb"))).size() > 1000);
}

void GuiEditingTest::savedProjectReopensToTheSameMorph() {
  ui::MainWindow& w = *window_;
  // A manual edit, so the project holds edited pairs.
  core::FeaturePairs pairs = *w.controller()->pairs();
  pairs.pairs.back().enabled = false;
  w.editPairs(pairs, QStringLiteral("Disable last"));
  QTRY_VERIFY_WITH_TIMEOUT(pipelineDone(w), kPipelineTimeoutMs);
  w.setView(ui::View::Morph);
  w.morphBar()->setT(0.25);
  const QString path = dir_.filePath(QStringLiteral("cactus-hand.smproj"));
  QVERIFY(w.saveProject(path));
  QVERIFY(!QFile::exists(path + QStringLiteral(".tmp")));

  ui::MainWindow reopened;
  QVERIFY(test::showQuietly(reopened));
  QVERIFY(reopened.openProject(path));
  QTRY_VERIFY_WITH_TIMEOUT(pipelineDone(reopened), kPipelineTimeoutMs);
  QCOMPARE(reopened.controller()->model(0)->path, w.controller()->model(0)->path);
  QCOMPARE(reopened.controller()->model(1)->path, w.controller()->model(1)->path);
  QVERIFY(reopened.controller()->options() == w.controller()->options());
  QCOMPARE(*reopened.controller()->pairs(), *w.controller()->pairs());
  QVERIFY(reopened.controller()->pairsEdited());
  QCOMPARE(reopened.currentView(), ui::View::Morph);
  QCOMPARE(reopened.morphBar()->t(), 0.25);
  qInfo("sphereA diff %.3g sphereB diff %.3g featureMap diff %.3g transform diff %.3g",
        (w.controller()->sphere(0)->map.sphere - reopened.controller()->sphere(0)->map.sphere).cwiseAbs().maxCoeff(),
        (w.controller()->sphere(1)->map.sphere - reopened.controller()->sphere(1)->map.sphere).cwiseAbs().maxCoeff(),
        (w.controller()->featureMap()->sphereB - reopened.controller()->featureMap()->sphereB).cwiseAbs().maxCoeff(),
        (w.controller()->sphere(1)->transform - reopened.controller()->sphere(1)->transform).cwiseAbs().maxCoeff());
  const auto& m0 = w.controller()->morph()->merge.merged;
  const auto& m1 = reopened.controller()->morph()->merge.merged;
  QCOMPARE(m1.vertexCount(), m0.vertexCount());
  QCOMPARE(m1.F.rows(), m0.F.rows());
  const double diffA = (m1.VA - m0.VA).cwiseAbs().maxCoeff(), diffB = (m1.VB - m0.VB).cwiseAbs().maxCoeff();
  qInfo("reopened morph: max vertex difference %.3g on A, %.3g on B", diffA, diffB);
  QVERIFY(diffA < 1e-9 && diffB < 1e-9);
  // A broken project is refused and the open models stay.
  const QString broken = dir_.filePath(QStringLiteral("broken.smproj"));
  QFile f(broken);
  QVERIFY(f.open(QIODevice::WriteOnly));
  f.write("{\"format\": \"spheremorph-project\", \"version\": 1}");
  f.close();
  const auto keptA = reopened.controller()->model(0);
  QVERIFY(!reopened.openProject(broken));
  QCOMPARE(reopened.controller()->model(0), keptA);
}

void GuiEditingTest::pairsExportAndImportAsCsv() {
  ui::MainWindow& w = *window_;
  const core::FeaturePairs original = *w.controller()->pairs();
  const QString csv = dir_.filePath(QStringLiteral("pairs.csv"));
  QVERIFY(w.exportPairsTo(csv));
  // Import a different set, then the exported one: each is one undoable edit.
  const QString other = dir_.filePath(QStringLiteral("other.csv"));
  QFile f(other);
  QVERIFY(f.open(QIODevice::WriteOnly));
  f.write("a_vertex,b_vertex,name\n5,7,tip\n");
  f.close();
  const int index = w.undoStack()->index();
  QVERIFY(w.importPairsFrom({other}));
  QCOMPARE(w.controller()->pairs()->pairs.size(), std::size_t(1));
  QCOMPARE(w.controller()->pairs()->pairs[0].name, std::string("tip"));
  QCOMPARE(w.pairModel()->rowCount(), 1);
  QVERIFY(w.importPairsFrom({csv}));
  QCOMPARE(*w.controller()->pairs(), original);
  QCOMPARE(w.undoStack()->index(), index + 2);
  // A malformed file is refused with its line, and the pairs stay.
  QVERIFY(f.open(QIODevice::WriteOnly));
  f.write("1,2\n3,x\n");
  f.close();
  QVERIFY(!w.importPairsFrom({other}));
  QCOMPARE(*w.controller()->pairs(), original);
  QTRY_VERIFY_WITH_TIMEOUT(pipelineDone(w), kPipelineTimeoutMs);
}

void GuiEditingTest::optionsAreRememberedInSettings() {
  ui::MainWindow& w = *window_;
  // The side panel's widgets change the controller's options at once ...
  w.optionsPanel()->findChild<QSpinBox*>(QStringLiteral("frameCount"))->setValue(17);
  w.optionsPanel()->findChild<QComboBox*>(QStringLiteral("initialMap"))->setCurrentIndex(1);
  auto* maxError = w.optionsPanel()->findChild<QDoubleSpinBox*>(QStringLiteral("maxError"));
  maxError->setValue(0.15);  // per cent of the diagonal
  emit maxError->editingFinished();
  auto* relax = w.optionsPanel()->findChild<QCheckBox*>(QStringLiteral("relaxOverlay"));
  QVERIFY(relax && relax->isChecked());  // the default
  relax->setChecked(false);
  QVERIFY(!w.controller()->options().relaxOverlay);
  QCOMPARE(w.controller()->options().frameCount, 17);
  QCOMPARE(w.controller()->options().initialMap, core::InitialMapMethod::Thermal);
  QCOMPARE(w.controller()->options().maxError, 0.0015);
  w.controller()->cancel();
  // ... and a new window starts with them.
  ui::MainWindow fresh;
  QCOMPARE(fresh.controller()->options().frameCount, 17);
  QCOMPARE(fresh.controller()->options().initialMap, core::InitialMapMethod::Thermal);
  QCOMPARE(fresh.controller()->options().maxError, 0.0015);
  QVERIFY(!fresh.controller()->options().relaxOverlay);
}

SPHEREMORPH_GUI_TEST_MAIN(GuiEditingTest)
#include "gui_test_editing.moc"

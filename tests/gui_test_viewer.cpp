// GUI tests of the main window and viewer: open two CGAL samples, check the rendered pixels of
// each model view, the trackball camera, errors, repair, drag-and-drop and --screenshot.
#include "gui_test_support.h"
#include "test_support.h"

#include "core/mesh/primitives.h"
#include "ui/command_line.h"
#include "ui/main_window.h"
#include "ui/mesh_viewer.h"
#include "ui/model_panel.h"
#include "ui/pipeline_controller.h"
#include "ui/screenshot_runner.h"

#include <QFileInfo>
#include <QMimeData>
#include <QPushButton>
#include <QSignalSpy>
#include <QTemporaryDir>

using namespace spheremorph;
using spheremorph::test::measure;
using spheremorph::test::sample;

namespace {

bool bothLoaded(const ui::MainWindow& w) { return w.controller()->model(0) && w.controller()->model(1) && !w.controller()->isBusy(); }

} // namespace

class GuiViewerTest : public QObject {
  Q_OBJECT
private slots:
  void initTestCase();
  void opensTwoModelsAndShadesThem();
  void insideOutSurfaceShowsBackFaceColour();
  void trackballRotatesPansZoomsFitsResets();
  void pickingUsesTheTreeOnceBuilt();
  void unreadableFileGivesClearErrorAndKeepsModel();
  void openModelOffersRepairAndRepairCloses();
  void genusOneIsExplainedWithoutRepair();
  void dropOpensModelsAndRecentFilesRemember();
  void commandLineOptions();
  void screenshotRunnerWritesPng();
  void cleanupTestCase() { spheremorph::test::keepGlDriverForLeakReport(); }
};

void GuiViewerTest::initTestCase() {
  QVERIFY2(QFile::exists(sample("cow.off")), "CGAL sample meshes missing (run scripts/setup)");
  QVERIFY(QFile::exists(sample("camel.off")));
}

void GuiViewerTest::opensTwoModelsAndShadesThem() {
  ui::MainWindow w;
  w.setQuiet(true);
  w.controller()->setAutoRun(false);  // these tests look at the models only
  w.show();
  QVERIFY(QTest::qWaitForWindowExposed(&w));
  w.openModels({sample("cow.off"), sample("camel.off")});
  QTRY_VERIFY_WITH_TIMEOUT(bothLoaded(w), 60000);
  QVERIFY2(w.viewer()->glError().isEmpty(), qPrintable(w.viewer()->glError()));
  QCOMPARE(w.currentView(), ui::View::SideBySide);
  QVERIFY(w.modelPanel(0)->reportText().contains(QStringLiteral("2904")));  // cow: 2904 vertices

  const QColor bg = ui::MeshViewer::backgroundColor();
  const QColor back = ui::MeshViewer::backFaceColor();
  for (ui::View view : {ui::View::ModelA, ui::View::ModelB}) {
    w.setView(view);
    const QImage img = w.viewer()->grabFramebuffer();
    test::keepImage(img, QStringLiteral("view-%1.png").arg(ui::viewKey(view)));
    const int slot = view == ui::View::ModelA ? 0 : 1;
    // Corners are background, exactly the clear colour.
    for (QPoint p : {QPoint(1, 1), QPoint(img.width() - 2, 1), QPoint(1, img.height() - 2)})
      QVERIFY(test::colorDistance(img.pixelColor(p), bg) <= 3);
    const auto s = measure(img, bg, QRect(), ui::modelColor(slot));
    const auto inside = measure(img, bg, QRect(), back);
    qInfo("%s: coverage %.3f, luma %.1f +- %.1f, model-hue %.3f, back-face %.4f", qPrintable(ui::viewKey(view)), s.coverage(),
          s.meanLuma, s.lumaStd, double(s.nearColor) / s.foreground, double(inside.nearColor) / s.foreground);
    QVERIFY2(s.coverage() > 0.05, "the fitted model covers a good part of the view");
    QVERIFY2(s.meanLuma > 70, "the model is lit, not black");
    QVERIFY2(s.lumaStd > 8, "shading varies over the surface (not a flat silhouette)");
    QVERIFY2(double(s.nearColor) / s.foreground > 0.6, "most pixels carry the model's own colour (front faces)");
    QVERIFY2(double(inside.nearColor) / s.foreground < 0.01, "no back faces visible: the model is not inside-out");
  }

  w.setView(ui::View::SideBySide);
  const QImage img = w.viewer()->grabFramebuffer();
  test::keepImage(img, QStringLiteral("view-side.png"));
  const QRect left(0, 0, img.width() / 2, img.height()), right(img.width() / 2, 0, img.width() - img.width() / 2, img.height());
  const auto la = measure(img, bg, left, ui::modelColor(0)), rb = measure(img, bg, right, ui::modelColor(1));
  QVERIFY(la.coverage() > 0.03 && rb.coverage() > 0.03);
  QVERIFY2(double(la.nearColor) / la.foreground > 0.6, "model A on the left");
  QVERIFY2(double(rb.nearColor) / rb.foreground > 0.6, "model B on the right");
  QVERIFY(la.meanR > la.meanB && rb.meanB > rb.meanR);
}

void GuiViewerTest::insideOutSurfaceShowsBackFaceColour() {
  ui::MeshViewer viewer;
  viewer.resize(400, 300);
  viewer.show();
  QVERIFY(QTest::qWaitForWindowExposed(&viewer));
  core::Mesh sphere = core::makeIcosphere(3);
  const QColor color(60, 200, 90);
  viewer.setSurface(QStringLiteral("sphere"), ui::surfaceFromMesh(sphere, color));
  const QImage outward = viewer.grabFramebuffer();
  test::keepImage(outward, QStringLiteral("sphere-outward.png"));
  const auto so = measure(outward, ui::MeshViewer::backgroundColor(), QRect(), color);
  QVERIFY(so.coverage() > 0.2);
  QVERIFY(double(so.nearColor) / so.foreground > 0.9);
  // Same sphere with every triangle reversed: what we see now are back faces.
  sphere.F.col(1).swap(sphere.F.col(2));
  sphere.N.resize(0, 3);
  viewer.setSurface(QStringLiteral("sphere"), ui::surfaceFromMesh(sphere, color));
  const QImage inward = viewer.grabFramebuffer();
  test::keepImage(inward, QStringLiteral("sphere-inward.png"));
  const auto si = measure(inward, ui::MeshViewer::backgroundColor(), QRect(), ui::MeshViewer::backFaceColor());
  QVERIFY(double(si.nearColor) / si.foreground > 0.9);
  QVERIFY(si.meanLuma > 40);  // still lit (two-sided), only the colour tells
}

// The first pick tests every triangle and starts the layer's AABB tree; once it is built, picks go
// through it and find the same point, display transform included; a miss is a miss both ways.
void GuiViewerTest::pickingUsesTheTreeOnceBuilt() {
  ui::MeshViewer viewer;
  viewer.resize(400, 300);
  viewer.show();
  QVERIFY(QTest::qWaitForWindowExposed(&viewer));
  ui::SurfaceData s = ui::surfaceFromMesh(core::makeIcosphere(4), QColor(60, 200, 90));
  s.transform.translate(0.3f, -0.2f, 0.1f);
  s.transform.rotate(30.0f, 0.0f, 1.0f, 0.0f);
  viewer.setSurface(QStringLiteral("sphere"), std::move(s));
  viewer.resetView();
  const QPointF inside(210, 160), outside(2, 2);
  QVERIFY(!viewer.pickerReady(QStringLiteral("sphere")));
  const auto first = viewer.pickSurface(QStringLiteral("sphere"), inside);
  QVERIFY(first.has_value());
  QVERIFY(!viewer.pickSurface(QStringLiteral("sphere"), outside));
  QTRY_VERIFY_WITH_TIMEOUT(viewer.pickerReady(QStringLiteral("sphere")), 10000);
  const auto second = viewer.pickSurface(QStringLiteral("sphere"), inside);
  QVERIFY(second.has_value());
  QCOMPARE(second->triangle, first->triangle);
  QCOMPARE(second->vertex, first->vertex);
  QVERIFY((second->world - first->world).length() < 1e-4f);
  QVERIFY(!viewer.pickSurface(QStringLiteral("sphere"), outside));
}

void GuiViewerTest::trackballRotatesPansZoomsFitsResets() {
  ui::MainWindow w;
  w.setQuiet(true);
  w.controller()->setAutoRun(false);  // these tests look at the models only
  w.show();
  QVERIFY(QTest::qWaitForWindowExposed(&w));
  w.openModel(0, sample("camel.off"));
  QTRY_VERIFY_WITH_TIMEOUT(w.controller()->model(0) && !w.controller()->isBusy(), 60000);
  ui::MeshViewer* v = w.viewer();
  const QColor bg = ui::MeshViewer::backgroundColor();
  const QImage start = v->grabFramebuffer();
  const QPoint c = v->rect().center();

  // Rotate: a left drag turns the camera.
  QTest::mousePress(v, Qt::LeftButton, Qt::NoModifier, c);
  QTest::mouseMove(v, c + QPoint(120, 40));
  QTest::mouseRelease(v, Qt::LeftButton, Qt::NoModifier, c + QPoint(120, 40));
  const QImage rotated = v->grabFramebuffer();
  QVERIFY(!qFuzzyCompare(v->camera().rotation().scalar(), 1.0f));
  QVERIFY(test::differingFraction(start, rotated) > 0.02);

  // Pan: a right drag moves the model's centre of mass on screen.
  auto centroidX = [&](const QImage& img) {
    double sx = 0;
    long n = 0;
    for (int y = 0; y < img.height(); y += 2)
      for (int x = 0; x < img.width(); x += 2)
        if (test::colorDistance(img.pixelColor(x, y), bg) > 6) {
          sx += x;
          ++n;
        }
    return n ? sx / n : 0.0;
  };
  const double before = centroidX(rotated);
  QTest::mousePress(v, Qt::RightButton, Qt::NoModifier, c);
  QTest::mouseMove(v, c + QPoint(100, 0));
  QTest::mouseRelease(v, Qt::RightButton, Qt::NoModifier, c + QPoint(100, 0));
  const double after = centroidX(v->grabFramebuffer());
  QVERIFY2(after - before > 60 && after - before < 140, qPrintable(QString::number(after - before)));

  // Zoom: wheel notches towards the model make it cover more of the view.
  const double covBefore = measure(v->grabFramebuffer(), bg).coverage();
  QWheelEvent wheel(QPointF(c), v->mapToGlobal(QPointF(c)), QPoint(), QPoint(0, 3 * 120), Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
  QCoreApplication::sendEvent(v, &wheel);
  const double covZoom = measure(v->grabFramebuffer(), bg).coverage();
  QVERIFY2(covZoom > 1.3 * covBefore, qPrintable(QStringLiteral("%1 -> %2").arg(covBefore).arg(covZoom)));

  // Fit brings the whole model back (no pixels on the border); reset also restores the rotation.
  v->fitView();
  const QImage fitted = v->grabFramebuffer();
  QVERIFY(measure(fitted, bg, QRect(0, 0, fitted.width(), 2)).foreground == 0);
  QVERIFY(measure(fitted, bg, QRect(0, fitted.height() - 2, fitted.width(), 2)).foreground == 0);
  QTest::keyClick(v, Qt::Key_R);
  QVERIFY(test::differingFraction(start, v->grabFramebuffer()) < 0.002);
}

void GuiViewerTest::unreadableFileGivesClearErrorAndKeepsModel() {
  QTemporaryDir dir;
  const QString bad = dir.filePath(QStringLiteral("garbage.off"));
  QFile f(bad);
  QVERIFY(f.open(QIODevice::WriteOnly));
  f.write("OFF\n3 1 0\n0 0 0\n1 0 0\n");  // truncated: a vertex and the face are missing
  f.close();
  ui::MainWindow w;
  w.setQuiet(true);
  w.controller()->setAutoRun(false);  // these tests look at the models only
  w.show();
  w.openModel(0, sample("cow.off"));
  QTRY_VERIFY_WITH_TIMEOUT(w.controller()->model(0) && !w.controller()->isBusy(), 60000);
  QSignalSpy failed(w.controller(), &ui::PipelineController::modelFailed);
  w.openModel(0, bad);
  QTRY_COMPARE_WITH_TIMEOUT(failed.count(), 1, 30000);
  const QString text = w.modelPanel(0)->reportText();
  QVERIFY2(text.contains(QStringLiteral("garbage.off")), qPrintable(text));  // names the file
  QVERIFY(text.contains(QStringLiteral("cannot be used")));
  QVERIFY(w.controller()->model(0)->path.endsWith(QStringLiteral("cow.off")));  // old model stays
  QVERIFY(w.viewer()->hasLayer(QStringLiteral("model A")));
}

void GuiViewerTest::openModelOffersRepairAndRepairCloses() {
  ui::MainWindow w;
  w.setQuiet(true);
  w.controller()->setAutoRun(false);  // these tests look at the models only
  w.show();
  w.openModel(0, sample("mushroom.off"));
  QTRY_VERIFY_WITH_TIMEOUT(w.controller()->model(0) && !w.controller()->isBusy(), 60000);
  auto model = w.controller()->model(0);
  QVERIFY(!model->report.closed);
  QVERIFY(w.modelPanel(0)->repairButton()->isVisibleTo(&w));
  QSignalSpy changed(w.controller(), &ui::PipelineController::modelChanged);
  QTest::mouseClick(w.modelPanel(0)->repairButton(), Qt::LeftButton);
  QTRY_VERIFY_WITH_TIMEOUT(changed.count() == 1 && !w.controller()->isBusy(), 120000);
  model = w.controller()->model(0);
  QVERIFY(model->repaired);
  QVERIFY(!model->repairs.empty());
  QVERIFY2(model->report.closed && model->report.genus0, qPrintable(w.modelPanel(0)->reportText()));
  QVERIFY(w.modelPanel(0)->reportText().contains(QStringLiteral("Repairs made")));
  QVERIFY(!w.modelPanel(0)->repairButton()->isVisibleTo(&w));
}

void GuiViewerTest::genusOneIsExplainedWithoutRepair() {
  ui::MainWindow w;
  w.setQuiet(true);
  w.controller()->setAutoRun(false);  // these tests look at the models only
  w.show();
  w.openModel(1, sample("elk.off"));
  QTRY_VERIFY_WITH_TIMEOUT(w.controller()->model(1) && !w.controller()->isBusy(), 60000);
  QCOMPARE(w.controller()->model(1)->report.genus, 1);
  QVERIFY(!w.modelPanel(1)->repairButton()->isVisibleTo(&w));
  QVERIFY2(w.modelPanel(1)->reportText().contains(QStringLiteral("genus")), qPrintable(w.modelPanel(1)->reportText()));
}

void GuiViewerTest::dropOpensModelsAndRecentFilesRemember() {
  ui::MainWindow w;
  w.setQuiet(true);
  w.controller()->setAutoRun(false);  // these tests look at the models only
  w.show();
  QVERIFY(QTest::qWaitForWindowExposed(&w));
  QMimeData mime;
  mime.setUrls({QUrl::fromLocalFile(sample("cow.off")), QUrl::fromLocalFile(sample("camel.off"))});
  const QPoint pos = w.rect().center();
  QDragEnterEvent enter(pos, Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
  QCoreApplication::sendEvent(&w, &enter);
  QVERIFY(enter.isAccepted());
  QDropEvent drop(QPointF(pos), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
  QCoreApplication::sendEvent(&w, &drop);
  QTRY_VERIFY_WITH_TIMEOUT(bothLoaded(w), 60000);
  QVERIFY(w.controller()->model(0)->path.endsWith(QStringLiteral("cow.off")));
  QVERIFY(w.controller()->model(1)->path.endsWith(QStringLiteral("camel.off")));
  const QStringList recent = w.recentFiles();
  QVERIFY(recent.size() >= 2);
  QVERIFY(recent[0].endsWith(QStringLiteral("camel.off")) && recent[1].endsWith(QStringLiteral("cow.off")));
  // A single file dropped on the right half goes to B.
  QMimeData one;
  one.setUrls({QUrl::fromLocalFile(sample("cow.off"))});
  const QPoint rightPos(w.width() - 20, w.height() / 2);
  QDragEnterEvent enterRight(rightPos, Qt::CopyAction, &one, Qt::LeftButton, Qt::NoModifier);
  QCoreApplication::sendEvent(&w, &enterRight);
  QDropEvent dropRight(QPointF(rightPos), Qt::CopyAction, &one, Qt::LeftButton, Qt::NoModifier);
  QCoreApplication::sendEvent(&w, &dropRight);
  QVERIFY(dropRight.isAccepted());
  QTRY_VERIFY_WITH_TIMEOUT(w.controller()->model(1)->path.endsWith(QStringLiteral("cow.off")) && !w.controller()->isBusy(), 60000);
}

void GuiViewerTest::commandLineOptions() {
  ui::GuiOptions o;
  QString error, help;
  QVERIFY(ui::parseGuiOptions({QStringLiteral("spheremorph"), QStringLiteral("a.off"), QStringLiteral("b.off")}, o, error, help));
  QCOMPARE(o.models, QStringList({QStringLiteral("a.off"), QStringLiteral("b.off")}));
  QVERIFY(o.screenshot.isEmpty());
  QVERIFY(ui::parseGuiOptions({QStringLiteral("spheremorph"), QStringLiteral("--screenshot"), QStringLiteral("x.png"), QStringLiteral("--view"),
                               QStringLiteral("side"), QStringLiteral("--t"), QStringLiteral("0.25"), QStringLiteral("--size"),
                               QStringLiteral("640x480"), QStringLiteral("a.off"), QStringLiteral("b.off")},
                              o, error, help));
  QCOMPARE(o.screenshot, QStringLiteral("x.png"));
  QCOMPARE(o.views, QStringList{QStringLiteral("side")});
  // Several views in one run need %v in the file name.
  ui::GuiOptions several;
  QVERIFY(ui::parseGuiOptions({QStringLiteral("spheremorph"), QStringLiteral("--screenshot"), QStringLiteral("s/%v.png"), QStringLiteral("--view"),
                               QStringLiteral("side,a"), QStringLiteral("a.off")}, several, error, help));
  QCOMPARE(several.views, (QStringList{QStringLiteral("side"), QStringLiteral("a")}));
  QVERIFY(!ui::parseGuiOptions({QStringLiteral("spheremorph"), QStringLiteral("--screenshot"), QStringLiteral("s.png"), QStringLiteral("--view"),
                                QStringLiteral("side,a"), QStringLiteral("a.off")}, several, error, help));
  QVERIFY(error.contains(QStringLiteral("%v")));
  QCOMPARE(o.t, 0.25);
  QCOMPARE(o.size, QSize(640, 480));
  ui::GuiOptions bad;
  QVERIFY(!ui::parseGuiOptions({QStringLiteral("spheremorph"), QStringLiteral("--view"), QStringLiteral("nope"), QStringLiteral("a.off")}, bad, error, help));
  QVERIFY(error.contains(QStringLiteral("nope")));
  QVERIFY(!ui::parseGuiOptions({QStringLiteral("spheremorph"), QStringLiteral("--t"), QStringLiteral("2"), QStringLiteral("a.off")}, bad, error, help));
  QVERIFY(!ui::parseGuiOptions({QStringLiteral("spheremorph"), QStringLiteral("a"), QStringLiteral("b"), QStringLiteral("c")}, bad, error, help));
  QVERIFY(!ui::parseGuiOptions({QStringLiteral("spheremorph"), QStringLiteral("--screenshot"), QStringLiteral("x.png")}, bad, error, help));
}

namespace {

// Runs --screenshot's runner with `o` in a fresh window: its finished() arguments (exit code,
// message), or none when it did not finish within a minute.
QVariantList runScreenshots(const ui::GuiOptions& o) {
  ui::MainWindow w;
  ui::ScreenshotRunner runner(w, o);
  QSignalSpy done(&runner, &ui::ScreenshotRunner::finished);
  w.show();
  runner.start();
  if (!QTest::qWaitFor([&] { return done.count() == 1; }, 60000)) return {};
  return done.at(0);
}

} // namespace

void GuiViewerTest::screenshotRunnerWritesPng() {
  QTemporaryDir dir;
  ui::GuiOptions o;
  o.models = {sample("cow.off"), sample("camel.off")};
  o.screenshot = dir.filePath(QStringLiteral("shot-%v.png"));
  o.views = {QStringLiteral("side"), QStringLiteral("a")};
  o.size = QSize(640, 360);
  const QVariantList done = runScreenshots(o);
  QCOMPARE(done.size(), 2);
  QCOMPARE(done.at(0).toInt(), 0);
  QImage img(dir.filePath(QStringLiteral("shot-side.png"))), onlyA(dir.filePath(QStringLiteral("shot-a.png")));
  QCOMPARE(img.size(), QSize(640, 360));
  QCOMPARE(onlyA.size(), QSize(640, 360));
  test::keepImage(img, QStringLiteral("screenshot-side.png"));
  const auto s = measure(img, ui::MeshViewer::backgroundColor());
  QVERIFY(s.coverage() > 0.05 && s.meanLuma > 70);
  QVERIFY(test::differingFraction(img, onlyA) > 0.02);  // two views, two different pictures

  // A model that fails to load gives exit code 2.
  ui::GuiOptions missing = o;
  missing.models = {dir.filePath(QStringLiteral("none.off"))};
  const QVariantList failed = runScreenshots(missing);
  QCOMPARE(failed.size(), 2);
  QCOMPARE(failed.at(0).toInt(), 2);
  QVERIFY(failed.at(1).toString().contains(QStringLiteral("none.off")));

  // A model that loads but has handles (CGAL's 3torus, genus 3): the morph view says which model
  // and why, exit code 3.
  ui::GuiOptions torus = o;
  torus.models = {sample("cow.off"), sample("3torus.off")};
  torus.views = {QStringLiteral("morph")};
  const QVariantList refused = runScreenshots(torus);
  QCOMPARE(refused.size(), 2);
  QCOMPARE(refused.at(0).toInt(), 3);
  const QString why = refused.at(1).toString();
  qInfo("%s", qPrintable(why));
  QVERIFY(why.contains(QStringLiteral("model B (3torus.off)")) && why.contains(QStringLiteral("genus 3")));
  QVERIFY(!QFileInfo::exists(dir.filePath(QStringLiteral("shot-morph.png"))));
}

SPHEREMORPH_GUI_TEST_MAIN(GuiViewerTest)
#include "gui_test_viewer.moc"

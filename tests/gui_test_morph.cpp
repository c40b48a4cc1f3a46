// GUI tests of the pipeline views and the live GPU morph on real CGAL samples: every view draws
// what it should, scrubbing t changes the image without uploading geometry, the GPU result equals
// the CPU reference (positions by transform feedback, pixels against a CPU frame), textures blend.
#include "gui_test_support.h"
#include "test_support.h"

#include "core/morph/interpolate.h"
#include "core/mesh/primitives.h"
#include "ui/main_window.h"
#include "ui/mesh_viewer.h"
#include "ui/morph_bar.h"
#include "ui/pipeline_controller.h"

#include <QAction>
#include <QElapsedTimer>
#include <QCheckBox>
#include <QSlider>
#include <QStatusBar>
#include <QTemporaryDir>
#include <algorithm>
#include <fstream>
#include <limits>
#include <vector>

using namespace spheremorph;
using spheremorph::test::measure;
using spheremorph::test::pipelineDone;
using spheremorph::test::sample;

namespace {


// An icosphere OBJ with per-vertex texture coordinates, an MTL and a one-colour PNG texture.
QString writeTexturedObj(const QString& dir, const QString& name, const QColor& color, double squash) {
  QImage tex(16, 16, QImage::Format_RGB32);
  tex.fill(color);
  tex.save(dir + QLatin1Char('/') + name + QStringLiteral(".png"));
  std::ofstream mtl((dir + QLatin1Char('/') + name + QStringLiteral(".mtl")).toStdString());
  mtl << "newmtl skin\nKd 1 1 1\nmap_Kd " << name.toStdString() << ".png\n";
  const core::Mesh m = core::makeIcosphere(2);
  const QString path = dir + QLatin1Char('/') + name + QStringLiteral(".obj");
  std::ofstream obj(path.toStdString());
  obj << "mtllib " << name.toStdString() << ".mtl\nusemtl skin\n";
  for (int v = 0; v < m.vertexCount(); ++v) obj << "v " << m.V(v, 0) << ' ' << m.V(v, 1) << ' ' << squash * m.V(v, 2) << '\n';
  for (int v = 0; v < m.vertexCount(); ++v) obj << "vt " << 0.5 + 0.4 * m.V(v, 0) << ' ' << 0.5 + 0.4 * m.V(v, 1) << '\n';
  for (int f = 0; f < m.faceCount(); ++f) {
    obj << 'f';
    for (int k = 0; k < 3; ++k) obj << ' ' << m.F(f, k) + 1 << '/' << m.F(f, k) + 1;
    obj << '\n';
  }
  return path;
}

// The share of pixels that differ between the window's GPU morph at t and the CPU `frame` drawn
// as an ordinary surface with the same camera (both images kept as morph-test-PREFIX{gpu,cpu}-0.6.png).
double gpuAgainstCpuFrame(ui::MainWindow& w, const core::Mesh& frame, double t, const QString& prefix) {
  w.morphBar()->setT(t);
  const QImage gpuImage = w.viewer()->grabFramebuffer();
  const QColor ca = ui::modelColor(0), cb = ui::modelColor(1);
  const QColor mixed = QColor::fromRgbF(float(ca.redF() + t * (cb.redF() - ca.redF())), float(ca.greenF() + t * (cb.greenF() - ca.greenF())),
                                        float(ca.blueF() + t * (cb.blueF() - ca.blueF())));
  w.viewer()->setLayerVisible(QStringLiteral("morph"), false);
  w.viewer()->setSurface(QStringLiteral("cpu frame"), ui::surfaceFromMesh(frame, mixed));
  const QImage cpuImage = w.viewer()->grabFramebuffer();
  test::keepImage(gpuImage, QStringLiteral("morph-test-%1gpu-0.6.png").arg(prefix));
  test::keepImage(cpuImage, QStringLiteral("morph-test-%1cpu-0.6.png").arg(prefix));
  w.viewer()->removeLayer(QStringLiteral("cpu frame"));
  w.viewer()->setLayerVisible(QStringLiteral("morph"), true);
  return test::differingFraction(gpuImage, cpuImage, 12);
}

} // namespace

class GuiMorphTest : public QObject {
  Q_OBJECT
private slots:
  void initTestCase();
  void uncertainAlignmentShowsInTheStatusBar();
  void everyViewDrawsItsLayers();
  void sliderChangesImageWithoutUpload();
  void scrubbingTheRigidPathStaysLive();
  void gpuMorphMatchesCpuReference();
  void texturedModelsBlendTheirTextures();
  void sphereMapsPersistAcrossWindows();
  void cleanupTestCase() {
    spheremorph::test::keepGlDriverForLeakReport();
    window_.reset();
  }

private:
  void rigidGpuMatchesCpu();
  std::unique_ptr<ui::MainWindow> window_;
};

void GuiMorphTest::initTestCase() {
  window_ = std::make_unique<ui::MainWindow>();
  QVERIFY(test::showQuietly(*window_));
  window_->openModels({sample("cactus.off"), sample("hand.off")});
  QTRY_VERIFY_WITH_TIMEOUT(pipelineDone(*window_), 600000);
  QVERIFY2(window_->controller()->lastError().isEmpty(), qPrintable(window_->controller()->lastError()));
  QCOMPARE(window_->currentView(), ui::View::Morph);  // the window shows the morph once it exists
}

// cactus -> hand: a pose of the hand turned ~176° fits within 1.5 % as well as the chosen one; the
// status bar says so with the morph's figures, and how much of the cactus turns over on the way
// (two arms, 1.4 % and 1.1 % of its area, measured with the CLI).
void GuiMorphTest::uncertainAlignmentShowsInTheStatusBar() {
  const auto c = window_->controller()->correspondence();
  QVERIFY(c);
  qInfo("runner-up %.4f x the chosen score, turned %.0f deg", c->alignment.runnerUpScore / c->alignment.score,
        c->alignment.runnerUpTurnDeg);
  QVERIFY(c->alignment.ambiguous);
  const QString message = window_->statusBar()->currentMessage();
  QVERIFY2(message.startsWith(QStringLiteral("Morph ready")) && message.contains(QStringLiteral("The alignment is uncertain")),
           qPrintable(message));
  double turned = 0;
  for (const auto& part : window_->controller()->morph()->turnedParts)
    if (part.area >= core::kNotableTurnedArea) turned += part.area;
  QVERIFY(turned > 0.01);
  QVERIFY2(message.contains(QStringLiteral("%1 % of A turns over on the way").arg(100 * turned, 0, 'f', 1)), qPrintable(message));
}

// Issue 16: the window's pipeline store keeps sphere maps on disk, so a second window (a later
// session) opening the same models takes them from there, bit for bit.
void GuiMorphTest::sphereMapsPersistAcrossWindows() {
  const QDir cache(ui::PipelineController::sphereCacheFolder());
  QVERIFY2(cache.entryList(QDir::Files).size() >= 2, qPrintable(cache.path()));
  ui::MainWindow fresh;
  QVERIFY(test::showQuietly(fresh));
  fresh.openModels({sample("cactus.off"), sample("hand.off")});
  QTRY_VERIFY_WITH_TIMEOUT(pipelineDone(fresh), 600000);
  for (int slot = 0; slot < 2; ++slot) {
    QVERIFY(fresh.controller()->sphere(slot)->map.fromCache);
    QVERIFY(fresh.controller()->sphere(slot)->map.sphere == window_->controller()->sphere(slot)->map.sphere);
  }
}

void GuiMorphTest::everyViewDrawsItsLayers() {
  ui::MainWindow& w = *window_;
  const QColor bg = ui::MeshViewer::backgroundColor();
  for (ui::View view : ui::allViews()) {
    w.setView(view);
    QVERIFY2(!w.viewer()->layerNames().isEmpty(), qPrintable(ui::viewKey(view)));
    const QImage img = w.viewer()->grabFramebuffer();
    test::keepImage(img, QStringLiteral("morph-test-%1.png").arg(ui::viewKey(view)));
    const auto s = measure(img, bg);
    qInfo("%s: layers %s coverage %.3f luma %.1f", qPrintable(ui::viewKey(view)), qPrintable(w.viewer()->layerNames().join(QLatin1Char(','))),
          s.coverage(), s.meanLuma);
    QVERIFY2(s.coverage() > 0.03 && s.meanLuma > 40, qPrintable(ui::viewKey(view)));
  }
  // Sphere maps: a certified map has no flipped (red) triangle.
  w.setView(ui::View::SphereA);
  QCOMPARE(w.controller()->sphere(0)->flipped, 0);
  const QImage sphere = w.viewer()->grabFramebuffer();
  QVERIFY(double(measure(sphere, bg, QRect(), QColor(230, 30, 30)).nearColor) / measure(sphere, bg).foreground < 0.001);
  // The sphere map is round: its silhouette's bounding box is square.
  int x0 = sphere.width(), x1 = 0, y0 = sphere.height(), y1 = 0;
  for (int y = 0; y < sphere.height(); ++y)
    for (int x = 0; x < sphere.width(); ++x)
      if (test::colorDistance(sphere.pixelColor(x, y), bg) > 6) x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
  QVERIFY2(std::abs((x1 - x0) - (y1 - y0)) <= 0.03 * std::max(x1 - x0, y1 - y0), qPrintable(QStringLiteral("%1 x %2").arg(x1 - x0).arg(y1 - y0)));
  // Hull distance has a legend: the colour bar's top (yellow end of viridis) at the right edge.
  w.setView(ui::View::HullDistance);
  const QImage hull = w.viewer()->grabFramebuffer();
  const QColor top = hull.pixelColor(hull.width() - 49, 44);
  QVERIFY2(top.red() > 200 && top.green() > 200 && top.blue() < 100, qPrintable(top.name()));
  // Regions: several distinct colours on each model, and the graph's white nodes on top.
  w.setView(ui::View::Regions);
  QVERIFY(w.viewer()->hasLayer(QStringLiteral("region graph A")) && w.viewer()->hasLayer(QStringLiteral("region nodes B")));
  const QImage regions = w.viewer()->grabFramebuffer();
  QVERIFY(measure(regions, bg, QRect(), QColor(250, 250, 250)).foreground > 0);
  QSet<int> hues;
  for (int y = 0; y < regions.height(); y += 3)
    for (int x = 0; x < regions.width(); x += 3) {
      const QColor c = regions.pixelColor(x, y);
      if (test::colorDistance(c, bg) > 6 && c.hsvSaturation() > 60) hues.insert(c.hsvHue() / 20);
    }
  QVERIFY2(hues.size() >= 3, qPrintable(QString::number(hues.size())));
}

void GuiMorphTest::sliderChangesImageWithoutUpload() {
  ui::MainWindow& w = *window_;
  w.setView(ui::View::Morph);
  w.morphBar()->setT(0.0);
  const QImage a = w.viewer()->grabFramebuffer();
  const int uploads = w.viewer()->uploadCount();
  w.morphBar()->slider()->setValue(500);
  QCOMPARE(w.viewer()->morphT(), 0.5f);
  const QImage mid = w.viewer()->grabFramebuffer();
  QAction* next = w.findChild<QAction*>(QStringLiteral("actionNextFrame"));
  QVERIFY(next && next->shortcut() == QKeySequence(Qt::Key_Right));
  next->trigger();  // one frame step (the → key)
  QVERIFY(w.viewer()->morphT() > 0.5f);
  w.morphBar()->setT(1.0);
  const QImage b = w.viewer()->grabFramebuffer();
  QCOMPARE(w.viewer()->uploadCount(), uploads);  // only the uniform t changed
  QVERIFY(test::differingFraction(a, mid) > 0.02);
  QVERIFY(test::differingFraction(mid, b) > 0.02);
  // At t = 0 the morph wears A's colour, at t = 1 B's.
  const auto sa = measure(a, ui::MeshViewer::backgroundColor(), QRect(), ui::modelColor(0));
  const auto sb = measure(b, ui::MeshViewer::backgroundColor(), QRect(), ui::modelColor(1));
  QVERIFY(double(sa.nearColor) / sa.foreground > 0.5 && double(sb.nearColor) / sb.foreground > 0.5);
  // Play advances t by itself.
  w.morphBar()->setT(0.0);
  w.morphBar()->setPlaying(true);
  QTRY_VERIFY_WITH_TIMEOUT(w.viewer()->morphT() > 0.05f, 5000);
  w.morphBar()->setPlaying(false);
  // The checker through the sphere maps shows light and dark cells.
  w.morphBar()->setT(0.0);
  w.morphBar()->checker()->setChecked(true);
  const QImage checker = w.viewer()->grabFramebuffer();
  test::keepImage(checker, QStringLiteral("morph-test-checker.png"));
  QVERIFY(test::differingFraction(a, checker) > 0.02);
  w.morphBar()->checker()->setChecked(false);
}

// Scrubbing the rigid path through every key interval: each slider move shows its frame (a new
// pair of key frames uploaded when the interval changes) well within 100 ms, and no move blocks
// the event loop for more than 50 ms. The scrub runs twice and each position keeps its better
// time: one hiccup of a shared machine (a frame of 105 ms among frames of 40–75 ms, software GL on
// two cores) does not decide it, while a slow move or upload is slow in both passes.
void GuiMorphTest::scrubbingTheRigidPathStaysLive() {
  ui::MainWindow& w = *window_;
  w.setView(ui::View::Morph);
  QVERIFY(w.controller()->morph()->gpu->keyIntervals() >= 4);
  QElapsedTimer clock;
  constexpr int kPositions = 41;
  std::vector<qint64> move(kPositions, std::numeric_limits<qint64>::max()), frameTime = move;
  QImage previous = w.viewer()->grabFramebuffer();
  int changed = 0;
  for (int pass = 0; pass < 2; ++pass)
    for (int p = 0; p < kPositions; ++p) {
      clock.start();
      w.morphBar()->slider()->setValue(25 * p);
      move[p] = std::min(move[p], clock.elapsed());
      const QImage frame = w.viewer()->grabFramebuffer();
      frameTime[p] = std::min(frameTime[p], clock.elapsed());
      if (pass == 0 && test::differingFraction(previous, frame) > 0.001) ++changed;
      previous = frame;
    }
  const qint64 worstMove = *std::max_element(move.begin(), move.end());
  const qint64 worstFrame = *std::max_element(frameTime.begin(), frameTime.end());
  qInfo("scrubbing 41 positions twice, the better time of each: worst slider move %lld ms, worst move + frame %lld ms; %d frames changed",
        static_cast<long long>(worstMove), static_cast<long long>(worstFrame), changed);
  // Timing bounds hold in the release build; under ASan they measure the instrumentation (test_support.h).
  QVERIFY(!test::kTimingBoundsAsserted || worstMove < 50);
  QVERIFY(!test::kTimingBoundsAsserted || worstFrame < 100);
  QVERIFY(changed >= 35);
}

// The rigid path (the default): the GPU blends the two key frames around t; at the key times it
// is the CPU path exactly, in between within the key frames' measured deviation.
void GuiMorphTest::rigidGpuMatchesCpu() {
  ui::MainWindow& w = *window_;
  w.setView(ui::View::Morph);
  const auto morph = w.controller()->morph();
  QVERIFY(morph->path != nullptr);
  const core::MergedMesh& merged = morph->merge.merged;
  const double diag = std::max(core::boundingBoxDiagonal(merged.VA), core::boundingBoxDiagonal(merged.VB));
  const int K = morph->gpu->keyIntervals();
  QVERIFY(K >= 4);
  auto worstAgainst = [&](const std::vector<float>& gpu, const core::MatX3d& cpu) {
    double worst = 0;
    for (Eigen::Index v = 0; v < cpu.rows(); ++v)
      for (int k = 0; k < 3; ++k) worst = std::max(worst, std::abs(double(gpu[3 * std::size_t(v) + std::size_t(k)]) - cpu(v, k)));
    return worst;
  };
  for (double t : {0.0, 1.0 / K, 3.0 / K, 1.0}) {
    const std::vector<float> gpu = w.viewer()->captureMorphPositions(QStringLiteral("morph"), static_cast<float>(t));
    QCOMPARE(static_cast<Eigen::Index>(gpu.size()), 3 * merged.VA.rows());
    const double worst = worstAgainst(gpu, morph->path->positions(t));
    QVERIFY2(worst < 1e-5 * diag, qPrintable(QStringLiteral("key t=%1: %2").arg(t).arg(worst)));
  }
  const core::MatX3d exact = morph->path->positions(0.37);
  const double between = worstAgainst(w.viewer()->captureMorphPositions(QStringLiteral("morph"), 0.37f), exact);
  qInfo("rigid path, %d key intervals: GPU blend at t = 0.37 is %.2e of the diagonal from the path", K, between / diag);
  QVERIFY(between < 1e-3 * diag + 1e-5 * diag);
  // Pixels: the GPU morph at t against the CPU path frame drawn as an ordinary surface.
  const double differ = gpuAgainstCpuFrame(w, core::morphFrame(merged, morph->path.get(), 0.6), 0.6, QStringLiteral("rigid-"));
  qInfo("rigid path: GPU vs CPU frame at t=0.6: %.4f of the pixels differ", differ);
  QVERIFY(differ < 0.005);
}

void GuiMorphTest::gpuMorphMatchesCpuReference() {
  ui::MainWindow& w = *window_;
  rigidGpuMatchesCpu();
  // The linear path (thesis), chosen in Parameters: the same checks against interpolateMorph.
  ui::PipelineOptions linear = w.controller()->options();
  linear.path = core::PathMethod::Linear;
  w.controller()->setOptions(linear);
  QTRY_VERIFY_WITH_TIMEOUT(pipelineDone(w) && w.controller()->morph() && !w.controller()->morph()->path, 600000);
  QCOMPARE(w.controller()->morph()->gpu->keyIntervals(), 0);
  w.setView(ui::View::Morph);
  const auto morph = w.controller()->morph();
  const core::MergedMesh& merged = morph->merge.merged;
  const double diag = std::max(core::boundingBoxDiagonal(merged.VA), core::boundingBoxDiagonal(merged.VB));
  for (double t : {0.0, 0.37, 1.0}) {
    const std::vector<float> gpu = w.viewer()->captureMorphPositions(QStringLiteral("morph"), static_cast<float>(t));
    const core::Mesh cpu = core::interpolateMorph(merged, t);
    QCOMPARE(static_cast<int>(gpu.size()), 3 * cpu.vertexCount());
    double worst = 0;
    for (int v = 0; v < cpu.vertexCount(); ++v)
      for (int k = 0; k < 3; ++k) worst = std::max(worst, std::abs(double(gpu[3 * std::size_t(v) + std::size_t(k)]) - cpu.V(v, k)));
    QVERIFY2(worst < 1e-5 * diag, qPrintable(QStringLiteral("t=%1: %2").arg(t).arg(worst)));
  }
  // Pixels: the GPU morph at t against the CPU frame drawn as an ordinary surface, same camera.
  const double differ = gpuAgainstCpuFrame(w, core::interpolateMorph(merged, 0.6), 0.6, QString());
  qInfo("GPU vs CPU frame at t=0.6: %.4f of the pixels differ", differ);
  QVERIFY(differ < 0.005);
}

void GuiMorphTest::texturedModelsBlendTheirTextures() {
  QTemporaryDir dir;
  const QString a = writeTexturedObj(dir.path(), QStringLiteral("red"), QColor(220, 30, 30), 1.0);
  const QString b = writeTexturedObj(dir.path(), QStringLiteral("green"), QColor(30, 200, 30), 0.6);
  ui::MainWindow w;
  QVERIFY(test::showQuietly(w));
  w.openModels({a, b});
  QTRY_VERIFY_WITH_TIMEOUT(pipelineDone(w), 300000);
  QVERIFY2(!w.controller()->morph()->gpu->diffuseA.isNull() && !w.controller()->morph()->gpu->diffuseB.isNull(), "both textures loaded");
  w.setView(ui::View::Morph);
  const QColor bg = ui::MeshViewer::backgroundColor();
  auto meanAt = [&](double t) {
    w.morphBar()->setT(t);
    return measure(w.viewer()->grabFramebuffer(), bg);
  };
  const auto s0 = meanAt(0.0), s5 = meanAt(0.5), s1 = meanAt(1.0);
  qInfo("t=0 rgb %.0f %.0f %.0f; t=0.5 %.0f %.0f %.0f; t=1 %.0f %.0f %.0f", s0.meanR, s0.meanG, s0.meanB, s5.meanR, s5.meanG, s5.meanB,
        s1.meanR, s1.meanG, s1.meanB);
  QVERIFY(s0.meanR > 2 * s0.meanG);                   // A's red texture
  QVERIFY(s1.meanG > 2 * s1.meanR);                   // B's green texture
  QVERIFY(std::abs(s5.meanR - s5.meanG) < 0.35 * s5.meanR);  // half and half
}

SPHEREMORPH_GUI_TEST_MAIN(GuiMorphTest)
#include "gui_test_morph.moc"

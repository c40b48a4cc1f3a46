// GUI test of the normal-map path (issue 15): a textured OBJ with a tangent-space normal map,
// written here (MTL, diffuse PNG, normal PNG), morphs with tangents from the loader, and the map
// visibly changes the shading against the same model without it.
#include "gui_test_support.h"
#include "test_support.h"

#include "core/mesh/primitives.h"
#include "ui/main_window.h"
#include "ui/mesh_viewer.h"
#include "ui/morph_bar.h"
#include "ui/pipeline_controller.h"

#include <QTemporaryDir>
#include <fstream>

using namespace spheremorph;
using spheremorph::test::measure;
using spheremorph::test::pipelineDone;

namespace {

// An icosphere OBJ with spherical texture coordinates and normals, a grey diffuse PNG and, when
// `normalMap`, a normal PNG tilting every normal towards the tangent (u direction).
QString writeModel(const QString& dir, const QString& name, bool normalMap, QColor texture = QColor(180, 180, 180)) {
  QImage diffuse(16, 16, QImage::Format_RGB32), normal(16, 16, QImage::Format_RGB32);
  diffuse.fill(texture);
  normal.fill(QColor(230, 128, 170));  // tangent-space (0.8, 0, 0.33): tilted about 67° along u
  diffuse.save(dir + QLatin1Char('/') + name + QStringLiteral("_diffuse.png"));
  normal.save(dir + QStringLiteral("/normal.png"));
  std::ofstream mtl((dir + QLatin1Char('/') + name + QStringLiteral(".mtl")).toStdString());
  mtl << "newmtl skin\nKd 1 1 1\nmap_Kd " << name.toStdString() << "_diffuse.png\n" << (normalMap ? "map_Bump normal.png\n" : "");
  const core::Mesh m = core::makeIcosphere(3);
  const QString path = dir + QLatin1Char('/') + name + QStringLiteral(".obj");
  std::ofstream obj(path.toStdString());
  obj << "mtllib " << name.toStdString() << ".mtl\nusemtl skin\n";
  for (int v = 0; v < m.vertexCount(); ++v) obj << "v " << m.V(v, 0) << ' ' << m.V(v, 1) << ' ' << m.V(v, 2) << '\n';
  for (int v = 0; v < m.vertexCount(); ++v)
    obj << "vt " << 0.5 + std::atan2(m.V(v, 1), m.V(v, 0)) / (2 * M_PI) << ' ' << 0.5 + std::asin(m.V(v, 2)) / M_PI << '\n';
  for (int v = 0; v < m.vertexCount(); ++v) obj << "vn " << m.V(v, 0) << ' ' << m.V(v, 1) << ' ' << m.V(v, 2) << '\n';
  for (int f = 0; f < m.faceCount(); ++f) {
    obj << 'f';
    for (int k = 0; k < 3; ++k) obj << ' ' << m.F(f, k) + 1 << '/' << m.F(f, k) + 1 << '/' << m.F(f, k) + 1;
    obj << '\n';
  }
  return path;
}

// The morph view at t = 0 of `path` morphed into itself.
QImage morphImage(const QString& path, bool expectNormalMap) {
  ui::MainWindow w;
  if (!test::showQuietly(w)) return {};
  w.openModels({path, path});
  if (!QTest::qWaitFor([&] { return pipelineDone(w); }, 300000)) return {};
  const auto gpu = w.controller()->morph()->gpu;
  if (gpu->normalMapA.isNull() == expectNormalMap) return {};
  // The loader gave tangents: they reach the GPU (non-zero), so the shader's normal-map branch runs.
  const bool anyTangent = std::any_of(gpu->tangentsA.begin(), gpu->tangentsA.end(), [](float x) { return x != 0.0f; });
  if (!anyTangent) return {};
  w.setView(ui::View::Morph);
  w.morphBar()->setT(0.0);
  return w.viewer()->grabFramebuffer();
}

} // namespace

class GuiNormalMapTest : public QObject {
  Q_OBJECT
private slots:
  void normalMapChangesShading() {
    QTemporaryDir dir;
    const QImage mapped = morphImage(writeModel(dir.path(), QStringLiteral("mapped"), true), true);
    const QImage plain = morphImage(writeModel(dir.path(), QStringLiteral("plain"), false), false);
    QVERIFY2(!mapped.isNull() && !plain.isNull(), "both morphs ran, with tangents, and the normal map loaded only for one");
    QCOMPARE(mapped.size(), plain.size());
    test::keepImage(mapped, QStringLiteral("normal-map-on.png"));
    test::keepImage(plain, QStringLiteral("normal-map-off.png"));
    const QColor bg = ui::MeshViewer::backgroundColor();
    int foreground = 0, changed = 0;
    for (int y = 0; y < mapped.height(); ++y)
      for (int x = 0; x < mapped.width(); ++x) {
        const QColor a = mapped.pixelColor(x, y), b = plain.pixelColor(x, y);
        if (test::colorDistance(a, bg) <= 6 && test::colorDistance(b, bg) <= 6) continue;
        ++foreground;
        if (test::colorDistance(a, b) > 30) ++changed;
      }
    const auto sm = measure(mapped, bg), sp = measure(plain, bg);
    qInfo("foreground %d px, %d changed by more than 30 (%.1f%%); mean luma %.1f with the map, %.1f without", foreground, changed,
          100.0 * changed / std::max(foreground, 1), sm.meanLuma, sp.meanLuma);
    QVERIFY(foreground > 10000);
    QVERIFY(changed > foreground / 4);
  }
  // Issue 15 item 3: the single-model view shows the model's diffuse texture (a red one here).
  void modelViewShowsTheTexture() {
    QTemporaryDir dir;
    ui::MainWindow w;
    QVERIFY(test::showQuietly(w));
    w.openModels({writeModel(dir.path(), QStringLiteral("red"), false, QColor(220, 30, 30))});
    QTRY_VERIFY_WITH_TIMEOUT(w.controller()->model(0) != nullptr, 60000);
    QVERIFY(!w.controller()->model(0)->diffuse.isNull());
    w.setView(ui::View::ModelA);
    const QImage image = w.viewer()->grabFramebuffer();
    test::keepImage(image, QStringLiteral("textured-model.png"));
    int foreground = 0, red = 0;
    for (int y = 0; y < image.height(); ++y)
      for (int x = 0; x < image.width(); ++x) {
        const QColor c = image.pixelColor(x, y);
        if (test::colorDistance(c, ui::MeshViewer::backgroundColor()) <= 6) continue;
        ++foreground;
        if (c.red() > 2 * c.green() + 20 && c.red() > 2 * c.blue() + 20) ++red;  // shaded red, not the model colour
      }
    qInfo("foreground %d px, %d red", foreground, red);
    QVERIFY(foreground > 10000);
    QVERIFY(red > foreground * 8 / 10);
  }
  void cleanupTestCase() { spheremorph::test::keepGlDriverForLeakReport(); }
};

SPHEREMORPH_GUI_TEST_MAIN(GuiNormalMapTest)
#include "gui_test_normal_map.moc"

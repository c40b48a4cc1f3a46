#pragma once
// Pixel statistics for the GUI tests: which pixels are mesh (not background), how bright, what hue.
#include "core/mesh/mesh.h"
#include "test_support.h"
#include "ui/app_setup.h"
#include "ui/main_window.h"
#include "ui/pipeline_controller.h"

#include <QApplication>
#include <QColor>
#include <QDir>
#include <QImage>
#include <QSettings>
#include <QStandardPaths>
#include <QtTest>
#include <cmath>
#include <cstring>
#include <ctime>
#include <dlfcn.h>
#include <link.h>
#include <string>
#include <vector>

namespace spheremorph::test {

// Under ASan: keeps Mesa's DRI driver (swrast_dri.so under software GL) mapped until the process
// ends. Mesa unloads it when the X connection closes, before LeakSanitizer's report at exit; the
// frames of the driver's own small leaks then read "<unknown module>" and escape the swrast_dri
// entry of tests/lsan.supp (the addresses were matched against /proc/PID/maps during a run: they
// lie in swrast_dri.so). Call it from cleanupTestCase(), once a GL view has been shown.
inline void keepGlDriverForLeakReport() {
#if defined(__SANITIZE_ADDRESS__)
  std::vector<std::string> drivers;
  dl_iterate_phdr(
      [](dl_phdr_info* info, size_t, void* out) {
        if (info->dlpi_name && std::strstr(info->dlpi_name, "_dri.so"))
          static_cast<std::vector<std::string>*>(out)->emplace_back(info->dlpi_name);
        return 0;
      },
      &drivers);
  // (Outside the iteration, which holds the loader's lock.) NOLOAD: only mark the loaded driver.
  for (const std::string& d : drivers) dlopen(d.c_str(), RTLD_NOW | RTLD_NOLOAD | RTLD_NODELETE);
#endif
}

// Statistics of the pixels of `image` inside `area` that differ from `background`.
struct PixelStats {
  int total = 0;        // pixels examined
  int foreground = 0;   // pixels not equal to the background (beyond a small tolerance)
  int nearColor = 0;    // foreground pixels whose hue is close to `probe`'s (see measure())
  double meanLuma = 0;  // mean luminance (0..255) of foreground pixels
  double lumaStd = 0;   // standard deviation of that luminance (shading varies over a lit mesh)
  double meanR = 0, meanG = 0, meanB = 0;  // mean colour of foreground pixels
  [[nodiscard]] double coverage() const { return total ? static_cast<double>(foreground) / total : 0.0; }
};

inline int colorDistance(const QColor& a, const QColor& b) {
  return std::abs(a.red() - b.red()) + std::abs(a.green() - b.green()) + std::abs(a.blue() - b.blue());
}

// Normalised chromaticity distance: compares hue and saturation regardless of shading brightness.
inline double chromaDistance(const QColor& a, const QColor& b) {
  const double sa = a.red() + a.green() + a.blue() + 1e-9, sb = b.red() + b.green() + b.blue() + 1e-9;
  return std::abs(a.red() / sa - b.red() / sb) + std::abs(a.green() / sa - b.green() / sb) + std::abs(a.blue() / sa - b.blue() / sb);
}

// Counts foreground pixels in `area`; `probe` (when valid) counts pixels of similar chromaticity.
inline PixelStats measure(const QImage& image, const QColor& background, QRect area = QRect(), QColor probe = QColor()) {
  if (area.isNull()) area = image.rect();
  PixelStats s;
  double sum = 0, sum2 = 0;
  for (int y = area.top(); y <= area.bottom(); ++y)
    for (int x = area.left(); x <= area.right(); ++x) {
      const QColor c = image.pixelColor(x, y);
      ++s.total;
      if (colorDistance(c, background) <= 6) continue;
      ++s.foreground;
      const double l = 0.2126 * c.red() + 0.7152 * c.green() + 0.0722 * c.blue();
      sum += l;
      sum2 += l * l;
      s.meanR += c.red();
      s.meanG += c.green();
      s.meanB += c.blue();
      if (probe.isValid() && chromaDistance(c, probe) < 0.08 && l > 20) ++s.nearColor;
    }
  if (s.foreground > 0) {
    s.meanLuma = sum / s.foreground;
    s.lumaStd = std::sqrt(std::max(0.0, sum2 / s.foreground - s.meanLuma * s.meanLuma));
    s.meanR /= s.foreground;
    s.meanG /= s.foreground;
    s.meanB /= s.foreground;
  }
  return s;
}

// Fraction of pixels that differ between two images of the same size.
inline double differingFraction(const QImage& a, const QImage& b, int tolerance = 12) {
  if (a.size() != b.size() || a.isNull()) return 1.0;
  long long diff = 0;
  for (int y = 0; y < a.height(); ++y)
    for (int x = 0; x < a.width(); ++x)
      if (colorDistance(a.pixelColor(x, y), b.pixelColor(x, y)) > tolerance) ++diff;
  return static_cast<double>(diff) / (static_cast<double>(a.width()) * a.height());
}

// Absolute path of a CGAL sample mesh as a QString.
inline QString sample(const char* name) { return QString::fromStdString(samplePath(name)); }

// The whole pipeline has run: a current morph exists and nothing is running.
inline bool pipelineDone(const ui::MainWindow& w) {
  return w.controller()->morph() && w.controller()->isCurrent(ui::Stage::Morph) && !w.controller()->isBusy();
}

// Shows `w` with its message boxes turned off and waits until it is on screen; false if it never is.
inline bool showQuietly(ui::MainWindow& w) {
  w.setQuiet(true);
  w.show();
  return QTest::qWaitForWindowExposed(&w);
}

// Generous bound (ms) for a whole pipeline run in a GUI test (sanitizer builds on two busy cores).
constexpr int kPipelineTimeoutMs = 900000;

// CPU seconds used so far by the calling thread (CLOCK_THREAD_CPUTIME_ID) or by the whole process
// (CLOCK_PROCESS_CPUTIME_ID).
inline double cpuSeconds(clockid_t clock) {
  timespec ts{};
  clock_gettime(clock, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// Writes `image` next to the test's other outputs so failures can be looked at.
inline void keepImage(const QImage& image, const QString& name) {
  const QString dir = qEnvironmentVariable("SPHEREMORPH_TEST_OUTPUT", QDir::tempPath() + QStringLiteral("/spheremorph-gui-tests"));
  QDir().mkpath(dir);
  image.save(dir + QLatin1Char('/') + name);
}

} // namespace spheremorph::test

// main() for GUI tests: GL 3.3 core format before QApplication, isolated settings.
#define SPHEREMORPH_GUI_TEST_MAIN(TestClass)                         \
  int main(int argc, char** argv) {                                  \
    spheremorph::ui::setDefaultSurfaceFormat();                      \
    QApplication app(argc, argv);                                    \
    QStandardPaths::setTestModeEnabled(true);                        \
    QCoreApplication::setOrganizationName(QStringLiteral("SpheremorphTest")); \
    QCoreApplication::setApplicationName(QStringLiteral(#TestClass)); \
    QSettings().clear(); /* every run starts from the defaults */      \
    QDir(spheremorph::ui::PipelineController::sphereCacheFolder()).removeRecursively(); /* and cold */ \
    TestClass test;                                                  \
    return QTest::qExec(&test, argc, argv);                          \
  }

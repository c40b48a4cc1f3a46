// spheremorph: the desktop application (and `--screenshot` for tests and the README).
#include "ui/command_line.h"
#include "ui/main_window.h"
#include "ui/screenshot_runner.h"
#include "ui/app_setup.h"

#include <QApplication>
#include <QTimer>
#include <cstdio>

namespace {

// --help and --version must work without a display: answer them before QApplication exists.
bool wantsHelp(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    const QByteArray a(argv[i]);
    if (a == "--help" || a == "-h" || a == "--version" || a == "-v" || a == "--help-all") return true;
  }
  return false;
}

} // namespace

int main(int argc, char** argv) {
  if (wantsHelp(argc, argv)) {
    QCoreApplication core(argc, argv);
    spheremorph::ui::setApplicationIdentity();
    spheremorph::ui::GuiOptions options;
    QString error, help;
    spheremorph::ui::parseGuiOptions(core.arguments(), options, error, help);
    std::fputs(qPrintable((help.isEmpty() ? error : help) + QLatin1Char('\n')), help.isEmpty() ? stderr : stdout);
    return help.isEmpty() ? 1 : 0;
  }
  spheremorph::ui::setDefaultSurfaceFormat();
  QApplication app(argc, argv);
  spheremorph::ui::setApplicationIdentity();

  spheremorph::ui::GuiOptions options;
  QString error, help;
  if (!spheremorph::ui::parseGuiOptions(app.arguments(), options, error, help)) {
    if (!help.isEmpty()) {
      std::fputs(qPrintable(help + QLatin1Char('\n')), stdout);
      return 0;
    }
    std::fprintf(stderr, "spheremorph: %s\n", qPrintable(error));
    return 1;
  }
  spheremorph::ui::installTranslations(app, options.language);

  spheremorph::ui::MainWindow window;
  if (!options.screenshot.isEmpty()) {
    auto* runner = new spheremorph::ui::ScreenshotRunner(window, options, &window);
    QObject::connect(runner, &spheremorph::ui::ScreenshotRunner::finished, &app, [](int code, const QString& message) {
      std::fprintf(code == 0 ? stdout : stderr, "spheremorph: %s\n", qPrintable(message));
      QCoreApplication::exit(code);
    });
    window.show();
    QTimer::singleShot(0, runner, &spheremorph::ui::ScreenshotRunner::start);
    return app.exec();
  }
  window.show();
  if (!options.views.isEmpty()) window.setView(*spheremorph::ui::viewFromKey(options.views.front()));
  window.openModels(options.models);
  return app.exec();
}

#pragma once
// Drives the window for `spheremorph --screenshot`: load the models, wait for the pipeline,
// show the requested view, write the PNG, and report an exit code.
#include "ui/command_line.h"

#include <QObject>

namespace spheremorph::ui {

class MainWindow;

// One screenshot request; emits finished(exitCode) once (0 ok, 2 bad input, 3 failed).
class ScreenshotRunner : public QObject {
  Q_OBJECT
public:
  ScreenshotRunner(MainWindow& window, GuiOptions options, QObject* parent = nullptr);
  // Starts loading; the rest follows from the controller's signals.
  void start();

signals:
  void finished(int exitCode, const QString& message);

private:
  void onIdle();
  // Why a view has no layer to save: the pipeline's last error or the model that cannot be morphed.
  [[nodiscard]] QString emptyViewReason(const QString& key) const;
  MainWindow& window_;
  GuiOptions options_;
  bool failed_ = false;
  QString failure_;
  bool done_ = false;
};

} // namespace spheremorph::ui

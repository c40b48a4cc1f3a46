#include "ui/screenshot_runner.h"

#include "ui/main_window.h"
#include "ui/mesh_viewer.h"
#include "ui/pipeline_controller.h"

#include <QFileInfo>
#include <cstdio>

namespace spheremorph::ui {

ScreenshotRunner::ScreenshotRunner(MainWindow& window, GuiOptions options, QObject* parent)
    : QObject(parent), window_(window), options_(std::move(options)) {
  connect(window_.controller(), &PipelineController::modelFailed, this, [this](int, const QString& message) {
    failed_ = true;
    failure_ = message;
  });
  connect(window_.controller(), &PipelineController::idle, this, &ScreenshotRunner::onIdle);
  // Say what is running, so a long stage does not look like a hang.
  connect(window_.controller(), &PipelineController::stageStarted, this, [](const QString& stage) {
    std::fprintf(stderr, "spheremorph: %s...\n", qPrintable(stage));
  });
  connect(window_.controller(), &PipelineController::stageFailed, this, [](const QString& stage, const QString& message) {
    std::fprintf(stderr, "spheremorph: %s failed: %s\n", qPrintable(stage), qPrintable(message));
  });
}

void ScreenshotRunner::start() {
  window_.setQuiet(true);
  window_.viewer()->setFixedSize(options_.size);
  // The model views need no pipeline stage; every other view waits for the stages it shows.
  bool modelsOnly = true;
  for (const QString& key : options_.views) {
    const View v = *viewFromKey(key);
    modelsOnly = modelsOnly && (v == View::ModelA || v == View::ModelB || v == View::SideBySide);
  }
  window_.controller()->setAutoRun(!modelsOnly || options_.views.isEmpty());
  if (!options_.views.isEmpty()) window_.setView(*viewFromKey(options_.views.front()));
  window_.openModels(options_.models);
}

QString ScreenshotRunner::emptyViewReason(const QString& key) const {
  const QString error = window_.controller()->lastError();
  if (!error.isEmpty()) return error;
  // A model that loaded but cannot be morphed (a torus, an open surface) stops every stage.
  for (int slot = 0; slot < 2; ++slot) {
    const std::shared_ptr<const ModelState> m = window_.controller()->model(slot);
    if (m && !morphable(m->report))
      return tr("the view '%1' needs both models morphable, and model %2 (%3) is not: %4")
          .arg(key, slot == 0 ? QStringLiteral("A") : QStringLiteral("B"), QFileInfo(m->path).fileName(),
               QString::fromStdString(core::morphabilityProblem(m->report)));
  }
  return tr("the view '%1' has nothing to show for these models").arg(key);
}

void ScreenshotRunner::onIdle() {
  if (done_) return;
  done_ = true;
  if (failed_) {
    emit finished(2, failure_);
    return;
  }
  window_.viewer()->setMorphT(static_cast<float>(options_.t));
  if (!window_.viewer()->glError().isEmpty()) {
    emit finished(3, window_.viewer()->glError());
    return;
  }
  const QStringList keys = options_.views.isEmpty() ? QStringList{viewKey(window_.currentView())} : options_.views;
  QStringList written;
  for (const QString& key : keys) {
    window_.setView(*viewFromKey(key));
    if (window_.viewer()->layerNames().isEmpty()) {
      emit finished(3, emptyViewReason(key));
      return;
    }
    QString path = options_.screenshot;
    path.replace(QStringLiteral("%v"), key);
    if (!window_.saveScreenshot(path)) {
      emit finished(3, tr("could not write %1").arg(path));
      return;
    }
    written << QFileInfo(path).absoluteFilePath();
  }
  emit finished(0, tr("wrote %1").arg(written.join(QStringLiteral(", "))));
}

} // namespace spheremorph::ui

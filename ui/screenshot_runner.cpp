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
  const auto view = options_.view.isEmpty() ? std::nullopt : viewFromKey(options_.view);
  // The model views need no pipeline stage; every other view waits for the stages it shows.
  const bool modelsOnly = !view || *view == View::ModelA || *view == View::ModelB || *view == View::SideBySide;
  window_.controller()->setAutoRun(!modelsOnly);
  if (view) window_.setView(*view);
  window_.openModels(options_.models);
}

void ScreenshotRunner::onIdle() {
  if (done_) return;
  done_ = true;
  if (failed_) {
    emit finished(2, failure_);
    return;
  }
  if (!options_.view.isEmpty()) window_.setView(*viewFromKey(options_.view));
  window_.viewer()->setMorphT(static_cast<float>(options_.t));
  if (!window_.controller()->lastError().isEmpty() && window_.viewer()->layerNames().isEmpty()) {
    emit finished(3, window_.controller()->lastError());
    return;
  }
  if (window_.viewer()->layerNames().isEmpty()) {
    emit finished(3, tr("the view '%1' has nothing to show for these models").arg(viewKey(window_.currentView())));
    return;
  }
  if (!window_.viewer()->glError().isEmpty()) {
    emit finished(3, window_.viewer()->glError());
    return;
  }
  if (!window_.saveScreenshot(options_.screenshot)) {
    emit finished(3, tr("could not write %1").arg(options_.screenshot));
    return;
  }
  emit finished(0, tr("wrote %1").arg(QFileInfo(options_.screenshot).absoluteFilePath()));
}

} // namespace spheremorph::ui

// MainWindow's export of the morph: mesh frames and glTF in the background, PNG frames off screen.
#include "core/common/status.h"
#include "core/export/morph_export.h"
#include "ui/export_dialog.h"
#include "ui/frame_exporter.h"
#include "ui/main_window.h"
#include "ui/mesh_viewer.h"
#include "ui/pipeline_controller.h"

#include <QDir>
#include <QProgressDialog>
#include <QSettings>
#include <QStatusBar>
#include <filesystem>

namespace spheremorph::ui {

void MainWindow::chooseExport() {
  if (!controller_->morph()) {
    showError(tr("Export morph"), tr("There is no morph yet: open two models and let the pipeline finish."));
    return;
  }
  ExportRequest initial;
  QSettings settings;
  initial.folder = settings.value(QStringLiteral("export/folder"), QDir::home().filePath(QStringLiteral("spheremorph-frames"))).toString();
  initial.frames = controller_->options().frameCount;
  ExportDialog dialog(initial, this);
  if (dialog.exec() != QDialog::Accepted) return;
  const ExportRequest request = dialog.request();
  settings.setValue(QStringLiteral("export/folder"), request.folder);
  exportMorph(request);
}

bool MainWindow::exportMorph(const ExportRequest& request) {
  const auto morph = controller_->morph();
  if (!morph || exportParts_ > 0 || (!request.png && !request.meshes && !request.gltf)) return false;
  exportOk_ = true;
  exportMessages_.clear();
  if (request.meshes || request.gltf) {
    ++exportParts_;
    auto done = std::make_shared<QMetaObject::Connection>();
    auto failed = std::make_shared<QMetaObject::Connection>();
    auto cancelled = std::make_shared<QMetaObject::Connection>();
    auto disconnectAll = [done, failed, cancelled] {
      QObject::disconnect(*done);
      QObject::disconnect(*failed);
      QObject::disconnect(*cancelled);
    };
    *done = connect(controller_, &PipelineController::stageFinished, this, [=, this](const QString&, Stage s) {
      if (s != Stage::Export) return;
      disconnectAll();
      finishExportPart(true, tr("Wrote the mesh frames to %1.").arg(request.folder));
    });
    *failed = connect(controller_, &PipelineController::stageFailed, this, [=, this](const QString&, const QString& message, Stage s) {
      if (s != Stage::Export) return;
      disconnectAll();
      finishExportPart(false, message);
    });
    *cancelled = connect(controller_, &PipelineController::stageCancelled, this, [=, this](const QString&, Stage s) {
      if (s != Stage::Export) return;
      disconnectAll();
      finishExportPart(false, tr("Mesh export cancelled; the frames written are complete."));
    });
    controller_->enqueue(Stage::Export, [morph, request](core::Progress& progress) -> PipelineController::Commit {
      const std::string dir = request.folder.toStdString();
      if (request.meshes) {
        core::SubProgress frames(progress, 0.0, request.gltf ? 0.9 : 1.0);
        const auto result = core::writeMeshFrames(morph->merge.merged, request.frames, dir, request.meshFormat, frames,
                                                  morph->path.get());
        if (result.status == core::Status::Cancelled) throw core::Error(core::Status::Cancelled, "cancelled");
      }
      if (request.gltf) {
        QDir().mkpath(request.folder);
        core::writeGltfMorph(morph->merge.merged, (std::filesystem::path(dir) / "morph.glb").string(), progress,
                             morph->path.get());
      }
      return {};
    });
  }
  if (request.png) {
    ++exportParts_;
    if (view_ != View::Morph) setView(View::Morph);
    auto* exporter = new FrameExporter(viewer_, request.folder, request.frames, request.size, this);
    QProgressDialog* dialog = nullptr;
    if (!quiet_) {
      dialog = new QProgressDialog(tr("Rendering frames…"), tr("Cancel"), 0, request.frames, this);
      dialog->setWindowModality(Qt::WindowModal);
      dialog->setMinimumDuration(300);
      connect(dialog, &QProgressDialog::canceled, exporter, &FrameExporter::cancel);
      connect(exporter, &FrameExporter::progress, dialog, &QProgressDialog::setValue);
    }
    connect(exporter, &FrameExporter::finished, this, [this, exporter, dialog](bool ok, const QString& message) {
      if (dialog) dialog->deleteLater();
      exporter->deleteLater();
      finishExportPart(ok, message);
    });
    connect(controller_, &PipelineController::destroyed, exporter, &FrameExporter::cancel);
    exporter->setObjectName(QStringLiteral("frameExporter"));
    exporter->start();
  }
  return true;
}

void MainWindow::finishExportPart(bool ok, const QString& message) {
  exportOk_ = exportOk_ && ok;
  exportMessages_ << message;
  if (--exportParts_ > 0) return;
  const QString all = exportMessages_.join(QLatin1Char(' '));
  statusBar()->showMessage(all, 15000);
  if (!exportOk_) showError(tr("Export morph"), all);
  emit exportFinished(exportOk_, all);
}

} // namespace spheremorph::ui

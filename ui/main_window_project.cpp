// MainWindow's options dock and project files.
#include "core/common/status.h"
#include "core/export/morph_export.h"
#include "ui/export_dialog.h"
#include "ui/main_window.h"
#include "ui/mesh_viewer.h"
#include "ui/morph_bar.h"
#include "ui/options_panel.h"
#include "ui/pipeline_controller.h"

#include <QDir>
#include <QDockWidget>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QProgressDialog>
#include <QSaveFile>
#include <QSettings>
#include <QStatusBar>
#include <QUndoStack>
#include <filesystem>

namespace spheremorph::ui {

namespace {

const QString kProjectFilter = QStringLiteral("Spheremorph projects (*.smproj)");

} // namespace

void MainWindow::createOptionsDock() {
  optionsPanel_ = new OptionsPanel(this);
  optionsPanel_->setObjectName(QStringLiteral("optionsPanel"));
  auto* dock = new QDockWidget(tr("Parameters"), this);
  dock->setObjectName(QStringLiteral("optionsDock"));
  dock->setWidget(optionsPanel_);
  addDockWidget(Qt::LeftDockWidgetArea, dock);
  QSettings settings;
  const PipelineOptions saved = loadOptions(settings);
  optionsPanel_->setOptions(saved);
  optionsPanel_->setLanguage(settings.value(QStringLiteral("language")).toString());
  controller_->setOptions(saved);
  morphBar_->setFrameCount(saved.frameCount);
  connect(optionsPanel_, &OptionsPanel::optionsChanged, this, &MainWindow::onOptionsChanged);
  connect(optionsPanel_, &OptionsPanel::languageChanged, this, [this](const QString& language) {
    QSettings().setValue(QStringLiteral("language"), language);
    statusBar()->showMessage(tr("The language changes at the next start."), 8000);
  });
}

void MainWindow::onOptionsChanged(const PipelineOptions& options) {
  QSettings settings;
  saveOptions(settings, options);
  morphBar_->setFrameCount(options.frameCount);
  controller_->setOptions(options);
}

void MainWindow::chooseProjectToOpen() {
  const QString path = QFileDialog::getOpenFileName(this, tr("Open project"), QString(), kProjectFilter);
  if (!path.isEmpty()) openProject(path);
}

void MainWindow::chooseProjectToSave(bool askPath) {
  QString path = projectPath_;
  if (askPath || path.isEmpty()) path = QFileDialog::getSaveFileName(this, tr("Save project"), QStringLiteral("morph.smproj"), kProjectFilter);
  if (!path.isEmpty()) saveProject(path);
}

bool MainWindow::saveProject(const QString& path) {
  const auto a = controller_->model(0), b = controller_->model(1);
  if (!a || !b) {
    showError(tr("Save project"), tr("Open both models first."));
    return false;
  }
  const std::string folder = QFileInfo(path).absolutePath().toStdString();
  core::ProjectFile p;
  p.modelA = core::pathRelativeTo(a->path.toStdString(), folder);
  p.modelB = core::pathRelativeTo(b->path.toStdString(), folder);
  p.options = controller_->options();
  p.pairsEdited = controller_->pairsEdited();
  p.pairs = currentPairs();
  p.view = viewKey(view_).toStdString();
  p.t = morphBar_->t();
  p.hasCamera = true;
  const auto& cam = viewer_->camera();
  p.camera.target = {cam.target().x(), cam.target().y(), cam.target().z()};
  p.camera.distance = cam.distance();
  p.camera.rotation = {cam.rotation().scalar(), cam.rotation().x(), cam.rotation().y(), cam.rotation().z()};
  const QByteArray text = QByteArray::fromStdString(core::encodeProject(p));
  QSaveFile file(path);
  if (!file.open(QIODevice::WriteOnly) || file.write(text) != text.size() || !file.commit()) {
    showError(tr("Save project"), tr("Could not write %1: %2").arg(path, file.errorString()));
    return false;
  }
  projectPath_ = path;
  setWindowTitle(tr("Spheremorph — %1").arg(QFileInfo(path).fileName()));
  statusBar()->showMessage(tr("Saved %1.").arg(QFileInfo(path).fileName()), 5000);
  return true;
}

bool MainWindow::openProject(const QString& path) {
  QFile file(path);
  core::ProjectFile p;
  try {
    if (!file.open(QIODevice::ReadOnly))
      throw core::Error(core::Status::BadInput, QFileInfo(path).fileName().toStdString() + ": " + file.errorString().toStdString());
    p = core::decodeProject(file.readAll().toStdString(), QFileInfo(path).fileName().toStdString());
  } catch (const core::Error& e) {
    showError(tr("Open project"), QString::fromStdString(e.what()));
    statusBar()->showMessage(QString::fromStdString(e.what()), 15000);
    return false;
  }
  const std::string folder = QFileInfo(path).absolutePath().toStdString();
  const QString models[2] = {QString::fromStdString(core::pathResolvedFrom(p.modelA, folder)),
                             QString::fromStdString(core::pathResolvedFrom(p.modelB, folder))};
  for (const QString& m : models)
    if (!QFileInfo(m).isFile()) {
      showError(tr("Open project"), tr("%1: the model %2 is missing.").arg(QFileInfo(path).fileName(), m));
      return false;
    }
  projectPath_ = path;
  setWindowTitle(tr("Spheremorph — %1").arg(QFileInfo(path).fileName()));
  optionsPanel_->setOptions(p.options);
  morphBar_->setFrameCount(p.options.frameCount);
  controller_->setOptions(p.options);
  if (const auto view = viewFromKey(QString::fromStdString(p.view))) setView(*view);
  morphBar_->setT(p.t);
  pendingProject_ = p;
  pendingCamera_ = p.hasCamera;
  projectView_ = p.view;
  projectCamera_ = p.camera;
  for (int slot = 0; slot < 2; ++slot) {
    pendingProjectPaths_[slot] = QFileInfo(models[slot]).absoluteFilePath();
    openModel(slot, models[slot]);
  }
  return true;
}

void MainWindow::applyPendingProject() {
  if (!pendingProject_) return;
  for (int slot = 0; slot < 2; ++slot) {
    const auto m = controller_->model(slot);
    if (!m || m->path != pendingProjectPaths_[slot]) return;
  }
  if (pendingProject_->pairsEdited) controller_->setPairs(pendingProject_->pairs);
  undo_->clear();
  pendingProject_.reset();
}

} // namespace spheremorph::ui

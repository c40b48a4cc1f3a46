// MainWindow's model files: open dialogs, recent files, dropped files and screenshots.
#include "core/io/load_mesh.h"
#include "ui/main_window.h"
#include "ui/mesh_viewer.h"
#include "ui/model_panel.h"
#include "ui/pipeline_controller.h"

#include <QAction>
#include <QDragEnterEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QMenu>
#include <QMimeData>
#include <QSettings>
#include <QStatusBar>

namespace spheremorph::ui {

namespace {

constexpr int kMaxRecent = 8;

QString meshFileFilter() {
  QStringList patterns;
  for (const auto& ext : core::supportedMeshExtensions()) patterns << QStringLiteral("*.") + QString::fromStdString(ext);
  return MainWindow::tr("Meshes (%1)").arg(patterns.join(QLatin1Char(' '))) + QStringLiteral(";;") + MainWindow::tr("All files (*)");
}

} // namespace

void MainWindow::chooseFile(int slot) {
  const QString dir = recentFiles().isEmpty() ? QString() : QFileInfo(recentFiles().front()).absolutePath();
  const QString path = QFileDialog::getOpenFileName(this, slot == 0 ? tr("Open model A") : tr("Open model B"), dir, meshFileFilter());
  if (!path.isEmpty()) openModel(slot, path);
}

void MainWindow::chooseScreenshotFile() {
  const QString path = QFileDialog::getSaveFileName(this, tr("Save screenshot"), QStringLiteral("spheremorph.png"), tr("PNG images (*.png)"));
  if (path.isEmpty()) return;
  if (!saveScreenshot(path)) showError(tr("Save screenshot"), tr("Could not write %1.").arg(path));
}

void MainWindow::openModel(int slot, const QString& path) {
  slot &= 1;
  pendingLoad_[slot] = path;
  addRecentFile(path);
  statusBar()->showMessage(tr("Loading %1…").arg(QFileInfo(path).fileName()));
  controller_->loadModel(slot, path);
}

void MainWindow::openModels(const QStringList& paths) {
  for (int i = 0; i < paths.size() && i < 2; ++i) openModel(i, paths[i]);
}

bool MainWindow::saveScreenshot(const QString& path) {
  const QImage image = viewer_->grabFramebuffer();
  return !image.isNull() && image.save(path);
}

QStringList MainWindow::recentFiles() const { return QSettings().value(QStringLiteral("recentFiles")).toStringList(); }

void MainWindow::addRecentFile(const QString& path) {
  QStringList files = recentFiles();
  const QString abs = QFileInfo(path).absoluteFilePath();
  files.removeAll(abs);
  files.prepend(abs);
  while (files.size() > kMaxRecent) files.removeLast();
  QSettings().setValue(QStringLiteral("recentFiles"), files);
  rebuildRecentMenu();
}

void MainWindow::rebuildRecentMenu() {
  recentMenu_->clear();
  const QStringList files = recentFiles();
  for (const QString& f : files) {
    QMenu* sub = recentMenu_->addMenu(QFileInfo(f).fileName());
    sub->setToolTip(f);
    sub->addAction(tr("Open as model A"), this, [this, f] { openModel(0, f); });
    sub->addAction(tr("Open as model B"), this, [this, f] { openModel(1, f); });
  }
  recentMenu_->setEnabled(!files.isEmpty());
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event) {
  if (event->mimeData()->hasUrls()) event->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* event) {
  QStringList paths;
  for (const QUrl& url : event->mimeData()->urls())
    if (url.isLocalFile()) paths << url.toLocalFile();
  if (paths.isEmpty()) return;
  event->acceptProposedAction();
  if (paths.size() >= 2) {
    openModels(paths);
    return;
  }
  // One file: the half of the window it was dropped on picks the slot.
  const bool right = event->position().x() > width() / 2.0;
  openModel(right ? 1 : 0, paths.front());
}

} // namespace spheremorph::ui

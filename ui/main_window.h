#pragma once
// The main window: menus and toolbar, the viewer, model cards, progress and cancel.
#include "ui/pipeline_results.h"
#include "ui/scene_builder.h"
#include "ui/views.h"

#include <QMainWindow>
#include <map>

class QActionGroup;
class QLabel;
class QMenu;
class QProgressBar;
class QToolButton;

namespace spheremorph::ui {

class MeshViewer;
class MorphBar;
class ModelPanel;
class PipelineController;

// Spheremorph's top-level window.
class MainWindow : public QMainWindow {
  Q_OBJECT
public:
  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  // Loads `path` into slot 0 (A) or 1 (B) in the background.
  void openModel(int slot, const QString& path);
  // Loads up to two files: the first into A, the second into B.
  void openModels(const QStringList& paths);
  // Shows `view` from now on (drawn once its inputs exist); the window stops choosing for the user.
  void setView(View view);
  [[nodiscard]] View currentView() const { return view_; }
  // Writes the viewer's current image to `path` (PNG by extension); false on failure.
  bool saveScreenshot(const QString& path);
  // No message boxes (tests, --screenshot): errors go to the panels and the status bar only.
  void setQuiet(bool quiet) { quiet_ = quiet; }

  [[nodiscard]] MeshViewer* viewer() const { return viewer_; }
  [[nodiscard]] PipelineController* controller() const { return controller_; }
  [[nodiscard]] ModelPanel* modelPanel(int slot) const { return panels_[slot & 1]; }
  [[nodiscard]] MorphBar* morphBar() const { return morphBar_; }
  // Highlights feature pair `index` (-1: none) in the feature view.
  void setSelectedPair(int index);
  // The controller's present results, as the scene builder takes them.
  [[nodiscard]] SceneInputs sceneInputs() const;
  // Recently opened files, newest first.
  [[nodiscard]] QStringList recentFiles() const;

signals:
  // The scene of the current view was rebuilt (tests wait on it).
  void sceneChanged();

protected:
  void dragEnterEvent(QDragEnterEvent* event) override;
  void dropEvent(QDropEvent* event) override;
  void closeEvent(QCloseEvent* event) override;

private:
  void createActions();
  void createDocks();
  void createMorphBar();
  void onResultsChanged(Stage stage);
  void createStatusBar();
  void chooseFile(int slot);
  void chooseScreenshotFile();
  void addRecentFile(const QString& path);
  void rebuildRecentMenu();
  void applyView(View view);
  void rebuildScene();
  void updateViewActions();
  void onModelChanged(int slot);
  void onStageFailed(const QString& stage, const QString& message);
  void showError(const QString& title, const QString& message);

  PipelineController* controller_;
  MeshViewer* viewer_;
  ModelPanel* panels_[2];
  QActionGroup* viewGroup_ = nullptr;
  std::map<View, QAction*> viewActions_;
  QMenu* recentMenu_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QLabel* stageLabel_ = nullptr;
  QToolButton* cancelButton_ = nullptr;
  MorphBar* morphBar_ = nullptr;
  int selectedPair_ = -1;
  bool viewChangedSinceBuild_ = true;
  View view_ = View::SideBySide;
  bool userChoseView_ = false;
  bool quiet_ = false;
  QString pendingLoad_[2];  // paths being loaded, for error messages
};

} // namespace spheremorph::ui

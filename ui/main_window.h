#pragma once
// The main window: menus and toolbar, the viewer, model cards, progress and cancel.
#include "core/io/project_file.h"
#include "ui/frame_exporter.h"
#include "ui/pipeline_results.h"
#include "ui/scene_builder.h"
#include "ui/views.h"

#include <QElapsedTimer>
#include <QMainWindow>
#include <map>
#include <optional>

class QActionGroup;
class QLabel;
class QMenu;
class QProgressBar;
class QToolButton;
class QUndoStack;

namespace spheremorph::ui {

class MeshViewer;
class MorphBar;
class ModelPanel;
class OptionsPanel;
class PairDragTool;
class PairPanel;
class PairTableModel;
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

  // Feature pairs: the table's model, the dock, the undo stack every pair edit goes through.
  [[nodiscard]] PairTableModel* pairModel() const { return pairModel_; }
  [[nodiscard]] PairPanel* pairPanel() const { return pairPanel_; }
  [[nodiscard]] PairDragTool* pairTool() const { return pairTool_; }
  [[nodiscard]] QUndoStack* undoStack() const { return undo_; }
  [[nodiscard]] OptionsPanel* optionsPanel() const { return optionsPanel_; }
  // Replaces the feature pairs by `pairs` as one undoable edit named `description`.
  void editPairs(const core::FeaturePairs& pairs, const QString& description);

  // Replaces the pairs by those of one CSV file, or of the landmark files of A and B (two paths),
  // as one undoable edit; false (and an error shown) when they cannot be read.
  bool importPairsFrom(const QStringList& files);
  // Writes the present pairs as CSV (atomically); false (and an error shown) on failure.
  bool exportPairsTo(const QString& path);

  // Writes the project (models, options, pairs, view) to `path` atomically; false (and an error
  // shown) on failure.
  bool saveProject(const QString& path);
  // Opens a project: loads both models, restores the options, the pairs and the view. False
  // (and an error shown) when the file cannot be read; the present models then stay.
  bool openProject(const QString& path);
  // Writes what `request` asks for; exportFinished() follows. False when nothing can start
  // (no morph yet, or an export is running).
  bool exportMorph(const ExportRequest& request);

signals:
  // The scene of the current view was rebuilt (tests wait on it).
  void sceneChanged();
  // An export started by exportMorph() ended; ok when everything asked for was written.
  void exportFinished(bool ok, const QString& message);

protected:
  void dragEnterEvent(QDragEnterEvent* event) override;
  void dropEvent(QDropEvent* event) override;
  void closeEvent(QCloseEvent* event) override;

private:
  void createActions();
  // The View menu (one action per view, fit, reset, frame steps); returns the fit and reset actions.
  void createViewMenu(QAction*& fit, QAction*& reset);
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
  // Pair editing (main_window_pairs.cpp).
  void createPairDock();
  void refreshPairs();
  void onPairEndMoved(int pair, int side, int vertex);
  void addPair();
  void deletePairs(const QList<int>& rows);
  void importPairs();
  void exportPairs();
  [[nodiscard]] core::FeaturePairs currentPairs() const;
  // Options, projects and export (main_window_project.cpp).
  void createOptionsDock();
  void onOptionsChanged(const PipelineOptions& options);
  void chooseProjectToOpen();
  void chooseProjectToSave(bool askPath);
  void chooseExport();
  void applyPendingProject();
  void cancelWork();
  void finishExportPart(bool ok, const QString& message);

  PipelineController* controller_;
  MeshViewer* viewer_;
  ModelPanel* panels_[2];
  QActionGroup* viewGroup_ = nullptr;
  std::map<View, QAction*> viewActions_;
  QMenu* recentMenu_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QElapsedTimer progressClock_;  // throttles progress-bar repaints
  QLabel* stageLabel_ = nullptr;
  QToolButton* cancelButton_ = nullptr;
  MorphBar* morphBar_ = nullptr;
  int selectedPair_ = -1;
  bool viewChangedSinceBuild_ = true;
  View view_ = View::SideBySide;
  bool userChoseView_ = false;
  bool quiet_ = false;
  QString pendingLoad_[2];  // paths being loaded, for error messages
  PairTableModel* pairModel_ = nullptr;
  PairPanel* pairPanel_ = nullptr;
  PairDragTool* pairTool_ = nullptr;
  QUndoStack* undo_ = nullptr;
  std::optional<core::FeaturePairs> previewPairs_;  // a pair being dragged, not yet committed
  OptionsPanel* optionsPanel_ = nullptr;
  QString projectPath_;
  std::optional<core::ProjectFile> pendingProject_;  // applied once its models are loaded
  QString pendingProjectPaths_[2];
  bool pendingCamera_ = false;
  std::string projectView_;
  core::ProjectCamera projectCamera_;
  int exportParts_ = 0;  // parts of the running export still writing
  bool exportOk_ = true;
  QStringList exportMessages_;
};

} // namespace spheremorph::ui

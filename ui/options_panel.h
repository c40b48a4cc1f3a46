#pragma once
// The side panel of pipeline parameters (initial map, the two epsilons, automatic features, map,
// in-betweens, merged-mesh bound, frame count) and the interface language; remembered with QSettings.
#include "ui/pipeline_results.h"

#include <QWidget>

class QComboBox;
class QDoubleSpinBox;
class QCheckBox;
class QSpinBox;
class QSettings;

namespace spheremorph::ui {

// Reads the options saved by saveOptions() (defaults for what is missing or malformed).
PipelineOptions loadOptions(const QSettings& settings);
// Saves the options under "options/".
void saveOptions(QSettings& settings, const PipelineOptions& options);

// Edits PipelineOptions; every change is emitted at once.
class OptionsPanel : public QWidget {
  Q_OBJECT
public:
  explicit OptionsPanel(QWidget* parent = nullptr);
  // Shows `options` without emitting optionsChanged.
  void setOptions(const PipelineOptions& options);
  [[nodiscard]] PipelineOptions options() const;
  // Shows the chosen interface language ("" = system).
  void setLanguage(const QString& language);

signals:
  void optionsChanged(const PipelineOptions& options);
  // The user picked an interface language ("" = follow the system); applies at the next start.
  void languageChanged(const QString& language);

private:
  void createWidgets();   // the editors, with their ranges and tool tips
  void layOut();          // the form they sit in
  void connectWidgets();  // edits -> optionsChanged (and the editors one setting enables)
  void emitChanged();
  // Automatic pairs need the features, their method needs automatic pairs.
  void enablePairWidgets();
  QComboBox* init_;
  QCheckBox* autoEpsilon_;
  QDoubleSpinBox* epsilon_;
  QDoubleSpinBox* featureEpsilon_;
  QCheckBox* features_;
  QCheckBox* autoPairs_;
  QComboBox* pairMethod_;  // extremities or the thesis's feature points
  QComboBox* path_;
  QComboBox* map_;  // low-distortion or thesis
  QCheckBox* relaxOverlay_;  // relax the overlay's vertices within their hosts
  QCheckBox* sameMeshByIndex_;  // two models with the same faces: vertex i to vertex i
  QDoubleSpinBox* maxError_;  // the compact merged mesh's bound, in % of the diagonal (0: exact)
  QSpinBox* frames_;
  QComboBox* language_;
  bool updating_ = false;
};

} // namespace spheremorph::ui

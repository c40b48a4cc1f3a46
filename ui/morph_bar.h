#pragma once
// The morph controls: a slider for t, play/pause, the checker-texture switch.
#include <QWidget>

class QSlider;
class QLabel;
class QToolButton;
class QCheckBox;
class QTimer;

namespace spheremorph::ui {

// Scrubs and plays the morph parameter t in [0, 1].
class MorphBar : public QWidget {
  Q_OBJECT
public:
  explicit MorphBar(QWidget* parent = nullptr);
  [[nodiscard]] double t() const;
  // Sets t (clamped); emits tChanged when it changes.
  void setT(double t);
  // Moves t by `frames` frame steps (the ←/→ keys).
  void step(int frames);
  // Frames per sweep, for stepping and playback.
  void setFrameCount(int frames);
  [[nodiscard]] bool isPlaying() const;
  void setPlaying(bool on);
  [[nodiscard]] QSlider* slider() const { return slider_; }
  [[nodiscard]] QCheckBox* checker() const { return checker_; }

signals:
  void tChanged(double t);
  void checkerToggled(bool on);

private:
  QSlider* slider_;
  QLabel* label_;
  QToolButton* play_;
  QCheckBox* checker_;
  QTimer* timer_;
  int frames_ = 30;
  int direction_ = 1;
};

} // namespace spheremorph::ui

#include "ui/morph_bar.h"

#include <QCheckBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QSlider>
#include <QTimer>
#include <QToolButton>
#include <algorithm>

namespace spheremorph::ui {

namespace {
constexpr int kSteps = 1000;  // slider resolution
}

MorphBar::MorphBar(QWidget* parent) : QWidget(parent) {
  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(6, 2, 6, 2);
  play_ = new QToolButton;
  play_->setObjectName(QStringLiteral("play"));
  play_->setCheckable(true);
  play_->setText(tr("Play"));
  play_->setToolTip(tr("Play the morph back and forth"));
  layout->addWidget(new QLabel(tr("A")));
  slider_ = new QSlider(Qt::Horizontal);
  slider_->setObjectName(QStringLiteral("morphSlider"));
  slider_->setRange(0, kSteps);
  slider_->setFocusPolicy(Qt::NoFocus);  // ←/→ belong to the window's frame steps
  layout->addWidget(slider_, 1);
  layout->addWidget(new QLabel(tr("B")));
  label_ = new QLabel(QStringLiteral("t = 0.000"));
  label_->setMinimumWidth(80);
  layout->addWidget(label_);
  layout->addWidget(play_);
  checker_ = new QCheckBox(tr("Checker through the sphere maps"));
  checker_->setObjectName(QStringLiteral("checker"));
  layout->addWidget(checker_);
  timer_ = new QTimer(this);
  timer_->setInterval(33);
  connect(slider_, &QSlider::valueChanged, this, [this](int v) {
    label_->setText(QStringLiteral("t = %1").arg(v / double(kSteps), 0, 'f', 3));
    emit tChanged(v / double(kSteps));
  });
  connect(play_, &QToolButton::toggled, this, &MorphBar::setPlaying);
  connect(checker_, &QCheckBox::toggled, this, &MorphBar::checkerToggled);
  connect(timer_, &QTimer::timeout, this, [this] {
    // Ping-pong through one sweep of frames_ frames, about 2 s at 30 frames.
    const int stepSize = std::max(1, kSteps / std::max(1, 2 * frames_));
    int v = slider_->value() + direction_ * stepSize;
    if (v >= kSteps || v <= 0) {
      direction_ = -direction_;
      v = std::clamp(v, 0, kSteps);
    }
    slider_->setValue(v);
  });
}

double MorphBar::t() const { return slider_->value() / double(kSteps); }

void MorphBar::setT(double t) { slider_->setValue(static_cast<int>(std::lround(std::clamp(t, 0.0, 1.0) * kSteps))); }

void MorphBar::step(int frames) { setT(t() + frames / double(std::max(1, frames_ - 1))); }

void MorphBar::setFrameCount(int frames) { frames_ = std::max(2, frames); }

bool MorphBar::isPlaying() const { return timer_->isActive(); }

void MorphBar::setPlaying(bool on) {
  if (on == timer_->isActive()) return;
  if (on)
    timer_->start();
  else
    timer_->stop();
  play_->setChecked(on);
  play_->setText(on ? tr("Pause") : tr("Play"));
}

} // namespace spheremorph::ui

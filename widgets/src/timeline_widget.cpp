#include "famc/widgets/timeline_widget.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSlider>
#include <QStyle>
#include <algorithm>
#include <cmath>

namespace famc::widgets {

TimelineWidget::TimelineWidget(QWidget* parent) : QWidget(parent) {
  play_button_ = new QPushButton(this);
  play_button_->setFocusPolicy(Qt::NoFocus);
  play_button_->setToolTip(tr("Play / pause (Space)"));
  slider_ = new QSlider(Qt::Horizontal, this);
  slider_->setFocusPolicy(Qt::NoFocus);
  slider_->setMinimum(0);
  frame_label_ = new QLabel(this);
  frame_label_->setMinimumWidth(
      frame_label_->fontMetrics().horizontalAdvance("Frame 00000 / 00000"));

  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(6, 2, 6, 2);
  layout->addWidget(play_button_);
  layout->addWidget(slider_, 1);
  layout->addWidget(frame_label_);

  timer_.setTimerType(Qt::PreciseTimer);
  connect(&timer_, &QTimer::timeout, this, &TimelineWidget::stepForward);
  connect(play_button_, &QPushButton::clicked, this, &TimelineWidget::togglePlay);
  connect(slider_, &QSlider::valueChanged, this, &TimelineWidget::setFrame);
  setFrameCount(0, 0);
}

void TimelineWidget::setFrameCount(int frame_count, double frames_per_second) {
  timer_.stop();
  frame_count_ = std::max(0, frame_count);
  const double rate = frames_per_second > 0 ? frames_per_second : 25.0;
  timer_.setInterval(std::max(1, static_cast<int>(std::lround(1000.0 / rate))));
  frame_ = 0;
  {
    const QSignalBlocker block(slider_);
    slider_->setMaximum(std::max(0, frame_count_ - 1));
    slider_->setValue(0);
  }
  UpdateControls();
}

void TimelineWidget::setFrame(int frame) {
  const int clamped = frame_count_ == 0 ? 0 : std::clamp(frame, 0, frame_count_ - 1);
  if (clamped == frame_) {
    UpdateControls();
    return;
  }
  frame_ = clamped;
  UpdateControls();
  emit frameChanged(frame_);
}

void TimelineWidget::play() {
  if (frame_count_ > 1) timer_.start();
  UpdateControls();
}

void TimelineWidget::pause() {
  timer_.stop();
  UpdateControls();
}

void TimelineWidget::togglePlay() { isPlaying() ? pause() : play(); }

void TimelineWidget::stepForward() {
  if (frame_count_ > 0) setFrame((frame_ + 1) % frame_count_);
}

void TimelineWidget::stepBackward() {
  if (frame_count_ > 0) setFrame((frame_ + frame_count_ - 1) % frame_count_);
}

void TimelineWidget::UpdateControls() {
  {
    const QSignalBlocker block(slider_);
    slider_->setValue(frame_);
  }
  slider_->setEnabled(frame_count_ > 1);
  play_button_->setEnabled(frame_count_ > 1);
  play_button_->setIcon(
      style()->standardIcon(isPlaying() ? QStyle::SP_MediaPause : QStyle::SP_MediaPlay));
  play_button_->setText(isPlaying() ? tr("Pause") : tr("Play"));
  frame_label_->setText(frame_count_ == 0 ? tr("No frames")
                                          : tr("Frame %1 / %2").arg(frame_ + 1).arg(frame_count_));
}

}  // namespace famc::widgets

#include "famc/widgets/timeline_widget.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QKeyEvent>
#include <QLabel>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSlider>
#include <QStyle>
#include <QStyleOptionSlider>
#include <QToolButton>
#include <algorithm>
#include <array>
#include <cmath>

#include "famc/widgets/core/inspection_session.h"
#include "famc/widgets/error_curve_strip.h"

namespace famc::widgets {

namespace {
constexpr std::array<double, 5> kSpeedChoices = {0.25, 0.5, 1.0, 2.0, 4.0};
constexpr double kMinFramesPerSecond = 0.1;
constexpr double kMaxFramesPerSecond = 1000.0;

QString SpeedText(double factor) { return QStringLiteral("%1x").arg(factor, 0, 'g', 3); }

QToolButton* TransportButton(QStyle::StandardPixmap icon, const QString& tip, QWidget* parent) {
  auto* button = new QToolButton(parent);
  button->setIcon(parent->style()->standardIcon(icon));
  button->setToolTip(tip);
  button->setFocusPolicy(Qt::NoFocus);
  button->setAutoRaise(true);
  return button;
}
}  // namespace

TimelineWidget::TimelineWidget(QWidget* parent) : QWidget(parent) {
  setFocusPolicy(Qt::StrongFocus);
  first_button_ = TransportButton(QStyle::SP_MediaSkipBackward, tr("First frame (Home)"), this);
  last_button_ = TransportButton(QStyle::SP_MediaSkipForward, tr("Last frame (End)"), this);
  play_button_ = new QPushButton(this);
  play_button_->setFocusPolicy(Qt::NoFocus);
  play_button_->setToolTip(tr("Play / pause (Space)"));
  slider_ = new QSlider(Qt::Horizontal, this);
  slider_->setFocusPolicy(Qt::NoFocus);
  slider_->setMinimum(0);
  slider_->installEventFilter(this);
  frame_label_ = new QLabel(this);
  frame_label_->setMinimumWidth(
      frame_label_->fontMetrics().horizontalAdvance("Frame 00000 / 00000"));

  mode_box_ = new QComboBox(this);
  mode_box_->setFocusPolicy(Qt::ClickFocus);
  mode_box_->setToolTip(tr("What playback does at the last frame"));
  mode_box_->addItem(tr("Once"), static_cast<int>(PlaybackMode::kOnce));
  mode_box_->addItem(tr("Loop"), static_cast<int>(PlaybackMode::kLoop));
  mode_box_->addItem(tr("Ping-pong"), static_cast<int>(PlaybackMode::kPingPong));
  speed_box_ = new QComboBox(this);
  speed_box_->setFocusPolicy(Qt::ClickFocus);
  speed_box_->setToolTip(tr("Playback speed"));
  for (double factor : kSpeedChoices) speed_box_->addItem(SpeedText(factor), factor);
  fps_box_ = new QDoubleSpinBox(this);
  fps_box_->setFocusPolicy(Qt::ClickFocus);
  fps_box_->setRange(kMinFramesPerSecond, kMaxFramesPerSecond);
  fps_box_->setDecimals(2);
  fps_box_->setSuffix(tr(" fps"));
  fps_box_->setKeyboardTracking(false);
  fps_box_->setToolTip(tr("Frame rate; editing it overrides the animation's rate"));
  rate_label_ = new QLabel(this);
  rate_label_->setMinimumWidth(rate_label_->fontMetrics().horizontalAdvance("= 0000.0 fps"));

  curve_strip_ = new ErrorCurveStrip(this);
  curve_strip_->installEventFilter(this);
  curve_label_ = new QLabel(this);
  curve_strip_->hide();
  curve_label_->hide();

  auto* transport = new QHBoxLayout();
  transport->setSpacing(2);
  transport->addWidget(first_button_);
  transport->addWidget(play_button_);
  transport->addWidget(last_button_);

  // The strip shares the slider's column so frame x-positions can line up with the handle.
  auto* layout = new QGridLayout(this);
  layout->setContentsMargins(6, 2, 6, 2);
  layout->setVerticalSpacing(0);
  layout->addLayout(transport, 0, 0);
  layout->addWidget(slider_, 0, 1);
  layout->addWidget(frame_label_, 0, 2);
  layout->addWidget(mode_box_, 0, 3);
  layout->addWidget(speed_box_, 0, 4);
  layout->addWidget(fps_box_, 0, 5);
  layout->addWidget(rate_label_, 0, 6);
  layout->addWidget(curve_strip_, 1, 1);
  layout->addWidget(curve_label_, 1, 2, 1, 5);
  layout->setColumnStretch(1, 1);

  timer_.setTimerType(Qt::PreciseTimer);
  connect(&timer_, &QTimer::timeout, this, &TimelineWidget::advance);
  connect(play_button_, &QPushButton::clicked, this, &TimelineWidget::togglePlay);
  connect(first_button_, &QToolButton::clicked, this, &TimelineWidget::goToFirst);
  connect(last_button_, &QToolButton::clicked, this, &TimelineWidget::goToLast);
  connect(slider_, &QSlider::valueChanged, this, &TimelineWidget::setFrame);
  connect(curve_strip_, &ErrorCurveStrip::frameSeeked, this, &TimelineWidget::setFrame);
  connect(mode_box_, &QComboBox::activated, this, [this](int index) {
    setPlaybackMode(static_cast<PlaybackMode>(mode_box_->itemData(index).toInt()));
  });
  connect(speed_box_, &QComboBox::activated, this,
          [this](int index) { setSpeed(speed_box_->itemData(index).toDouble()); });
  connect(fps_box_, &QDoubleSpinBox::valueChanged, this, &TimelineWidget::setFramesPerSecond);
  setPlaybackMode(PlaybackMode::kLoop);
  setFrameCount(0, 0);
}

void TimelineWidget::setFrameCount(int frame_count, double frames_per_second) {
  SetPlaying(false);
  frame_count_ = std::max(0, frame_count);
  animation_fps_ = std::isfinite(frames_per_second) && frames_per_second > 0
                       ? frames_per_second
                       : kDefaultFramesPerSecond;
  fps_override_ = 0.0;
  frame_ = 0;
  direction_ = 1;
  {
    const QSignalBlocker block(slider_);
    slider_->setMaximum(std::max(0, frame_count_ - 1));
    slider_->setValue(0);
  }
  setErrorCurve({}, {});
  UpdateRate();
  UpdateControls();
}

double TimelineWidget::framesPerSecond() const {
  return fps_override_ > 0 ? fps_override_ : animation_fps_;
}

bool TimelineWidget::setErrorCurve(std::vector<float> values, const QString& label) {
  if (!values.empty() && values.size() != static_cast<size_t>(frame_count_)) return false;
  const bool visible = !values.empty();
  curve_strip_->setValues(std::move(values), label);
  curve_strip_->setCurrentFrame(frame_);
  curve_strip_->setToolTip(label);
  curve_label_->setText(label);
  curve_strip_->setVisible(visible);
  curve_label_->setVisible(visible);
  AlignCurveWithSlider();
  return true;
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
  if (frame_count_ <= 1) return UpdateControls();
  if (mode_ == PlaybackMode::kOnce && frame_ == frame_count_ - 1) setFrame(0);
  SetPlaying(true);
}

void TimelineWidget::pause() { SetPlaying(false); }

void TimelineWidget::togglePlay() { isPlaying() ? pause() : play(); }

void TimelineWidget::SetPlaying(bool playing) {
  const bool was_playing = isPlaying();
  if (playing) {
    timer_.start();
  } else {
    timer_.stop();
  }
  UpdateControls();
  if (was_playing != isPlaying()) emit playingChanged(isPlaying());
}

void TimelineWidget::stepForward() {
  if (frame_count_ > 0) setFrame((frame_ + 1) % frame_count_);
}

void TimelineWidget::stepBackward() {
  if (frame_count_ > 0) setFrame((frame_ + frame_count_ - 1) % frame_count_);
}

void TimelineWidget::stepForward10() { setFrame(frame_ + 10); }
void TimelineWidget::stepBackward10() { setFrame(frame_ - 10); }
void TimelineWidget::goToFirst() { setFrame(0); }
void TimelineWidget::goToLast() { setFrame(frame_count_ - 1); }

void TimelineWidget::advance() {
  if (frame_count_ <= 1) {
    if (isPlaying()) pause();
    return;
  }
  const int last = frame_count_ - 1;
  switch (mode_) {
    case PlaybackMode::kLoop:
      setFrame(frame_ >= last ? 0 : frame_ + 1);
      break;
    case PlaybackMode::kOnce:
      if (frame_ < last) setFrame(frame_ + 1);
      if (frame_ >= last) pause();
      break;
    case PlaybackMode::kPingPong:
      if (frame_ + direction_ > last || frame_ + direction_ < 0) direction_ = -direction_;
      setFrame(frame_ + direction_);
      break;
  }
}

void TimelineWidget::setPlaybackMode(PlaybackMode mode) {
  const bool changed = mode != mode_;
  mode_ = mode;
  if (mode_ != PlaybackMode::kPingPong) direction_ = 1;
  {
    const QSignalBlocker block(mode_box_);
    mode_box_->setCurrentIndex(mode_box_->findData(static_cast<int>(mode_)));
  }
  if (changed) emit playbackModeChanged(mode_);
}

void TimelineWidget::setSpeed(double factor) {
  if (!(factor > 0) || !std::isfinite(factor)) return;
  const double clamped = std::clamp(factor, kMinSpeed, kMaxSpeed);
  const bool changed = clamped != speed_;
  speed_ = clamped;
  UpdateRate();
  if (changed) emit speedChanged(speed_);
}

void TimelineWidget::setFramesPerSecond(double frames_per_second) {
  fps_override_ = std::isfinite(frames_per_second) && frames_per_second > 0
                      ? std::clamp(frames_per_second, kMinFramesPerSecond, kMaxFramesPerSecond)
                      : 0.0;
  UpdateRate();
}

void TimelineWidget::UpdateRate() {
  const double effective = effectiveFramesPerSecond();
  timer_.setInterval(std::max(1, static_cast<int>(std::lround(1000.0 / effective))));
  {
    const QSignalBlocker block(speed_box_);
    int index = speed_box_->findData(speed_);
    if (index < 0) {
      // A factor set from code that the menu does not offer gets its own entry, kept sorted.
      index = 0;
      while (index < speed_box_->count() && speed_box_->itemData(index).toDouble() < speed_) {
        ++index;
      }
      speed_box_->insertItem(index, SpeedText(speed_), speed_);
    }
    speed_box_->setCurrentIndex(index);
  }
  {
    const QSignalBlocker block(fps_box_);
    fps_box_->setValue(framesPerSecond());
  }
  rate_label_->setText(tr("= %1 fps").arg(effective, 0, 'f', 1));
  rate_label_->setToolTip(tr("%1 fps%2 x %3 speed = %4 frames per second (%5 ms per frame)")
                              .arg(framesPerSecond(), 0, 'g', 4)
                              .arg(hasFramesPerSecondOverride() ? tr(" (override)") : QString())
                              .arg(speed_, 0, 'g', 3)
                              .arg(effective, 0, 'g', 4)
                              .arg(frameIntervalMs()));
}

void TimelineWidget::UpdateControls() {
  {
    const QSignalBlocker block(slider_);
    slider_->setValue(frame_);
  }
  curve_strip_->setCurrentFrame(frame_);
  const bool can_move = frame_count_ > 1;
  slider_->setEnabled(can_move);
  play_button_->setEnabled(can_move);
  first_button_->setEnabled(can_move);
  last_button_->setEnabled(can_move);
  play_button_->setIcon(
      style()->standardIcon(isPlaying() ? QStyle::SP_MediaPause : QStyle::SP_MediaPlay));
  play_button_->setText(isPlaying() ? tr("Pause") : tr("Play"));
  frame_label_->setText(frame_count_ == 0 ? tr("No frames")
                                          : tr("Frame %1 / %2").arg(frame_ + 1).arg(frame_count_));
}

void TimelineWidget::keyPressEvent(QKeyEvent* event) {
  if (event->modifiers() & ~Qt::KeypadModifier) return QWidget::keyPressEvent(event);
  switch (event->key()) {
    case Qt::Key_Space:
      togglePlay();
      break;
    case Qt::Key_Right:
      stepForward();
      break;
    case Qt::Key_Left:
      stepBackward();
      break;
    case Qt::Key_Up:
      stepForward10();
      break;
    case Qt::Key_Down:
      stepBackward10();
      break;
    case Qt::Key_Home:
      goToFirst();
      break;
    case Qt::Key_End:
      goToLast();
      break;
    default:
      return QWidget::keyPressEvent(event);
  }
  event->accept();
}

void TimelineWidget::resizeEvent(QResizeEvent* event) {
  QWidget::resizeEvent(event);
  AlignCurveWithSlider();
}

void TimelineWidget::showEvent(QShowEvent* event) {
  QWidget::showEvent(event);
  AlignCurveWithSlider();
}

bool TimelineWidget::eventFilter(QObject* watched, QEvent* event) {
  if ((watched == slider_ || watched == curve_strip_) &&
      (event->type() == QEvent::Resize || event->type() == QEvent::Move)) {
    AlignCurveWithSlider();
  }
  return QWidget::eventFilter(watched, event);
}

// Frame 0 and the last frame sit under the centre of the slider's handle at its two ends.
void TimelineWidget::AlignCurveWithSlider() {
  QStyleOptionSlider option;
  option.initFrom(slider_);
  option.orientation = Qt::Horizontal;
  option.minimum = 0;
  option.maximum = std::max(1, slider_->maximum());
  option.subControls = QStyle::SC_SliderGroove | QStyle::SC_SliderHandle;
  option.sliderPosition = option.minimum;
  option.sliderValue = option.minimum;
  const QRect first = slider_->style()->subControlRect(QStyle::CC_Slider, &option,
                                                       QStyle::SC_SliderHandle, slider_);
  option.sliderPosition = option.maximum;
  option.sliderValue = option.maximum;
  const QRect last = slider_->style()->subControlRect(QStyle::CC_Slider, &option,
                                                      QStyle::SC_SliderHandle, slider_);
  const int offset = slider_->x() - curve_strip_->x();
  const int left = offset + first.center().x();
  const int right = curve_strip_->width() - 1 - (offset + last.center().x());
  curve_strip_->setHorizontalInsets(left, right);
}

void TimelineWidget::setSession(InspectionSession* session) {
  auto show_original = [this, session] {
    const auto& original = session->original();
    setFrameCount(original ? original->frame_count : 0, original ? original->frame_rate : 0.0);
    setFrame(session->frame());
  };
  auto show_curve = [this, session] {
    const auto& outcome = session->outcome();
    const std::vector<double> curve =
        outcome ? PerFrameRmsDisplacement(outcome->maps) : std::vector<double>();
    (void)setErrorCurve(std::vector<float>(curve.begin(), curve.end()),
                        curve.empty() ? QString() : tr("RMS displacement / diagonal"));
  };
  connect(session, &InspectionSession::originalChanged, this, show_original);
  connect(session, &InspectionSession::outcomeChanged, this, show_curve);
  connect(session, &InspectionSession::frameChanged, this, &TimelineWidget::setFrame);
  connect(this, &TimelineWidget::frameChanged, session, &InspectionSession::setFrame);
  show_original();
  show_curve();
}

}  // namespace famc::widgets

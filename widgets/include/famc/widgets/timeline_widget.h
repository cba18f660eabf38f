// famc/widgets/timeline_widget.h: the inspector's timeline: frame slider, transport buttons,
// "Frame i / N" label, play mode, speed and frame-rate controls, and an optional per-frame error
// curve (ErrorCurveStrip) under the slider that also seeks.
//
// Playback is a QTimer ticking every frameIntervalMs() = round(1000 / (fps * speed)) ms, at least
// 1 ms; fps is the animation's rate (25 when unknown) unless overridden. Each tick calls advance(),
// which follows the PlaybackMode. Frames are 0-based in the API and 1-based in the label.
// When the timeline itself has keyboard focus it handles Space (play/pause), Left/Right (one
// frame, wrapping), Up/Down (+10 / -10 frames, clamped) and Home/End (first / last frame).
// Following an InspectionSession (setSession) the timeline and the session share one frame, a new
// original sets the frame count and rate, and each outcome's per-frame RMS displacement is the
// error curve. Owns its child widgets. GUI thread only.
#pragma once

#include <QString>
#include <QTimer>
#include <QWidget>
#include <vector>

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QSlider;
class QToolButton;

namespace famc::widgets {

class ErrorCurveStrip;
class InspectionSession;

// What playback does at the ends of the animation.
enum class PlaybackMode {
  kOnce,      // plays to the last frame, then stops (play() from the last frame restarts at 0)
  kLoop,      // wraps from the last frame to frame 0
  kPingPong,  // reverses at both ends: 0, 1, .., N-1, N-2, .., 0, 1, ..
};

class TimelineWidget : public QWidget {
  Q_OBJECT

 public:
  static constexpr double kMinSpeed = 0.05;
  static constexpr double kMaxSpeed = 16.0;
  static constexpr double kDefaultFramesPerSecond = 25.0;

  explicit TimelineWidget(QWidget* parent = nullptr);

  // Sets the number of frames (>= 0) and the animation's rate in frames per second (<= 0: 25).
  // Resets to frame 0, stops playback, clears any fps override and the error curve. Keeps the
  // playback mode and speed.
  void setFrameCount(int frame_count, double frames_per_second);
  int frameCount() const { return frame_count_; }
  int frame() const { return frame_; }
  bool isPlaying() const { return timer_.isActive(); }
  // Milliseconds between frames during playback: round(1000 / effectiveFramesPerSecond()), >= 1.
  int frameIntervalMs() const { return timer_.interval(); }

  PlaybackMode playbackMode() const { return mode_; }
  // Playback speed factor in [kMinSpeed, kMaxSpeed]; 1 is real time.
  double speed() const { return speed_; }
  // The base rate: the fps override when set, else the animation's rate.
  double framesPerSecond() const;
  bool hasFramesPerSecondOverride() const { return fps_override_ > 0; }
  // framesPerSecond() * speed(): frames shown per second while playing.
  double effectiveFramesPerSecond() const { return framesPerSecond() * speed_; }
  // +1 or -1: the direction the next ping-pong tick moves (always +1 in the other modes).
  int playbackDirection() const { return direction_; }

  // Shows `values` (one per frame, e.g. per-frame KG error) under the slider, `label` naming the
  // quantity. Empty clears and hides the curve (returns true). Returns false and changes nothing
  // when values.size() != frameCount().
  bool setErrorCurve(std::vector<float> values, const QString& label);
  // Follows `session` (not owned; must outlive the timeline) and drives its frame. Call once.
  void setSession(InspectionSession* session);

  QSlider* slider() const { return slider_; }
  QPushButton* playButton() const { return play_button_; }
  QLabel* frameLabel() const { return frame_label_; }
  QComboBox* playbackModeBox() const { return mode_box_; }
  QComboBox* speedBox() const { return speed_box_; }
  QDoubleSpinBox* framesPerSecondBox() const { return fps_box_; }
  // Shows effectiveFramesPerSecond(); its tooltip explains fps x speed.
  QLabel* effectiveRateLabel() const { return rate_label_; }
  ErrorCurveStrip* errorCurveStrip() const { return curve_strip_; }
  QLabel* errorCurveLabel() const { return curve_label_; }

 public slots:
  // Clamped to [0, frameCount() - 1]; emits frameChanged when the frame changes.
  void setFrame(int frame);
  void play();
  void pause();
  void togglePlay();
  void stepForward();     // wraps to 0 after the last frame
  void stepBackward();    // wraps to the last frame before 0
  void stepForward10();   // +10 frames, clamped at the last frame
  void stepBackward10();  // -10 frames, clamped at frame 0
  void goToFirst();
  void goToLast();
  // One playback tick (what the timer calls): moves one frame as playbackMode() says; in kOnce
  // it pauses on reaching the last frame. Does nothing with fewer than two frames.
  void advance();
  void setPlaybackMode(PlaybackMode mode);
  // Positive factors are clamped to [kMinSpeed, kMaxSpeed]; others are ignored.
  void setSpeed(double factor);
  // Overrides the animation's rate (clamped to [0.1, 1000]); <= 0 restores the animation's rate.
  void setFramesPerSecond(double frames_per_second);

 signals:
  void frameChanged(int frame);
  void playingChanged(bool playing);
  void playbackModeChanged(famc::widgets::PlaybackMode mode);
  void speedChanged(double factor);

 protected:
  void keyPressEvent(QKeyEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;
  void showEvent(QShowEvent* event) override;
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  void UpdateControls();
  void UpdateRate();
  void SetPlaying(bool playing);
  void AlignCurveWithSlider();

  int frame_count_ = 0;
  int frame_ = 0;
  int direction_ = 1;
  PlaybackMode mode_ = PlaybackMode::kLoop;
  double speed_ = 1.0;
  double animation_fps_ = kDefaultFramesPerSecond;
  double fps_override_ = 0.0;  // 0: none
  QTimer timer_;
  QSlider* slider_;
  QPushButton* play_button_;
  QToolButton* first_button_;
  QToolButton* last_button_;
  QLabel* frame_label_;
  QComboBox* mode_box_;
  QComboBox* speed_box_;
  QDoubleSpinBox* fps_box_;
  QLabel* rate_label_;
  ErrorCurveStrip* curve_strip_;
  QLabel* curve_label_;
};

}  // namespace famc::widgets

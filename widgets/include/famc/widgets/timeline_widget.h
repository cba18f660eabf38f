// famc/widgets/timeline_widget.h: frame slider, play/pause button and "Frame i / N" label.
//
// Playback is a QTimer at the animation's frame rate (25 fps when unknown) that loops at the
// end. Frames are 0-based in the API and 1-based in the label. GUI thread only.
#pragma once

#include <QTimer>
#include <QWidget>

class QLabel;
class QPushButton;
class QSlider;

namespace famc::widgets {

class TimelineWidget : public QWidget {
  Q_OBJECT

 public:
  explicit TimelineWidget(QWidget* parent = nullptr);

  // Sets the number of frames (>= 0) and the playback rate in frames per second (<= 0: 25).
  // Resets to frame 0 and stops playback.
  void setFrameCount(int frame_count, double frames_per_second);
  int frameCount() const { return frame_count_; }
  int frame() const { return frame_; }
  bool isPlaying() const { return timer_.isActive(); }
  // Milliseconds between frames during playback.
  int frameIntervalMs() const { return timer_.interval(); }

  QSlider* slider() const { return slider_; }
  QPushButton* playButton() const { return play_button_; }
  QLabel* frameLabel() const { return frame_label_; }

 public slots:
  // Clamped to [0, frameCount() - 1]; emits frameChanged when the frame changes.
  void setFrame(int frame);
  void play();
  void pause();
  void togglePlay();
  void stepForward();   // wraps to 0 after the last frame
  void stepBackward();  // wraps to the last frame before 0

 signals:
  void frameChanged(int frame);

 private:
  void UpdateControls();

  int frame_count_ = 0;
  int frame_ = 0;
  QTimer timer_;
  QSlider* slider_;
  QPushButton* play_button_;
  QLabel* frame_label_;
};

}  // namespace famc::widgets

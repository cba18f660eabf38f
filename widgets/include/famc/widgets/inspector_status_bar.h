// famc/widgets/inspector_status_bar.h: the inspector's status bar.
//
// Left: what is shown (the session's original: vertices, triangles, frames and rate) or
// "Loading PATH..." while the AnimationOpener reads; right: the live encode's state (stage and
// progress of the EncodeController; once the session shows its result, the encode time or the
// rate control's summary; or the codec's error) with a progress bar, and the load's progress bar.
// notify() puts a one-off message (e.g. "Saved PATH") in the encode label. Progress reaches the
// bars and the stage label at most every progressIntervalMs() (QProgressBar::setValue repaints at
// once, and a window with OpenGL views composes all of itself on every repaint: on a software
// renderer, progress at the encoder's rate took as much CPU as the encoder). GUI thread only.
#pragma once

#include <QStatusBar>
#include <QString>
#include <QTimer>

class QLabel;
class QProgressBar;

namespace famc::widgets {

class AnimationOpener;
class EncodeController;
class InspectionSession;

class InspectorStatusBar : public QStatusBar {
  Q_OBJECT

 public:
  explicit InspectorStatusBar(QWidget* parent = nullptr);

  // Each follows its source (not owned; must outlive the status bar). Call each once.
  void followSession(const InspectionSession* session);
  void followLoading(const AnimationOpener* opener);
  void followEncoding(const EncodeController* controller);

  // Shows `text` in the encode label until the next encode event.
  void notify(const QString& text);

  QLabel* infoLabel() const { return info_label_; }
  // The state of the live re-encode (progress, errors).
  QLabel* encodeStatusLabel() const { return encode_status_; }
  QProgressBar* encodeProgressBar() const { return encode_progress_; }
  QProgressBar* loadProgressBar() const { return load_progress_; }
  static constexpr int progressIntervalMs() { return 250; }

 private:
  void ShowDescription();
  void ShowEncodeSummary();
  void ApplyPendingProgress();

  // The latest progress not yet shown (-1: none), applied by progress_timer_.
  struct PendingProgress {
    int encode_percent = -1;
    QString encode_stage;
    int load_percent = -1;
  };

  const InspectionSession* session_ = nullptr;
  const EncodeController* controller_ = nullptr;
  QLabel* info_label_;
  QLabel* encode_status_;
  QProgressBar* encode_progress_;
  QProgressBar* load_progress_;
  PendingProgress pending_;
  QTimer progress_timer_;
};

}  // namespace famc::widgets

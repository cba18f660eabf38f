// famc/widgets/inspector_status_bar.h: the inspector's status bar.
//
// Left: what is shown (the session's original: vertices, triangles, frames and rate) or
// "Loading PATH..." while the AnimationOpener reads; right: the live encode's state (stage and
// progress of the EncodeController; once the session shows its result, the encode time or the
// rate control's summary; or the codec's error) with a progress bar, and the load's progress bar.
// notify() puts a one-off message (e.g. "Saved PATH") in the encode label. GUI thread only.
#pragma once

#include <QStatusBar>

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

 private:
  void ShowDescription();
  void ShowEncodeSummary();

  const InspectionSession* session_ = nullptr;
  const EncodeController* controller_ = nullptr;
  QLabel* info_label_;
  QLabel* encode_status_;
  QProgressBar* encode_progress_;
  QProgressBar* load_progress_;
};

}  // namespace famc::widgets

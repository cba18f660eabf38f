#include "famc/widgets/inspector_status_bar.h"

#include <QLabel>
#include <QProgressBar>

#include "famc/widgets/animation_opener.h"
#include "famc/widgets/core/inspection_session.h"
#include "famc/widgets/encode_controller.h"

namespace famc::widgets {

namespace {

QString Describe(const Animation& animation) {
  return QObject::tr("%1 vertices, %2 triangles, %3 frames at %4 fps")
      .arg(animation.vertex_count)
      .arg(animation.triangles.size())
      .arg(animation.frame_count)
      .arg(animation.frame_rate, 0, 'g', 4);
}

QProgressBar* ProgressBar(const char* name, int maximum_width, QWidget* parent) {
  auto* bar = new QProgressBar(parent);
  bar->setObjectName(name);
  bar->setRange(0, 100);
  bar->setMaximumWidth(maximum_width);
  bar->setVisible(false);
  return bar;
}

}  // namespace

InspectorStatusBar::InspectorStatusBar(QWidget* parent) : QStatusBar(parent) {
  info_label_ = new QLabel(tr("Open an animation (File > Open)"), this);
  info_label_->setObjectName("infoLabel");
  encode_status_ = new QLabel(this);
  encode_status_->setObjectName("encodeStatusLabel");
  encode_status_->setMaximumWidth(420);  // a long codec error must not widen the window
  encode_progress_ = ProgressBar("encodeProgressBar", 160, this);
  encode_progress_->setFormat(tr("encode %p%"));
  load_progress_ = ProgressBar("loadProgressBar", 220, this);
  addWidget(info_label_, 1);
  addPermanentWidget(encode_status_);
  addPermanentWidget(encode_progress_);
  addPermanentWidget(load_progress_);
  progress_timer_.setSingleShot(true);
  progress_timer_.setInterval(progressIntervalMs());
  connect(&progress_timer_, &QTimer::timeout, this, &InspectorStatusBar::ApplyPendingProgress);
}

void InspectorStatusBar::ApplyPendingProgress() {
  if (pending_.encode_percent >= 0 && !encode_progress_->isHidden()) {
    encode_progress_->setValue(pending_.encode_percent);
    encode_status_->setText(tr("Encoding: %1").arg(pending_.encode_stage));
  }
  if (pending_.load_percent >= 0 && !load_progress_->isHidden())
    load_progress_->setValue(pending_.load_percent);
  pending_ = {};
}

void InspectorStatusBar::followSession(const InspectionSession* session) {
  session_ = session;
  connect(session, &InspectionSession::originalChanged, this, &InspectorStatusBar::ShowDescription);
  connect(session, &InspectionSession::outcomeChanged, this,
          &InspectorStatusBar::ShowEncodeSummary);
}

void InspectorStatusBar::ShowEncodeSummary() {
  // Only for the live encoder's own results (the session may be given other outcomes).
  const auto& outcome = session_->outcome();
  if (outcome == nullptr || controller_ == nullptr || outcome != controller_->lastResult()) return;
  if (outcome->target_bpfv > 0) {
    encode_status_->setText(tr("Rate control: %1 candidates in %2 s (target %3 bpfv)")
                                .arg(outcome->rate_candidates)
                                .arg(outcome->stats.seconds, 0, 'f', 1)
                                .arg(outcome->target_bpfv, 0, 'f', 2));
  } else if (outcome->target.kind != EncodeTarget::Kind::kNone) {
    const bool kg = outcome->target.kind == EncodeTarget::Kind::kKg;
    encode_status_->setText(tr("Quality control: %1 candidates (target %2 %3)")
                                .arg(outcome->rate_candidates)
                                .arg(kg ? tr("KG") : tr("STED"))
                                .arg(outcome->target.value, 0, 'g', 4));
  } else {
    encode_status_->setText(tr("Encoded in %1 ms").arg(outcome->stats.seconds * 1000, 0, 'f', 0));
  }
}

void InspectorStatusBar::ShowDescription() {
  const auto& original = session_ ? session_->original() : nullptr;
  info_label_->setText(original ? Describe(*original) : tr("Open an animation (File > Open)"));
}

void InspectorStatusBar::followLoading(const AnimationOpener* opener) {
  connect(opener, &AnimationOpener::loadStarted, this, [this](const QString& path) {
    pending_.load_percent = -1;
    load_progress_->setValue(0);
    load_progress_->setVisible(true);
    info_label_->setText(tr("Loading %1...").arg(path));
  });
  connect(opener, &AnimationOpener::progressChanged, this, [this](int percent) {
    pending_.load_percent = percent;
    if (!progress_timer_.isActive()) progress_timer_.start();
  });
  connect(opener, &AnimationOpener::loadFinished, this, [this](bool ok) {
    load_progress_->setVisible(false);
    if (!ok) ShowDescription();  // the previous animation stays
  });
}

void InspectorStatusBar::followEncoding(const EncodeController* controller) {
  controller_ = controller;
  connect(controller, &EncodeController::encodeStarted, this, [this] {
    pending_.encode_percent = -1;
    encode_progress_->setValue(0);
    encode_progress_->setVisible(true);
    encode_status_->setText(tr("Encoding..."));
  });
  connect(controller, &EncodeController::progressChanged, this,
          [this](int percent, const QString& stage) {
            pending_.encode_percent = percent;
            pending_.encode_stage = stage;
            if (!progress_timer_.isActive()) progress_timer_.start();
          });
  connect(controller, &EncodeController::resultReady, this,
          [this] { encode_progress_->setVisible(controller_->isBusy()); });
  connect(controller, &EncodeController::encodeFailed, this,
          [this](qint64, const QString& message) {
            encode_progress_->setVisible(controller_->isBusy());
            encode_status_->setText(tr("Encode failed: %1").arg(message));
            encode_status_->setToolTip(message);
          });
}

void InspectorStatusBar::notify(const QString& text) { encode_status_->setText(text); }

}  // namespace famc::widgets

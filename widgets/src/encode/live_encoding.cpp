#include "famc/widgets/live_encoding.h"

#include "famc/widgets/core/inspection_session.h"
#include "famc/widgets/encode_controller.h"
#include "famc/widgets/encode_panel.h"

namespace famc::widgets {

LiveEncoding::LiveEncoding(InspectionSession* session, EncodePanel* panel, QObject* parent)
    : QObject(parent), session_(session), panel_(panel), controller_(new EncodeController(this)) {
  connect(session_, &InspectionSession::originalChanged, this, &LiveEncoding::OnOriginalChanged);
  connect(panel_, &EncodePanel::optionsChanged, this, [this](const EncoderOptions& options) {
    controller_->requestEncode(options, panel_->targetBpfv());
  });
  connect(controller_, &EncodeController::resultReady, this, &LiveEncoding::OnResultReady);
}

void LiveEncoding::OnOriginalChanged() {
  controller_->setOriginal(session_->original());
  controller_->requestEncode(panel_->options(), panel_->targetBpfv());
}

void LiveEncoding::OnResultReady() {
  const std::shared_ptr<const EncodeOutcome>& outcome = controller_->lastResult();
  if (outcome == nullptr) return;
  if (Status status = session_->setOutcome(outcome); !status.ok()) {
    emit outcomeRejected(QString::fromStdString(status.ToString()));
    return;
  }
  // Show the parameters the rate control chose (the controls are disabled meanwhile).
  if (outcome->target_bpfv > 0) panel_->setOptions(outcome->options);
}

}  // namespace famc::widgets

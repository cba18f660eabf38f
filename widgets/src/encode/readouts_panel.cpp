#include "famc/widgets/readouts_panel.h"

#include <QFormLayout>
#include <QLabel>

#include "famc/widgets/chunk_bar_widget.h"
#include "famc/widgets/core/inspection_session.h"

namespace famc::widgets {

namespace {
QLabel* ValueLabel(const char* name, QWidget* parent) {
  auto* label = new QLabel(parent);
  label->setObjectName(name);
  label->setTextInteractionFlags(Qt::TextSelectableByMouse);
  return label;
}
}  // namespace

ReadoutsPanel::ReadoutsPanel(QWidget* parent) : QWidget(parent) {
  auto* form = new QFormLayout(this);
  bytes_ = ValueLabel("bytesLabel", this);
  bpfv_ = ValueLabel("bpfvLabel", this);
  bpfv_no_key_ = ValueLabel("bpfvNoKeyLabel", this);
  kg_ = ValueLabel("kgLabel", this);
  sted_ = ValueLabel("stedLabel", this);
  times_ = ValueLabel("timesLabel", this);
  times_->setWordWrap(true);
  clusters_ = ValueLabel("clustersLabel", this);
  chunk_bar_ = new ChunkBarWidget(this);
  chunk_bar_->setObjectName("chunkBar");
  form->addRow(tr("Stream"), bytes_);
  form->addRow(tr("bpfv (whole file)"), bpfv_);
  form->addRow(tr("bpfv (no key frame)"), bpfv_no_key_);
  form->addRow(tr("KG"), kg_);
  form->addRow(tr("STED (s, t)"), sted_);
  form->addRow(tr("Time"), times_);
  form->addRow(tr("Clusters"), clusters_);
  form->addRow(new QLabel(tr("Bytes per chunk"), this));
  form->addRow(chunk_bar_);
  clear();
}

void ReadoutsPanel::setOutcome(const EncodeOutcome& outcome) {
  const EncodeStats& stats = outcome.stats;
  bytes_->setText(tr("%1 bytes").arg(stats.bytes));
  bpfv_->setText(QString::number(stats.bpfv, 'f', 4));
  bpfv_no_key_->setText(QString::number(stats.bpfv_no_key, 'f', 4));
  kg_->setText(tr("%1 %").arg(outcome.measures.kg, 0, 'f', 4));
  sted_->setText(tr("%1 (s %2, t %3)")
                     .arg(outcome.measures.sted, 0, 'g', 4)
                     .arg(outcome.measures.sted_s, 0, 'g', 4)
                     .arg(outcome.measures.sted_t, 0, 'g', 4));
  const QString decode = outcome.decode_seconds > 0
                             ? tr(", decode %1 ms").arg(outcome.decode_seconds * 1000, 0, 'f', 0)
                             : QString();
  times_->setText(tr("encode %1 ms%2, measures %3 ms")
                      .arg(stats.seconds * 1000, 0, 'f', 0)
                      .arg(decode)
                      .arg(outcome.measure_seconds * 1000, 0, 'f', 0));
  clusters_->setText(QString::number(stats.clusters));
  chunk_bar_->setChunkBytes(stats.chunk_bytes, stats.key_frame);
}

void ReadoutsPanel::clear() {
  for (QLabel* label : {bytes_, bpfv_, bpfv_no_key_, kg_, sted_, times_, clusters_}) {
    label->setText(QStringLiteral("–"));
  }
  chunk_bar_->setChunkBytes(ChunkBytes{});
}

void ReadoutsPanel::setSession(const InspectionSession* session) {
  auto show = [this, session] {
    if (session->outcome()) {
      setOutcome(*session->outcome());
    } else {
      clear();
    }
  };
  connect(session, &InspectionSession::outcomeChanged, this, show);
  show();
}

}  // namespace famc::widgets

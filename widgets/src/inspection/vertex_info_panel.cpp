#include "famc/widgets/vertex_info_panel.h"

#include <QFormLayout>
#include <QLabel>
#include <QPaintEvent>
#include <QPainter>
#include <QPainterPath>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

#include "famc/widgets/core/inspection_session.h"

namespace famc::widgets {

namespace {

constexpr int kCurveMargin = 6;
const QString kMissing = QStringLiteral("-");

QString FormatPosition(const float* p) {
  return QStringLiteral("(%1, %2, %3)")
      .arg(QString::number(p[0], 'f', 3), QString::number(p[1], 'f', 3),
           QString::number(p[2], 'f', 3));
}

QString FormatError(float value) {
  return std::isfinite(value) ? QString::number(value, 'g', 4) : QStringLiteral("n/a");
}

// The value of (frame, vertex) in one frame-major map, or NaN when the map lacks it.
float MapValue(const VertexErrorMaps& maps, const std::vector<float>& map, int frame, int vertex) {
  if (frame < 0 || frame >= maps.frame_count || vertex < 0 || vertex >= maps.vertex_count ||
      map.size() < static_cast<size_t>(maps.frame_count) * maps.vertex_count) {
    return std::nanf("");
  }
  return maps.At(map, frame, vertex);
}

}  // namespace

VertexErrorCurve::VertexErrorCurve(QWidget* parent) : QWidget(parent) {
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
}

QSize VertexErrorCurve::sizeHint() const { return {240, 80}; }
QSize VertexErrorCurve::minimumSizeHint() const { return {80, 60}; }

void VertexErrorCurve::setValues(std::vector<float> values) {
  values_ = std::move(values);
  update();
}

void VertexErrorCurve::setCurrentFrame(int frame) {
  current_frame_ = frame;
  update();
}

double VertexErrorCurve::frameX(int frame) const {
  const double left = kCurveMargin;
  const double width = std::max(1, this->width() - 2 * kCurveMargin);
  if (values_.size() < 2) return left + width / 2;
  return left + width * frame / static_cast<double>(values_.size() - 1);
}

void VertexErrorCurve::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  painter.fillRect(rect(), palette().base());
  const QRectF plot =
      QRectF(rect()).adjusted(kCurveMargin, kCurveMargin + 12, -kCurveMargin, -kCurveMargin);
  painter.setPen(palette().color(QPalette::Mid));
  painter.drawRect(plot);
  if (values_.empty()) return;
  float peak = 0;
  for (const float value : values_) {
    if (std::isfinite(value)) peak = std::max(peak, value);
  }
  const double scale = peak > 0 ? plot.height() / peak : 0.0;
  const auto point_of = [&](size_t f) {
    return QPointF(frameX(static_cast<int>(f)), plot.bottom() - values_[f] * scale);
  };

  QPainterPath path;
  bool drawing = false;
  for (size_t f = 0; f < values_.size(); ++f) {
    if (!std::isfinite(values_[f])) {
      drawing = false;
      continue;
    }
    if (drawing) {
      path.lineTo(point_of(f));
    } else {
      path.moveTo(point_of(f));
      drawing = true;
    }
  }
  painter.setRenderHint(QPainter::Antialiasing);
  painter.setPen(QPen(QColor(200, 40, 30), 1.5));
  painter.drawPath(path);

  const int frame = std::clamp(current_frame_, 0, static_cast<int>(values_.size()) - 1);
  const double x = frameX(frame);
  painter.setPen(QPen(palette().color(QPalette::Highlight), 1.0));
  painter.drawLine(QPointF(x, plot.top()), QPointF(x, plot.bottom()));
  if (std::isfinite(values_[static_cast<size_t>(frame)])) {
    painter.setBrush(palette().color(QPalette::Highlight));
    painter.drawEllipse(point_of(static_cast<size_t>(frame)), 3.0, 3.0);
  }
  painter.setPen(palette().color(QPalette::Text));
  painter.drawText(QRectF(plot.left(), 0, plot.width(), kCurveMargin + 12),
                   Qt::AlignLeft | Qt::AlignVCenter,
                   tr("max %1").arg(QString::number(peak, 'g', 3)));
}

VertexInfoPanel::VertexInfoPanel(QWidget* parent) : QWidget(parent) {
  auto* form = new QFormLayout;
  const std::pair<QString, const char*> rows[] = {
      {tr("Vertex"), "vertexIdValue"},
      {tr("Original"), "originalPositionValue"},
      {tr("Decoded"), "decodedPositionValue"},
      {tr("Displacement"), "displacementValue"},
      {tr("Local STED \u03c3"), "localStedValue"},
      {tr("Temporal error"), "temporalErrorValue"},
      {tr("Cluster"), "clusterValue"},
      {tr("Weight w0"), "ownWeightValue"},
  };
  for (const auto& [caption, name] : rows) {
    auto* label = new QLabel(kMissing, this);
    label->setObjectName(QString::fromLatin1(name));
    label->setTextInteractionFlags(Qt::TextSelectableByMouse);
    form->addRow(caption, label);
    labels_.push_back(label);
  }
  labels_[static_cast<size_t>(Field::kDisplacement)]->setToolTip(
      tr("|p - p\u0302| / bounding-box diagonal of the original, this frame"));
  labels_[static_cast<size_t>(Field::kTemporalError)]->setToolTip(
      tr("|t_d - t_o| / speed, this frame (0 at frame 0)"));
  curve_ = new VertexErrorCurve(this);
  curve_->setObjectName(QStringLiteral("errorCurve"));
  curve_->setToolTip(tr("Displacement error of this vertex over all frames"));
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(form);
  layout->addWidget(new QLabel(tr("Displacement over time"), this));
  layout->addWidget(curve_);
  layout->addStretch(1);
}

void VertexInfoPanel::setOutcome(std::shared_ptr<const EncodeOutcome> outcome) {
  outcome_ = std::move(outcome);
  RefreshCurve();
  Refresh();
}

void VertexInfoPanel::setOriginal(std::shared_ptr<const Animation> original) {
  original_ = std::move(original);
  RefreshCurve();
  setFrame(frame_);  // clamps to the new frame count and refreshes
}

void VertexInfoPanel::setVertex(int vertex) {
  vertex_ = vertex;
  RefreshCurve();
  Refresh();
}

void VertexInfoPanel::setFrame(int frame) {
  const int frames = original_ ? original_->frame_count : 0;
  frame_ = frames > 0 ? std::clamp(frame, 0, frames - 1) : 0;
  curve_->setCurrentFrame(frame_);
  Refresh();
}

QString VertexInfoPanel::text(Field field) const {
  return labels_.at(static_cast<size_t>(field))->text();
}

bool VertexInfoPanel::HasVertex() const {
  return original_ != nullptr && vertex_ >= 0 && vertex_ < original_->vertex_count &&
         original_->frame_count > 0;
}

void VertexInfoPanel::RefreshCurve() {
  // The cluster and its size do not change with the frame: counted here, not per frame.
  cluster_text_.clear();
  if (HasVertex() && outcome_ != nullptr &&
      static_cast<size_t>(vertex_) < outcome_->partition.size()) {
    const std::vector<int32_t>& partition = outcome_->partition;
    const int32_t cluster = partition[static_cast<size_t>(vertex_)];
    const auto size = std::count(partition.begin(), partition.end(), cluster);
    cluster_text_ = tr("%1 (%2 vertices)").arg(cluster).arg(size);
  }
  std::vector<float> values;
  if (HasVertex() && outcome_ != nullptr) {
    const VertexErrorMaps& maps = outcome_->maps;
    values.resize(static_cast<size_t>(std::max(0, maps.frame_count)));
    for (int f = 0; f < maps.frame_count; ++f) {
      values[static_cast<size_t>(f)] = MapValue(maps, maps.displacement, f, vertex_);
    }
  }
  curve_->setValues(std::move(values));
}

void VertexInfoPanel::Refresh() {
  for (QLabel* label : labels_) label->setText(kMissing);
  if (!HasVertex() || frame_ >= original_->frame_count) return;
  const auto set = [this](Field field, const QString& text) {
    labels_[static_cast<size_t>(field)]->setText(text);
  };
  set(Field::kVertexId, QString::number(vertex_));
  set(Field::kOriginalPosition, FormatPosition(original_->position(frame_, vertex_)));
  if (outcome_ == nullptr) return;

  const Animation* decoded = outcome_->decoded.get();
  if (decoded != nullptr && vertex_ < decoded->vertex_count && frame_ < decoded->frame_count &&
      decoded->positions.size() ==
          static_cast<size_t>(decoded->frame_count) * decoded->vertex_count * 3) {
    set(Field::kDecodedPosition, FormatPosition(decoded->position(frame_, vertex_)));
  }
  const VertexErrorMaps& maps = outcome_->maps;
  const float displacement = MapValue(maps, maps.displacement, frame_, vertex_);
  const float sigma = MapValue(maps, maps.local_sted, frame_, vertex_);
  const float ted = MapValue(maps, maps.temporal_ted, frame_, vertex_);
  if (!std::isnan(displacement)) set(Field::kDisplacement, FormatError(displacement));
  if (!std::isnan(sigma)) set(Field::kLocalSted, FormatError(sigma));
  if (!std::isnan(ted)) set(Field::kTemporalError, FormatError(ted));
  if (!cluster_text_.isEmpty()) set(Field::kCluster, cluster_text_);
  if (static_cast<size_t>(vertex_) < outcome_->own_weight.size()) {
    set(Field::kOwnWeight,
        QString::number(outcome_->own_weight[static_cast<size_t>(vertex_)], 'f', 3));
  }
}

void VertexInfoPanel::setSession(const InspectionSession* session) {
  auto show_all = [this, session] {
    outcome_ = session->outcome();  // before the original: both belong to the same animation
    setOriginal(session->original());
    setVertex(session->selectedVertex());
    setFrame(session->frame());
  };
  connect(session, &InspectionSession::originalChanged, this, show_all);
  connect(session, &InspectionSession::outcomeChanged, this,
          [this, session] { setOutcome(session->outcome()); });
  connect(session, &InspectionSession::frameChanged, this, &VertexInfoPanel::setFrame);
  connect(session, &InspectionSession::selectedVertexChanged, this, &VertexInfoPanel::setVertex);
  show_all();
}

}  // namespace famc::widgets

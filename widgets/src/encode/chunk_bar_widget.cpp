#include "famc/widgets/chunk_bar_widget.h"

#include <QPainter>
#include <algorithm>
#include <numeric>

namespace famc::widgets {

namespace {
constexpr int kBarHeight = 22;
constexpr int kSwatch = 10;
constexpr std::array<const char*, ChunkBarWidget::kChunkCount> kNames = {
    "header", "key frame", "partition", "virtual edges", "transforms", "weights", "residuals"};
constexpr std::array<QRgb, ChunkBarWidget::kChunkCount> kColours = {
    0x9e9e9e, 0x4e79a7, 0xf28e2b, 0xe15759, 0x76b7b2, 0x59a14f, 0xedc948};
}  // namespace

ChunkBarWidget::ChunkBarWidget(QWidget* parent) : QWidget(parent) {
  QSizePolicy policy(QSizePolicy::Expanding, QSizePolicy::Fixed);
  policy.setHeightForWidth(true);
  setSizePolicy(policy);
}

int ChunkBarWidget::LegendCellWidth() const {
  int widest = 0;
  for (int i = 0; i < kChunkCount; ++i) {
    widest = std::max(widest, fontMetrics().horizontalAdvance(chunkName(i)));
  }
  return kSwatch + 4 + widest + 10;
}

int ChunkBarWidget::LegendRowHeight() const { return fontMetrics().height() + 2; }

int ChunkBarWidget::legendColumns(int width) const {
  return std::clamp(width / LegendCellWidth(), 1, kChunkCount);
}

int ChunkBarWidget::heightForWidth(int width) const {
  const int columns = legendColumns(width);
  const int rows = (kChunkCount + columns - 1) / columns;
  return kBarHeight + 4 + rows * LegendRowHeight();
}

QString ChunkBarWidget::chunkName(int index) { return QString::fromLatin1(kNames.at(index)); }
QColor ChunkBarWidget::chunkColour(int index) { return QColor(kColours.at(index)); }

namespace {

// The key frame's order side information: the vertex and triangle parts where the chunk
// records them, and which order is the codec's.
QString KeyFrameOrderTip(const KeyFrameInfo& k) {
  if (k.vertex_order == VertexOrder::kCodec)
    return ChunkBarWidget::tr("    order: the codec's (none stored)\n");
  QString tip = ChunkBarWidget::tr("    order: %1 bytes\n").arg(k.order_bytes);
  if (k.order_vertex_bytes + k.order_triangle_bytes > 0)
    tip += ChunkBarWidget::tr("      vertex order: %1 bytes\n").arg(k.order_vertex_bytes);
  tip += k.triangle_order == TriangleOrder::kCodec
             ? ChunkBarWidget::tr("      triangle order: the codec's (none stored)\n")
             : ChunkBarWidget::tr("      triangle order: %1 bytes\n").arg(k.order_triangle_bytes);
  return tip;
}

}  // namespace

void ChunkBarWidget::setChunkBytes(const ChunkBytes& bytes, const KeyFrameInfo& key_frame) {
  values_ = {bytes.header,     bytes.key_frame, bytes.partition, bytes.virtual_edges,
             bytes.transforms, bytes.weights,   bytes.residuals};
  const uint64_t total = bytes.total();
  QString tip;
  for (int i = 0; i < kChunkCount; ++i) {
    const double share = total > 0 ? 100.0 * values_[i] / total : 0.0;
    tip += tr("%1: %2 bytes (%3 %)\n").arg(chunkName(i)).arg(values_[i]).arg(share, 0, 'f', 1);
    if (i == 1 && key_frame.draco_bytes > 0) {
      tip += tr("    Draco (connectivity + positions): %1 bytes\n").arg(key_frame.draco_bytes);
      tip += KeyFrameOrderTip(key_frame);
    }
  }
  setToolTip(tip.trimmed());
  update();
}

QRect ChunkBarWidget::BarRect() const { return QRect(0, 0, width(), kBarHeight); }

QRect ChunkBarWidget::segmentRect(int index) const {
  const uint64_t total = std::accumulate(values_.begin(), values_.end(), uint64_t{0});
  if (total == 0 || values_.at(index) == 0) return {};
  const QRect bar = BarRect();
  uint64_t before = 0;
  for (int i = 0; i < index; ++i) before += values_[i];
  const int left = bar.left() + static_cast<int>(bar.width() * before / total);
  const int right = bar.left() + static_cast<int>(bar.width() * (before + values_[index]) / total);
  return QRect(left, bar.top(), std::max(1, right - left), bar.height());
}

QSize ChunkBarWidget::sizeHint() const {
  const int width = 4 * LegendCellWidth();
  return QSize(width, heightForWidth(width));
}
QSize ChunkBarWidget::minimumSizeHint() const {
  return QSize(LegendCellWidth(), heightForWidth(LegendCellWidth()));
}

void ChunkBarWidget::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  painter.fillRect(BarRect(), palette().color(QPalette::Base));
  for (int i = 0; i < kChunkCount; ++i) {
    const QRect segment = segmentRect(i);
    if (!segment.isEmpty()) painter.fillRect(segment, chunkColour(i));
  }
  painter.setPen(palette().color(QPalette::Mid));
  painter.drawRect(BarRect().adjusted(0, 0, -1, -1));
  // Legend: swatch + name, in as many columns as fit.
  painter.setPen(palette().color(QPalette::WindowText));
  const int columns = legendColumns(width());
  const int column = width() / columns;
  const int row = LegendRowHeight();
  for (int i = 0; i < kChunkCount; ++i) {
    const int x = (i % columns) * column;
    const int y = kBarHeight + 4 + (i / columns) * row;
    painter.fillRect(QRect(x, y + (row - kSwatch) / 2, kSwatch, kSwatch), chunkColour(i));
    painter.drawText(QRect(x + kSwatch + 4, y, column - kSwatch - 4, row), Qt::AlignVCenter,
                     chunkName(i));
  }
}

}  // namespace famc::widgets

// famc/widgets/chunk_bar_widget.h: a horizontal stacked bar of a stream's bytes per chunk.
//
// One coloured segment per famc::ChunkBytes field (header, key frame, partition, virtual edges,
// transforms, weights, residuals), widths proportional to the bytes, with a legend below (as many
// columns as the widest name allows, so no name is ever cut; the height follows the width) and a
// tooltip giving each chunk's bytes and share, and the key frame's parts (Draco's connectivity +
// positions, the order side information) when given. GUI thread only.
#pragma once

#include <QColor>
#include <QString>
#include <QWidget>
#include <array>
#include <cstdint>

#include "famc/decoder.h"

namespace famc::widgets {

class ChunkBarWidget : public QWidget {
  Q_OBJECT

 public:
  static constexpr int kChunkCount = 7;
  explicit ChunkBarWidget(QWidget* parent = nullptr);

  void setChunkBytes(const ChunkBytes& bytes, const KeyFrameInfo& key_frame = {});
  const std::array<uint64_t, kChunkCount>& chunkValues() const { return values_; }
  static QString chunkName(int index);
  static QColor chunkColour(int index);
  // The bar's segment rectangle of chunk `index` in widget pixels (empty when it has no bytes).
  QRect segmentRect(int index) const;

  // Legend columns at width `width` (>= 1): every name fits its column.
  int legendColumns(int width) const;

  QSize sizeHint() const override;
  QSize minimumSizeHint() const override;
  bool hasHeightForWidth() const override { return true; }
  int heightForWidth(int width) const override;

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  QRect BarRect() const;
  int LegendCellWidth() const;
  int LegendRowHeight() const;

  std::array<uint64_t, kChunkCount> values_{};
};

}  // namespace famc::widgets

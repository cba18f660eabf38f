#include "famc/widgets/error_histogram.h"

#include <QHelpEvent>
#include <QPaintEvent>
#include <QPainter>
#include <QToolTip>
#include <algorithm>
#include <cmath>
#include <tuple>

#include "famc/widgets/core/inspection_session.h"

namespace famc::widgets {

namespace {

constexpr int kMaxBins = 1024;
constexpr int kMarginLeft = 6;
constexpr int kMarginRight = 6;
constexpr int kMarginTop = 18;
constexpr int kMarginBottom = 30;
const QColor kUnderOverflowShade(70, 70, 70);

ScalarRange UsableRange(ScalarRange range) {
  if (!std::isfinite(range.min) || !std::isfinite(range.max)) return {0, 1};
  if (!(range.min < range.max)) return {range.min, range.min + 1};
  return range;
}

QString FormatValue(double value) { return QString::number(value, 'g', 3); }

}  // namespace

ErrorHistogram::ErrorHistogram(QWidget* parent)
    : QWidget(parent), bin_counts_(kDefaultBinCount, 0) {
  setMouseTracking(true);
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Preferred);
}

QSize ErrorHistogram::sizeHint() const { return {320, 140}; }
QSize ErrorHistogram::minimumSizeHint() const { return {160, 90}; }

void ErrorHistogram::setValues(std::span<const float> values, ScalarRange range) {
  values_.assign(values.begin(), values.end());
  range_ = UsableRange(range);
  Rebin();
}

void ErrorHistogram::clear() {
  values_.clear();
  Rebin();
}

void ErrorHistogram::setBinCount(int bins) {
  bin_counts_.assign(static_cast<size_t>(std::clamp(bins, 1, kMaxBins)), 0);
  Rebin();
}

void ErrorHistogram::setReversed(bool reversed) {
  reversed_ = reversed;
  update();
}

void ErrorHistogram::setTitle(const QString& title) {
  title_ = title;
  update();
}

void ErrorHistogram::Rebin() {
  std::fill(bin_counts_.begin(), bin_counts_.end(), 0);
  underflow_ = overflow_ = ignored_ = 0;
  value_count_ = static_cast<int64_t>(values_.size());
  const int bins = binCount();
  const double scale = bins / (range_.max - range_.min);
  for (const float value : values_) {
    if (std::isnan(value)) {
      ++ignored_;
    } else if (value < range_.min) {
      ++underflow_;
    } else if (value > range_.max) {
      ++overflow_;
    } else {
      // value == max falls into the last bin.
      const int bin = static_cast<int>((value - range_.min) * scale);
      ++bin_counts_[std::clamp(bin, 0, bins - 1)];
    }
  }
  update();
}

QRect ErrorHistogram::PlotArea() const {
  return rect().adjusted(kMarginLeft, kMarginTop, -kMarginRight, -kMarginBottom);
}

// Slots: underflow, a half-slot gap, the bins, a half-slot gap, overflow.
QRect ErrorHistogram::Slot(int index) const {
  const QRect area = PlotArea();
  const int bins = binCount();
  const double unit = area.width() / (bins + 3.0);
  double left = area.left();
  if (index >= 1) left += unit * (0.5 + index);
  if (index == bins + 1) left += unit * 0.5;
  const int x0 = static_cast<int>(std::lround(left));
  const int x1 = std::max(x0 + 1, static_cast<int>(std::lround(left + unit)) - 1);
  return QRect(QPoint(x0, area.top()), QPoint(x1 - 1, area.bottom()));
}

QRect ErrorHistogram::binSlot(int bin) const {
  if (bin < 0 || bin >= binCount()) return {};
  return Slot(bin + 1);
}
QRect ErrorHistogram::underflowSlot() const { return Slot(0); }
QRect ErrorHistogram::overflowSlot() const { return Slot(binCount() + 1); }

int64_t ErrorHistogram::CountOfSlot(int index) const {
  if (index == 0) return underflow_;
  if (index == binCount() + 1) return overflow_;
  return bin_counts_[static_cast<size_t>(index - 1)];
}

QString ErrorHistogram::toolTipAt(QPoint position) const {
  const int bins = binCount();
  for (int index = 0; index <= bins + 1; ++index) {
    if (!Slot(index).contains(position)) continue;
    const int64_t count = CountOfSlot(index);
    if (index == 0) return tr("below %1: %2 values").arg(FormatValue(range_.min)).arg(count);
    if (index == bins + 1) return tr("above %1: %2 values").arg(FormatValue(range_.max)).arg(count);
    const double width = (range_.max - range_.min) / bins;
    const double low = range_.min + width * (index - 1);
    return tr("[%1, %2): %3 values").arg(FormatValue(low), FormatValue(low + width)).arg(count);
  }
  return {};
}

bool ErrorHistogram::event(QEvent* event) {
  if (event->type() == QEvent::ToolTip) {
    auto* help = static_cast<QHelpEvent*>(event);
    const QString text = toolTipAt(help->pos());
    if (text.isEmpty()) {
      QToolTip::hideText();
    } else {
      QToolTip::showText(help->globalPos(), text, this);
    }
    return true;
  }
  return QWidget::event(event);
}

void ErrorHistogram::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  painter.fillRect(rect(), palette().base());
  const QRect area = PlotArea();
  if (area.width() < 4 || area.height() < 4) return;
  const int bins = binCount();
  int64_t tallest = 1;
  for (int index = 0; index <= bins + 1; ++index) tallest = std::max(tallest, CountOfSlot(index));

  for (int index = 0; index <= bins + 1; ++index) {
    const int64_t count = CountOfSlot(index);
    if (count == 0) continue;
    const QRect slot = Slot(index);
    const int height =
        std::max(1, static_cast<int>(std::lround(static_cast<double>(count) * area.height() /
                                                 static_cast<double>(tallest))));
    const QRect bar(slot.left(), area.bottom() - height + 1, slot.width(), height);
    QColor colour;
    if (index == 0) {
      colour = HeatmapColour(0.0, reversed_).darker(160);
    } else if (index == bins + 1) {
      colour = HeatmapColour(1.0, reversed_).darker(160);
    } else {
      colour = HeatmapColour((index - 0.5) / bins, reversed_);
    }
    painter.fillRect(bar, colour);
    if (index == 0 || index == bins + 1)
      painter.fillRect(bar, QBrush(kUnderOverflowShade, Qt::BDiagPattern));
  }

  // Baseline, range ticks at the outer edges of the first and last bins, and their labels.
  const QColor ink = palette().color(QPalette::Text);
  painter.setPen(ink);
  painter.drawLine(area.left(), area.bottom() + 1, area.right(), area.bottom() + 1);
  const int tick_min = binSlot(0).left() - 1;
  const int tick_max = binSlot(bins - 1).right() + 1;
  const QFontMetrics metrics = painter.fontMetrics();
  const int label_top = area.bottom() + 7;
  for (const auto& [x, value, align] :
       {std::tuple{tick_min, range_.min, Qt::AlignLeft}, {tick_max, range_.max, Qt::AlignRight}}) {
    painter.drawLine(x, area.top(), x, area.bottom() + 5);
    const QString label = FormatValue(value);
    const int width = metrics.horizontalAdvance(label);
    const int left = std::clamp(x - width / 2, 0, std::max(0, this->width() - width));
    painter.drawText(QRect(left, label_top, width + 1, metrics.height()), align, label);
  }
  const QString summary = tr("%1 values").arg(value_count_);
  painter.drawText(QRect(area.left(), 0, area.width(), kMarginTop),
                   Qt::AlignRight | Qt::AlignVCenter, summary);
  if (!title_.isEmpty()) {
    const int room = area.width() - metrics.horizontalAdvance(summary) - 8;
    painter.drawText(QRect(area.left(), 0, std::max(0, room), kMarginTop),
                     Qt::AlignLeft | Qt::AlignVCenter,
                     metrics.elidedText(title_, Qt::ElideRight, std::max(0, room)));
  }
}

void ErrorHistogram::setSession(const InspectionSession* session) {
  // The range changes only with the outcome, the heatmap choice or the frame, whose signals come
  // with the range already updated: no need to follow heatmapRangeChanged too.
  auto show = [this, session] {
    if (!session->showsOutcome()) return clear();
    setTitle(HeatmapTitle(InspectedQuantity(session->heatmap())));
    setReversed(session->heatmap().reversed);
    setValues(session->inspectedValues(), session->heatmapRange());
  };
  connect(session, &InspectionSession::outcomeChanged, this, show);
  connect(session, &InspectionSession::heatmapChanged, this, show);
  connect(session, &InspectionSession::decodedChanged, this, [this, session] {
    if (!session->showsOutcome()) clear();  // with an outcome, outcomeChanged follows
  });
  connect(session, &InspectionSession::frameChanged, this, [session, show] {
    if (IsPerFrame(InspectedQuantity(session->heatmap()))) show();
  });
  show();
}

}  // namespace famc::widgets

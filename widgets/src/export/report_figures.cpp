#include <QPainter>
#include <QPainterPath>
#include <algorithm>
#include <cmath>

#include "famc/widgets/report.h"

namespace famc::widgets {

namespace {

// A "nice" tick step (1, 2 or 5 times a power of ten) giving about `ticks` intervals over `span`.
double TickStep(double span, int ticks) {
  if (!(span > 0)) return 1.0;
  const double raw = span / ticks;
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  const double fraction = raw / power;
  const double nice = fraction < 1.5 ? 1 : fraction < 3.5 ? 2 : fraction < 7.5 ? 5 : 10;
  return nice * power;
}

}  // namespace

QImage RenderFrameErrorPlot(const std::vector<double>& values, const QString& y_label,
                            const std::vector<int>& marked_frames, QSize size) {
  size = size.expandedTo(QSize(200, 120));
  QImage image(size, QImage::Format_RGB32);
  image.fill(Qt::white);
  QPainter painter(&image);  // axes and markers crisp; only the curve antialiased
  const int line = painter.fontMetrics().height();  // y label on top, ticks and "frame" below
  const QRect plot(70, 8 + 2 * line, size.width() - 90, size.height() - 16 - 5 * line);
  painter.setPen(QPen(Qt::black, 1));
  painter.drawRect(plot);

  double top = 0;
  for (double v : values) {
    if (std::isfinite(v)) top = std::max(top, v);
  }
  const double y_step = TickStep(top > 0 ? top : 1.0, 5);
  top = std::max(y_step, std::ceil(top / y_step) * y_step);
  const int last_frame = std::max(1, static_cast<int>(values.size()) - 1);
  auto x_of = [&](double frame) { return plot.left() + plot.width() * frame / last_frame; };
  auto y_of = [&](double value) { return plot.bottom() - plot.height() * value / top; };

  const QFontMetrics metrics = painter.fontMetrics();
  for (double y = 0; y <= top + y_step / 2; y += y_step) {
    const int py = static_cast<int>(std::lround(y_of(y)));
    painter.setPen(QPen(QColor(225, 225, 225), 1));
    painter.drawLine(plot.left(), py, plot.right(), py);
    painter.setPen(Qt::black);
    const QString label = QString::number(y, 'g', 3);
    painter.drawText(plot.left() - 6 - metrics.horizontalAdvance(label), py + metrics.ascent() / 2,
                     label);
  }
  const double x_step = std::max(1.0, TickStep(last_frame, 8));
  for (double x = 0; x <= last_frame; x += x_step) {
    const int px = static_cast<int>(std::lround(x_of(x)));
    painter.drawLine(px, plot.bottom(), px, plot.bottom() + 4);
    const QString label = QString::number(static_cast<int>(x));
    painter.drawText(px - metrics.horizontalAdvance(label) / 2,
                     plot.bottom() + 6 + metrics.ascent(), label);
  }
  painter.drawText(
      QRect(plot.left(), size.height() - metrics.height() - 4, plot.width(), metrics.height()),
      Qt::AlignCenter, "frame");
  painter.drawText(QRect(8, 2, size.width() - 16, metrics.height()), Qt::AlignLeft, y_label);

  painter.setPen(QPen(QColor(200, 40, 40), 1, Qt::DashLine));
  for (int frame : marked_frames) {
    if (frame < 0 || frame > last_frame) continue;
    const int px = static_cast<int>(std::lround(x_of(frame)));
    painter.drawLine(px, plot.top(), px, plot.bottom());
  }
  QPainterPath curve;
  for (size_t f = 0; f < values.size(); ++f) {
    const double v = std::isfinite(values[f]) ? values[f] : top;
    const QPointF point(x_of(static_cast<double>(f)), y_of(v));
    if (f == 0) {
      curve.moveTo(point);
    } else {
      curve.lineTo(point);
    }
  }
  painter.setRenderHint(QPainter::Antialiasing);
  painter.setPen(QPen(QColor(30, 90, 200), 2));
  painter.drawPath(curve);
  return image;
}

}  // namespace famc::widgets

#include <QDateTime>
#include <QFileInfo>

#include "famc/widgets/core/encode_outcome.h"
#include "famc/widgets/core/screenshot_sidecar.h"

namespace famc::widgets {

namespace {

QString ModeName(const Improvements& improvements) {
  if (improvements == Improvements::All()) return "improved";
  if (improvements == Improvements::None()) return "original";
  return "custom";
}

StatusOr<QString> TokenValue(const QString& token, const ScreenshotContext& context) {
  const EncoderOptions* options = context.outcome ? &context.outcome->options : nullptr;
  auto option = [options](int value) { return options ? QString::number(value) : QString("-"); };
  if (token == "input") {
    const QString base = QFileInfo(context.input).completeBaseName();
    return base.isEmpty() ? QString("animation") : base;
  }
  if (token == "frame") return QString("%1").arg(context.frame, 4, 10, QChar('0'));
  if (token == "views") return ScreenshotViewsName(context.views);
  if (token == "scale") return QString::number(context.scale);
  if (token == "qt") return option(options ? options->qt : 0);
  if (token == "qw") return option(options ? options->qw : 0);
  if (token == "qr") return option(options ? options->qr : 0);
  if (token == "clusters") {
    return context.outcome ? QString::number(context.outcome->stats.clusters) : QString("-");
  }
  if (token == "mode") return options ? ModeName(options->improvements) : QString("-");
  if (token == "heatmap") return QString(HeatmapQuantityName(context.heatmap.quantity));
  if (token == "date") return QDateTime::currentDateTime().toString("yyyyMMdd-HHmmss");
  return InvalidArgumentError("unknown screenshot name token {" + token.toStdString() + "}");
}

}  // namespace

StatusOr<QString> ExpandScreenshotName(const QString& pattern, const ScreenshotContext& context) {
  QString result;
  qsizetype i = 0;
  while (i < pattern.size()) {
    const qsizetype open = pattern.indexOf('{', i);
    if (open < 0) {
      result += pattern.mid(i);
      break;
    }
    const qsizetype close = pattern.indexOf('}', open);
    if (close < 0) {
      return InvalidArgumentError("unclosed '{' in the screenshot name " + pattern.toStdString());
    }
    result += pattern.mid(i, open - i);
    FAMC_ASSIGN_OR_RETURN(const QString value,
                          TokenValue(pattern.mid(open + 1, close - open - 1), context));
    result += value;
    i = close + 1;
  }
  return result;
}

}  // namespace famc::widgets

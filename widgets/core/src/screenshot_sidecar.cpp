#include "famc/widgets/core/screenshot_sidecar.h"

#include <QFileInfo>
#include <QJsonArray>

#include "famc/widgets/core/encode_outcome.h"

namespace famc::widgets {

namespace {

QJsonArray Vector(const std::array<double, 3>& v) { return QJsonArray{v[0], v[1], v[2]}; }

QJsonObject CameraJson(const std::optional<Viewpoint>& camera) {
  if (!camera) return {};
  return QJsonObject{{"position", Vector(camera->position)},
                     {"focal_point", Vector(camera->focal_point)},
                     {"view_up", Vector(camera->view_up)},
                     {"view_angle_deg", camera->view_angle},
                     {"parallel_projection", camera->parallel}};
}

}  // namespace

StatusOr<ScreenshotViews> ParseScreenshotViews(const QString& text) {
  if (text == "original") return ScreenshotViews::kOriginal;
  if (text == "decoded") return ScreenshotViews::kDecoded;
  if (text == "both") return ScreenshotViews::kBoth;
  return InvalidArgumentError("screenshot views must be original, decoded or both, not '" +
                              text.toStdString() + "'");
}

QString ScreenshotViewsName(ScreenshotViews views) {
  switch (views) {
    case ScreenshotViews::kOriginal:
      return "original";
    case ScreenshotViews::kDecoded:
      return "decoded";
    case ScreenshotViews::kBoth:
      break;
  }
  return "both";
}

QString SidecarPath(const QString& png_path) {
  const QFileInfo info(png_path);
  const QString suffix = info.suffix();
  if (suffix.isEmpty()) return png_path + ".json";
  return png_path.left(png_path.size() - suffix.size()) + "json";
}

QJsonObject EncoderOptionsToJson(const EncoderOptions& options) {
  return QJsonObject{
      {"qt", options.qt},
      {"qw", options.qw},
      {"qr", options.qr},
      {"key_position_bits", options.key_position_bits},
      {"threshold", options.threshold},
      {"target_clusters", options.target_clusters},
      {"segment_frames", options.segment_frames},
      {"residual_mode", ResidualModeName(options.residual_mode)},
      {"dct_block", options.dct_block},
      {"improvements", QString::fromStdString(ImprovementsToString(options.improvements))},
      {"seed", QString::number(options.seed)},
  };
}

QJsonObject ScreenshotSidecar(const ScreenshotContext& context) {
  QJsonObject json{
      {"input", context.input},
      {"frame", context.frame},
      {"views", ScreenshotViewsName(context.views)},
      {"scale", context.scale},
      {"camera", CameraJson(context.camera)},
  };
  QJsonObject heatmap{{"quantity", HeatmapQuantityName(context.heatmap.quantity)},
                      {"range_policy", RangePolicyName(context.heatmap.range)},
                      {"reversed", context.heatmap.reversed},
                      {"cluster_borders", context.heatmap.cluster_borders}};
  if (context.heatmap.quantity != HeatmapQuantity::kNone) {
    heatmap["title"] = HeatmapTitle(context.heatmap.quantity);
    heatmap["colour_range"] = QJsonArray{context.colour_range.min, context.colour_range.max};
  }
  json["heatmap"] = heatmap;
  if (context.outcome != nullptr) {
    const EncodeOutcome& outcome = *context.outcome;
    json["parameters"] = EncoderOptionsToJson(outcome.options);
    json["measures"] = QJsonObject{
        {"bytes", static_cast<double>(outcome.stats.bytes)},
        {"bpfv", outcome.stats.bpfv},
        {"bpfv_no_key_frame", outcome.stats.bpfv_no_key},
        {"kg_percent", outcome.measures.kg},
        {"sted", outcome.measures.sted},
        {"sted_s", outcome.measures.sted_s},
        {"sted_t", outcome.measures.sted_t},
        {"clusters", outcome.stats.clusters},
        {"encode_seconds", outcome.stats.seconds},
        {"decode_seconds", outcome.decode_seconds},
    };
  }
  return json;
}

}  // namespace famc::widgets

// famc/widgets/core/screenshot_sidecar.h: the names and the JSON written beside an exported
// screenshot (no widgets; the rendering is famc/widgets/screenshot_export.h).
//
// Records what the image shows so that it can be reproduced and cited: the input path, the
// frame (0-based), which views and the scale, the camera, the encoder parameters, the heatmap
// (quantity, range policy, the colour range in use) and the measures of the encode shown (bytes,
// bpfv with and without the key frame, KG in percent, STED with its s and t parts, clusters).
// Pure functions; thread-safe.
#pragma once

#include <QJsonObject>
#include <QString>
#include <optional>

#include "famc/options.h"
#include "famc/status.h"
#include "famc/widgets/core/heatmap_values.h"
#include "famc/widgets/core/viewpoint.h"

namespace famc::widgets {

struct EncodeOutcome;

enum class ScreenshotViews { kOriginal, kDecoded, kBoth };

// Parses "original", "decoded" or "both" (InvalidArgument naming the text otherwise).
StatusOr<ScreenshotViews> ParseScreenshotViews(const QString& text);
QString ScreenshotViewsName(ScreenshotViews views);

// OUT.png -> OUT.json (any other extension: the extension is replaced by .json, none: appended).
QString SidecarPath(const QString& png_path);

struct ScreenshotContext {
  QString input;  // path of the animation shown (may be empty)
  int frame = 0;
  ScreenshotViews views = ScreenshotViews::kBoth;
  int scale = 1;
  std::optional<Viewpoint> camera;         // the shared camera of the views; none: "camera": {}
  const EncodeOutcome* outcome = nullptr;  // not owned; null before the first encode
  HeatmapSettings heatmap;
  ScalarRange colour_range;
};

QJsonObject EncoderOptionsToJson(const EncoderOptions& options);
// The default screenshot name template (see ExpandScreenshotName).
inline constexpr const char* kDefaultScreenshotTemplate = "{input}_f{frame}_{views}@{scale}x.png";
// Expands the tokens of a screenshot file name: {input} (the input's file name without
// extension, "animation" when empty), {frame} (0-based, 4 digits), {views} (both, original,
// decoded), {scale}, {qt}, {qw}, {qr}, {clusters} ("-" before the first encode), {mode}
// (improved, original or custom), {heatmap} (HeatmapQuantityName), {date} (yyyyMMdd-HHmmss, local
// time). Text outside braces is kept. InvalidArgument naming an unknown token or an unclosed brace.
StatusOr<QString> ExpandScreenshotName(const QString& pattern, const ScreenshotContext& context);
// The camera is {"position", "focal_point", "view_up": [x, y, z], "view_angle_deg",
// "parallel_projection"}.
QJsonObject ScreenshotSidecar(const ScreenshotContext& context);

}  // namespace famc::widgets

// famc/widgets/screenshot_sidecar.h: the JSON written beside an exported screenshot.
//
// Records what the image shows so that it can be reproduced and cited: the input path, the
// frame (0-based), which views and the scale, the camera, the encoder parameters, the heatmap
// (quantity, range policy, the colour range in use) and the measures of the encode shown (bytes,
// bpfv with and without the key frame, KG in percent, STED with its s and t parts, clusters).
// Pure functions; thread-safe.
#pragma once

#include <QJsonObject>
#include <QString>

#include "famc/options.h"
#include "famc/widgets/heatmap.h"
#include "famc/widgets/screenshot_export.h"

class vtkCamera;

namespace famc::widgets {

struct EncodeOutcome;

struct ScreenshotContext {
  QString input;  // path of the animation shown (may be empty)
  int frame = 0;
  ScreenshotViews views = ScreenshotViews::kBoth;
  int scale = 1;
  vtkCamera* camera = nullptr;             // not owned; may be null
  const EncodeOutcome* outcome = nullptr;  // not owned; null before the first encode
  HeatmapSettings heatmap;
  ScalarRange colour_range;
};

QJsonObject EncoderOptionsToJson(const EncoderOptions& options);
QJsonObject ScreenshotSidecar(const ScreenshotContext& context);

}  // namespace famc::widgets

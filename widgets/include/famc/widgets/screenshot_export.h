// famc/widgets/screenshot_export.h: view screenshots at 1x/2x/4x, composited side by side, saved
// atomically as PNG with a JSON sidecar (its names and contents:
// famc/widgets/core/screenshot_sidecar.h).
//
// Images are in device pixels. SaveScreenshot writes OUT.png and OUT.json (the sidecar path is
// SidecarPath(OUT.png)) each through QSaveFile: a reader never sees a half-written file, and a
// failure leaves any previous file untouched. GUI thread only (rendering needs the GL context).
#pragma once

#include <QImage>
#include <QJsonObject>
#include <QString>

#include "famc/status.h"
#include "famc/widgets/core/screenshot_sidecar.h"

namespace famc::widgets {

class VtkViewWidget;

// Renders `view` at `scale` times its size (1, 2 or 4; other values: InvalidArgument) with the
// same camera. The view is resized for the render and restored before returning.
StatusOr<QImage> RenderViewAtScale(VtkViewWidget& view, int scale);

// `left` and `right` next to each other with a `gap`-pixel strip of `gap_colour` between; the
// shorter image is centred vertically.
QImage ComposeSideBySide(const QImage& left, const QImage& right, int gap,
                         QColor gap_colour = Qt::black);

// Writes `image` as PNG to `png_path` and `sidecar` (indented JSON) to SidecarPath(png_path).
// Errors name the file that could not be written and why.
Status SaveScreenshot(const QImage& image, const QJsonObject& sidecar, const QString& png_path);

}  // namespace famc::widgets

// Internals of the report writers: the HTML page with a caller-chosen image reference, so the
// HTML file embeds data URIs and the PDF refers to QTextDocument resources.
#pragma once

#include <QImage>
#include <QString>
#include <functional>

#include "famc/status.h"
#include "famc/widgets/report.h"

namespace famc::widgets::report_internal {

// Returns the `src` for `image`, named `name` (unique within the report, ends in .png), or an
// empty string when the image cannot be stored.
using ImageSource = std::function<QString(const QString& name, const QImage& image)>;

// `max_width_px`: images wider than this are shown scaled down to it (CSS pixels).
StatusOr<QString> BuildHtml(const ReportContent& content, const ImageSource& image_source,
                            int max_width_px);

}  // namespace famc::widgets::report_internal

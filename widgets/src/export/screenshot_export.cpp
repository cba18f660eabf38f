#include "famc/widgets/screenshot_export.h"

#include <QBuffer>
#include <QJsonDocument>
#include <QPainter>
#include <QSaveFile>

#include "famc/widgets/vtk_view_widget.h"

namespace famc::widgets {

namespace {

Status WriteAtomically(const QString& path, const QByteArray& bytes) {
  QSaveFile file(path);
  if (!file.open(QIODevice::WriteOnly)) {
    return InternalError("cannot write " + path.toStdString() + ": " +
                         file.errorString().toStdString());
  }
  if (file.write(bytes) != bytes.size() || !file.commit()) {
    return InternalError("cannot write " + path.toStdString() + ": " +
                         file.errorString().toStdString());
  }
  return Status::Ok();
}

}  // namespace

StatusOr<QImage> RenderViewAtScale(VtkViewWidget& view, int scale) {
  if (scale != 1 && scale != 2 && scale != 4) {
    return InvalidArgumentError("screenshot scale must be 1, 2 or 4, not " + std::to_string(scale));
  }
  QImage image = view.screenshot(scale);
  const QSize expected = view.size() * scale * view.devicePixelRatio();
  if (image.size() != expected) {
    return InternalError("the view could not be rendered at " + std::to_string(scale) + "x");
  }
  return image;
}

QImage ComposeSideBySide(const QImage& left, const QImage& right, int gap, QColor gap_colour) {
  const int height = std::max(left.height(), right.height());
  QImage image(left.width() + gap + right.width(), height, QImage::Format_RGBA8888);
  image.fill(gap_colour);
  QPainter painter(&image);
  painter.drawImage(0, (height - left.height()) / 2, left);
  painter.drawImage(left.width() + gap, (height - right.height()) / 2, right);
  return image;
}

Status SaveScreenshot(const QImage& image, const QJsonObject& sidecar, const QString& png_path) {
  if (image.isNull()) return InvalidArgumentError("no image to save to " + png_path.toStdString());
  QByteArray png;
  QBuffer buffer(&png);
  buffer.open(QIODevice::WriteOnly);
  if (!image.save(&buffer, "PNG")) {
    return InternalError("cannot encode the screenshot as PNG for " + png_path.toStdString());
  }
  FAMC_RETURN_IF_ERROR(WriteAtomically(png_path, png));
  return WriteAtomically(SidecarPath(png_path),
                         QJsonDocument(sidecar).toJson(QJsonDocument::Indented));
}

}  // namespace famc::widgets

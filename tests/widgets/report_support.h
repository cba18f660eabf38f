// Helpers of the report QTests: running poppler's pdfinfo/pdftoppm and judging rendered pages.
#pragma once

#include <QDir>
#include <QFile>
#include <QImage>
#include <QProcess>
#include <QRegularExpression>
#include <QStandardPaths>
#include <QString>
#include <algorithm>

namespace famc::testing {

inline bool HasPoppler() {
  return !QStandardPaths::findExecutable("pdfinfo").isEmpty() &&
         !QStandardPaths::findExecutable("pdftoppm").isEmpty();
}

inline QByteArray FileHead(const QString& path, int bytes) {
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly)) return {};
  return file.read(bytes);
}

// The page count pdfinfo reports; -1 when it fails.
inline int PdfPageCount(const QString& pdf) {
  QProcess process;
  process.start("pdfinfo", {pdf});
  if (!process.waitForFinished(30000) || process.exitCode() != 0) return -1;
  const QRegularExpression pages("^Pages:\\s+(\\d+)", QRegularExpression::MultilineOption);
  const auto match = pages.match(QString::fromUtf8(process.readAllStandardOutput()));
  return match.hasMatch() ? match.captured(1).toInt() : -1;
}

// Renders every page at `dpi` into `dir` (prefix "page") and returns the PNG paths in order.
inline QStringList RenderPdfPages(const QString& pdf, const QString& dir, int dpi = 50) {
  QProcess process;
  process.start("pdftoppm", {"-r", QString::number(dpi), "-png", pdf, dir + "/page"});
  if (!process.waitForFinished(60000) || process.exitCode() != 0) return {};
  QStringList pages;
  for (const QString& name : QDir(dir).entryList({"page*.png"}, QDir::Files, QDir::Name))
    pages << dir + "/" + name;
  return pages;
}

struct PixelCounts {
  long non_white = 0;
  long coloured = 0;  // channel spread > 60: not grey
};

inline PixelCounts CountPagePixels(const QImage& page) {
  PixelCounts counts;
  const QImage image = page.convertToFormat(QImage::Format_RGB32);
  for (int y = 0; y < image.height(); ++y) {
    const auto* row = reinterpret_cast<const QRgb*>(image.constScanLine(y));
    for (int x = 0; x < image.width(); ++x) {
      const int r = qRed(row[x]), g = qGreen(row[x]), b = qBlue(row[x]);
      counts.non_white += std::min({r, g, b}) < 240;
      counts.coloured += std::max({r, g, b}) - std::min({r, g, b}) > 60;
    }
  }
  return counts;
}

}  // namespace famc::testing

// Shared helpers of the QTest suites in tests/widgets: the surface format set before
// QApplication, a procedural animation, and image comparisons.
#pragma once

#include <QImage>
#include <QTest>
#include <QWidget>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <numbers>

#include "famc/animation.h"
#include "famc/widgets/animation_loader.h"
#include "famc/widgets/core/encode_outcome.h"
#include "famc/widgets/surface_format.h"

namespace famc::testing {

// Runs before QTEST_MAIN constructs the QApplication (VTK needs a 3.2 core context).
inline const bool kSurfaceFormatIsSet = (famc::widgets::SetDefaultSurfaceFormat(), true);

// `animation` shared (as the session and the views take animations).
inline std::shared_ptr<const Animation> Shared(const Animation& animation) {
  return std::make_shared<const Animation>(animation);
}

// A loader that returns `result` for every path (for windows whose tests do not read files).
inline widgets::AnimationLoader FixedLoader(StatusOr<Animation> result) {
  return [result](const std::filesystem::path&, const ProgressContext&) { return result; };
}

// A UV sphere (radius ~1, `rings` x `segments`) whose radius ripples and which slides along +x
// over `frames` frames: every frame differs in shape and position.
inline Animation MakeRipplingSphere(int rings = 24, int segments = 32, int frames = 8) {
  Animation a;
  a.name = "rippling-sphere";
  a.frame_rate = 10.0;
  a.frame_count = frames;
  const int ring_vertices = (rings - 1) * segments;
  a.vertex_count = ring_vertices + 2;  // plus the two poles
  a.positions.resize(static_cast<size_t>(frames) * a.vertex_count * 3);
  const double pi = std::numbers::pi;
  for (int f = 0; f < frames; ++f) {
    const double phase = 2.0 * pi * f / frames;
    auto put = [&](int v, double theta, double phi) {
      const double r = 1.0 + 0.15 * std::sin(4.0 * phi + phase) * std::sin(theta);
      float* p = a.position(f, v);
      p[0] = static_cast<float>(r * std::sin(theta) * std::cos(phi) + 0.08 * f);
      p[1] = static_cast<float>(r * std::cos(theta));
      p[2] = static_cast<float>(r * std::sin(theta) * std::sin(phi));
    };
    for (int i = 1; i < rings; ++i) {
      for (int j = 0; j < segments; ++j) {
        put((i - 1) * segments + j, pi * i / rings, 2.0 * pi * j / segments);
      }
    }
    put(ring_vertices, 0.0, 0.0);
    put(ring_vertices + 1, pi, 0.0);
  }
  auto ring = [segments](int i, int j) { return (i - 1) * segments + (j % segments); };
  for (int j = 0; j < segments; ++j) {
    a.triangles.push_back({ring_vertices, ring(1, j + 1), ring(1, j)});
    a.triangles.push_back({ring_vertices + 1, ring(rings - 1, j), ring(rings - 1, j + 1)});
    for (int i = 1; i + 1 < rings; ++i) {
      a.triangles.push_back({ring(i, j), ring(i, j + 1), ring(i + 1, j)});
      a.triangles.push_back({ring(i, j + 1), ring(i + 1, j + 1), ring(i + 1, j)});
    }
  }
  return a;
}

// An outcome for `animation` whose displacement error grows with x (vertex v's error in frame
// f is (x + 2) * (f + 1)), two clusters split at x = 0 and w0 = 0.5 everywhere.
inline std::shared_ptr<widgets::EncodeOutcome> SyntheticOutcome(
    const std::shared_ptr<const Animation>& a) {
  auto outcome = std::make_shared<widgets::EncodeOutcome>();
  outcome->decoded = a;
  outcome->stats.clusters = 2;
  outcome->maps.frame_count = a->frame_count;
  outcome->maps.vertex_count = a->vertex_count;
  const size_t n = static_cast<size_t>(a->frame_count) * a->vertex_count;
  outcome->maps.displacement.resize(n);
  outcome->maps.local_sted.assign(n, 0.25f);
  outcome->maps.temporal_ted.assign(n, 0.0f);
  for (int f = 0; f < a->frame_count; ++f) {
    for (int v = 0; v < a->vertex_count; ++v) {
      outcome->maps.displacement[static_cast<size_t>(f) * a->vertex_count + v] =
          static_cast<float>((a->position(0, v)[0] + 2.0) * (f + 1));
    }
  }
  outcome->partition.resize(a->vertex_count);
  for (int v = 0; v < a->vertex_count; ++v) outcome->partition[v] = a->position(0, v)[0] > 0;
  outcome->own_weight.assign(a->vertex_count, 0.5f);
  return outcome;
}

// Shows `widget` at `size` and waits until it is on screen.
inline bool ShowAndWait(QWidget& widget, QSize size = QSize(320, 240)) {
  widget.resize(size);
  widget.show();
  return QTest::qWaitForWindowExposed(&widget, 5000);
}

inline int MaxChannelDifference(QRgb a, QRgb b) {
  return std::max({std::abs(qRed(a) - qRed(b)), std::abs(qGreen(a) - qGreen(b)),
                   std::abs(qBlue(a) - qBlue(b)), std::abs(qAlpha(a) - qAlpha(b))});
}

// Pixels whose largest channel difference exceeds `tolerance`; -1 when the sizes differ.
inline long CountDifferentPixels(const QImage& a, const QImage& b, int tolerance = 0) {
  if (a.size() != b.size()) return -1;
  const QImage x = a.convertToFormat(QImage::Format_ARGB32);
  const QImage y = b.convertToFormat(QImage::Format_ARGB32);
  long count = 0;
  for (int row = 0; row < x.height(); ++row) {
    const auto* p = reinterpret_cast<const QRgb*>(x.constScanLine(row));
    const auto* q = reinterpret_cast<const QRgb*>(y.constScanLine(row));
    for (int col = 0; col < x.width(); ++col)
      count += MaxChannelDifference(p[col], q[col]) > tolerance;
  }
  return count;
}

// Pixels differing from `colour` by more than `tolerance` in some RGB channel.
inline long CountPixelsUnlike(const QImage& image, QColor colour, int tolerance) {
  const QImage x = image.convertToFormat(QImage::Format_ARGB32);
  const QRgb c = colour.rgb();
  long count = 0;
  for (int row = 0; row < x.height(); ++row) {
    const auto* p = reinterpret_cast<const QRgb*>(x.constScanLine(row));
    for (int col = 0; col < x.width(); ++col) {
      count += MaxChannelDifference(p[col] | 0xff000000u, c | 0xff000000u) > tolerance;
    }
  }
  return count;
}

inline QColor BackgroundColour(const double rgb[3]) {
  return QColor::fromRgbF(static_cast<float>(rgb[0]), static_cast<float>(rgb[1]),
                          static_cast<float>(rgb[2]));
}

}  // namespace famc::testing

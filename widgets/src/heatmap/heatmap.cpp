#include "famc/widgets/heatmap.h"

#include <algorithm>
#include <cmath>

namespace famc::widgets {

QColor HeatmapColour(double t, bool reversed) {
  const double clamped = std::isfinite(t) ? std::clamp(t, 0.0, 1.0) : 0.0;
  const double hue = 0.667 * (reversed ? clamped : 1.0 - clamped);
  return QColor::fromHsvF(static_cast<float>(hue), 1.0f, 1.0f);
}

QColor ClusterColour(int32_t id) {
  constexpr double kGoldenRatio = 0.618033988749895;
  const double hue = std::fmod(0.11 + kGoldenRatio * id, 1.0);
  const double value = id % 2 == 0 ? 0.95 : 0.75;
  return QColor::fromHsvF(static_cast<float>(hue), 0.7f, static_cast<float>(value));
}

}  // namespace famc::widgets

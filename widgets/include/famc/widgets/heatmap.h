// famc/widgets/heatmap.h: the heatmap's colours (the values and ranges are in
// famc/widgets/core/heatmap_values.h, which this header includes). Pure and thread-safe.
#pragma once

#include <QColor>
#include <cstdint>

#include "famc/widgets/core/heatmap_values.h"

namespace famc::widgets {

// The blue-to-red colour of the heatmap at `t` in [0, 1] (clamped; 0 = blue, 1 = red, swapped
// when `reversed`): the same HSV hue ramp 0.667 -> 0 as the views' lookup table.
QColor HeatmapColour(double t, bool reversed = false);
// A distinct colour for cluster `id` (golden-ratio hue steps; deterministic).
QColor ClusterColour(int32_t id);

}  // namespace famc::widgets

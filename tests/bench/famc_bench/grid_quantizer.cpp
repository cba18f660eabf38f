#include "grid_quantizer.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace famc::bench {

GridQuantizer GridQuantizer::ForAnimation(const Animation& animation, int bits) {
  std::array<float, 3> lo, hi;
  lo.fill(std::numeric_limits<float>::max());
  hi.fill(std::numeric_limits<float>::lowest());
  for (size_t i = 0; i < animation.positions.size(); ++i) {
    lo[i % 3] = std::min(lo[i % 3], animation.positions[i]);
    hi[i % 3] = std::max(hi[i % 3], animation.positions[i]);
  }
  float extent = 0;
  for (int a = 0; a < 3; ++a) extent = std::max(extent, hi[a] - lo[a]);
  GridQuantizer q;
  q.origin = lo;
  q.bits = bits;
  q.step = extent > 0 ? extent / float((uint64_t{1} << bits) - 1) : 1.0f;
  return q;
}

std::vector<uint32_t> GridQuantizer::Quantize(const Animation& animation) const {
  std::vector<uint32_t> out(animation.positions.size());
  const double max_level = double((uint64_t{1} << bits) - 1);
  for (size_t i = 0; i < out.size(); ++i) {
    const double level = std::round((animation.positions[i] - origin[i % 3]) / double(step));
    out[i] = static_cast<uint32_t>(std::clamp(level, 0.0, max_level));
  }
  return out;
}

}  // namespace famc::bench

// grid_quantizer.h: uniform quantisation of positions on a grid over the sequence's bounding box
// (all frames), the same step on every axis: step = largest side / (2^bits - 1).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "famc/animation.h"

namespace famc::bench {

struct GridQuantizer {
  std::array<float, 3> origin{};
  float step = 1;
  int bits = 0;

  // Header bytes a decoder needs for Dequantize (origin, step, bits).
  static constexpr uint64_t kHeaderBytes = 3 * 4 + 4 + 1;

  static GridQuantizer ForAnimation(const Animation& animation, int bits);
  // Frame-major, V*3 per frame, values in [0, 2^bits).
  std::vector<uint32_t> Quantize(const Animation& animation) const;
  float Dequantize(uint32_t q, int axis) const { return origin[axis] + step * float(q); }
};

}  // namespace famc::bench

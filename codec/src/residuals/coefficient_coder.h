// Context-adaptive coding of quantised residual levels for the format-2 residual coders
// (internal header), after FAMC's CABAC residual coder (significance, "last" position, levels
// with truncated-unary prefixes and Exp-Golomb escapes, bypass signs) with richer contexts: the
// coefficient's band, and the magnitude of the same coefficient in the already decoded context
// vertices (Layered Decomposition neighbours), which says how active this part of the surface is.
//
// Thread safety: holds adaptive state; one instance per stream. Copyable (snapshots for trial
// encodes).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "entropy/binarization.h"
#include "entropy/cabac.h"

namespace famc {

inline constexpr int kNeighbourClasses = 5;
// Class of a mean absolute neighbour level: 0 (all zero), <= 0.5, <= 1.5, <= 4, larger. Vertices
// without context use the previous vertex of the coding order as their neighbour.
int NeighbourClass(double mean_abs_level);

// Vectors of levels q[0, n) (one vertex, one axis, one block of coefficients): the count (index
// of the last non-zero + 1) given the neighbours' mean count, then each level before the last
// (zero flag, bypass sign, magnitude - 1), then the last one (magnitude - 1, bypass sign).
class CoefficientVectorCoder {
 public:
  // band_of[k]: band (0..kBandCount-1) of coefficient k.
  static constexpr int kBandCount = 10;
  CoefficientVectorCoder();

  // neighbour_mean[k]: mean |level| of coefficient k over the context (or the previous vertex).
  void Encode(BinEncoder& e, std::span<const int64_t> q, std::span<const uint8_t> band_of,
              std::span<const double> neighbour_mean, double neighbour_count);
  // Fills q[0, n) (n = q.size() <= band_of.size()); zeros after the count.
  void Decode(BinDecoder& d, std::span<int64_t> q, std::span<const uint8_t> band_of,
              std::span<const double> neighbour_mean, double neighbour_count);

 private:
  int CountContext(double neighbour_count) const;
  std::vector<UnsignedCoder> count_;
  std::vector<BinModel> zero_;        // [band][class]
  std::vector<UnsignedCoder> level_;  // [band group][class]
  std::vector<UnsignedCoder> last_;   // [band group][class]
};

// Single levels (one coordinate of one vertex in one frame) for the predictive coders: zero flag
// by (layer class, neighbour class, previous-frame class), sign in bypass, magnitude - 1 by
// (neighbour class, previous-frame class).
class PredictiveLevelCoder {
 public:
  static constexpr int kLayerClasses = 3;  // base without context, base with, removed
  static constexpr int kPreviousClasses = 3;
  PredictiveLevelCoder();
  void Encode(BinEncoder& e, int64_t q, int layer_class, int neighbour_class, int previous_class);
  int64_t Decode(BinDecoder& d, int layer_class, int neighbour_class, int previous_class);

 private:
  std::vector<BinModel> zero_;
  std::vector<UnsignedCoder> magnitude_;
};

// Class of |previous level| for PredictiveLevelCoder: 0, 1, more.
inline int PreviousClass(int64_t previous) {
  const int64_t a = previous < 0 ? -previous : previous;
  return a == 0 ? 0 : (a == 1 ? 1 : 2);
}

}  // namespace famc

#include "residuals/coefficient_coder.h"

#include <algorithm>
#include <cstdlib>

namespace famc {

namespace {

constexpr int kCountClasses = 7;
constexpr int kBandGroups = 3;
constexpr uint64_t kMaxMagnitude = uint64_t{1} << 50;

int BandGroup(int band) { return band <= 1 ? 0 : (band <= 4 ? 1 : 2); }

uint64_t Magnitude(int64_t q) {
  return q < 0 ? static_cast<uint64_t>(-(q + 1)) + 1 : static_cast<uint64_t>(q);
}

// A signed level whose bypass sign was read already: magnitude - 1 from `coder`.
int64_t DecodeLevel(BinDecoder& d, UnsignedCoder& coder, int negative) {
  uint64_t m = coder.Decode(d);
  if (m >= kMaxMagnitude) {
    d.MarkCorrupt();
    m = kMaxMagnitude;
  }
  const int64_t level = static_cast<int64_t>(m + 1);
  return negative ? -level : level;
}

}  // namespace

int NeighbourClass(double m) {
  if (!(m > 0)) return 0;
  if (m <= 0.5) return 1;
  if (m <= 1.5) return 2;
  if (m <= 4) return 3;
  return 4;
}

CoefficientVectorCoder::CoefficientVectorCoder()
    : count_(kCountClasses, UnsignedCoder(12, 2)),
      zero_(kBandCount * kNeighbourClasses),
      level_(kBandGroups * kNeighbourClasses, UnsignedCoder(14, 0)),
      last_(kBandGroups * kNeighbourClasses, UnsignedCoder(14, 0)) {}

int CoefficientVectorCoder::CountContext(double c) const {
  if (!(c > 0)) return 0;
  if (c <= 1) return 1;
  if (c <= 2) return 2;
  if (c <= 4) return 3;
  if (c <= 8) return 4;
  if (c <= 16) return 5;
  return 6;
}

void CoefficientVectorCoder::Encode(BinEncoder& e, std::span<const int64_t> q,
                                    std::span<const uint8_t> band_of,
                                    std::span<const double> neighbour_mean,
                                    double neighbour_count) {
  size_t count = 0;
  for (size_t k = 0; k < q.size(); ++k)
    if (q[k] != 0) count = k + 1;
  count_[CountContext(neighbour_count)].Encode(e, count);
  for (size_t k = 0; k < count; ++k) {
    const int band = band_of[k];
    const int cls = NeighbourClass(neighbour_mean[k]);
    const int slot = BandGroup(band) * kNeighbourClasses + cls;
    if (k + 1 < count) {
      e.Encode(q[k] == 0 ? 1 : 0, zero_[band * kNeighbourClasses + cls]);
      if (q[k] == 0) continue;
      e.EncodeBypass(q[k] < 0 ? 1 : 0);
      level_[slot].Encode(e, Magnitude(q[k]) - 1);
    } else {
      e.EncodeBypass(q[k] < 0 ? 1 : 0);
      last_[slot].Encode(e, Magnitude(q[k]) - 1);
    }
  }
}

void CoefficientVectorCoder::Decode(BinDecoder& d, std::span<int64_t> q,
                                    std::span<const uint8_t> band_of,
                                    std::span<const double> neighbour_mean,
                                    double neighbour_count) {
  std::fill(q.begin(), q.end(), 0);
  uint64_t count = count_[CountContext(neighbour_count)].Decode(d);
  if (count > q.size()) {
    d.MarkCorrupt();
    count = q.size();
  }
  for (size_t k = 0; k < count; ++k) {
    const int band = band_of[k];
    const int cls = NeighbourClass(neighbour_mean[k]);
    const int slot = BandGroup(band) * kNeighbourClasses + cls;
    if (k + 1 < count) {
      if (d.Decode(zero_[band * kNeighbourClasses + cls])) continue;
      const int negative = d.DecodeBypass();
      q[k] = DecodeLevel(d, level_[slot], negative);
    } else {
      const int negative = d.DecodeBypass();
      q[k] = DecodeLevel(d, last_[slot], negative);
    }
  }
}

PredictiveLevelCoder::PredictiveLevelCoder()
    : zero_(kLayerClasses * kNeighbourClasses * kPreviousClasses),
      magnitude_(kNeighbourClasses * kPreviousClasses, UnsignedCoder(14, 0)) {}

void PredictiveLevelCoder::Encode(BinEncoder& e, int64_t q, int layer_class, int neighbour_class,
                                  int previous_class) {
  const int slot = neighbour_class * kPreviousClasses + previous_class;
  e.Encode(q == 0 ? 1 : 0, zero_[layer_class * kNeighbourClasses * kPreviousClasses + slot]);
  if (q == 0) return;
  e.EncodeBypass(q < 0 ? 1 : 0);
  magnitude_[slot].Encode(e, Magnitude(q) - 1);
}

int64_t PredictiveLevelCoder::Decode(BinDecoder& d, int layer_class, int neighbour_class,
                                     int previous_class) {
  const int slot = neighbour_class * kPreviousClasses + previous_class;
  if (d.Decode(zero_[layer_class * kNeighbourClasses * kPreviousClasses + slot])) return 0;
  const int negative = d.DecodeBypass();
  return DecodeLevel(d, magnitude_[slot], negative);
}

}  // namespace famc

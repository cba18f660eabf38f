#include "transforms/barycentres.h"

#include <cmath>

#include "entropy/binarization.h"
#include "entropy/cabac.h"

namespace famc {

namespace {

// 2 ĝ_(f-1) - ĝ_(f-2), or ĝ_0 for f = 1.
double Predict(const std::vector<double>& g, int32_t f, int a) {
  if (f == 1) return g[a];
  return 2 * g[(f - 1) * 3 + a] - g[(f - 2) * 3 + a];
}

}  // namespace

std::vector<double> FrameBarycentres(std::span<const float> positions, int32_t n, int32_t frames) {
  std::vector<double> g(static_cast<size_t>(frames) * 3, 0.0);
  for (int32_t f = 0; f < frames; ++f) {
    double s[3] = {0, 0, 0};
    const float* p = positions.data() + static_cast<size_t>(f) * n * 3;
    for (int32_t v = 0; v < n; ++v)
      for (int a = 0; a < 3; ++a) s[a] += p[v * 3 + a];
    for (int a = 0; a < 3; ++a) g[f * 3 + a] = n > 0 ? s[a] / n : 0.0;
  }
  return g;
}

std::vector<uint8_t> EncodeBarycentres(std::span<const double> barycentres, double step,
                                       std::vector<double>& decoded) {
  const int32_t frames = static_cast<int32_t>(barycentres.size() / 3);
  decoded.assign(barycentres.begin(), barycentres.end());
  BinEncoder enc;
  std::vector<SignedCoder> coders(3, SignedCoder(14, 2));
  for (int32_t f = 1; f < frames; ++f)
    for (int a = 0; a < 3; ++a) {
      const double prediction = Predict(decoded, f, a);
      const int64_t q = std::llround((barycentres[f * 3 + a] - prediction) / step);
      coders[a].Encode(enc, q);
      decoded[f * 3 + a] = prediction + static_cast<double>(q) * step;
    }
  return enc.Finish();
}

bool DecodeBarycentres(std::span<const uint8_t> payload, const double key[3], int32_t frames,
                       double step, std::vector<double>& decoded) {
  decoded.assign(static_cast<size_t>(frames) * 3, 0.0);
  for (int a = 0; a < 3 && frames > 0; ++a) decoded[a] = key[a];
  BinDecoder dec(payload);
  std::vector<SignedCoder> coders(3, SignedCoder(14, 2));
  for (int32_t f = 1; f < frames; ++f)
    for (int a = 0; a < 3; ++a) {
      const int64_t q = coders[a].Decode(dec);
      decoded[f * 3 + a] = Predict(decoded, f, a) + static_cast<double>(q) * step;
      if (!std::isfinite(decoded[f * 3 + a])) return false;
    }
  return !dec.failed();
}

std::vector<float> CentredPositions(std::span<const float> positions, int32_t n, int32_t frames,
                                    std::span<const double> g) {
  std::vector<float> out(static_cast<size_t>(frames) * n * 3);
  for (int32_t f = 0; f < frames; ++f)
    for (int32_t v = 0; v < n; ++v)
      for (int a = 0; a < 3; ++a) {
        const size_t i = (static_cast<size_t>(f) * n + v) * 3 + a;
        out[i] = static_cast<float>(positions[i] - g[f * 3 + a]);
      }
  return out;
}

void AddBarycentres(std::span<double> prediction, int32_t n, int32_t first, int32_t frames,
                    std::span<const double> g) {
  for (int32_t f = 0; f < frames; ++f)
    for (int32_t v = 0; v < n; ++v)
      for (int a = 0; a < 3; ++a)
        prediction[(static_cast<size_t>(f) * n + v) * 3 + a] += g[(first + f) * 3 + a];
}

}  // namespace famc

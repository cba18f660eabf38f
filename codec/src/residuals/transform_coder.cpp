#include "residuals/transform_coder.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <vector>

namespace famc {

namespace {

constexpr int kBands = CoefficientVectorCoder::kBandCount;
constexpr int kBetaSteps = 8;  // β = i / 8
constexpr int kBetaBits = 4;
using Betas = std::array<std::array<uint8_t, kBands>, 3>;

// The walk shared by the encoder and the decoder. `code(v, axis, prediction, neighbour_mean,
// neighbour_count, q)` produces the levels q of one vector (encoding or decoding them); `coef`
// holds the decoded coefficients of every vertex (V x 3 x n) for the spatial predictions.
template <typename Code>
void WalkBlock(const ResidualBlock& b, TimeTransform kind, bool spatial, const Betas& beta,
               Code&& code) {
  const int n = b.frames;
  const int32_t n_vertices = b.vertex_count;
  const LayerDecomposition& layers = *b.layers;
  TimeTransformer transformer(kind);
  const std::vector<uint8_t> bands = transformer.Bands(n);
  std::vector<double> coef(static_cast<size_t>(n_vertices) * 3 * n, 0.0);
  std::vector<int64_t> level(coef.size(), 0);
  std::vector<int32_t> count(static_cast<size_t>(n_vertices) * 3, 0);
  std::vector<double> prediction(n), neighbour_mean(n), x(n);
  std::vector<int64_t> q(n);
  int32_t previous = -1;
  for (int32_t v : layers.order) {
    const std::span<const int32_t> context = layers.ContextOf(v);
    const int32_t* neighbours = context.empty() ? &previous : context.data();
    const size_t neighbour_size = !b.neighbour_contexts ? 0
                                  : context.empty()     ? (previous >= 0 ? 1 : 0)
                                                        : context.size();
    for (int a = 0; a < 3; ++a) {
      std::fill(neighbour_mean.begin(), neighbour_mean.end(), 0.0);
      std::fill(prediction.begin(), prediction.end(), 0.0);
      double neighbour_count = 0;
      for (size_t i = 0; i < neighbour_size; ++i) {
        const size_t base = (static_cast<size_t>(neighbours[i]) * 3 + a) * n;
        for (int k = 0; k < n; ++k) neighbour_mean[k] += std::abs(level[base + k]);
        neighbour_count += count[static_cast<size_t>(neighbours[i]) * 3 + a];
      }
      if (neighbour_size > 1) {
        for (int k = 0; k < n; ++k) neighbour_mean[k] /= static_cast<double>(neighbour_size);
        neighbour_count /= static_cast<double>(neighbour_size);
      }
      if (spatial && !context.empty()) {
        for (size_t i = 0; i < context.size(); ++i) {
          const double w = b.weights->weight[layers.context_offset[v] + i];
          const size_t base = (static_cast<size_t>(context[i]) * 3 + a) * n;
          for (int k = 0; k < n; ++k) prediction[k] += w * coef[base + k];
        }
        for (int k = 0; k < n; ++k) prediction[k] *= beta[a][bands[k]] / double{kBetaSteps};
      }
      code(v, a, prediction, neighbour_mean, neighbour_count, q);
      const size_t base = (static_cast<size_t>(v) * 3 + a) * n;
      int32_t last = 0;
      for (int k = 0; k < n; ++k) {
        coef[base + k] = prediction[k] + static_cast<double>(q[k]) * b.step;
        level[base + k] = q[k];
        if (q[k] != 0) last = k + 1;
        x[k] = coef[base + k];
      }
      count[static_cast<size_t>(v) * 3 + a] = last;
      transformer.Inverse(x);
      for (int t = 0; t < n; ++t) b.decoded[b.Index(b.first + t, v, a)] = x[t];
    }
    previous = v;
  }
}

// Open-loop choice of β per axis and band: the least-squares factor of the context prediction
// computed from the original coefficients, rounded to the nearest eighth in [0, 1].
Betas ChooseBetas(const ResidualBlock& b, const std::vector<double>& original,
                  const std::vector<uint8_t>& bands) {
  const int n = b.frames;
  const LayerDecomposition& layers = *b.layers;
  double num[3][kBands] = {}, den[3][kBands] = {};
  for (int32_t v = 0; v < b.vertex_count; ++v) {
    const std::span<const int32_t> context = layers.ContextOf(v);
    if (context.empty()) continue;
    for (int a = 0; a < 3; ++a)
      for (int k = 0; k < n; ++k) {
        double p = 0;
        for (size_t i = 0; i < context.size(); ++i)
          p += b.weights->weight[layers.context_offset[v] + i] *
               original[(static_cast<size_t>(context[i]) * 3 + a) * n + k];
        const double c = original[(static_cast<size_t>(v) * 3 + a) * n + k];
        num[a][bands[k]] += c * p;
        den[a][bands[k]] += p * p;
      }
  }
  Betas beta{};
  for (int a = 0; a < 3; ++a)
    for (int band = 0; band < kBands; ++band) {
      const double f = den[a][band] > 0 ? num[a][band] / den[a][band] : 0.0;
      beta[a][band] =
          static_cast<uint8_t>(std::clamp<long>(std::lround(f * kBetaSteps), 0, kBetaSteps));
    }
  return beta;
}

}  // namespace

void EncodeTransformBlock(BinEncoder& enc, TransformCoderState& state, const ResidualBlock& b,
                          TimeTransform kind, bool spatial) {
  const int n = b.frames;
  TimeTransformer transformer(kind);
  const std::vector<uint8_t> bands = transformer.Bands(n);
  std::vector<double> original(static_cast<size_t>(b.vertex_count) * 3 * n);
  std::vector<double> x(n);
  for (int32_t v = 0; v < b.vertex_count; ++v)
    for (int a = 0; a < 3; ++a) {
      for (int t = 0; t < n; ++t) x[t] = b.target[b.Index(b.first + t, v, a)];
      transformer.Forward(x);
      std::copy(x.begin(), x.end(), original.begin() + (static_cast<size_t>(v) * 3 + a) * n);
    }
  Betas beta{};
  if (spatial) {
    beta = ChooseBetas(b, original, bands);
    for (const auto& axis : beta)
      for (uint8_t value : axis) enc.EncodeBypassBits(value, kBetaBits);
  }
  WalkBlock(
      b, kind, spatial, beta,
      [&](int32_t v, int a, std::span<const double> prediction,
          std::span<const double> neighbour_mean, double neighbour_count, std::span<int64_t> q) {
        const double* c = original.data() + (static_cast<size_t>(v) * 3 + a) * n;
        for (int k = 0; k < n; ++k)
          q[k] = DeadZoneQuantise(c[k] - prediction[k], b.step, b.rounding);
        state.coefficients.Encode(enc, q, bands, neighbour_mean, neighbour_count);
      });
}

void DecodeTransformBlock(BinDecoder& dec, TransformCoderState& state, const ResidualBlock& b,
                          TimeTransform kind, bool spatial) {
  TimeTransformer transformer(kind);
  const std::vector<uint8_t> bands = transformer.Bands(b.frames);
  Betas beta{};
  if (spatial)
    for (auto& axis : beta)
      for (uint8_t& value : axis) {
        value = static_cast<uint8_t>(dec.DecodeBypassBits(kBetaBits));
        if (value > kBetaSteps) {
          dec.MarkCorrupt();
          value = kBetaSteps;
        }
      }
  WalkBlock(b, kind, spatial, beta,
            [&](int32_t, int, std::span<const double>, std::span<const double> neighbour_mean,
                double neighbour_count, std::span<int64_t> q) {
              state.coefficients.Decode(dec, q, bands, neighbour_mean, neighbour_count);
            });
}

}  // namespace famc

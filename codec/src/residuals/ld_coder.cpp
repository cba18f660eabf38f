#include "residuals/ld_coder.h"

#include <cmath>
#include <cstdlib>

namespace famc {

namespace {

constexpr int kPredictorBits = 2;

struct FrameViews {
  std::span<const double> reference, reference_prediction, current_prediction;
};

// Frame t (of the segment) of one of a block's V x 3 frame-major spans.
template <typename T>
std::span<T> FrameOf(const ResidualBlock& b, std::span<T> all, int32_t t) {
  const size_t size = static_cast<size_t>(b.vertex_count) * 3;
  return all.subspan(static_cast<size_t>(t - b.base) * size, size);
}

FrameViews ViewsFor(const ResidualBlock& b, int32_t t, std::span<const double> zeros,
                    std::span<const double> residuals) {
  FrameViews f;
  const std::span<const double> prediction = b.prediction;
  f.current_prediction = FrameOf(b, prediction, t);
  if (t == 0) {
    f.reference = zeros;
    f.reference_prediction = f.current_prediction;
  } else {
    f.reference = FrameOf(b, residuals, t - 1);
    f.reference_prediction = FrameOf(b, prediction, t - 1);
  }
  return f;
}

int LayerClass(const LayerDecomposition& layers, int32_t v) {
  if (layers.layer_of_vertex[v] > 0) return 2;
  return layers.context_offset[v + 1] > layers.context_offset[v] ? 1 : 0;
}

// Open-loop cost estimate of a predictor over the block: Σ log2(1 + |e - prediction| / step)
// with the original residuals standing in for the decoded ones.
double EstimateCost(const ResidualBlock& b, LdPredictor predictor, std::span<const double> zeros) {
  double bits = 0;
  for (int32_t t = b.first; t < b.first + b.frames; ++t) {
    const FrameViews f = ViewsFor(b, t, zeros, b.target);
    const std::span<const double> current = FrameOf(b, b.target, t);
    for (int32_t v = 0; v < b.vertex_count; ++v) {
      double p[3];
      PredictResidual(predictor, *b.layers, *b.weights, v, current, f.reference,
                      f.current_prediction, f.reference_prediction, p);
      for (int a = 0; a < 3; ++a)
        bits += std::log2(1 + std::abs(current[static_cast<size_t>(v) * 3 + a] - p[a]) / b.step);
    }
  }
  return bits;
}

// The walk shared by the encoder and the decoder; code(index, prediction, layer class, neighbour
// class, previous class) returns the level of the coordinate at `index` (segment layout).
template <typename Code>
void WalkLdBlock(LdCoderState& state, const ResidualBlock& b, LdPredictor predictor, Code&& code) {
  const LayerDecomposition& layers = *b.layers;
  const size_t frame_size = static_cast<size_t>(b.vertex_count) * 3;
  const std::vector<double> zeros(frame_size, 0.0);
  if (state.previous_frame != b.first - 1 || state.previous_levels.size() != frame_size)
    state.previous_levels.assign(frame_size, 0);
  std::vector<int64_t> levels(frame_size, 0);
  const std::span<const double> decoded = b.decoded;
  for (int32_t t = b.first; t < b.first + b.frames; ++t) {
    const FrameViews f = ViewsFor(b, t, zeros, decoded);
    const std::span<double> current = FrameOf(b, b.decoded, t);
    int32_t previous = -1;
    for (int32_t v : layers.order) {
      double p[3];
      PredictResidual(predictor, layers, *b.weights, v, current, f.reference, f.current_prediction,
                      f.reference_prediction, p);
      const std::span<const int32_t> context = layers.ContextOf(v);
      const int layer_class = b.neighbour_contexts ? LayerClass(layers, v) : 0;
      for (int a = 0; a < 3; ++a) {
        double mean = 0;
        if (!b.neighbour_contexts) {
        } else if (!context.empty()) {
          for (int32_t u : context) mean += std::abs(levels[static_cast<size_t>(u) * 3 + a]);
          mean /= static_cast<double>(context.size());
        } else if (previous >= 0) {
          mean = std::abs(levels[static_cast<size_t>(previous) * 3 + a]);
        }
        const size_t i = static_cast<size_t>(v) * 3 + a;
        const int64_t q = code(b.Index(t, v, a), p[a], layer_class, NeighbourClass(mean),
                               PreviousClass(state.previous_levels[i]));
        levels[i] = q;
        current[i] = p[a] + static_cast<double>(q) * b.step;
      }
      previous = v;
    }
    state.previous_levels.swap(levels);
  }
  state.previous_frame = b.first + b.frames - 1;
}

}  // namespace

void EncodeLdBlock(BinEncoder& enc, LdCoderState& state, const ResidualBlock& b,
                   int forced_predictor) {
  int chosen = forced_predictor;
  if (chosen < 0 || chosen >= kLdPredictorCount) {
    const std::vector<double> zeros(static_cast<size_t>(b.vertex_count) * 3, 0.0);
    double best = 0;
    for (int p = 0; p < kLdPredictorCount; ++p) {
      const double cost = EstimateCost(b, static_cast<LdPredictor>(p), zeros);
      if (p == 0 || cost < best) {
        best = cost;
        chosen = p;
      }
    }
  }
  enc.EncodeBypassBits(static_cast<uint64_t>(chosen), kPredictorBits);
  WalkLdBlock(state, b, static_cast<LdPredictor>(chosen),
              [&](size_t index, double prediction, int layer_class, int neighbour_class,
                  int previous_class) {
                const int64_t q =
                    DeadZoneQuantise(b.target[index] - prediction, b.step, b.rounding);
                state.levels.Encode(enc, q, layer_class, neighbour_class, previous_class);
                return q;
              });
}

void DecodeLdBlock(BinDecoder& dec, LdCoderState& state, const ResidualBlock& b) {
  uint64_t chosen = dec.DecodeBypassBits(kPredictorBits);
  if (chosen >= static_cast<uint64_t>(kLdPredictorCount)) {
    dec.MarkCorrupt();
    chosen = 0;
  }
  WalkLdBlock(state, b, static_cast<LdPredictor>(chosen),
              [&](size_t, double, int layer_class, int neighbour_class, int previous_class) {
                return state.levels.Decode(dec, layer_class, neighbour_class, previous_class);
              });
}

}  // namespace famc

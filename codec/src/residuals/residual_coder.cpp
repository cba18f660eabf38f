#include "residuals/residual_coder.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <vector>

#include "residuals/time_transform.h"

namespace famc {

namespace {

constexpr int kCountContexts = 6;
int CountContext(uint64_t previous_count) {
  if (previous_count <= 2) return static_cast<int>(previous_count);
  if (previous_count <= 4) return 3;
  if (previous_count <= 8) return 4;
  return 5;
}
constexpr int kBands = 10;

int LevelContext(int64_t previous) {
  const int64_t a = previous < 0 ? -previous : previous;
  return a == 0 ? 0 : (a == 1 ? 1 : 2);
}

// Walk over the vertices and axes of one DCT block. `code_vector` codes (or decodes) the
// quantised coefficients q[0..n) of one vector and returns its count (index of the last non-zero
// + 1); the decoded residuals go to block.decoded.
template <typename CodeVector>
void WalkDctBlock(const ResidualBlock& b, CodeVector&& code_vector) {
  const int n = b.frames;
  TimeTransformer transformer(TimeTransform::kDct);
  std::vector<int64_t> q(n);
  std::vector<double> e(n);
  uint64_t previous_count[3] = {0, 0, 0};
  for (int32_t v = 0; v < b.vertex_count; ++v)
    for (int a = 0; a < 3; ++a) {
      std::fill(q.begin(), q.end(), 0);
      const uint64_t count = code_vector(v, a, previous_count[a], q);
      previous_count[a] = count;
      for (int k = 0; k < n; ++k) e[k] = static_cast<double>(q[k]) * b.step;
      transformer.Inverse(e);
      for (int t = 0; t < n; ++t) b.decoded[b.Index(b.first + t, v, a)] = e[t];
    }
}

void EncodeCoefficients(BinEncoder& enc, DctCoderState& ctx, std::span<const int64_t> q,
                        uint64_t count, uint64_t previous_count) {
  ctx.count[CountContext(previous_count)].Encode(enc, count);
  for (uint64_t k = 0; k + 1 < count; ++k)
    ctx.level[DctBand(static_cast<int>(k))].Encode(enc, q[k]);
  if (count > 0) {
    const int64_t last = q[count - 1];
    ctx.last_level[DctBand(static_cast<int>(count - 1))].Encode(
        enc, static_cast<uint64_t>(std::abs(last)) - 1);
    enc.EncodeBypass(last < 0 ? 1 : 0);
  }
}

uint64_t DecodeCoefficients(BinDecoder& dec, DctCoderState& ctx, int n, uint64_t previous_count,
                            std::span<int64_t> q) {
  uint64_t count = ctx.count[CountContext(previous_count)].Decode(dec);
  if (count > static_cast<uint64_t>(n)) count = n;  // corrupt stream: stay in bounds
  for (uint64_t k = 0; k + 1 < count; ++k)
    q[k] = ctx.level[DctBand(static_cast<int>(k))].Decode(dec);
  if (count > 0) {
    const uint64_t mag =
        std::min<uint64_t>(ctx.last_level[DctBand(static_cast<int>(count - 1))].Decode(dec),
                           uint64_t{1} << 50) +
        1;
    q[count - 1] = dec.DecodeBypass() ? -static_cast<int64_t>(mag) : static_cast<int64_t>(mag);
  }
  return count;
}

// Walk over the frames of a temporal block: code(index, previous level of the same axis in this
// frame) returns the level of one coordinate; decoded = previous frame's decoded + level * step.
template <typename CodeLevel>
void WalkTemporalBlock(const ResidualBlock& b, CodeLevel&& code_level) {
  for (int32_t t = b.first; t < b.first + b.frames; ++t) {
    int64_t previous[3] = {0, 0, 0};
    for (int32_t v = 0; v < b.vertex_count; ++v)
      for (int a = 0; a < 3; ++a) {
        const size_t i = b.Index(t, v, a);
        const double reference = t == 0 ? 0.0 : b.decoded[b.Index(t - 1, v, a)];
        const int64_t q = code_level(i, reference, previous[a]);
        previous[a] = q;
        b.decoded[i] = reference + static_cast<double>(q) * b.step;
      }
  }
}

// The format-1 segment as blocks over one coder: residual targets from the animation.
ResidualBlock SegmentBlock(int32_t vertex_count, int32_t frames, const ResidualCodingParams& p,
                           std::span<const double> prediction, std::span<const double> target,
                           std::span<double> decoded) {
  ResidualBlock b;
  b.vertex_count = vertex_count;
  b.frames = frames;
  b.step = p.step;
  b.rounding = p.rounding;
  b.prediction = prediction;
  b.target = target;
  b.decoded = decoded;
  return b;
}

}  // namespace

DctCoderState::DctCoderState()
    : count(kCountContexts, UnsignedCoder(16, 1)),
      level(kBands, SignedCoder(14, 0)),
      last_level(kBands, UnsignedCoder(14, 0)) {}

void EncodeDctBlock(BinEncoder& enc, DctCoderState& state, const ResidualBlock& b) {
  const int n = b.frames;
  TimeTransformer transformer(TimeTransform::kDct);
  std::vector<double> c(n);
  WalkDctBlock(b, [&](int32_t v, int a, uint64_t previous_count, std::vector<int64_t>& q) {
    for (int t = 0; t < n; ++t) c[t] = b.target[b.Index(b.first + t, v, a)];
    transformer.Forward(c);
    uint64_t count = 0;
    for (int k = 0; k < n; ++k) {
      q[k] = DeadZoneQuantise(c[k], b.step, b.rounding);
      if (q[k] != 0) count = k + 1;
    }
    EncodeCoefficients(enc, state, q, count, previous_count);
    return count;
  });
}

void DecodeDctBlock(BinDecoder& dec, DctCoderState& state, const ResidualBlock& b) {
  WalkDctBlock(b, [&](int32_t, int, uint64_t previous_count, std::vector<int64_t>& q) {
    return DecodeCoefficients(dec, state, b.frames, previous_count, q);
  });
}

void EncodeTemporalBlock(BinEncoder& enc, TemporalCoderState& state, const ResidualBlock& b) {
  WalkTemporalBlock(b, [&](size_t i, double reference, int64_t previous) {
    const int64_t q = DeadZoneQuantise(b.target[i] - reference, b.step, b.rounding);
    state.level[LevelContext(previous)].Encode(enc, q);
    return q;
  });
}

void DecodeTemporalBlock(BinDecoder& dec, TemporalCoderState& state, const ResidualBlock& b) {
  WalkTemporalBlock(b, [&](size_t, double, int64_t previous) {
    return state.level[LevelContext(previous)].Decode(dec);
  });
}

void ReconstructWithoutResiduals(std::span<const double> prediction, std::span<float> out) {
  for (size_t i = 0; i < prediction.size(); ++i) out[i] = static_cast<float>(prediction[i]);
}

void ReconstructWithResiduals(std::span<const double> prediction, std::span<const double> decoded,
                              std::span<float> out) {
  for (size_t i = 0; i < prediction.size(); ++i)
    out[i] = static_cast<float>(prediction[i] + decoded[i]);
}

void EncodeResiduals(BinEncoder& enc, const Animation& anim, int32_t first, int32_t frames,
                     std::span<const double> prediction, const ResidualCodingParams& p,
                     std::span<float> reconstruction) {
  const int32_t n_vertices = anim.vertex_count;
  std::vector<double> target(prediction.size()), decoded(prediction.size(), 0.0);
  for (int32_t t = 0; t < frames; ++t)
    for (int32_t v = 0; v < n_vertices; ++v)
      for (int a = 0; a < 3; ++a) {
        const size_t i = (static_cast<size_t>(t) * n_vertices + v) * 3 + a;
        target[i] = anim.position(first + t, v)[a] - prediction[i];
      }
  ResidualBlock b = SegmentBlock(n_vertices, frames, p, prediction, target, decoded);
  if (p.mode == ResidualMode::kTemporal) {
    TemporalCoderState state;
    EncodeTemporalBlock(enc, state, b);
  } else {
    DctCoderState state;
    for (int32_t b0 = 0; b0 < frames; b0 += p.dct_block) {
      b.first = b0;
      b.frames = std::min<int32_t>(p.dct_block, frames - b0);
      EncodeDctBlock(enc, state, b);
    }
  }
  ReconstructWithResiduals(prediction, decoded, reconstruction);
}

void DecodeResiduals(BinDecoder& dec, int32_t n_vertices, int32_t frames,
                     std::span<const double> prediction, const ResidualCodingParams& p,
                     std::span<float> reconstruction) {
  std::vector<double> decoded(prediction.size(), 0.0);
  ResidualBlock b = SegmentBlock(n_vertices, frames, p, prediction, {}, decoded);
  if (p.mode == ResidualMode::kTemporal) {
    TemporalCoderState state;
    DecodeTemporalBlock(dec, state, b);
  } else {
    DctCoderState state;
    for (int32_t b0 = 0; b0 < frames; b0 += p.dct_block) {
      b.first = b0;
      b.frames = std::min<int32_t>(p.dct_block, frames - b0);
      DecodeDctBlock(dec, state, b);
    }
  }
  ReconstructWithResiduals(prediction, decoded, reconstruction);
}

}  // namespace famc

#include "residuals/residual_coder.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <vector>

#include "core/thread_pool.h"
#include "residuals/time_transform.h"

namespace famc {

namespace {

constexpr int32_t kTemporalBlockFrames = 8;
constexpr int64_t kVectorsPerChunk = 256;        // DCT vectors per parallel work item
constexpr int64_t kParallelMinValues = 1 << 15;  // fewer values per call stay on one thread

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

// Runs body(begin, end) over [0, count) in chunks of `chunk`, on several threads when the work
// (count * values_per_item) is worth it.
template <typename Body>
void ForChunks(int64_t count, int64_t chunk, int64_t values_per_item, int threads, Body&& body) {
  const int64_t chunks = (count + chunk - 1) / chunk;
  auto run = [&](int64_t c0, int64_t c1) {
    for (int64_t c = c0; c < c1; ++c) body(c * chunk, std::min(count, (c + 1) * chunk));
  };
  if (count * values_per_item < kParallelMinValues)
    run(0, chunks);
  else
    ParallelFor(chunks, threads, run);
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

int32_t ResidualBlockFrames(const ResidualCodingParams& p) {
  return p.mode == ResidualMode::kDct ? p.dct_block : kTemporalBlockFrames;
}

// What the encoder and the decoder of one segment carry from block to block.
struct ResidualState {
  ResidualState(int32_t v, const ResidualCodingParams& params)
      : vertex_count(v), p(params), last(static_cast<size_t>(v) * 3, 0.0) {}
  int32_t vertex_count;
  ResidualCodingParams p;
  DctTables tables;
  DctCoderState dct;
  TemporalCoderState temporal;
  std::vector<double> last;  // kTemporal: decoded residual of the previous frame
};
struct ResidualEncoder::State : ResidualState {
  using ResidualState::ResidualState;
  ResidualLevels block;
};
struct ResidualDecoder::State : ResidualState {
  using ResidualState::ResidualState;
};

namespace {

// e(t) = Σ_k q_k step basis_k(t) for every vector of a DCT block, then
// reconstruction = float(prediction + e): the one reconstruction both sides use.
void ReconstructDct(const ResidualLevels& block, const std::vector<double>& basis, double step,
                    int32_t vertex_count, std::span<const double> prediction, std::span<float> out,
                    int threads) {
  const int n = block.frames;
  const int64_t vectors = int64_t{vertex_count} * 3;
  ForChunks(vectors, kVectorsPerChunk, n, threads, [&](int64_t i0, int64_t i1) {
    thread_local std::vector<double> e;
    e.assign(static_cast<size_t>(i1 - i0) * n, 0.0);
    for (int64_t i = i0; i < i1; ++i) {
      double* ei = e.data() + (i - i0) * n;
      for (uint32_t j = block.offset[i], k = 0; j < block.offset[i + 1]; ++j, ++k) {
        if (block.levels[j] == 0) continue;
        const double c = static_cast<double>(block.levels[j]) * step;
        const double* bk = basis.data() + static_cast<size_t>(k) * n;
        for (int t = 0; t < n; ++t) ei[t] += c * bk[t];
      }
    }
    for (int t = 0; t < n; ++t) {
      const size_t row = static_cast<size_t>(t) * vectors;
      for (int64_t i = i0; i < i1; ++i)
        out[row + i] = static_cast<float>(prediction[row + i] + e[(i - i0) * n + t]);
    }
  });
}

// kTemporal: last += level * step and reconstruction = float(prediction + last), frame by frame.
void ReconstructTemporal(const ResidualLevels& block, double step, std::vector<double>& last,
                         std::span<const double> prediction, std::span<float> out, int threads) {
  const int64_t values = static_cast<int64_t>(last.size());
  ForChunks(values, kVectorsPerChunk * 8, block.frames, threads, [&](int64_t j0, int64_t j1) {
    for (int32_t t = 0; t < block.frames; ++t) {
      const size_t row = static_cast<size_t>(t) * values;
      for (int64_t j = j0; j < j1; ++j) {
        last[j] += static_cast<double>(block.levels[row + j]) * step;
        out[row + j] = static_cast<float>(prediction[row + j] + last[j]);
      }
    }
  });
}

}  // namespace

ResidualEncoder::ResidualEncoder(int32_t vertex_count, const ResidualCodingParams& params) {
  state_.emplace_back(vertex_count, params);
}
ResidualEncoder::~ResidualEncoder() = default;

void ResidualEncoder::EncodeBlock(BinEncoder& enc, const Animation& anim, int32_t frame,
                                  int32_t frames, std::span<const double> prediction,
                                  std::span<float> reconstruction, int threads) {
  State& s = state_.front();
  const ResidualCodingParams& p = s.p;
  const int32_t n_vertices = s.vertex_count;
  const int64_t vectors = int64_t{n_vertices} * 3;
  if (p.mode == ResidualMode::kTemporal) {
    // Closed loop per value (independent of the contexts), then the context coding of the frame.
    ResidualLevels& b = s.block;
    b.frames = frames;
    b.levels.assign(static_cast<size_t>(frames) * vectors, 0);
    for (int32_t t = 0; t < frames; ++t) {
      const size_t row = static_cast<size_t>(t) * vectors;
      const float* original = anim.position(frame + t, 0);
      ForChunks(vectors, kVectorsPerChunk * 8, 1, threads, [&](int64_t j0, int64_t j1) {
        for (int64_t j = j0; j < j1; ++j) {
          const double e = original[j] - prediction[row + j];
          const int64_t q = DeadZoneQuantise(e - s.last[j], p.step, p.rounding);
          b.levels[row + j] = q;
          s.last[j] += static_cast<double>(q) * p.step;
          reconstruction[row + j] = static_cast<float>(prediction[row + j] + s.last[j]);
        }
      });
      int64_t previous[3] = {0, 0, 0};
      for (int64_t j = 0; j < vectors; ++j) {
        const int64_t q = b.levels[row + j];
        s.temporal.level[LevelContext(previous[j % 3])].Encode(enc, q);
        previous[j % 3] = q;
      }
    }
    return;
  }
  // DCT: forward transform and quantisation per vector (parallel), levels kept up to the last
  // non-zero one; then the context coding in vector order; then the shared reconstruction.
  const int n = frames;
  const std::vector<double>& basis = s.tables.Get(n);
  const int64_t chunks = (vectors + kVectorsPerChunk - 1) / kVectorsPerChunk;
  std::vector<std::vector<int64_t>> chunk_levels(chunks);
  std::vector<uint32_t> counts(vectors);
  ForChunks(vectors, kVectorsPerChunk, n * n, threads, [&](int64_t i0, int64_t i1) {
    std::vector<int64_t>& levels = chunk_levels[i0 / kVectorsPerChunk];
    levels.clear();
    std::vector<double> e(n);
    std::vector<int64_t> q(n);
    for (int64_t i = i0; i < i1; ++i) {
      for (int t = 0; t < n; ++t)
        e[t] = anim.position(frame + t, 0)[i] - prediction[static_cast<size_t>(t) * vectors + i];
      uint32_t count = 0;
      for (int k = 0; k < n; ++k) {
        double c = 0;
        for (int t = 0; t < n; ++t) c += basis[k * n + t] * e[t];
        q[k] = DeadZoneQuantise(c, p.step, p.rounding);
        if (q[k] != 0) count = k + 1;
      }
      counts[i] = count;
      levels.insert(levels.end(), q.begin(), q.begin() + count);
    }
  });
  ResidualLevels& b = s.block;
  b.frames = n;
  b.offset.assign(vectors + 1, 0);
  b.levels.clear();
  for (const auto& levels : chunk_levels)
    b.levels.insert(b.levels.end(), levels.begin(), levels.end());
  for (int64_t i = 0; i < vectors; ++i) b.offset[i + 1] = b.offset[i] + counts[i];
  uint64_t previous_count[3] = {0, 0, 0};
  for (int64_t i = 0; i < vectors; ++i) {
    const std::span<const int64_t> q(b.levels.data() + b.offset[i], counts[i]);
    EncodeCoefficients(enc, s.dct, q, counts[i], previous_count[i % 3]);
    previous_count[i % 3] = counts[i];
  }
  ReconstructDct(b, basis, p.step, n_vertices, prediction, reconstruction, threads);
}

ResidualDecoder::ResidualDecoder(int32_t vertex_count, const ResidualCodingParams& params) {
  state_.emplace_back(vertex_count, params);
}
ResidualDecoder::~ResidualDecoder() = default;

void ResidualDecoder::DecodeBlock(BinDecoder& dec, int32_t frames, ResidualLevels& b) {
  State& s = state_.front();
  const int64_t vectors = int64_t{s.vertex_count} * 3;
  b.frames = frames;
  if (s.p.mode == ResidualMode::kTemporal) {
    b.levels.resize(static_cast<size_t>(frames) * vectors);
    for (int32_t t = 0; t < frames; ++t) {
      int64_t previous[3] = {0, 0, 0};
      int64_t* row = b.levels.data() + static_cast<size_t>(t) * vectors;
      for (int64_t j = 0; j < vectors; ++j) {
        const int64_t q = s.temporal.level[LevelContext(previous[j % 3])].Decode(dec);
        row[j] = q;
        previous[j % 3] = q;
      }
    }
    return;
  }
  b.offset.resize(vectors + 1);
  b.offset[0] = 0;
  b.levels.clear();
  std::vector<int64_t> q(frames);
  uint64_t previous_count[3] = {0, 0, 0};
  for (int64_t i = 0; i < vectors; ++i) {
    const uint64_t count = DecodeCoefficients(dec, s.dct, frames, previous_count[i % 3], q);
    previous_count[i % 3] = count;
    b.levels.insert(b.levels.end(), q.begin(), q.begin() + static_cast<int64_t>(count));
    b.offset[i + 1] = static_cast<uint32_t>(b.levels.size());
  }
}

void ResidualDecoder::Reconstruct(const ResidualLevels& b, std::span<const double> prediction,
                                  std::span<float> reconstruction, int threads) {
  State& s = state_.front();
  if (s.p.mode == ResidualMode::kTemporal)
    ReconstructTemporal(b, s.p.step, s.last, prediction, reconstruction, threads);
  else
    ReconstructDct(b, s.tables.Get(b.frames), s.p.step, s.vertex_count, prediction, reconstruction,
                   threads);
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
                     std::span<float> reconstruction, int threads) {
  ResidualEncoder encoder(anim.vertex_count, p);
  const size_t frame_size = static_cast<size_t>(anim.vertex_count) * 3;
  for (int32_t b0 = 0; b0 < frames; b0 += ResidualBlockFrames(p)) {
    const int32_t n = std::min(ResidualBlockFrames(p), frames - b0);
    encoder.EncodeBlock(enc, anim, first + b0, n,
                        prediction.subspan(b0 * frame_size, n * frame_size),
                        reconstruction.subspan(b0 * frame_size, n * frame_size), threads);
  }
}

void DecodeResiduals(BinDecoder& dec, int32_t n_vertices, int32_t frames,
                     std::span<const double> prediction, const ResidualCodingParams& p,
                     std::span<float> reconstruction) {
  ResidualDecoder decoder(n_vertices, p);
  ResidualLevels block;
  const size_t frame_size = static_cast<size_t>(n_vertices) * 3;
  for (int32_t b0 = 0; b0 < frames; b0 += ResidualBlockFrames(p)) {
    const int32_t n = std::min(ResidualBlockFrames(p), frames - b0);
    decoder.DecodeBlock(dec, n, block);
    decoder.Reconstruct(block, prediction.subspan(b0 * frame_size, n * frame_size),
                        reconstruction.subspan(b0 * frame_size, n * frame_size), 1);
  }
}

}  // namespace famc

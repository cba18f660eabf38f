#include "residuals/residual_segment.h"

#include <algorithm>
#include <array>
#include <numbers>
#include <string>

#include "bitstream/byte_io.h"
#include "residuals/ld_coder.h"
#include "residuals/ld_predictors.h"
#include "residuals/residual_coder.h"
#include "residuals/transform_coder.h"

namespace famc {

namespace {

// Adaptive state of every block coder of a segment.
struct CoderStates {
  DctCoderState dct;
  TemporalCoderState temporal;
  TransformCoderState lift, dct_ld, lift_ld;
  LdCoderState ld;
};

void EncodeOneBlock(BinEncoder& enc, CoderStates& s, ResidualMode mode, const ResidualBlock& b) {
  switch (mode) {
    case ResidualMode::kDct:
      return EncodeDctBlock(enc, s.dct, b);
    case ResidualMode::kTemporal:
      return EncodeTemporalBlock(enc, s.temporal, b);
    case ResidualMode::kLift:
      return EncodeTransformBlock(enc, s.lift, b, TimeTransform::kLifting, false);
    case ResidualMode::kLd:
      return EncodeLdBlock(enc, s.ld, b);
    case ResidualMode::kDctLd:
      return EncodeTransformBlock(enc, s.dct_ld, b, TimeTransform::kDct, true);
    case ResidualMode::kLiftLd:
    default:
      return EncodeTransformBlock(enc, s.lift_ld, b, TimeTransform::kLifting, true);
  }
}

void DecodeOneBlock(BinDecoder& dec, CoderStates& s, ResidualMode mode, const ResidualBlock& b) {
  switch (mode) {
    case ResidualMode::kDct:
      return DecodeDctBlock(dec, s.dct, b);
    case ResidualMode::kTemporal:
      return DecodeTemporalBlock(dec, s.temporal, b);
    case ResidualMode::kLift:
      return DecodeTransformBlock(dec, s.lift, b, TimeTransform::kLifting, false);
    case ResidualMode::kLd:
      return DecodeLdBlock(dec, s.ld, b);
    case ResidualMode::kDctLd:
      return DecodeTransformBlock(dec, s.dct_ld, b, TimeTransform::kDct, true);
    case ResidualMode::kLiftLd:
    default:
      return DecodeTransformBlock(dec, s.lift_ld, b, TimeTransform::kLifting, true);
  }
}

ResidualBlock MakeBlock(int32_t vertex_count, const ResidualSegmentParams& p,
                        const ResidualTools* tools, std::span<const double> prediction,
                        std::span<double> decoded) {
  ResidualBlock b;
  b.vertex_count = vertex_count;
  b.step = p.step;
  b.rounding = p.rounding;
  b.neighbour_contexts = p.neighbour_contexts;
  b.layers = tools ? &tools->layers : nullptr;
  b.weights = tools ? &tools->weights : nullptr;
  b.prediction = prediction;
  b.decoded = decoded;
  return b;
}

double SquaredError(const ResidualBlock& b) {
  double d = 0;
  const size_t begin = b.Index(b.first, 0, 0), end = b.Index(b.first + b.frames, 0, 0);
  for (size_t i = begin; i < end; ++i) {
    const double e = b.target[i] - b.decoded[i];
    d += e * e;
  }
  return d;
}

}  // namespace

ResidualTools BuildResidualTools(int32_t vertex_count, std::span<const Triangle> triangles,
                                 std::span<const float> key_frame, int32_t layer_count,
                                 LdWeights weights) {
  ResidualTools tools;
  tools.layers = BuildLayerDecomposition(vertex_count, triangles, layer_count);
  tools.weights = weights == LdWeights::kLeastSquares
                      ? LeastSquaresContextWeights(tools.layers, key_frame)
                      : UniformContextWeights(tools.layers);
  return tools;
}

bool ModeNeedsTools(ResidualMode mode) {
  return mode != ResidualMode::kDct && mode != ResidualMode::kTemporal;
}

std::vector<uint8_t> EncodeResidualSegment(int32_t vertex_count, int32_t frames,
                                           std::span<const double> target,
                                           std::span<const double> prediction,
                                           const ResidualSegmentParams& p,
                                           const ResidualTools* tools, std::span<double> decoded,
                                           ResidualBlockCounts* counts) {
  std::fill(decoded.begin(), decoded.end(), 0.0);
  ResidualBlock b = MakeBlock(vertex_count, p, tools, prediction, decoded);
  b.target = target;
  CoderStates states;
  ByteWriter out;
  std::vector<ResidualMode> candidates;
  if (p.mode != ResidualMode::kAuto) {
    candidates.push_back(p.mode);
  } else {
    for (int m = 0; m < kCodedResidualModeCount; ++m)
      if (tools || !ModeNeedsTools(static_cast<ResidualMode>(m)))
        candidates.push_back(static_cast<ResidualMode>(m));
  }
  // λ: squared error per bit at high rate for a uniform quantiser of step Δ, (ln 2 / 6) Δ².
  const double lambda = std::numbers::ln2 / 6 * p.step * p.step;
  // Auto tries every mode on every kFullTrialPeriod-th block; in between only the modes that
  // cost at most kTrialMargin times the best at the last full trial.
  constexpr int kFullTrialPeriod = 4;
  constexpr double kTrialMargin = 1.05;
  std::array<double, kCodedResidualModeCount> relative_cost;
  relative_cost.fill(1.0);
  std::vector<double> best_decoded;
  for (int32_t first = 0, index = 0; first < frames; first += p.block_frames, ++index) {
    b.first = first;
    b.frames = std::min(p.block_frames, frames - first);
    const size_t begin = b.Index(first, 0, 0), end = b.Index(first + b.frames, 0, 0);
    const bool full = index % kFullTrialPeriod == 0;
    std::array<double, kCodedResidualModeCount> cost_of;
    cost_of.fill(-1);
    ResidualMode best_mode = candidates.front();
    std::vector<uint8_t> best_bytes;
    CoderStates best_states;
    double best_cost = 0;
    for (ResidualMode mode : candidates) {
      if (!full && relative_cost[static_cast<int>(mode)] > kTrialMargin) continue;
      CoderStates trial = candidates.size() == 1 ? std::move(states) : states;
      BinEncoder enc;
      EncodeOneBlock(enc, trial, mode, b);
      std::vector<uint8_t> bytes = enc.Finish();
      const double cost = SquaredError(b) + lambda * 8.0 * static_cast<double>(bytes.size());
      cost_of[static_cast<int>(mode)] = cost;
      if (best_bytes.empty() || cost < best_cost) {
        best_cost = cost;
        best_mode = mode;
        best_bytes = std::move(bytes);
        best_states = std::move(trial);
        best_decoded.assign(decoded.begin() + begin, decoded.begin() + end);
      }
    }
    if (full)
      for (int m = 0; m < kCodedResidualModeCount; ++m)
        relative_cost[m] = cost_of[m] >= 0 && best_cost > 0 ? cost_of[m] / best_cost : 1e300;
    std::copy(best_decoded.begin(), best_decoded.end(), decoded.begin() + begin);
    states = std::move(best_states);
    out.PutU8(static_cast<uint8_t>(best_mode));
    out.PutVarint(best_bytes.size());
    out.PutBytes(best_bytes);
    if (counts) ++(*counts)[static_cast<int>(best_mode)];
  }
  return out.Take();
}

struct ResidualSegmentDecoder::State {
  State(std::span<const uint8_t> payload, int32_t v, int32_t f, const ResidualSegmentParams& p,
        const ResidualTools* t)
      : reader(payload, "chunk RESI"), vertex_count(v), frames(f), params(p), tools(t) {}
  ByteReader reader;
  int32_t vertex_count, frames;
  ResidualSegmentParams params;
  const ResidualTools* tools;
  CoderStates coders;
  int32_t next = 0;  // index of the next block
  // The frames a block reads: the previous block's last frame (none for the first block), then
  // the block's own frames.
  std::vector<double> prediction, decoded;
};

ResidualSegmentDecoder::ResidualSegmentDecoder(std::span<const uint8_t> payload,
                                               int32_t vertex_count, int32_t frames,
                                               const ResidualSegmentParams& params,
                                               const ResidualTools* tools) {
  state_.emplace_back(payload, vertex_count, frames, params, tools);
}
ResidualSegmentDecoder::~ResidualSegmentDecoder() = default;

int32_t ResidualSegmentDecoder::block_count() const {
  const State& s = state_.front();
  return (s.frames + s.params.block_frames - 1) / s.params.block_frames;
}

int32_t ResidualSegmentDecoder::block_frames(int32_t index) const {
  const State& s = state_.front();
  return std::min(s.params.block_frames, s.frames - index * s.params.block_frames);
}

Status ResidualSegmentDecoder::DecodeBlock(std::span<const double> prediction,
                                           std::span<double> decoded, ResidualBlockCounts* counts) {
  State& s = state_.front();
  const int32_t index = s.next++;
  const std::string name = "chunk RESI block " + std::to_string(index);
  if (index >= block_count()) return CorruptDataError(name + ": past the segment's last block");
  ResidualBlock b = MakeBlock(s.vertex_count, s.params, s.tools, {}, {});
  b.first = index * s.params.block_frames;
  b.frames = block_frames(index);
  const size_t frame_size = static_cast<size_t>(s.vertex_count) * 3;
  const size_t block_size = static_cast<size_t>(b.frames) * frame_size;
  if (prediction.size() != block_size || decoded.size() != block_size)
    return InternalError(name + ": buffers of the wrong size");
  // The window starts at the previous frame (kept from the last block) or at the block.
  const size_t kept = b.first > 0 ? frame_size : 0;
  b.base = b.first > 0 ? b.first - 1 : 0;
  if (kept > 0) {
    std::copy(s.prediction.end() - static_cast<ptrdiff_t>(kept), s.prediction.end(),
              s.prediction.begin());
    std::copy(s.decoded.end() - static_cast<ptrdiff_t>(kept), s.decoded.end(), s.decoded.begin());
  }
  s.prediction.resize(kept + block_size);
  s.decoded.resize(kept + block_size);
  std::copy(prediction.begin(), prediction.end(), s.prediction.begin() + kept);
  std::fill(s.decoded.begin() + kept, s.decoded.end(), 0.0);
  b.prediction = s.prediction;
  b.decoded = s.decoded;

  FAMC_ASSIGN_OR_RETURN(const uint8_t mode_byte, s.reader.GetU8());
  if (mode_byte >= kCodedResidualModeCount)
    return CorruptDataError(name + ": unknown residual mode " + std::to_string(mode_byte));
  const ResidualMode mode = static_cast<ResidualMode>(mode_byte);
  if (!s.tools && ModeNeedsTools(mode))
    return CorruptDataError(name + ": mode " + ResidualModeName(mode) +
                            " is not allowed by the stream's residual mode");
  FAMC_ASSIGN_OR_RETURN(const uint64_t size, s.reader.GetVarint());
  FAMC_ASSIGN_OR_RETURN(const std::span<const uint8_t> bytes, s.reader.GetBytes(size));
  BinDecoder dec(bytes);
  DecodeOneBlock(dec, s.coders, mode, b);
  if (dec.failed()) return CorruptDataError(name + " (" + ResidualModeName(mode) + ") is corrupt");
  if (counts) ++(*counts)[mode_byte];
  std::copy(s.decoded.begin() + kept, s.decoded.end(), decoded.begin());
  return Status::Ok();
}

Status ResidualSegmentDecoder::Finish() const {
  const State& s = state_.front();
  if (!s.reader.at_end())
    return CorruptDataError("chunk RESI: " + std::to_string(s.reader.remaining()) +
                            " bytes after the last block");
  return Status::Ok();
}

Status DecodeResidualSegment(std::span<const uint8_t> payload, int32_t vertex_count, int32_t frames,
                             std::span<const double> prediction, const ResidualSegmentParams& p,
                             const ResidualTools* tools, std::span<double> decoded,
                             ResidualBlockCounts* counts) {
  ResidualSegmentDecoder decoder(payload, vertex_count, frames, p, tools);
  const size_t frame_size = static_cast<size_t>(vertex_count) * 3;
  for (int32_t index = 0; index < decoder.block_count(); ++index) {
    const size_t offset = static_cast<size_t>(index) * p.block_frames * frame_size;
    const size_t size = static_cast<size_t>(decoder.block_frames(index)) * frame_size;
    FAMC_RETURN_IF_ERROR(decoder.DecodeBlock(prediction.subspan(offset, size),
                                             decoded.subspan(offset, size), counts));
  }
  return decoder.Finish();
}

}  // namespace famc

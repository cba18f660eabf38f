#include "residuals/residual_segment.h"

#include <algorithm>
#include <array>
#include <numbers>
#include <string>

#include "bitstream/byte_io.h"
#include "residuals/ld_coder.h"
#include "residuals/residual_coder.h"
#include "residuals/ld_predictors.h"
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

void EncodeBlock(BinEncoder& enc, CoderStates& s, ResidualMode mode, const ResidualBlock& b) {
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

void DecodeBlock(BinDecoder& dec, CoderStates& s, ResidualMode mode, const ResidualBlock& b) {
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
                                           const ResidualTools* tools,
                                           std::span<double> decoded,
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
      EncodeBlock(enc, trial, mode, b);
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

Status DecodeResidualSegment(std::span<const uint8_t> payload, int32_t vertex_count,
                             int32_t frames, std::span<const double> prediction,
                             const ResidualSegmentParams& p, const ResidualTools* tools,
                             std::span<double> decoded, ResidualBlockCounts* counts) {
  std::fill(decoded.begin(), decoded.end(), 0.0);
  ResidualBlock b = MakeBlock(vertex_count, p, tools, prediction, decoded);
  CoderStates states;
  ByteReader r(payload, "chunk RESI");
  for (int32_t first = 0, index = 0; first < frames; first += p.block_frames, ++index) {
    b.first = first;
    b.frames = std::min(p.block_frames, frames - first);
    const std::string name = "chunk RESI block " + std::to_string(index);
    FAMC_ASSIGN_OR_RETURN(const uint8_t mode_byte, r.GetU8());
    if (mode_byte >= kCodedResidualModeCount)
      return CorruptDataError(name + ": unknown residual mode " + std::to_string(mode_byte));
    const ResidualMode mode = static_cast<ResidualMode>(mode_byte);
    if (!tools && ModeNeedsTools(mode))
      return CorruptDataError(name + ": mode " + ResidualModeName(mode) +
                              " is not allowed by the stream's residual mode");
    FAMC_ASSIGN_OR_RETURN(const uint64_t size, r.GetVarint());
    FAMC_ASSIGN_OR_RETURN(const std::span<const uint8_t> bytes, r.GetBytes(size));
    BinDecoder dec(bytes);
    DecodeBlock(dec, states, mode, b);
    if (dec.failed()) return CorruptDataError(name + " (" + ResidualModeName(mode) + ") is corrupt");
    if (counts) ++(*counts)[mode_byte];
  }
  if (!r.at_end())
    return CorruptDataError("chunk RESI: " + std::to_string(r.remaining()) +
                            " bytes after the last block");
  return Status::Ok();
}

}  // namespace famc

// Format-2 residual coding of one segment (DESIGN.md 4.5): the segment's frames are cut into
// blocks of `block_frames`; each block is coded by one of the coded modes (dct, temporal, lift,
// ld, dct-ld, lift-ld), fixed or, for ResidualMode::kAuto, the one of least rate-distortion
// cost J = D + λ R at the segment's step (D the squared error of the block, R its bits). The
// adaptive state of every mode carries over from block to block; every block may use the
// previous block's decoded frames as its temporal reference, whichever mode made them.
//
// To save time, auto tries every mode on every fourth block only, and in between the modes within
// 5 % of the best at the last full trial.
//
// Payload (after the segment index): per block, u8 mode, varint byte count, that many bytes of
// one BinEncoder stream.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "famc/decoder.h"
#include "famc/options.h"
#include "famc/status.h"
#include "residuals/ld_layers.h"
#include "residuals/residual_block.h"

namespace famc {

// Connectivity-derived data of the LD-ordered modes, shared by every segment of a stream.
struct ResidualTools {
  LayerDecomposition layers;
  ContextWeights weights;  // the stream's LdWeights
};
// Builds the tools from the decoded key frame (V x 3) and triangles.
ResidualTools BuildResidualTools(int32_t vertex_count, std::span<const Triangle> triangles,
                                 std::span<const float> key_frame, int32_t layer_count,
                                 LdWeights weights);
// True when `mode` (a block's) needs the ResidualTools.
bool ModeNeedsTools(ResidualMode mode);

struct ResidualSegmentParams {
  double step = 1e-3;
  double rounding = 0.3;
  int32_t block_frames = 32;
  ResidualMode mode = ResidualMode::kAuto;
  bool neighbour_contexts = true;  // ResidualBlock::neighbour_contexts
};

// Encoder: target = residuals to code, prediction = skinning prediction (read by the LD
// predictors only), both frames x V x 3 of the segment. Writes the decoded residuals (what the
// decoder will have, bit for bit) into `decoded` (same size) and returns the payload. `tools`
// may be null when params.mode is kDct or kTemporal.
std::vector<uint8_t> EncodeResidualSegment(int32_t vertex_count, int32_t frames,
                                           std::span<const double> target,
                                           std::span<const double> prediction,
                                           const ResidualSegmentParams& params,
                                           const ResidualTools* tools, std::span<double> decoded,
                                           ResidualBlockCounts* counts = nullptr);

// Decoder mirror, block by block: the blocks of one segment's payload in order, each into the
// caller's buffers, holding only the previous block's last frame (the temporal reference of the
// next block; every mode reads the decoded residuals and the skinning prediction of frames t and
// t - 1 only). Decodes exactly what DecodeResidualSegment does. One per segment; not thread-safe.
class ResidualSegmentDecoder {
 public:
  // `payload` and `tools` must outlive the decoder; `tools` may be null, then any block needing
  // them is an error.
  ResidualSegmentDecoder(std::span<const uint8_t> payload, int32_t vertex_count, int32_t frames,
                         const ResidualSegmentParams& params, const ResidualTools* tools);
  ~ResidualSegmentDecoder();

  int32_t block_count() const;
  // Frames of block `index`: [index * block_frames, ...) within the segment.
  int32_t block_frames(int32_t index) const;
  // Decodes the next block: `prediction` (the block's frames x V x 3) in, the decoded residuals
  // (same size) out. Errors name the block and what is wrong; `counts` (may be null) is
  // incremented for the block's mode.
  Status DecodeBlock(std::span<const double> prediction, std::span<double> decoded,
                     ResidualBlockCounts* counts = nullptr);
  // After the last block: an error when bytes follow it.
  Status Finish() const;

 private:
  struct State;
  std::vector<State> state_;  // one element
};

// Decoder mirror; `tools` may be null, then any block needing them is an error. Errors name the
// segment's block and what is wrong.
Status DecodeResidualSegment(std::span<const uint8_t> payload, int32_t vertex_count, int32_t frames,
                             std::span<const double> prediction,
                             const ResidualSegmentParams& params, const ResidualTools* tools,
                             std::span<double> decoded, ResidualBlockCounts* counts = nullptr);

}  // namespace famc

// Residual coding (DESIGN.md 4.5): the difference between the original positions and the
// skinning prediction. This file holds the two coders of format version 1, usable per block
// (ResidualBlock) by the format-2 segment coder (residuals/residual_segment.h) too:
//   DCT       DCT-II along time over blocks of frames, dead-zone quantised, coefficients coded
//             per vertex and axis (count of the last non-zero, then the levels by band);
//   temporal  closed-loop previous-frame (DPCM) prediction, dead-zone quantised.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "entropy/binarization.h"
#include "entropy/cabac.h"
#include "famc/animation.h"
#include "famc/options.h"
#include "residuals/residual_block.h"

namespace famc {

struct ResidualCodingParams {
  double step = 1e-3;  // quantisation step (position units)
  ResidualMode mode = ResidualMode::kDct;
  int32_t dct_block = 32;
  // Dead zone: a value x is quantised to sign(x) floor(|x| / step + rounding); 0.5 is plain
  // rounding, smaller values widen the zero bin (fewer, cheaper non-zero levels).
  double rounding = 0.3;
};

// Adaptive state of the DCT coder, carried from block to block of a segment.
struct DctCoderState {
  DctCoderState();
  std::vector<UnsignedCoder> count;
  std::vector<SignedCoder> level;
  std::vector<UnsignedCoder> last_level;
};
// Adaptive state of the temporal coder.
struct TemporalCoderState {
  std::vector<SignedCoder> level = std::vector<SignedCoder>(3, SignedCoder(14, 0));
};

// One block (vertices in index order, DCT of length block.frames).
void EncodeDctBlock(BinEncoder& encoder, DctCoderState& state, const ResidualBlock& block);
void DecodeDctBlock(BinDecoder& decoder, DctCoderState& state, const ResidualBlock& block);
// One block of frames, each predicted from the previous frame's decoded residual (zeros before
// the segment's first frame).
void EncodeTemporalBlock(BinEncoder& encoder, TemporalCoderState& state,
                         const ResidualBlock& block);
void DecodeTemporalBlock(BinDecoder& decoder, TemporalCoderState& state,
                         const ResidualBlock& block);

// Format 1: codes the residuals of frames [first, first + frames) of `animation` against
// `prediction` (frames * V * 3 doubles) and writes the decoded positions into `reconstruction`
// (frames * V * 3 floats), exactly as DecodeResiduals will. params.mode must be kDct or
// kTemporal.
void EncodeResiduals(BinEncoder& encoder, const Animation& animation, int32_t first, int32_t frames,
                     std::span<const double> prediction, const ResidualCodingParams& params,
                     std::span<float> reconstruction);

// Mirror of EncodeResiduals. Check decoder.overrun() afterwards.
void DecodeResiduals(BinDecoder& decoder, int32_t vertex_count, int32_t frames,
                     std::span<const double> prediction, const ResidualCodingParams& params,
                     std::span<float> reconstruction);

// Writes float(prediction) into reconstruction (the qr == 0 case: no residuals).
void ReconstructWithoutResiduals(std::span<const double> prediction,
                                 std::span<float> reconstruction);
// reconstruction = float(prediction + decoded).
void ReconstructWithResiduals(std::span<const double> prediction, std::span<const double> decoded,
                              std::span<float> reconstruction);

}  // namespace famc

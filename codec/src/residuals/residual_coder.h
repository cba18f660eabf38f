// Residual coding (docs/DESIGN.md 4.5): the difference between the original positions and the
// skinning prediction. This file holds the two coders of format version 1, usable per block
// (ResidualBlock) by the format-2 segment coder (residuals/residual_segment.h) too:
//   DCT       DCT-II along time over blocks of frames, dead-zone quantised, coefficients coded
//             per vertex and axis (count of the last non-zero, then the levels by band);
//   temporal  closed-loop previous-frame (DPCM) prediction, dead-zone quantised.
//
// A format-1 segment is coded block by block (ResidualBlockFrames frames each, the last one
// shorter) over one entropy coder, so that the encoder and the decoder hold one block of frames
// at a time: the quantisation and the reconstruction of a block are independent per vertex and
// axis (spread over threads), only the context coding is sequential (ResidualEncoder,
// ResidualDecoder). The stream is the same as coding the whole segment in one walk.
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

// Format 2, one block (vertices in index order, DCT of length block.frames).
void EncodeDctBlock(BinEncoder& encoder, DctCoderState& state, const ResidualBlock& block);
void DecodeDctBlock(BinDecoder& decoder, DctCoderState& state, const ResidualBlock& block);
// Format 2, one block of frames, each predicted from the previous frame's decoded residual (zeros
// before the segment's first frame).
void EncodeTemporalBlock(BinEncoder& encoder, TemporalCoderState& state,
                         const ResidualBlock& block);
void DecodeTemporalBlock(BinDecoder& decoder, TemporalCoderState& state,
                         const ResidualBlock& block);

// Format 1: frames per block, the DCT block length, or a fixed small count for kTemporal.
// params.mode must be kDct or kTemporal.
int32_t ResidualBlockFrames(const ResidualCodingParams& params);

// Format 1: the quantised residuals of one block of `frames` frames over V vertices. kDct: vector
// i = v * 3 + axis has the levels levels[offset[i] .. offset[i + 1]) of its first DCT
// coefficients (up to the last non-zero one). kTemporal: levels[(t * V + v) * 3 + axis].
struct ResidualLevels {
  int32_t frames = 0;
  std::vector<uint32_t> offset;
  std::vector<int64_t> levels;
};

// Format 1: context state and closed-loop state of one segment's residual coding; blocks are
// coded in order. Not thread-safe (one per segment); the `threads` arguments only spread
// independent work.
class ResidualEncoder {
 public:
  ResidualEncoder(int32_t vertex_count, const ResidualCodingParams& params);
  ~ResidualEncoder();
  // Codes frames [frame, frame + frames) of `animation` against `prediction` (frames * V * 3)
  // and writes the decoded positions into `reconstruction` (frames * V * 3), exactly as
  // ResidualDecoder will. `frames` <= ResidualBlockFrames (the segment's last block may be
  // shorter).
  void EncodeBlock(BinEncoder& encoder, const Animation& animation, int32_t frame, int32_t frames,
                   std::span<const double> prediction, std::span<float> reconstruction,
                   int threads);

 private:
  struct State;
  std::vector<State> state_;  // one element (a vector keeps the header light)
};

class ResidualDecoder {
 public:
  ResidualDecoder(int32_t vertex_count, const ResidualCodingParams& params);
  ~ResidualDecoder();
  // Entropy decoding of the next block (sequential). Check decoder.failed() afterwards.
  void DecodeBlock(BinDecoder& decoder, int32_t frames, ResidualLevels& block);
  // reconstruction = float(prediction + residual) for a block from DecodeBlock, in block order
  // (kTemporal carries the decoded residual from one block to the next). May run concurrently
  // with DecodeBlock of the next block.
  void Reconstruct(const ResidualLevels& block, std::span<const double> prediction,
                   std::span<float> reconstruction, int threads);

 private:
  struct State;
  std::vector<State> state_;
};

// Format 1, a whole segment: frames [first, first + frames) of `animation`, blocks in order; each
// block's quantisation and reconstruction spread over `threads` (the bytes do not depend on it).
void EncodeResiduals(BinEncoder& encoder, const Animation& animation, int32_t first, int32_t frames,
                     std::span<const double> prediction, const ResidualCodingParams& params,
                     std::span<float> reconstruction, int threads = 1);
// Mirror of EncodeResiduals. Check decoder.failed() afterwards.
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

// Layered Decomposition residual coding (DESIGN.md 4.5; Stefanoski et al., the LD of the MPEG-4
// FAMC reference) for one block of frames (internal header): frame by frame (each frame a P frame
// referencing the previous decoded frame, the segment's first frame referencing the key frame's
// zero residual), vertices in layer order, each residual predicted by an ld_predictors.h
// predictor, dead-zone quantised in closed loop and coded with PredictiveLevelCoder (contexts by
// layer class, the context vertices' levels in this frame and the vertex's level in the previous
// frame). The block starts with its predictor (2 bypass bits); the encoder picks it by an
// open-loop estimate of the levels' cost.
#pragma once

#include <vector>

#include "entropy/cabac.h"
#include "residuals/coefficient_coder.h"
#include "residuals/ld_predictors.h"
#include "residuals/residual_block.h"

namespace famc {

struct LdCoderState {
  PredictiveLevelCoder levels;
  // Levels of the frame before the block when this coder coded it (contexts), else zeros.
  std::vector<int64_t> previous_levels;
  int32_t previous_frame = -2;
};

// `forced` >= 0 fixes the predictor (tests, measurements); -1 lets the encoder choose.
void EncodeLdBlock(BinEncoder& encoder, LdCoderState& state, const ResidualBlock& block,
                   int forced_predictor = -1);
void DecodeLdBlock(BinDecoder& decoder, LdCoderState& state, const ResidualBlock& block);

}  // namespace famc

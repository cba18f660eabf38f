// Residual blocks transformed along time (DCT or 5/3 lifting), optionally predicted spatially in
// the transform domain by Layered Decomposition (the MPEG-4 FAMC reference's modes DCT+LD and
// lifting+LD), dead-zone quantised, coded with CoefficientVectorCoder (internal header).
//
// Walk: vertices in LayerDecomposition::order, axes x, y, z; per vertex and axis the n
// coefficients c of its residual over the block. With spatial prediction the coded value is
// c - β_b P, P = Σ α_u ĉ_u over the decoded coefficients of the context (uniform α), β_b in
// {0, 1/8, .., 1} per axis and band b chosen by the encoder (open loop, least squares) and sent
// first; the decoded coefficients ĉ = β_b P + step q feed later predictions. The transforms are
// linear, so this equals a spatial prediction of the residual trajectories themselves.
#pragma once

#include "entropy/cabac.h"
#include "residuals/coefficient_coder.h"
#include "residuals/residual_block.h"
#include "residuals/time_transform.h"

namespace famc {

struct TransformCoderState {
  CoefficientVectorCoder coefficients;
};

void EncodeTransformBlock(BinEncoder& encoder, TransformCoderState& state,
                          const ResidualBlock& block, TimeTransform transform, bool spatial);
void DecodeTransformBlock(BinDecoder& decoder, TransformCoderState& state,
                          const ResidualBlock& block, TimeTransform transform, bool spatial);

}  // namespace famc

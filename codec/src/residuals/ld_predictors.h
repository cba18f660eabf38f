// Spatial and spatio-temporal predictors of Layered Decomposition (DESIGN.md 4.5), applied to
// skinning residuals: the residual ê_t(v) of vertex v in frame t is predicted from the decoded
// residuals of its context C(v) (coarser layers, already decoded) in frame t and from frame
// r = t - 1 (the temporal reference; all zeros before the first frame of a segment, the key
// frame having no residual).
//
//   S_t(v) = Σ_u α_u ê_t(u) over u in C(v) (0 for an empty context)
//   delta       ê_r(v)
//   linear      S_t(v) + [ê_r(v) - S_r(v)]        (the reference's default)
//   non-linear  S_t(v) + R [ê_r(v) - S_r(v)], R the rotation between the local frames of the
//               context in frames r and t (built from decoded positions x̂ = p̃ + ê: origin the
//               context mean, z the normal of (mean, c0, c1), x towards c0); linear when the
//               context has fewer than 3 vertices or a frame is degenerate.
//
// The weights α are uniform (the MPEG reference's mean) or, after Bici & Akar (ICIP 2010,
// "weighted spatial prediction"), least-squares weights with linear precision: the sum-to-one
// weights that best reproduce the vertex's own decoded key-frame position from its context,
// regularised towards uniform. Both sides compute them from decoded data only.
// Pure functions; thread-safe.
#pragma once

#include <cstdint>
#include <span>

#include "residuals/ld_layers.h"
#include "residuals/residual_block.h"

namespace famc {

enum class LdPredictor : uint8_t { kDelta = 0, kLinear = 1, kNonLinear = 2 };
inline constexpr int kLdPredictorCount = 3;

ContextWeights UniformContextWeights(const LayerDecomposition& layers);
// key_frame: V x 3 decoded key-frame positions.
ContextWeights LeastSquaresContextWeights(const LayerDecomposition& layers,
                                          std::span<const float> key_frame);

// S(v) = Σ α_u values[u] (xyz) over the context of v; values is V x 3.
void SpatialMean(const LayerDecomposition& layers, const ContextWeights& weights, int32_t v,
                 std::span<const double> values, double out[3]);

// The prediction of ê_t(v). current / reference: V x 3 decoded residuals of frames t and r
// (current valid for the context of v), current_positions / reference_positions: V x 3 skinning
// predictions p̃ of the two frames (only read by kNonLinear).
void PredictResidual(LdPredictor predictor, const LayerDecomposition& layers,
                     const ContextWeights& weights, int32_t v, std::span<const double> current,
                     std::span<const double> reference, std::span<const double> current_prediction,
                     std::span<const double> reference_prediction, double out[3]);

}  // namespace famc

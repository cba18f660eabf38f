// Per-frame barycentre removal before skinning (DESIGN.md 4.3; the MPEG-4 FAMC reference codes
// each frame's barycentre and subtracts it): the cluster transforms and weights are fitted and
// applied in coordinates centred on each frame's decoded barycentre ĝ_f, and ĝ_f is added back
// to the skinning prediction. A weight sum that is not 1 then scales a vertex's distance from the
// barycentre instead of its distance from the origin (which is large when the animation sits far
// from it: chicken crossing is 27 units away with a 2.5 unit diagonal).
//
// ĝ_0 is the mean of the decoded key frame (computed, not sent); ĝ_f, f >= 1, is the mean of the
// original frame quantised with step Δ_T / 4, predicted by 2 ĝ_(f-1) - ĝ_(f-2) (ĝ_0 for f = 1)
// and coded with one adaptive signed coder per axis (chunk CENT).
// Pure functions; thread-safe.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "famc/animation.h"

namespace famc {

// Mean position of each of `frame_count` frames of V x 3 floats: frame_count x 3.
std::vector<double> FrameBarycentres(std::span<const float> positions, int32_t vertex_count,
                                     int32_t frame_count);

// Codes barycentres[3 .. ) (frames 1..F-1; barycentres[0..3) = ĝ_0 is known to the decoder) and
// returns the payload; `decoded` (F x 3) receives ĝ.
std::vector<uint8_t> EncodeBarycentres(std::span<const double> barycentres, double step,
                                       std::vector<double>& decoded);
// Mirror: `key` = ĝ_0, `frame_count` = F. Returns false when the payload is corrupt.
bool DecodeBarycentres(std::span<const uint8_t> payload, const double key[3], int32_t frame_count,
                       double step, std::vector<double>& decoded);

// positions (frame_count x V x 3) minus each frame's barycentre, rounded to float.
std::vector<float> CentredPositions(std::span<const float> positions, int32_t vertex_count,
                                    int32_t frame_count, std::span<const double> barycentres);

// prediction[f] += barycentres[first + f] for `frames` frames of V x 3 doubles.
void AddBarycentres(std::span<double> prediction, int32_t vertex_count, int32_t first,
                    int32_t frames, std::span<const double> barycentres);

}  // namespace famc

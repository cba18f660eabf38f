// Lifting wavelet along time (DESIGN.md 4.5): the MPEG-4 FAMC reference's alternative to the
// DCT. CDF 5/3 (LeGall) lifting with symmetric extension, repeated on the low band (Mallat
// order), any length >= 1 (odd lengths too), in floating point. The bands are scaled
// (low x sqrt 2, high / sqrt 2 per level) so that a uniform quantisation step spends about the
// same squared error per coefficient in every band, as for the orthonormal DCT.
//
// Layout of the coefficients of a length-n signal: [low band of the last level | high band of
// the last level | ... | high band of level 1]; LiftingBandOf gives the level of each index.
// Pure functions; thread-safe.
#pragma once

#include <cstdint>
#include <span>

namespace famc {

// Number of levels used for length n: while the low band has >= 2 samples, up to max 8.
int LiftingLevels(int n);

// In place: signal (n samples) -> coefficients. `scratch` needs n doubles.
void ForwardLifting(std::span<double> x, std::span<double> scratch);
// In place: coefficients -> signal; exact inverse of ForwardLifting up to rounding.
void InverseLifting(std::span<double> x, std::span<double> scratch);

// Band of coefficient index k of a length-n transform: 0 for the final low band, then 1 for
// the coarsest high band .. LiftingLevels(n) for the finest.
int LiftingBandOf(int k, int n);

}  // namespace famc

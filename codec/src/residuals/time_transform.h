// Transforms along time for residual blocks (internal header): the orthonormal DCT-II and the
// 5/3 lifting wavelet (residuals/lifting.h) behind one interface, with the coefficient bands the
// context models use.
// Not thread-safe (caches tables); one instance per coder.
#pragma once

#include <cstdint>
#include <map>
#include <span>
#include <vector>

namespace famc {

enum class TimeTransform : uint8_t { kDct = 0, kLifting = 1 };

// Orthonormal DCT-II basis of length n: basis[k * n + t] = s_k cos(pi (t + 1/2) k / n).
class DctTables {
 public:
  const std::vector<double>& Get(int n);

 private:
  std::map<int, std::vector<double>> tables_;
};

// Band of DCT coefficient k: 0..9 (roughly logarithmic in k).
int DctBand(int k);

class TimeTransformer {
 public:
  explicit TimeTransformer(TimeTransform kind) : kind_(kind) {}
  // x (n samples) -> coefficients, in place.
  void Forward(std::span<double> x);
  // coefficients -> x, in place.
  void Inverse(std::span<double> x);
  // band_of[k] for k < n (values 0..9).
  std::vector<uint8_t> Bands(int n) const;

 private:
  TimeTransform kind_;
  DctTables dct_;
  std::vector<double> scratch_;
};

}  // namespace famc

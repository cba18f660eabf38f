#include "residuals/time_transform.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "residuals/lifting.h"

namespace famc {

const std::vector<double>& DctTables::Get(int n) {
  auto it = tables_.find(n);
  if (it != tables_.end()) return it->second;
  std::vector<double> b(static_cast<size_t>(n) * n);
  for (int k = 0; k < n; ++k) {
    const double s = k == 0 ? std::sqrt(1.0 / n) : std::sqrt(2.0 / n);
    for (int t = 0; t < n; ++t) b[k * n + t] = s * std::cos(std::numbers::pi * (t + 0.5) * k / n);
  }
  return tables_.emplace(n, std::move(b)).first->second;
}

int DctBand(int k) {
  static constexpr std::array<int, 24> kTable = {0, 1, 2, 3, 4, 5, 5, 6, 6, 6, 7, 7,
                                                 7, 7, 7, 8, 8, 8, 8, 8, 8, 8, 9, 9};
  return k < 24 ? kTable[k] : 9;
}

void TimeTransformer::Forward(std::span<double> x) {
  const int n = static_cast<int>(x.size());
  scratch_.resize(n);
  if (kind_ == TimeTransform::kLifting) {
    ForwardLifting(x, scratch_);
    return;
  }
  const std::vector<double>& basis = dct_.Get(n);
  for (int k = 0; k < n; ++k) {
    double c = 0;
    for (int t = 0; t < n; ++t) c += basis[k * n + t] * x[t];
    scratch_[k] = c;
  }
  std::copy(scratch_.begin(), scratch_.end(), x.begin());
}

void TimeTransformer::Inverse(std::span<double> x) {
  const int n = static_cast<int>(x.size());
  scratch_.resize(n);
  if (kind_ == TimeTransform::kLifting) {
    InverseLifting(x, scratch_);
    return;
  }
  const std::vector<double>& basis = dct_.Get(n);
  std::fill(scratch_.begin(), scratch_.end(), 0.0);
  for (int k = 0; k < n; ++k) {
    if (x[k] == 0) continue;
    for (int t = 0; t < n; ++t) scratch_[t] += x[k] * basis[k * n + t];
  }
  std::copy(scratch_.begin(), scratch_.end(), x.begin());
}

std::vector<uint8_t> TimeTransformer::Bands(int n) const {
  std::vector<uint8_t> bands(n);
  for (int k = 0; k < n; ++k)
    bands[k] =
        static_cast<uint8_t>(kind_ == TimeTransform::kLifting ? LiftingBandOf(k, n) : DctBand(k));
  return bands;
}

}  // namespace famc

#include "residuals/lifting.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace famc {

namespace {

constexpr int kMaxLevels = 8;

// One level on x[0, m): evens s_i = x[2i], odds d_i = x[2i+1]; predict d_i -= (s_i + s_i+1) / 2,
// update s_i += (d_i-1 + d_i) / 4, whole-sample symmetric extension at both ends (a missing
// right even neighbour mirrors to s_i, a missing d_-1 to d_0, a missing d_i to d_i-1). Output
// [s | d] in x.
void ForwardLevel(double* x, int m, double* tmp) {
  const int ns = (m + 1) / 2, nd = m / 2;
  double* s = tmp;
  double* d = tmp + ns;
  for (int i = 0; i < ns; ++i) s[i] = x[2 * i];
  for (int i = 0; i < nd; ++i) d[i] = x[2 * i + 1];
  for (int i = 0; i < nd; ++i) d[i] -= 0.5 * (s[i] + s[i + 1 < ns ? i + 1 : i]);
  for (int i = 0; i < ns && nd > 0; ++i) {
    const double left = d[i > 0 ? i - 1 : 0];
    const double right = d[i < nd ? i : nd - 1];
    s[i] += 0.25 * (left + right);
  }
  for (int i = 0; i < ns; ++i) x[i] = s[i] * std::numbers::sqrt2;
  for (int i = 0; i < nd; ++i) x[ns + i] = d[i] / std::numbers::sqrt2;
}

void InverseLevel(double* x, int m, double* tmp) {
  const int ns = (m + 1) / 2, nd = m / 2;
  double* s = tmp;
  double* d = tmp + ns;
  for (int i = 0; i < ns; ++i) s[i] = x[i] / std::numbers::sqrt2;
  for (int i = 0; i < nd; ++i) d[i] = x[ns + i] * std::numbers::sqrt2;
  for (int i = 0; i < ns && nd > 0; ++i) {
    const double left = d[i > 0 ? i - 1 : 0];
    const double right = d[i < nd ? i : nd - 1];
    s[i] -= 0.25 * (left + right);
  }
  for (int i = 0; i < nd; ++i) d[i] += 0.5 * (s[i] + s[i + 1 < ns ? i + 1 : i]);
  for (int i = 0; i < ns; ++i) x[2 * i] = s[i];
  for (int i = 0; i < nd; ++i) x[2 * i + 1] = d[i];
}

}  // namespace

int LiftingLevels(int n) {
  int levels = 0;
  for (int m = n; m >= 2 && levels < kMaxLevels; m = (m + 1) / 2) ++levels;
  return levels;
}

void ForwardLifting(std::span<double> x, std::span<double> scratch) {
  const int n = static_cast<int>(x.size());
  const int levels = LiftingLevels(n);
  for (int level = 0, m = n; level < levels; ++level, m = (m + 1) / 2)
    ForwardLevel(x.data(), m, scratch.data());
}

void InverseLifting(std::span<double> x, std::span<double> scratch) {
  const int n = static_cast<int>(x.size());
  const int levels = LiftingLevels(n);
  int lengths[kMaxLevels + 1];
  lengths[0] = n;
  for (int j = 1; j <= levels; ++j) lengths[j] = (lengths[j - 1] + 1) / 2;
  for (int level = levels; level-- > 0;) InverseLevel(x.data(), lengths[level], scratch.data());
}

int LiftingBandOf(int k, int n) {
  const int levels = LiftingLevels(n);
  int length = n;
  // Walk from the finest high band [ceil(n/2), n) towards the low band.
  for (int j = 1; j <= levels; ++j) {
    const int low = (length + 1) / 2;
    if (k >= low) return levels - j + 1;
    length = low;
  }
  return 0;
}

}  // namespace famc

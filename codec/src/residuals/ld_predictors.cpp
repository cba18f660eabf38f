#include "residuals/ld_predictors.h"

#include <array>
#include <cmath>
#include <vector>

namespace famc {

namespace {

// Least-squares weights of one context: α = 1/k + δ, minimise |r - D δ|² + μ|δ|² with Σδ = 0,
// r = x_v - mean, D the context positions minus their mean, μ = 0.1 trace(DᵀD) / k (keeps
// the weights near uniform where the ring does not determine them). Solved through the KKT
// system by Gaussian elimination with partial pivoting; uniform when it is singular.
constexpr int kMaxLeastSquaresContext = 12;
constexpr double kRegularisation = 0.1;

void FitWeights(std::span<const int32_t> context, int32_t v, std::span<const float> key,
                double* out) {
  const int k = static_cast<int>(context.size());
  for (int i = 0; i < k; ++i) out[i] = 1.0 / k;
  if (k < 2 || k > kMaxLeastSquaresContext) return;
  double mean[3] = {0, 0, 0};
  for (int32_t u : context)
    for (int a = 0; a < 3; ++a) mean[a] += key[static_cast<size_t>(u) * 3 + a] / k;
  std::array<std::array<double, 3>, kMaxLeastSquaresContext> d{};
  double r[3], trace = 0;
  for (int i = 0; i < k; ++i)
    for (int a = 0; a < 3; ++a) {
      d[i][a] = key[static_cast<size_t>(context[i]) * 3 + a] - mean[a];
      trace += d[i][a] * d[i][a];
    }
  for (int a = 0; a < 3; ++a) r[a] = key[static_cast<size_t>(v) * 3 + a] - mean[a];
  if (!(trace > 0)) return;
  const double mu = kRegularisation * trace / k;
  const int n = k + 1;
  double m[kMaxLeastSquaresContext + 1][kMaxLeastSquaresContext + 2] = {};
  for (int i = 0; i < k; ++i) {
    for (int j = 0; j < k; ++j)
      m[i][j] = d[i][0] * d[j][0] + d[i][1] * d[j][1] + d[i][2] * d[j][2] + (i == j ? mu : 0);
    m[i][k] = 1;
    m[k][i] = 1;
    m[i][n] = d[i][0] * r[0] + d[i][1] * r[1] + d[i][2] * r[2];
  }
  for (int c = 0; c < n; ++c) {
    int pivot = c;
    for (int i = c + 1; i < n; ++i)
      if (std::abs(m[i][c]) > std::abs(m[pivot][c])) pivot = i;
    if (!(std::abs(m[pivot][c]) > 1e-12 * (trace + mu))) return;
    if (pivot != c)
      for (int j = 0; j <= n; ++j) std::swap(m[c][j], m[pivot][j]);
    for (int i = 0; i < n; ++i) {
      if (i == c) continue;
      const double f = m[i][c] / m[c][c];
      for (int j = c; j <= n; ++j) m[i][j] -= f * m[c][j];
    }
  }
  for (int i = 0; i < k; ++i) out[i] += m[i][n] / m[i][i];
}

// Local frame of a context in one frame: columns x, y, z (row-major 3x3, frame[a * 3 + col]).
bool LocalFrame(std::span<const int32_t> context, std::span<const double> residual,
                std::span<const double> prediction, double frame[9]) {
  auto position = [&](int32_t u, int a) {
    const size_t i = static_cast<size_t>(u) * 3 + a;
    return prediction[i] + residual[i];
  };
  const double k = static_cast<double>(context.size());
  double mean[3] = {0, 0, 0};
  for (int32_t u : context)
    for (int a = 0; a < 3; ++a) mean[a] += position(u, a) / k;
  double x[3], e1[3];
  for (int a = 0; a < 3; ++a) {
    x[a] = position(context[0], a) - mean[a];
    e1[a] = position(context[1], a) - mean[a];
  }
  double z[3] = {x[1] * e1[2] - x[2] * e1[1], x[2] * e1[0] - x[0] * e1[2],
                 x[0] * e1[1] - x[1] * e1[0]};
  const double nx = std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
  const double nz = std::sqrt(z[0] * z[0] + z[1] * z[1] + z[2] * z[2]);
  if (!(nx > 1e-30) || !(nz > 1e-30 * nx)) return false;
  for (int a = 0; a < 3; ++a) {
    x[a] /= nx;
    z[a] /= nz;
  }
  const double y[3] = {z[1] * x[2] - z[2] * x[1], z[2] * x[0] - z[0] * x[2],
                       z[0] * x[1] - z[1] * x[0]};
  for (int a = 0; a < 3; ++a) {
    frame[a * 3 + 0] = x[a];
    frame[a * 3 + 1] = y[a];
    frame[a * 3 + 2] = z[a];
  }
  return true;
}

}  // namespace

ContextWeights UniformContextWeights(const LayerDecomposition& layers) {
  ContextWeights w;
  w.weight.resize(layers.context.size());
  const int32_t n = static_cast<int32_t>(layers.layer_of_vertex.size());
  for (int32_t v = 0; v < n; ++v) {
    const int32_t b = layers.context_offset[v], e = layers.context_offset[v + 1];
    for (int32_t i = b; i < e; ++i) w.weight[i] = 1.0 / (e - b);
  }
  return w;
}

ContextWeights LeastSquaresContextWeights(const LayerDecomposition& layers,
                                          std::span<const float> key_frame) {
  ContextWeights w;
  w.weight.resize(layers.context.size());
  const int32_t n = static_cast<int32_t>(layers.layer_of_vertex.size());
  for (int32_t v = 0; v < n; ++v)
    FitWeights(layers.ContextOf(v), v, key_frame, w.weight.data() + layers.context_offset[v]);
  return w;
}

void SpatialMean(const LayerDecomposition& layers, const ContextWeights& weights, int32_t v,
                 std::span<const double> values, double out[3]) {
  out[0] = out[1] = out[2] = 0;
  for (int32_t i = layers.context_offset[v]; i < layers.context_offset[v + 1]; ++i) {
    const double* x = values.data() + static_cast<size_t>(layers.context[i]) * 3;
    const double w = weights.weight[i];
    out[0] += w * x[0];
    out[1] += w * x[1];
    out[2] += w * x[2];
  }
}

void PredictResidual(LdPredictor predictor, const LayerDecomposition& layers,
                     const ContextWeights& weights, int32_t v, std::span<const double> current,
                     std::span<const double> reference, std::span<const double> current_prediction,
                     std::span<const double> reference_prediction, double out[3]) {
  const double* own = reference.data() + static_cast<size_t>(v) * 3;
  if (predictor == LdPredictor::kDelta) {
    for (int a = 0; a < 3; ++a) out[a] = own[a];
    return;
  }
  double s_t[3], s_r[3];
  SpatialMean(layers, weights, v, current, s_t);
  SpatialMean(layers, weights, v, reference, s_r);
  double detail[3] = {own[0] - s_r[0], own[1] - s_r[1], own[2] - s_r[2]};
  const std::span<const int32_t> context = layers.ContextOf(v);
  double f_r[9], f_t[9];
  if (predictor == LdPredictor::kNonLinear && context.size() >= 3 &&
      LocalFrame(context, reference, reference_prediction, f_r) &&
      LocalFrame(context, current, current_prediction, f_t)) {
    // detail in the reference frame's local coordinates, then back with the current frame's.
    double local[3];
    for (int c = 0; c < 3; ++c)
      local[c] =
          f_r[0 * 3 + c] * detail[0] + f_r[1 * 3 + c] * detail[1] + f_r[2 * 3 + c] * detail[2];
    for (int a = 0; a < 3; ++a)
      detail[a] = f_t[a * 3 + 0] * local[0] + f_t[a * 3 + 1] * local[1] + f_t[a * 3 + 2] * local[2];
  }
  for (int a = 0; a < 3; ++a) out[a] = s_t[a] + detail[a];
}

}  // namespace famc

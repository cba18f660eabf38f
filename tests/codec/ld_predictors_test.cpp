// LD predictors (residuals/ld_predictors.h): exact where they should be (a spatially constant
// field moving linearly in time for linear, a detail constant in time for linear with any
// temporal change, a rigidly rotating detail for non-linear), and the least-squares weights'
// linear precision.
#include "residuals/ld_predictors.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "synthetic.h"

namespace famc {
namespace {

struct Fixture {
  Animation sheet = testing::WavySheet(12, 2, false);
  LayerDecomposition layers = BuildLayerDecomposition(sheet.vertex_count, sheet.triangles, 6);
  ContextWeights uniform = UniformContextWeights(layers);
  int32_t n = sheet.vertex_count;
  std::vector<double> Field(double (*f)(const float* p, int axis), int frame = 0) const {
    std::vector<double> out(static_cast<size_t>(n) * 3);
    for (int32_t v = 0; v < n; ++v)
      for (int a = 0; a < 3; ++a) out[v * 3 + a] = f(sheet.position(frame, v), a);
    return out;
  }
};

double MaxError(const Fixture& x, LdPredictor p, const std::vector<double>& current,
                const std::vector<double>& reference, const std::vector<double>& cur_pos,
                const std::vector<double>& ref_pos, const ContextWeights& w,
                size_t min_context = 1) {
  double worst = 0;
  for (int32_t v = 0; v < x.n; ++v) {
    if (x.layers.ContextOf(v).size() < min_context) continue;
    double out[3];
    PredictResidual(p, x.layers, w, v, current, reference, cur_pos, ref_pos, out);
    for (int a = 0; a < 3; ++a) worst = std::max(worst, std::abs(out[a] - current[v * 3 + a]));
  }
  return worst;
}

TEST(LdPredictors, LinearIsExactOnAConstantFieldMovingLinearlyAndDeltaIsNot) {
  Fixture x;
  std::vector<double> reference(x.n * 3), current(x.n * 3), zeros(x.n * 3, 0.0);
  for (int32_t i = 0; i < x.n * 3; ++i) {
    reference[i] = 0.01 * (i % 3 + 1);
    current[i] = reference[i] + 0.004;
  }
  EXPECT_LT(MaxError(x, LdPredictor::kLinear, current, reference, zeros, zeros, x.uniform), 1e-15);
  EXPECT_NEAR(MaxError(x, LdPredictor::kDelta, current, reference, zeros, zeros, x.uniform), 0.004,
              1e-12);
}

TEST(LdPredictors, LinearCarriesADetailThatIsConstantInTime) {
  Fixture x;
  // A detail field (bumpy in space), plus a frame-dependent smooth offset.
  auto detail = [](const float* p, int a) {
    return 0.01 * std::sin(13.0 * p[0] + a) * std::cos(11.0 * p[1]);
  };
  const std::vector<double> d = x.Field(detail);
  std::vector<double> reference = d, current = d, zeros(x.n * 3, 0.0);
  for (int32_t i = 0; i < x.n * 3; ++i) current[i] += 0.02;
  EXPECT_LT(MaxError(x, LdPredictor::kLinear, current, reference, zeros, zeros, x.uniform), 1e-14);
}

TEST(LdPredictors, NonLinearFollowsARigidRotationAndLinearDoesNot) {
  Fixture x;
  // Positions of the reference frame: the sheet; of the current frame: rotated 0.5 rad about z.
  // The residuals are a detail field attached to the surface, rotated with it.
  const double c = std::cos(0.5), s = std::sin(0.5);
  std::vector<double> ref_pos(x.n * 3), cur_pos(x.n * 3), reference(x.n * 3), current(x.n * 3);
  for (int32_t v = 0; v < x.n; ++v) {
    const float* p = x.sheet.position(0, v);
    const double bump[3] = {0.01 * std::sin(9.0 * p[0]), 0.01 * std::cos(7.0 * p[1]),
                            0.02 * std::sin(5.0 * p[0] * p[1] + 1)};
    for (int a = 0; a < 3; ++a) ref_pos[v * 3 + a] = p[a];
    cur_pos[v * 3 + 0] = c * p[0] - s * p[1];
    cur_pos[v * 3 + 1] = s * p[0] + c * p[1];
    cur_pos[v * 3 + 2] = p[2];
    for (int a = 0; a < 3; ++a) reference[v * 3 + a] = bump[a];
    current[v * 3 + 0] = c * bump[0] - s * bump[1];
    current[v * 3 + 1] = s * bump[0] + c * bump[1];
    current[v * 3 + 2] = bump[2];
  }
  // The predictors see positions p̃ + ê: subtract the residuals from the rigid positions.
  for (int32_t i = 0; i < x.n * 3; ++i) {
    ref_pos[i] -= reference[i];
    cur_pos[i] -= current[i];
  }
  // (Contexts of fewer than 3 vertices define no local frame: non-linear falls back to linear.)
  const double nonlinear =
      MaxError(x, LdPredictor::kNonLinear, current, reference, cur_pos, ref_pos, x.uniform, 3);
  const double linear =
      MaxError(x, LdPredictor::kLinear, current, reference, cur_pos, ref_pos, x.uniform, 3);
  EXPECT_LT(nonlinear, 1e-12);
  EXPECT_GT(linear, 1e-4);
}

TEST(LdPredictors, LeastSquaresWeightsSumToOneAndPredictPositionsBetterThanTheMean) {
  Animation sheet = testing::WavySheet(12, 1, false);
  // Perturb the grid so that rings are irregular (the mean is then not the vertex).
  for (int32_t v = 0; v < sheet.vertex_count; ++v) {
    float* p = sheet.position(0, v);
    p[0] += 0.02f * static_cast<float>(std::sin(v * 1.7));
    p[1] += 0.02f * static_cast<float>(std::cos(v * 2.3));
  }
  const LayerDecomposition layers = BuildLayerDecomposition(sheet.vertex_count, sheet.triangles, 6);
  const ContextWeights uniform = UniformContextWeights(layers);
  const ContextWeights fitted = LeastSquaresContextWeights(layers, sheet.frame(0));
  std::vector<double> positions(sheet.positions.begin(), sheet.positions.end());
  double error_uniform = 0, error_fitted = 0;
  for (int32_t v = 0; v < sheet.vertex_count; ++v) {
    if (!layers.HasRing(v)) continue;
    double sum = 0;
    for (int32_t i = layers.context_offset[v]; i < layers.context_offset[v + 1]; ++i)
      sum += fitted.weight[i];
    EXPECT_NEAR(sum, 1.0, 1e-12) << "vertex " << v;
    double mu[3], mf[3];
    SpatialMean(layers, uniform, v, positions, mu);
    SpatialMean(layers, fitted, v, positions, mf);
    for (int a = 0; a < 2; ++a) {
      error_uniform += std::pow(mu[a] - positions[v * 3 + a], 2);
      error_fitted += std::pow(mf[a] - positions[v * 3 + a], 2);
    }
  }
  EXPECT_LT(error_fitted, 0.5 * error_uniform);
}

}  // namespace
}  // namespace famc

// Format-2 residual coding per block (residuals/residual_segment.h): every mode round-trips
// bit-exactly and within the quantiser's error, the mode of each block is signalled and
// decoded, auto picks the cheapest mode of a block, and malformed payloads are rejected.
#include "residuals/residual_segment.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "synthetic.h"

namespace famc {
namespace {

constexpr ResidualMode kCoded[] = {ResidualMode::kDct,   ResidualMode::kTemporal,
                                   ResidualMode::kLift,  ResidualMode::kLd,
                                   ResidualMode::kDctLd, ResidualMode::kLiftLd};

// A smooth residual field over the sheet (what skinning leaves on a bending surface), plus a
// little noise, and a skinning prediction (the sheet itself).
struct Segment {
  Animation sheet = testing::WavySheet(10, 1, true);
  int32_t n = sheet.vertex_count;
  int32_t frames = 21;
  std::vector<double> target, prediction;
  ResidualTools tools =
      BuildResidualTools(n, sheet.triangles, sheet.frame(0), 6, LdWeights::kUniform);
  Segment() {
    target.resize(static_cast<size_t>(frames) * n * 3);
    prediction.resize(target.size());
    for (int32_t t = 0; t < frames; ++t)
      for (int32_t v = 0; v < n; ++v)
        for (int a = 0; a < 3; ++a) {
          const float* p = sheet.position(0, v);
          const size_t i = (static_cast<size_t>(t) * n + v) * 3 + a;
          target[i] = 0.02 * std::sin(3.0 * p[0] + 0.2 * t + a) * std::cos(2.0 * p[1]) +
                      0.0005 * std::sin(37.0 * i);
          prediction[i] = p[a];
        }
  }
};

// The segment coders give decoded residuals; the positions are prediction + decoded, as floats.
std::vector<uint8_t> Encode(const Segment& s, const ResidualSegmentParams& p,
                            std::vector<float>& out, ResidualBlockCounts* counts = nullptr) {
  std::vector<double> decoded(s.target.size());
  auto payload =
      EncodeResidualSegment(s.n, s.frames, s.target, s.prediction, p, &s.tools, decoded, counts);
  out.resize(decoded.size());
  for (size_t i = 0; i < decoded.size(); ++i)
    out[i] = static_cast<float>(s.prediction[i] + decoded[i]);
  return payload;
}

Status Decode(const Segment& s, std::span<const uint8_t> payload, const ResidualSegmentParams& p,
              const ResidualTools* tools, std::vector<float>& out,
              ResidualBlockCounts* counts = nullptr) {
  std::vector<double> decoded(s.target.size());
  const Status st =
      DecodeResidualSegment(payload, s.n, s.frames, s.prediction, p, tools, decoded, counts);
  out.resize(decoded.size());
  for (size_t i = 0; i < decoded.size(); ++i)
    out[i] = static_cast<float>(s.prediction[i] + decoded[i]);
  return st;
}

ResidualSegmentParams Params(ResidualMode mode, double step = 1e-3) {
  ResidualSegmentParams p;
  p.step = step;
  p.block_frames = 8;
  p.mode = mode;
  return p;
}

TEST(ResidualModes, EveryModeRoundTripsBitExactlyWithinTheStep) {
  Segment s;
  for (ResidualMode mode : kCoded) {
    std::vector<float> encoded(s.target.size()), decoded(s.target.size());
    ResidualBlockCounts enc_counts{}, dec_counts{};
    const auto payload = Encode(s, Params(mode), encoded, &enc_counts);
    const Status st = Decode(s, payload, Params(mode), &s.tools, decoded, &dec_counts);
    ASSERT_TRUE(st.ok()) << ResidualModeName(mode) << ": " << st.ToString();
    EXPECT_EQ(encoded, decoded) << ResidualModeName(mode);
    EXPECT_EQ(enc_counts, dec_counts);
    EXPECT_EQ(enc_counts[static_cast<int>(mode)], 3) << "21 frames in blocks of 8";
    double worst = 0;
    for (size_t i = 0; i < s.target.size(); ++i)
      worst = std::max(worst, std::abs(decoded[i] - (s.prediction[i] + s.target[i])));
    // Transform modes spread the dead-zone error of the coefficients over the block.
    EXPECT_LT(worst, 4e-3) << ResidualModeName(mode);
  }
}

TEST(ResidualModes, FinerStepsGiveSmallerErrors) {
  Segment s;
  for (ResidualMode mode : kCoded) {
    double previous = 1e300;
    for (double step : {4e-3, 1e-3, 2.5e-4}) {
      std::vector<float> out(s.target.size());
      Encode(s, Params(mode, step), out);
      double d = 0;
      for (size_t i = 0; i < out.size(); ++i)
        d += std::pow(out[i] - (s.prediction[i] + s.target[i]), 2);
      EXPECT_LT(d, previous) << ResidualModeName(mode) << " step " << step;
      previous = d;
    }
  }
}

TEST(ResidualModes, SpatialPredictionMakesTheSmoothFieldCheaper) {
  Segment s;
  std::vector<float> out(s.target.size());
  const size_t lift = Encode(s, Params(ResidualMode::kLift), out).size();
  const size_t lift_ld = Encode(s, Params(ResidualMode::kLiftLd), out).size();
  EXPECT_LT(lift_ld, lift);
}

TEST(ResidualModes, AutoPicksTheCheapestModeOfASingleBlock) {
  Segment s;
  ResidualSegmentParams p = Params(ResidualMode::kAuto);
  p.block_frames = s.frames;
  const double lambda = std::log(2.0) / 6 * p.step * p.step;
  auto cost = [&](ResidualMode mode, ResidualBlockCounts* counts) {
    ResidualSegmentParams q = p;
    q.mode = mode;
    std::vector<float> out(s.target.size());
    const auto payload = Encode(s, q, out, counts);
    double d = 0;
    for (size_t i = 0; i < out.size(); ++i) {
      const double e = s.prediction[i] + s.target[i] - out[i];
      d += e * e;
    }
    return d + lambda * 8.0 * static_cast<double>(payload.size());
  };
  ResidualBlockCounts counts{};
  const double automatic = cost(ResidualMode::kAuto, &counts);
  int chosen = -1;
  for (int m = 0; m < kCodedResidualModeCount; ++m)
    if (counts[m] == 1) chosen = m;
  ASSERT_GE(chosen, 0);
  for (ResidualMode mode : kCoded)
    EXPECT_LE(automatic, cost(mode, nullptr) * (1 + 1e-6)) << ResidualModeName(mode);
  EXPECT_NEAR(automatic, cost(static_cast<ResidualMode>(chosen), nullptr), 1e-9 * automatic);
}

TEST(ResidualModes, RejectsAnUnknownModeByte) {
  Segment s;
  std::vector<float> out(s.target.size());
  auto payload = Encode(s, Params(ResidualMode::kDct), out);
  payload[0] = 9;
  const Status st = Decode(s, payload, Params(ResidualMode::kDct), &s.tools, out);
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.message().find("unknown residual mode 9"), std::string::npos) << st.ToString();
}

TEST(ResidualModes, RejectsLdBlocksWithoutTheirTools) {
  Segment s;
  std::vector<float> out(s.target.size());
  const auto payload = Encode(s, Params(ResidualMode::kLd), out);
  const Status st = Decode(s, payload, Params(ResidualMode::kDct), nullptr, out);
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.message().find("not allowed"), std::string::npos) << st.ToString();
}

TEST(ResidualModes, RejectsTruncatedAndTrailingPayloads) {
  Segment s;
  std::vector<float> out(s.target.size());
  for (ResidualMode mode : kCoded) {
    auto payload = Encode(s, Params(mode), out);
    auto truncated = payload;
    truncated.resize(payload.size() / 2);
    EXPECT_FALSE(Decode(s, truncated, Params(mode), &s.tools, out).ok()) << ResidualModeName(mode);
    auto trailing = payload;
    trailing.push_back(0);
    const Status st = Decode(s, trailing, Params(mode), &s.tools, out);
    ASSERT_FALSE(st.ok()) << ResidualModeName(mode);
    EXPECT_NE(st.message().find("after the last block"), std::string::npos) << st.ToString();
  }
}

}  // namespace
}  // namespace famc

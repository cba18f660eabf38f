// One test group per improvement of Petrik & Vasa (paper section 3), each showing its specific
// effect through the encoder's options and the decoded stream: 3.1 virtual edges (closest pair),
// 3.2 neighbour inclusion, 3.3 renormalise (sum-to-one weights), 3.4 storing 1 - w0, 3.5
// cross-product prediction (and its two scales).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "entropy/cabac.h"
#include "famc/decoder.h"
#include "famc/encoder.h"
#include "famc/io.h"
#include "famc/options.h"
#include "partition/virtual_edges.h"
#include "synthetic.h"
#include "test_data.h"
#include "weights/skinning_weights.h"

namespace famc {
namespace {

// ---------------------------------------------------------------------------------------------
// Helpers

EncoderOptions Options(Improvements improvements, int32_t clusters) {
  EncoderOptions o;
  o.improvements = improvements;
  o.target_clusters = clusters;
  o.qr = 0;
  o.qt = 12;
  o.qw = 8;
  return o;
}

Improvements Only(bool Improvements::*flag) {
  Improvements i = Improvements::None();
  i.*flag = true;
  return i;
}

Improvements AllBut(bool Improvements::*flag) {
  Improvements i = Improvements::All();
  i.*flag = false;
  return i;
}

struct Encoded {
  EncodeStats stats;
  DecodedAnimation decoded;
};

Encoded EncodeAndDecode(const Animation& a, const EncoderOptions& o) {
  auto enc = EncodeAnimation(a, o);
  EXPECT_TRUE(enc.ok()) << enc.status().ToString();
  if (!enc.ok()) return {};
  auto dec = Decode(enc->bytes);
  EXPECT_TRUE(dec.ok()) << dec.status().ToString();
  if (!dec.ok()) return {};
  return {enc->stats, std::move(*dec)};
}

std::vector<std::vector<int32_t>> Members(const std::vector<int32_t>& partition) {
  std::vector<std::vector<int32_t>> members;
  for (size_t v = 0; v < partition.size(); ++v) {
    if (partition[v] >= static_cast<int32_t>(members.size())) members.resize(partition[v] + 1);
    members[partition[v]].push_back(static_cast<int32_t>(v));
  }
  return members;
}

// Sum over clusters of the least-squares error of one affine map per frame from the original
// key frame (centred on its centroid, in double) to the original positions.
double PartitionFitError(const Animation& a, const std::vector<int32_t>& partition) {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (int32_t v = 0; v < a.vertex_count; ++v)
    for (int k = 0; k < 3; ++k) centre[k] += a.position(0, v)[k] / a.vertex_count;
  double error = 0;
  for (const auto& members : Members(partition)) {
    const Eigen::Index n = static_cast<Eigen::Index>(members.size());
    Eigen::MatrixXd x(n, 4), p(n, 3 * a.frame_count);
    for (Eigen::Index i = 0; i < n; ++i) {
      for (int k = 0; k < 3; ++k) x(i, k) = a.position(0, members[i])[k] - centre[k];
      x(i, 3) = 1;
      for (int32_t f = 0; f < a.frame_count; ++f)
        for (int k = 0; k < 3; ++k) p(i, 3 * f + k) = a.position(f, members[i])[k] - centre[k];
    }
    const Eigen::MatrixXd fit = x * x.completeOrthogonalDecomposition().solve(p);
    error += (p - fit).squaredNorm();
  }
  return error;
}

// A bumpy width x height grid (two triangles per quad), vertex (i, j) at index j * width + i,
// whose column bands [part * band, (part + 1) * band) each move rigidly in their own way.
Animation RigidBands(int32_t width, int32_t height, int32_t band, int32_t frames) {
  Animation a;
  a.vertex_count = width * height;
  a.frame_count = frames;
  for (int32_t j = 0; j + 1 < height; ++j)
    for (int32_t i = 0; i + 1 < width; ++i) {
      const int32_t v = j * width + i;
      a.triangles.push_back({v, v + 1, v + width});
      a.triangles.push_back({v + 1, v + width + 1, v + width});
    }
  a.positions.resize(static_cast<size_t>(frames) * a.vertex_count * 3);
  for (int32_t f = 0; f < frames; ++f)
    for (int32_t v = 0; v < a.vertex_count; ++v) {
      const int32_t i = v % width, j = v / width, part = i / band;
      const Eigen::Vector3d rest(0.1 * i, 0.1 * j, 0.05 * std::sin(1.3 * i) * std::cos(0.9 * j));
      const Eigen::Vector3d axis = Eigen::Vector3d(0.3 * part, 1.0, 0.5 - part).normalized();
      const Eigen::AngleAxisd rotation(0.15 * f * (part + 1) * (part % 2 ? -1 : 1), axis);
      const Eigen::Vector3d shift(0.02 * f * part, -0.03 * f, 0.01 * f * (2 - part));
      const Eigen::Vector3d q = rotation * rest + shift;
      for (int k = 0; k < 3; ++k) a.position(f, v)[k] = static_cast<float>(q[k]);
    }
  return a;
}

int32_t StraddlingClusters(const std::vector<int32_t>& partition, int32_t width, int32_t band) {
  int32_t straddling = 0;
  for (const auto& members : Members(partition)) {
    std::set<int32_t> parts;
    for (int32_t v : members) parts.insert((v % width) / band);
    straddling += parts.size() > 1;
  }
  return straddling;
}

// `parts` separate bumpy spheres (icosphere-like UV spheres), part k moving rigidly with its own
// rotation and translation; when `scaling`, each also scales uniformly over time.
Animation MovingSpheres(int32_t parts, int32_t frames, bool scaling) {
  constexpr int32_t kRings = 6, kSegments = 8;
  const int32_t per_part = kRings * kSegments + 2;
  Animation a;
  a.vertex_count = parts * per_part;
  a.frame_count = frames;
  for (int32_t p = 0; p < parts; ++p) {
    const int32_t base = p * per_part, north = base + kRings * kSegments, south = north + 1;
    auto at = [&](int32_t r, int32_t s) { return base + r * kSegments + (s % kSegments); };
    for (int32_t s = 0; s < kSegments; ++s) {
      a.triangles.push_back({north, at(0, s), at(0, s + 1)});
      a.triangles.push_back({south, at(kRings - 1, s + 1), at(kRings - 1, s)});
      for (int32_t r = 0; r + 1 < kRings; ++r) {
        a.triangles.push_back({at(r, s), at(r + 1, s), at(r + 1, s + 1)});
        a.triangles.push_back({at(r, s), at(r + 1, s + 1), at(r, s + 1)});
      }
    }
  }
  a.positions.resize(static_cast<size_t>(frames) * a.vertex_count * 3);
  for (int32_t p = 0; p < parts; ++p)
    for (int32_t k = 0; k < per_part; ++k) {
      Eigen::Vector3d rest;
      if (k < kRings * kSegments) {
        const double theta = M_PI * (k / kSegments + 1) / (kRings + 1);
        const double phi = 2 * M_PI * (k % kSegments) / kSegments;
        const double radius = 0.3 * (1 + 0.1 * std::sin(3 * phi + p));
        rest = radius * Eigen::Vector3d(std::sin(theta) * std::cos(phi),
                                        std::sin(theta) * std::sin(phi), std::cos(theta));
      } else {
        rest = Eigen::Vector3d(0, 0, k == kRings * kSegments ? 0.3 : -0.3);
      }
      rest += Eigen::Vector3d(1.0 * p, 0.3 * std::sin(p), 0);
      for (int32_t f = 0; f < frames; ++f) {
        const double t = f / 25.0;
        const Eigen::Vector3d axis = Eigen::Vector3d(0.2 + p, 1.0, 0.4 * p - 0.5).normalized();
        const Eigen::Vector3d centre(1.0 * p, 0.3 * std::sin(p), 0);
        const Eigen::AngleAxisd rotation((1.0 + 0.4 * p) * t, axis);
        const double scale = scaling ? 1.0 + 0.5 * std::sin((1.5 + 0.3 * p) * t) : 1.0;
        const Eigen::Vector3d q = centre + scale * (rotation * (rest - centre)) +
                                  Eigen::Vector3d(0.3 * t, 0.2 * std::sin(t + p), 0.1 * t * p);
        for (int c = 0; c < 3; ++c) a.position(f, p * per_part + k)[c] = static_cast<float>(q[c]);
      }
    }
  return a;
}

// ---------------------------------------------------------------------------------------------
// 3.1: virtual edges at the closest pair (chicken-crossing, 41 components)

const Animation* Chicken() {
  static const Animation* chicken = []() -> const Animation* {
    const auto path = testing::SharedSequence("chicken-crossing");
    if (!path) return nullptr;
    auto read = ReadAnimation(*path);
    return read.ok() ? new Animation(std::move(read).value()) : nullptr;
  }();
  return chicken;
}

// Chicken encoded at 60 clusters, once per set of improvements (the tests share them).
const Encoded& ChickenAt60(const Improvements& improvements) {
  static std::map<std::string, Encoded> cache;
  auto [it, inserted] = cache.try_emplace(ImprovementsToString(improvements));
  if (inserted) it->second = EncodeAndDecode(*Chicken(), Options(improvements, 60));
  return it->second;
}

std::vector<std::array<double, 3>> AveragePositions(const Animation& a) {
  std::vector<std::array<double, 3>> average(a.vertex_count, {0, 0, 0});
  for (int32_t f = 0; f < a.frame_count; ++f)
    for (int32_t v = 0; v < a.vertex_count; ++v)
      for (int k = 0; k < 3; ++k) average[v][k] += a.position(f, v)[k] / a.frame_count;
  return average;
}

double Distance2(const std::array<double, 3>& p, const std::array<double, 3>& q) {
  return (p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) +
         (p[2] - q[2]) * (p[2] - q[2]);
}

TEST(ClosestVirtualEdgesTest, ChickenStreamJoinsEveryComponentPairAtItsClosestAveragePair) {
  FAMC_REQUIRE_SHARED_SEQUENCE(path, "chicken-crossing");
  const Animation* chicken = Chicken();
  ASSERT_NE(chicken, nullptr);
  const Encoded& e = ChickenAt60(Only(&Improvements::virtual_edges));
  const auto& edges = e.decoded.virtual_edges;
  int32_t components = 0;
  const std::vector<int32_t> component =
      ConnectedComponents(chicken->vertex_count, chicken->triangles, &components);
  ASSERT_EQ(components, 41);
  EXPECT_EQ(edges.size(), size_t{41 * 40 / 2}) << "one edge per component pair";
  std::vector<std::vector<int32_t>> members(components);
  for (int32_t v = 0; v < chicken->vertex_count; ++v) members[component[v]].push_back(v);
  const auto average = AveragePositions(*chicken);
  std::set<std::pair<int32_t, int32_t>> pairs;
  for (const auto& [u, w] : edges) {
    const int32_t cu = component[u], cw = component[w];
    ASSERT_NE(cu, cw) << "edge " << u << "-" << w << " inside one component";
    pairs.insert({std::min(cu, cw), std::max(cu, cw)});
    double best = INFINITY;
    for (int32_t x : members[cu])
      for (int32_t y : members[cw]) best = std::min(best, Distance2(average[x], average[y]));
    EXPECT_NEAR(Distance2(average[u], average[w]), best, 1e-9 * (1 + best))
        << "edge " << u << "-" << w;
  }
  EXPECT_EQ(pairs.size(), edges.size()) << "no component pair joined twice";
}

TEST(ClosestVirtualEdgesTest, ChickenRandomEdgesAreNotTheClosestPairs) {
  FAMC_REQUIRE_SHARED_SEQUENCE(path, "chicken-crossing");
  const Animation* chicken = Chicken();
  ASSERT_NE(chicken, nullptr);
  const Encoded& random = ChickenAt60(Improvements::None());
  const Encoded& closest = ChickenAt60(Only(&Improvements::virtual_edges));
  ASSERT_EQ(random.decoded.virtual_edges.size(), closest.decoded.virtual_edges.size());
  const auto average = AveragePositions(*chicken);
  double random_length = 0, closest_length = 0;
  for (const auto& [u, w] : random.decoded.virtual_edges)
    random_length += std::sqrt(Distance2(average[u], average[w]));
  for (const auto& [u, w] : closest.decoded.virtual_edges)
    closest_length += std::sqrt(Distance2(average[u], average[w]));
  EXPECT_LT(closest_length, 0.8 * random_length);
}

TEST(ClosestVirtualEdgesTest, ChickenFitsBetterThanRandomEdgesAtFixedClusterCount) {
  FAMC_REQUIRE_SHARED_SEQUENCE(path, "chicken-crossing");
  const Animation* chicken = Chicken();
  ASSERT_NE(chicken, nullptr);
  // Without and with 3.2, 3.1 alone changes the result for the better.
  for (const Improvements base : {Improvements::None(), Only(&Improvements::neighbour_inclusion)}) {
    Improvements with = base;
    with.virtual_edges = true;
    const Encoded& random = ChickenAt60(base);
    const Encoded& closest = ChickenAt60(with);
    ASSERT_EQ(closest.decoded.info.cluster_count, 60);
    ASSERT_EQ(random.decoded.info.cluster_count, 60);
    EXPECT_TRUE(closest.decoded.info.improvements.virtual_edges);
    EXPECT_LT(PartitionFitError(*chicken, closest.decoded.partition),
              PartitionFitError(*chicken, random.decoded.partition))
        << "3.2 " << base.neighbour_inclusion;
  }
}

// ---------------------------------------------------------------------------------------------
// 3.2: neighbour inclusion

TEST(NeighbourInclusionTest, ClustersFollowTheRigidPartsOnlyWithNeighbourInclusion) {
  const Animation a = RigidBands(30, 8, 10, 12);  // three rigid column bands
  int32_t original_straddles = 0;
  for (uint64_t seed = 1; seed <= 5; ++seed) {
    EncoderOptions with = Options(Only(&Improvements::neighbour_inclusion), 3);
    with.seed = seed;
    EncoderOptions without = Options(Improvements::None(), 3);
    without.seed = seed;
    const Encoded n = EncodeAndDecode(a, with);
    const Encoded o = EncodeAndDecode(a, without);
    ASSERT_EQ(n.decoded.info.cluster_count, 3);
    EXPECT_EQ(StraddlingClusters(n.decoded.partition, 30, 10), 0) << "seed " << seed;
    const double fit_n = PartitionFitError(a, n.decoded.partition);
    const double fit_o = PartitionFitError(a, o.decoded.partition);
    EXPECT_LE(fit_n, fit_o * (1 + 1e-9) + 1e-9) << "seed " << seed;
    original_straddles += StraddlingClusters(o.decoded.partition, 30, 10) > 0;
  }
  EXPECT_GE(original_straddles, 3) << "random early collapses should usually cross a part border";
}

TEST(NeighbourInclusionTest, FollowingTheMotionLowersTheReconstructionError) {
  const Animation a = RigidBands(30, 8, 10, 12);
  EncoderOptions with = Options(Only(&Improvements::neighbour_inclusion), 3);
  EncoderOptions without = Options(Improvements::None(), 3);
  with.seed = without.seed = 2;
  const Encoded n = EncodeAndDecode(a, with);
  const Encoded o = EncodeAndDecode(a, without);
  auto squared_error = [&](const Animation& d) {
    double e = 0;
    for (size_t i = 0; i < a.positions.size(); ++i)
      e += (a.positions[i] - d.positions[i]) * double(a.positions[i] - d.positions[i]);
    return e;
  };
  EXPECT_LT(squared_error(n.decoded.animation), squared_error(o.decoded.animation));
}

// ---------------------------------------------------------------------------------------------
// 3.3: renormalise (sum-to-one weights)

// Number of vertices whose decoded weights do not sum to 1 within `tolerance`, and the number
// with more than one weight.
std::pair<int32_t, int32_t> WeightSumStats(const VertexWeights& w, double tolerance) {
  int32_t off = 0, mixed = 0;
  for (size_t v = 0; v + 1 < w.offset.size(); ++v) {
    double sum = 0;
    for (int32_t i = w.offset[v]; i < w.offset[v + 1]; ++i) sum += w.weight[i];
    off += std::abs(sum - 1) > tolerance;
    mixed += w.offset[v + 1] - w.offset[v] > 1;
  }
  return {off, mixed};
}

TEST(SumToOneWeightsTest, DecodedWeightsOfEveryVertexSumToOne) {
  const Animation a = testing::WavySheet(14, 24, true);
  for (const Improvements improvements : {Only(&Improvements::renormalise), Improvements::All()}) {
    EncoderOptions o = Options(improvements, 10);
    o.qw = 4;
    const Encoded e = EncodeAndDecode(a, o);
    ASSERT_EQ(e.decoded.weights.offset.size(), size_t(a.vertex_count) + 1);
    const auto [off, mixed] = WeightSumStats(e.decoded.weights, 1e-6);
    EXPECT_EQ(off, 0) << ImprovementsToString(improvements);
    EXPECT_GT(mixed, 0) << "no vertex uses neighbour weights: the test would be vacuous";
  }
}

TEST(SumToOneWeightsTest, WithoutRenormalisationWeightSumsDriftFromOne) {
  const Animation a = testing::WavySheet(14, 24, true);
  {
    const Improvements improvements = Improvements::None();
    EncoderOptions o = Options(improvements, 10);
    o.qw = 4;
    const Encoded e = EncodeAndDecode(a, o);
    const auto [off, mixed] = WeightSumStats(e.decoded.weights, 1e-3);
    EXPECT_GT(mixed, 0);
    EXPECT_GT(off, 0) << ImprovementsToString(improvements);
  }
}

// ---------------------------------------------------------------------------------------------
// 3.4: storing 1 - w0

// Two clusters of 4 key-frame points each (both neighbours of each other) with known transforms
// per frame; vertex 0 (cluster 0) moves with 0.9 A_0 + 0.1 A_1, so its unconstrained weights are
// (0.9, 0.1). Returns its decoded weights after coding with `params`.
std::vector<float> CodeMixedVertex(const WeightCodingParams& params) {
  Animation a;
  a.vertex_count = 8;
  a.frame_count = 6;
  a.positions.resize(size_t(a.frame_count) * a.vertex_count * 3);
  const std::vector<int32_t> partition = {0, 0, 0, 0, 1, 1, 1, 1};
  const std::vector<std::vector<int32_t>> adjacency = {{1}, {0}};
  const float key[8][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1},
                           {2, 0, 0}, {3, 0, 0}, {2, 1, 0}, {2, 0, 1}};
  std::vector<float> key_frame(&key[0][0], &key[0][0] + 24);
  std::vector<Affine> transforms;  // frames 1..F-1, [(f-1)*K + c]
  for (int32_t f = 0; f < a.frame_count; ++f) {
    Affine t[2];
    t[0].t = {0.1 * f, 0.02 * f * f, 0};
    t[1].l = {1, -0.1 * f, 0, 0.1 * f, 1, 0, 0, 0, 1 + 0.05 * f};
    t[1].t = {0, 0.3 * f, -0.2 * f};
    if (f > 0) transforms.insert(transforms.end(), {t[0], t[1]});
    for (int32_t v = 0; v < a.vertex_count; ++v) {
      const double x[3] = {key[v][0], key[v][1], key[v][2]};
      double y0[3], y1[3];
      t[0].Apply(x, y0);
      t[1].Apply(x, y1);
      const int32_t c = partition[v];
      for (int k = 0; k < 3; ++k)
        a.position(f, v)[k] =
            static_cast<float>(v == 0 ? 0.9 * y0[k] + 0.1 * y1[k] : (c == 0 ? y0[k] : y1[k]));
    }
  }
  BinEncoder encoder;
  const VertexWeights encoded =
      EncodeWeights(encoder, a, key_frame, partition, adjacency, transforms, params, 1);
  const std::vector<uint8_t> bytes = encoder.Finish();
  BinDecoder decoder(bytes);
  const StatusOr<VertexWeights> decoded_or =
      DecodeWeights(decoder, partition, adjacency, params, INT64_MAX);
  if (!decoded_or.ok()) {
    ADD_FAILURE() << decoded_or.status().ToString();
    return {};
  }
  const VertexWeights& decoded = *decoded_or;
  EXPECT_EQ(decoded.weight, encoded.weight) << "the encoder must predict what the decoder gets";
  return {decoded.weight.begin() + decoded.offset[0], decoded.weight.begin() + decoded.offset[1]};
}

// A step so coarse that both 0.9 and 0.1 round to 0, with neighbour weights forced on (lambda
// very negative: the encoder's rate-distortion test would otherwise drop them): the paper's
// "all weights round to 0" case. Without 3.3, so that no renormalisation hides the difference.
WeightCodingParams AllRoundToZero(bool one_minus_w0) {
  WeightCodingParams p;
  p.step = 2.0;
  p.renormalise = false;
  p.one_minus_w0 = one_minus_w0;
  p.lambda = -1e300;
  return p;
}

TEST(OneMinusW0Test, WeightsQuantisedToZeroDecodeW0ToOne) {
  const std::vector<float> w = CodeMixedVertex(AllRoundToZero(true));
  ASSERT_EQ(w.size(), 2u);
  EXPECT_EQ(w[0], 1.0f);
  EXPECT_EQ(w[1], 0.0f);
}

TEST(OneMinusW0Test, WithoutItWeightsQuantisedToZeroDecodeW0ToZero) {
  const std::vector<float> w = CodeMixedVertex(AllRoundToZero(false));
  ASSERT_EQ(w.size(), 2u);
  EXPECT_EQ(w[0], 0.0f);
  EXPECT_EQ(w[1], 0.0f);
}

TEST(OneMinusW0Test, AtAFineStepBothCodingsDecodeTheSameWeights) {
  WeightCodingParams p = AllRoundToZero(true);
  p.step = 1.0 / 1024;
  const std::vector<float> with = CodeMixedVertex(p);
  p.one_minus_w0 = false;
  const std::vector<float> without = CodeMixedVertex(p);
  ASSERT_EQ(with.size(), 2u);
  ASSERT_EQ(without.size(), 2u);
  EXPECT_NEAR(with[0], 0.9, 1e-3);
  EXPECT_NEAR(with[1], 0.1, 1e-3);
  EXPECT_NEAR(without[0], with[0], 1e-3);
}

// ---------------------------------------------------------------------------------------------
// 3.5: cross-product prediction of the fourth control point

TEST(CrossProductTest, RigidPartsSpendFewerTransformBytes) {
  const Animation a = MovingSpheres(4, 40, false);
  const Encoded with = EncodeAndDecode(a, Options(Improvements::All(), 4));
  const Encoded without = EncodeAndDecode(a, Options(AllBut(&Improvements::cross_product), 4));
  ASSERT_EQ(with.decoded.info.cluster_count, 4);
  EXPECT_TRUE(with.decoded.info.improvements.cross_product);
  EXPECT_LT(with.stats.chunk_bytes.transforms, without.stats.chunk_bytes.transforms);
  // The other chunks of a stream are unaffected by 3.5.
  EXPECT_EQ(with.stats.chunk_bytes.partition, without.stats.chunk_bytes.partition);
}

TEST(CrossProductTest, RigidPartsSpendFewerTransformBytesWithTheOriginalsOtherChoices) {
  const Animation a = MovingSpheres(4, 40, false);
  const Encoded with = EncodeAndDecode(a, Options(Only(&Improvements::cross_product), 4));
  const Encoded without = EncodeAndDecode(a, Options(Improvements::None(), 4));
  EXPECT_LT(with.stats.chunk_bytes.transforms, without.stats.chunk_bytes.transforms);
}

TEST(CrossProductTest, GeometricMeanScaleSpendsFewerBytesOnUniformScaling) {
  const Animation a = MovingSpheres(4, 40, true);
  EncoderOptions radius = Options(Improvements::All(), 4);
  radius.cross_product_scale = CrossProductScale::kRadius;
  EncoderOptions geometric = radius;
  geometric.cross_product_scale = CrossProductScale::kGeometricMean;
  const Encoded r = EncodeAndDecode(a, radius);
  const Encoded g = EncodeAndDecode(a, geometric);
  EXPECT_EQ(g.decoded.info.cross_product_scale, CrossProductScale::kGeometricMean);
  EXPECT_LT(g.stats.chunk_bytes.transforms, r.stats.chunk_bytes.transforms);
}

TEST(CrossProductTest, BothScalesAreExactForRigidMotion) {
  // Without scaling the two normalisations agree (|M2 - M1| = |M3 - M1| = r), so do the bytes.
  const Animation a = MovingSpheres(4, 40, false);
  EncoderOptions radius = Options(Improvements::All(), 4);
  EncoderOptions geometric = radius;
  geometric.cross_product_scale = CrossProductScale::kGeometricMean;
  const Encoded r = EncodeAndDecode(a, radius);
  const Encoded g = EncodeAndDecode(a, geometric);
  const double rb = r.stats.chunk_bytes.transforms, gb = g.stats.chunk_bytes.transforms;
  EXPECT_NEAR(gb, rb, 0.05 * rb);
}

}  // namespace
}  // namespace famc

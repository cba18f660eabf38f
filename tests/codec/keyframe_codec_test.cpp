// Tests of the Draco key-frame chunk: exact vertex/triangle order, quantisation bound, unusual
// meshes, bad arguments, the shared sequences' key frames (damaged input: keyframe_malformed_test).
#include "keyframe/keyframe_codec.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include "famc/io.h"
#include "keyframe_test_meshes.h"
#include "test_data.h"

namespace famc {
namespace {

using testing::EncodeOrDie;
using testing::GridMesh;
using testing::TestMesh;

// Reads the `v` and `f` lines of an OBJ (fan-triangulated), enough for the shared key frames.
TestMesh ReadObjFrame(const std::filesystem::path& file) {
  TestMesh m;
  std::ifstream in(file);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream s(line);
    std::string tag;
    s >> tag;
    if (tag == "v") {
      double x = 0, y = 0, z = 0;
      s >> x >> y >> z;
      m.positions.insert(m.positions.end(), {float(x), float(y), float(z)});
    } else if (tag == "f") {
      std::vector<int32_t> ids;
      std::string corner;
      while (s >> corner) ids.push_back(std::stoi(corner) - 1);
      for (size_t k = 2; k < ids.size(); ++k) m.triangles.push_back({ids[0], ids[k - 1], ids[k]});
    }
  }
  m.vertex_count = static_cast<int32_t>(m.positions.size() / 3);
  return m;
}

// Per-coordinate bound implied by position_bits: half a step of the grid over the largest side.
double QuantisationBound(const TestMesh& m, int bits) {
  double largest_side = 0;
  for (int k = 0; k < 3; ++k) {
    double lo = INFINITY, hi = -INFINITY;
    for (int32_t v = 0; v < m.vertex_count; ++v) {
      lo = std::min<double>(lo, m.positions[v * 3 + k]);
      hi = std::max<double>(hi, m.positions[v * 3 + k]);
    }
    if (m.vertex_count > 0) largest_side = std::max(largest_side, hi - lo);
  }
  return 0.5 * largest_side / (std::ldexp(1.0, bits) - 1.0);
}

double MaxCoordinateError(const TestMesh& m, const std::vector<float>& decoded) {
  double worst = 0;
  for (size_t i = 0; i < m.positions.size(); ++i) {
    worst = std::max(worst, std::abs(double(m.positions[i]) - double(decoded[i])));
  }
  return worst;
}

double AbsoluteSlack(const TestMesh& m) {
  double largest = 0;
  for (float x : m.positions) largest = std::max(largest, double(std::abs(x)));
  return 4.0 * 1.2e-7 * (largest + 1.0);
}

// Encodes, decodes and checks everything the chunk promises.
void ExpectExactRoundTrip(const TestMesh& m, const KeyFrameOptions& options = {}) {
  const KeyFrameEncoding encoded = EncodeOrDie(m, options);
  auto decoded = DecodeKeyFrame(encoded.bytes);
  ASSERT_TRUE(decoded.ok()) << decoded.status().ToString();
  EXPECT_EQ(decoded->vertex_count, m.vertex_count);
  EXPECT_EQ(decoded->triangles, m.triangles);
  ASSERT_EQ(decoded->positions.size(), m.positions.size());
  EXPECT_EQ(decoded->positions, encoded.decoded_positions);  // bit for bit (finite floats)
  EXPECT_LE(MaxCoordinateError(m, decoded->positions),
            QuantisationBound(m, options.position_bits) * 1.0001 + AbsoluteSlack(m));
  EXPECT_EQ(encoded.sizes.total_bytes, static_cast<int64_t>(encoded.bytes.size()));
}

TEST(KeyFrameCodec, GridRoundTripsExactly) { ExpectExactRoundTrip(GridMesh(12, 9)); }

TEST(KeyFrameCodec, ShuffledGridKeepsVertexAndTriangleOrder) {
  ExpectExactRoundTrip(GridMesh(20, 15, 7));
}

TEST(KeyFrameCodec, EdgebreakerVariantRoundTripsExactly) {
  const TestMesh m = GridMesh(30, 30, 3);
  KeyFrameOptions options;
  auto encoded = EncodeOrDie(m, options);
  EXPECT_GT(encoded.sizes.edgebreaker_total_bytes, 0) << "edgebreaker was not exact on a grid";
  EXPECT_GT(encoded.sizes.sequential_total_bytes, 0);
  EXPECT_EQ(encoded.sizes.total_bytes,
            std::min(encoded.sizes.edgebreaker_total_bytes, encoded.sizes.sequential_total_bytes));
  ExpectExactRoundTrip(m, options);
}

TEST(KeyFrameCodec, CoincidentVerticesStaySeparateAndInOrder) {
  // Two components sharing a seam of coincident positions (like cow and chicken crossing): a
  // position-merging coder would fuse them.
  TestMesh m = GridMesh(6, 4);
  const TestMesh other = GridMesh(6, 4);
  const int32_t offset = m.vertex_count;
  m.positions.insert(m.positions.end(), other.positions.begin(), other.positions.end());
  for (Triangle t : other.triangles) {
    for (int32_t& i : t) i += offset;
    m.triangles.push_back(t);
  }
  m.vertex_count *= 2;
  for (const KeyFrameOptions& options :
       {KeyFrameOptions{}, KeyFrameOptions{.try_edgebreaker = false}}) {
    const KeyFrameEncoding encoded = EncodeOrDie(m, options);
    auto decoded = DecodeKeyFrame(encoded.bytes);
    ASSERT_TRUE(decoded.ok()) << decoded.status().ToString();
    EXPECT_EQ(decoded->vertex_count, m.vertex_count);
    EXPECT_EQ(decoded->triangles, m.triangles);
    for (int32_t v = 0; v < offset; ++v) {
      for (int k = 0; k < 3; ++k) {
        EXPECT_EQ(decoded->positions[v * 3 + k], decoded->positions[(v + offset) * 3 + k]);
      }
    }
    ExpectExactRoundTrip(m, options);
  }
}

TEST(KeyFrameCodec, SequentialOnlyKeepsOrder) {
  const TestMesh m = GridMesh(10, 10, 11);
  KeyFrameOptions options;
  options.try_edgebreaker = false;
  const KeyFrameEncoding encoded = EncodeOrDie(m, options);
  EXPECT_EQ(encoded.variant, KeyFrameVariant::kSequential);
  EXPECT_EQ(encoded.sizes.edgebreaker_total_bytes, 0);
  ExpectExactRoundTrip(m, options);
}

TEST(KeyFrameCodec, MeshWithoutTrianglesRoundTrips) {
  TestMesh m = GridMesh(3, 3);
  m.triangles.clear();
  ExpectExactRoundTrip(m);
}

TEST(KeyFrameCodec, EmptyMeshRoundTrips) { ExpectExactRoundTrip(TestMesh{}); }

TEST(KeyFrameCodec, SingleVertexRoundTrips) {
  TestMesh m;
  m.vertex_count = 1;
  m.positions = {1.5f, -2.0f, 3.25f};
  ExpectExactRoundTrip(m);
}

TEST(KeyFrameCodec, UnreferencedVerticesSurvive) {
  TestMesh m = GridMesh(5, 5);
  m.vertex_count += 3;
  m.positions.insert(m.positions.end(), {9.f, 9.f, 9.f, -1.f, 0.f, 2.f, 0.f, 0.f, 0.f});
  const KeyFrameEncoding encoded = EncodeOrDie(m);
  EXPECT_EQ(encoded.variant, KeyFrameVariant::kEdgebreakerCleaned);  // the leftovers variant
  ExpectExactRoundTrip(m);
  KeyFrameOptions sequential;
  sequential.try_edgebreaker = false;
  EXPECT_EQ(EncodeOrDie(m, sequential).variant, KeyFrameVariant::kSequential);
  ExpectExactRoundTrip(m, sequential);
}

TEST(KeyFrameCodec, DegenerateTrianglesWithRepeatedIndicesSurvive) {
  TestMesh m = GridMesh(5, 5);
  m.triangles.insert(m.triangles.begin() + 3, Triangle{4, 4, 7});
  m.triangles.push_back({2, 2, 2});
  ExpectExactRoundTrip(m);
}

TEST(KeyFrameCodec, NonManifoldEdgeSurvives) {
  TestMesh m = GridMesh(4, 4);
  // A fin: a third triangle on the edge (0, 1), plus the same triangle twice.
  m.vertex_count += 1;
  m.positions.insert(m.positions.end(), {0.05f, 0.f, 1.f});
  m.triangles.push_back({0, 1, m.vertex_count - 1});
  m.triangles.push_back(m.triangles.front());
  ExpectExactRoundTrip(m);
}

TEST(KeyFrameCodec, InconsistentOrientationSurvives) {
  TestMesh m = GridMesh(4, 4);
  std::swap(m.triangles[5][1], m.triangles[5][2]);
  ExpectExactRoundTrip(m);
}

TEST(KeyFrameCodec, EdgebreakerHandlesSplitVerticesExactly) {
  // Flipped triangles and a fin make Draco split vertices (more decoded points than vertices);
  // the vertex map must send every split point back to its input vertex.
  TestMesh m = GridMesh(30, 30, 4);
  std::swap(m.triangles[10][1], m.triangles[10][2]);
  std::swap(m.triangles[500][0], m.triangles[500][1]);
  m.vertex_count += 1;
  m.positions.insert(m.positions.end(), {0.5f, 0.5f, 1.f});
  m.triangles.push_back({m.triangles[20][0], m.triangles[20][1], m.vertex_count - 1});
  KeyFrameOptions symbols;
  symbols.try_context_order = false;
  symbols.try_vertex_order = false;
  const KeyFrameEncoding encoded = EncodeOrDie(m, symbols);
  EXPECT_GT(encoded.sizes.edgebreaker_total_bytes, 0);
  EXPECT_EQ(encoded.variant, KeyFrameVariant::kEdgebreaker);
  ExpectExactRoundTrip(m, symbols);
  ExpectExactRoundTrip(m);
}

TEST(KeyFrameCodec, AllPositionsEqualRoundTrips) {
  TestMesh m = GridMesh(4, 4);
  for (size_t i = 0; i < m.positions.size(); ++i) m.positions[i] = (i % 3 == 0) ? 2.f : -1.f;
  const KeyFrameEncoding encoded = EncodeOrDie(m);
  auto decoded = DecodeKeyFrame(encoded.bytes);
  ASSERT_TRUE(decoded.ok()) << decoded.status().ToString();
  EXPECT_EQ(decoded->triangles, m.triangles);
  EXPECT_LE(MaxCoordinateError(m, decoded->positions), 1e-6);
}

class KeyFrameBits : public ::testing::TestWithParam<int> {};

TEST_P(KeyFrameBits, ErrorWithinQuantisationBound) {
  KeyFrameOptions options;
  options.position_bits = GetParam();
  ExpectExactRoundTrip(GridMesh(16, 12, 5), options);
}

INSTANTIATE_TEST_SUITE_P(Bits, KeyFrameBits, ::testing::Values(1, 4, 8, 11, 14, 18, 24));

class KeyFrameLevels : public ::testing::TestWithParam<int> {};

TEST_P(KeyFrameLevels, EveryCompressionLevelIsExact) {
  KeyFrameOptions options;
  options.compression_level = GetParam();
  ExpectExactRoundTrip(GridMesh(14, 10, 9), options);
}

INSTANTIATE_TEST_SUITE_P(Levels, KeyFrameLevels, ::testing::Values(0, 3, 5, 7, 10));

TEST(KeyFrameCodec, RejectsBadArguments) {
  const TestMesh m = GridMesh(2, 2);
  KeyFrameOptions options;
  options.position_bits = kMaxKeyFramePositionBits + 1;
  EXPECT_EQ(EncodeKeyFrame(m.vertex_count, m.triangles, m.positions, options).status().code(),
            StatusCode::kInvalidArgument);
  options = {};
  options.compression_level = 11;
  EXPECT_EQ(EncodeKeyFrame(m.vertex_count, m.triangles, m.positions, options).status().code(),
            StatusCode::kInvalidArgument);
  std::vector<Triangle> bad = m.triangles;
  bad[1][2] = m.vertex_count;
  auto status = EncodeKeyFrame(m.vertex_count, bad, m.positions, {}).status();
  EXPECT_EQ(status.code(), StatusCode::kInvalidArgument);
  EXPECT_NE(status.message().find("triangle 1"), std::string::npos) << status.message();
  std::vector<float> nan_positions = m.positions;
  nan_positions[4] = NAN;
  status = EncodeKeyFrame(m.vertex_count, m.triangles, nan_positions, {}).status();
  EXPECT_EQ(status.code(), StatusCode::kInvalidArgument);
  EXPECT_NE(status.message().find("vertex 1"), std::string::npos) << status.message();
  EXPECT_FALSE(EncodeKeyFrame(m.vertex_count + 1, m.triangles, m.positions, {}).ok());
}

// The real key frames: exact connectivity and order, bounded error; prints the byte counts of
// both variants (the figures in the report).
void PrintSizes(const std::string& name, const TestMesh& m, const KeyFrameEncoding& encoded);

void CheckSharedKeyFrame(const std::filesystem::path& folder, const std::string& name) {
  const TestMesh m = ReadObjFrame(folder / "1.obj");
  ASSERT_GT(m.vertex_count, 0) << folder;
  ASSERT_FALSE(m.triangles.empty()) << folder;
  const KeyFrameEncoding encoded = EncodeOrDie(m);
  ExpectExactRoundTrip(m);
  PrintSizes(name, m, encoded);
  EXPECT_GT(encoded.sizes.edgebreaker_total_bytes, 0) << "edgebreaker was not exact on " << name;
}

void PrintSizes(const std::string& name, const TestMesh& m, const KeyFrameEncoding& encoded) {
  std::printf(
      "[ keyframe ] %s V=%d T=%zu bits=14 level=10: sequential %lld B, edgebreaker %lld B"
      " (draco %lld + permutations %lld when chosen), chosen variant %d %lld B\n",
      name.c_str(), m.vertex_count, m.triangles.size(),
      static_cast<long long>(encoded.sizes.sequential_total_bytes),
      static_cast<long long>(encoded.sizes.edgebreaker_total_bytes),
      static_cast<long long>(encoded.sizes.draco_bytes),
      static_cast<long long>(encoded.sizes.permutation_bytes), static_cast<int>(encoded.variant),
      static_cast<long long>(encoded.sizes.total_bytes));
}

TEST(KeyFrameShared, SampleKeyFrameRoundTrips) {
  if (!std::filesystem::exists(testing::SampleInput())) {
    FAMC_SKIP_OR_FAIL(testing::SampleInput() << " is missing (build the famc_sample target)");
  }
  auto animation = ReadAnimation(testing::SampleInput());
  ASSERT_TRUE(animation.ok()) << animation.status().ToString();
  TestMesh m;
  m.vertex_count = animation->vertex_count;
  m.triangles = animation->triangles;
  const auto frame = animation->frame(0);
  m.positions.assign(frame.begin(), frame.end());
  const KeyFrameEncoding encoded = EncodeOrDie(m);
  ExpectExactRoundTrip(m);
  PrintSizes("sample", m, encoded);
}

TEST(KeyFrameShared, CowKeyFrameRoundTrips) {
  FAMC_REQUIRE_SHARED_SEQUENCE(folder, "cow");
  CheckSharedKeyFrame(folder, "cow");
}

TEST(KeyFrameShared, DanceKeyFrameRoundTrips) {
  FAMC_REQUIRE_SHARED_SEQUENCE(folder, "dance");
  CheckSharedKeyFrame(folder, "dance");
}

TEST(KeyFrameShared, ChickenCrossingKeyFrameRoundTrips) {
  FAMC_REQUIRE_SHARED_SEQUENCE(folder, "chicken-crossing");
  CheckSharedKeyFrame(folder, "chicken-crossing");
}

}  // namespace
}  // namespace famc

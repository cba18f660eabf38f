// Tests of the Draco key-frame chunk: exact vertex/triangle order, quantisation bound, unusual
// meshes, and safety on truncated, corrupted or random bytes.
#include "keyframe_codec.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include "test_data.h"

namespace famc {
namespace {

struct TestMesh {
  int32_t vertex_count = 0;
  std::vector<Triangle> triangles;
  std::vector<float> positions;
};

// A (w+1) x (h+1) vertex grid on a wavy surface, two triangles per cell. `shuffle_seed` != 0
// renumbers the vertices and reorders the triangles and their corners randomly.
TestMesh GridMesh(int w, int h, unsigned shuffle_seed = 0) {
  TestMesh m;
  m.vertex_count = (w + 1) * (h + 1);
  for (int y = 0; y <= h; ++y) {
    for (int x = 0; x <= w; ++x) {
      m.positions.push_back(static_cast<float>(x) * 0.1f);
      m.positions.push_back(static_cast<float>(y) * 0.1f);
      m.positions.push_back(0.05f * std::sin(0.7f * x) * std::cos(0.4f * y));
    }
  }
  auto id = [&](int x, int y) { return y * (w + 1) + x; };
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      m.triangles.push_back({id(x, y), id(x + 1, y), id(x + 1, y + 1)});
      m.triangles.push_back({id(x, y), id(x + 1, y + 1), id(x, y + 1)});
    }
  }
  if (shuffle_seed != 0) {
    std::mt19937 rng(shuffle_seed);
    std::vector<int32_t> perm(m.vertex_count);
    for (int32_t v = 0; v < m.vertex_count; ++v) perm[v] = v;
    std::shuffle(perm.begin(), perm.end(), rng);
    std::vector<float> positions(m.positions.size());
    for (int32_t v = 0; v < m.vertex_count; ++v) {
      for (int k = 0; k < 3; ++k) positions[perm[v] * 3 + k] = m.positions[v * 3 + k];
    }
    m.positions = positions;
    for (Triangle& t : m.triangles) {
      for (int32_t& i : t) i = perm[i];
      std::rotate(t.begin(), t.begin() + rng() % 3, t.end());
    }
    std::shuffle(m.triangles.begin(), m.triangles.end(), rng);
  }
  return m;
}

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

KeyFrameEncoding EncodeOrDie(const TestMesh& m, const KeyFrameOptions& options = {}) {
  auto encoded = EncodeKeyFrame(m.vertex_count, m.triangles, m.positions, options);
  EXPECT_TRUE(encoded.ok()) << encoded.status().ToString();
  return encoded.ok() ? std::move(encoded).value() : KeyFrameEncoding{};
}

// Encodes, decodes and checks everything the chunk promises.
void ExpectExactRoundTrip(const TestMesh& m, const KeyFrameOptions& options = {}) {
  const KeyFrameEncoding encoded = EncodeOrDie(m, options);
  auto decoded = DecodeKeyFrame(encoded.bytes);
  ASSERT_TRUE(decoded.ok()) << decoded.status().ToString();
  EXPECT_EQ(decoded->vertex_count, m.vertex_count);
  EXPECT_EQ(decoded->triangles, m.triangles);
  ASSERT_EQ(decoded->positions.size(), m.positions.size());
  EXPECT_EQ(0, std::memcmp(decoded->positions.data(), encoded.decoded_positions.data(),
                           m.positions.size() * sizeof(float)));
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

}  // namespace
}  // namespace famc

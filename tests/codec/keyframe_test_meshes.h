// Small meshes and helpers shared by the key-frame chunk tests (keyframe_codec_test,
// keyframe_malformed_test).
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "keyframe/keyframe_codec.h"

namespace famc::testing {

struct TestMesh {
  int32_t vertex_count = 0;
  std::vector<Triangle> triangles;
  std::vector<float> positions;
};

// A (w+1) x (h+1) vertex grid on a wavy surface, two triangles per cell. `shuffle_seed` != 0
// renumbers the vertices and reorders the triangles and their corners randomly.
inline TestMesh GridMesh(int w, int h, unsigned shuffle_seed = 0) {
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

// A shuffled 12 x 10 grid where Draco splits vertices: a fin makes an edge non-manifold and a
// flipped triangle breaks the orientation, so several decoded points carry the same input vertex.
inline TestMesh SplitVertexMesh() {
  TestMesh m = GridMesh(12, 10, 4);
  std::swap(m.triangles[10][1], m.triangles[10][2]);
  m.vertex_count += 1;
  m.positions.insert(m.positions.end(), {0.5f, 0.5f, 1.f});
  m.triangles.push_back({m.triangles[20][0], m.triangles[20][1], m.vertex_count - 1});
  return m;
}

inline KeyFrameEncoding EncodeOrDie(const TestMesh& m, const KeyFrameOptions& options = {}) {
  auto encoded = EncodeKeyFrame(m.vertex_count, m.triangles, m.positions, options);
  EXPECT_TRUE(encoded.ok()) << encoded.status().ToString();
  return encoded.ok() ? std::move(encoded).value() : KeyFrameEncoding{};
}

}  // namespace famc::testing

// Shared data of the inspector_core tests: a small animation and an outcome with known maps.
#pragma once

#include <memory>

#include "famc/animation.h"
#include "famc/widgets/core/encode_outcome.h"

namespace famc::testing {

// A strip of `vertices` vertices (a triangle fan-free zigzag) over `frames` frames; vertex v sits
// at x = v and rises by f / 10 in frame f.
inline std::shared_ptr<const Animation> MakeStrip(int vertices = 6, int frames = 4) {
  Animation a;
  a.name = "strip";
  a.vertex_count = vertices;
  a.frame_count = frames;
  a.frame_rate = 10.0;
  for (int f = 0; f < frames; ++f) {
    for (int v = 0; v < vertices; ++v) {
      a.positions.insert(a.positions.end(), {static_cast<float>(v), (v % 2) + 0.1f * f, 0.0f});
    }
  }
  for (int v = 0; v + 2 < vertices; ++v) a.triangles.push_back({v, v + 1, v + 2});
  return std::make_shared<const Animation>(std::move(a));
}

// An outcome "decoding" to `decoded` whose displacement error of vertex v in frame f is
// (v + 1) * (f + 1), local STED 0.25 everywhere, two clusters (v < V/2 and the rest), w0 = 0.5.
inline std::shared_ptr<widgets::EncodeOutcome> MakeOutcome(
    const std::shared_ptr<const Animation>& decoded) {
  auto outcome = std::make_shared<widgets::EncodeOutcome>();
  outcome->decoded = decoded;
  const int32_t vertices = decoded->vertex_count;
  const int32_t frames = decoded->frame_count;
  outcome->stats.clusters = 2;
  outcome->maps.frame_count = frames;
  outcome->maps.vertex_count = vertices;
  const size_t n = static_cast<size_t>(frames) * vertices;
  outcome->maps.displacement.resize(n);
  outcome->maps.local_sted.assign(n, 0.25f);
  outcome->maps.temporal_ted.assign(n, 0.0f);
  for (int f = 0; f < frames; ++f) {
    for (int v = 0; v < vertices; ++v) {
      outcome->maps.displacement[static_cast<size_t>(f) * vertices + v] =
          static_cast<float>((v + 1) * (f + 1));
    }
  }
  outcome->partition.resize(vertices);
  for (int v = 0; v < vertices; ++v) outcome->partition[v] = v < vertices / 2 ? 0 : 1;
  outcome->own_weight.assign(vertices, 0.5f);
  return outcome;
}

}  // namespace famc::testing

// Benchmarks of famc/metrics.h: STED/KG on dance (201 frames x 7061 vertices, from
// FAMC_UNPACKED_DATA or ../shared/data; skipped when absent) and on a synthetic grid, and the
// exact d_max on 30k points. Single-threaded: the measures run on the calling thread only.
#include <benchmark/benchmark.h>

#include <cmath>
#include <optional>
#include <random>

#include "famc/io.h"
#include "famc/metrics.h"
#include "test_data.h"

namespace {

// The decoded stand-in: the original plus small deterministic noise.
famc::Animation Noisy(const famc::Animation& a, float sigma) {
  famc::Animation d = a;
  std::mt19937 rng(1);
  std::normal_distribution<float> noise(0.0f, sigma);
  for (float& c : d.positions) c += noise(rng);
  return d;
}

struct Pair {
  famc::Animation original, decoded;
};

const std::optional<Pair>& Dance() {
  static const std::optional<Pair> pair = []() -> std::optional<Pair> {
    auto path = famc::testing::SharedSequence("dance");
    if (!path) return std::nullopt;
    auto a = famc::ReadAnimation(*path);
    if (!a.ok()) return std::nullopt;
    Pair p{*a, Noisy(*a, 1e-3f)};
    return p;
  }();
  return pair;
}

// A side x side grid, `frames` frames of a travelling wave.
Pair Grid(int side, int frames) {
  famc::Animation a;
  a.vertex_count = side * side;
  a.frame_count = frames;
  for (int y = 0; y + 1 < side; ++y)
    for (int x = 0; x + 1 < side; ++x) {
      const int v = y * side + x;
      a.triangles.push_back({v, v + 1, v + side + 1});
      a.triangles.push_back({v, v + side + 1, v + side});
    }
  for (int f = 0; f < frames; ++f)
    for (int y = 0; y < side; ++y)
      for (int x = 0; x < side; ++x) {
        a.positions.push_back(static_cast<float>(x));
        a.positions.push_back(static_cast<float>(y));
        a.positions.push_back(std::sin(0.3f * x + 0.1f * f) * 2.0f);
      }
  return {a, Noisy(a, 1e-2f)};
}

void RunMeasure(benchmark::State& state, const Pair& p, bool with_frames, bool with_maps) {
  for (auto _ : state) {
    auto result = famc::AnalyzeError(p.original, p.decoded, {}, with_frames, with_maps);
    if (!result.ok()) {
      state.SkipWithError(result.status().ToString().c_str());
      return;
    }
    benchmark::DoNotOptimize(result->measures.sted);
  }
  state.counters["vertex_frames"] =
      static_cast<double>(p.original.vertex_count) * p.original.frame_count;
}

void BM_MeasureErrorDance(benchmark::State& state) {
  if (!Dance()) return state.SkipWithError("dance is not available (set FAMC_UNPACKED_DATA)");
  RunMeasure(state, *Dance(), false, false);
}
BENCHMARK(BM_MeasureErrorDance)->Unit(benchmark::kMillisecond);

void BM_AnalyzeErrorDanceWithMaps(benchmark::State& state) {
  if (!Dance()) return state.SkipWithError("dance is not available (set FAMC_UNPACKED_DATA)");
  RunMeasure(state, *Dance(), true, true);
}
BENCHMARK(BM_AnalyzeErrorDanceWithMaps)->Unit(benchmark::kMillisecond);

void BM_MeasureErrorGrid(benchmark::State& state) {
  static const Pair grid = Grid(100, 100);
  RunMeasure(state, grid, false, false);
}
BENCHMARK(BM_MeasureErrorGrid)->Unit(benchmark::kMillisecond);

void BM_PointSetDiameter(benchmark::State& state) {
  // An ellipsoidal cloud of 30k points (a shape-like distribution, not a sphere).
  std::mt19937 rng(5);
  std::normal_distribution<float> gauss(0.0f, 1.0f);
  std::vector<float> xyz(30000 * 3);
  for (size_t i = 0; i < xyz.size(); ++i) xyz[i] = gauss(rng) * (i % 3 == 0 ? 1.0f : 0.4f);
  for (auto _ : state) benchmark::DoNotOptimize(famc::PointSetDiameter(xyz));
}
BENCHMARK(BM_PointSetDiameter)->Unit(benchmark::kMillisecond);

void BM_PointSetDiameterFacePoses(benchmark::State& state) {
  static const std::optional<famc::Animation> face = []() -> std::optional<famc::Animation> {
    auto path = famc::testing::SharedSequence("face-poses");
    if (!path) return std::nullopt;
    auto a = famc::ReadAnimation(*path);
    if (!a.ok()) return std::nullopt;
    return *a;
  }();
  if (!face) return state.SkipWithError("face-poses is not available");
  for (auto _ : state) benchmark::DoNotOptimize(famc::PointSetDiameter(face->frame(0)));
  state.counters["vertices"] = face->vertex_count;
}
BENCHMARK(BM_PointSetDiameterFacePoses)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();

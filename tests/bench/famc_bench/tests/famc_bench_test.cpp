// famc-bench's pieces on a small procedural animation: quantiser, adapters, front and report.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "adapters.h"
#include "famc/io.h"
#include "grid_quantizer.h"
#include "report.h"
#include "synthetic.h"
#include "test_data.h"

namespace famc::bench {
namespace {

Animation Sheet() {
  Animation a = famc::testing::WavySheet(10, 12, true);
  a.name = "sheet";
  return a;
}

SweepConfig FastConfig() {
  SweepConfig c;
  c.draco_bits = c.meshopt_bits = c.zstd_bits = {8, 12, 16};
  c.zstd_level = 3;
  c.famc_clusters = {4};
  c.famc_qr = {0, 8};
  c.min_timing_seconds = 0;
  c.max_timing_repeats = 1;
  return c;
}

BenchPoint Point(const std::string& codec, double bpfv, double kg) {
  BenchPoint p;
  p.sequence = "s";
  p.codec = codec;
  p.bpfv = bpfv;
  p.kg = kg;
  return p;
}

TEST(GridQuantizer, ErrorIsAtMostHalfAStep) {
  const Animation a = Sheet();
  const GridQuantizer grid = GridQuantizer::ForAnimation(a, 10);
  const std::vector<uint32_t> levels = grid.Quantize(a);
  ASSERT_EQ(levels.size(), a.positions.size());
  for (size_t i = 0; i < levels.size(); ++i) {
    EXPECT_LT(levels[i], 1u << 10);
    EXPECT_LE(std::abs(grid.Dequantize(levels[i], int(i % 3)) - a.positions[i]),
              0.5f * grid.step * 1.001f);
  }
}

TEST(KgFront, DropsDominatedPointsAndSortsByRate) {
  const std::vector<BenchPoint> points = {Point("c", 4, 0.2), Point("c", 2, 1.0),
                                          Point("c", 3, 1.5), Point("d", 1, 0.01)};
  const auto front = KgFront(points, "s", "c");
  ASSERT_EQ(front.size(), 2u);
  EXPECT_EQ(front[0].bpfv, 2);
  EXPECT_EQ(front[1].bpfv, 4);
}

TEST(BpfvAtKg, InterpolatesInLogKg) {
  const std::vector<BenchPoint> front = {Point("c", 2, 1.0), Point("c", 4, 0.01)};
  const auto at = BpfvAtKg(front, 0.1);  // halfway in log KG
  ASSERT_TRUE(at.has_value());
  EXPECT_NEAR(*at, 3.0, 1e-9);
  EXPECT_FALSE(BpfvAtKg(front, 5.0).has_value());
  EXPECT_FALSE(BpfvAtKg(front, 0.001).has_value());
}

TEST(Adapters, DracoSequentialErrorFallsWithBits) {
  auto points = RunDraco(Sheet(), DracoMethod::kSequential, FastConfig());
  ASSERT_TRUE(points.ok()) << points.status().ToString();
  ASSERT_EQ(points->size(), 3u);
  EXPECT_GT((*points)[0].kg, (*points)[2].kg);
  EXPECT_LT((*points)[2].kg, 0.05);
  EXPECT_LT((*points)[0].bytes, (*points)[2].bytes);
}

// Two 6x6 grids whose vertices coincide in frame 0 and move apart later: nearest-position matching
// cannot tell them apart, the id attribute can.
Animation TwoCoincidentSheets() {
  constexpr int n = 6, frames = 8;
  Animation a;
  a.name = "coincident";
  a.vertex_count = 2 * n * n;
  a.frame_count = frames;
  for (int c = 0; c < 2; ++c)
    for (int i = 0; i + 1 < n; ++i)
      for (int j = 0; j + 1 < n; ++j) {
        const int32_t v = c * n * n + i * n + j;
        a.triangles.push_back({v, v + 1, v + n});
        a.triangles.push_back({v + 1, v + n + 1, v + n});
      }
  for (int f = 0; f < frames; ++f)
    for (int c = 0; c < 2; ++c)
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
          const float lift = (c == 0 ? 1.0f : -1.0f) * 0.1f * f * (1 + i + j);
          a.positions.insert(a.positions.end(), {float(i), float(j), lift});
        }
  return a;
}

TEST(DracoPointMap, IsExactOnCoincidentVerticesInTwoComponents) {
  const Animation a = TwoCoincidentSheets();
  ASSERT_TRUE(a.Validate().ok());
  auto map = LearnDracoPointMap(a);
  ASSERT_TRUE(map.ok()) << map.status().ToString();
  ASSERT_EQ(map->vertex_of_point.size(), size_t(a.vertex_count));
  std::vector<int32_t> sorted = map->vertex_of_point;
  std::sort(sorted.begin(), sorted.end());
  for (int32_t v = 0; v < a.vertex_count; ++v) EXPECT_EQ(sorted[v], v);
  EXPECT_EQ(map->point_triangles.size(), a.triangles.size() * 3);
  for (int bits : {8, 14}) EXPECT_TRUE(CheckDracoPointMap(a, *map, bits).ok()) << bits;
}

TEST(DracoPointMap, EdgebreakerErrorMatchesSequentialOnCoincidentVertices) {
  SweepConfig config = FastConfig();
  config.draco_bits = {14};
  auto eb = RunDraco(TwoCoincidentSheets(), DracoMethod::kEdgebreaker, config);
  auto seq = RunDraco(TwoCoincidentSheets(), DracoMethod::kSequential, config);
  ASSERT_TRUE(eb.ok()) << eb.status().ToString();
  ASSERT_TRUE(seq.ok()) << seq.status().ToString();
  EXPECT_LT(eb->front().kg, 0.05);
  EXPECT_NEAR(eb->front().kg, seq->front().kg, 0.5 * seq->front().kg + 1e-3);
}

TEST(DracoPointMap, RejectsAStreamWhoseTrianglesDiffer) {
  const Animation a = TwoCoincidentSheets();
  auto map = LearnDracoPointMap(a);
  ASSERT_TRUE(map.ok()) << map.status().ToString();
  std::swap(map->point_triangles[0], map->point_triangles[3]);
  EXPECT_FALSE(CheckDracoPointMap(a, *map, 12).ok());
}

TEST(DracoPointMap, IsExactOnChickenCrossing) {
  FAMC_REQUIRE_SHARED_SEQUENCE(path, "chicken-crossing");
  auto read = ReadAnimation(path);
  ASSERT_TRUE(read.ok()) << read.status().ToString();
  const Animation a = SubAnimation(*read, 0, 2);
  auto map = LearnDracoPointMap(a);
  ASSERT_TRUE(map.ok()) << map.status().ToString();
  EXPECT_GE(map->vertex_of_point.size(), size_t(a.vertex_count));
  EXPECT_TRUE(CheckDracoPointMap(a, *map, 11).ok());
  SweepConfig config = FastConfig();
  config.draco_bits = {14};
  auto eb = RunDraco(a, DracoMethod::kEdgebreaker, config);
  ASSERT_TRUE(eb.ok()) << eb.status().ToString();
  EXPECT_LT(eb->front().kg, 0.1);
}

TEST(Adapters, DracoEdgebreakerMapsPointsBackToInputVertices) {
  const SweepConfig config = FastConfig();
  auto eb = RunDraco(Sheet(), DracoMethod::kEdgebreaker, config);
  auto seq = RunDraco(Sheet(), DracoMethod::kSequential, config);
  ASSERT_TRUE(eb.ok()) << eb.status().ToString();
  ASSERT_TRUE(seq.ok());
  // A wrong vertex map would give KG in the tens of percent.
  for (size_t i = 0; i < eb->size(); ++i)
    EXPECT_NEAR((*eb)[i].kg, (*seq)[i].kg, 0.5 * (*seq)[i].kg);
  EXPECT_LT(eb->back().kg, 0.05);
}

TEST(Adapters, MeshoptFrameAndDeltaAndZstdShareTheGridError) {
  const SweepConfig config = FastConfig();
  auto frame = RunMeshopt(Sheet(), MeshoptMode::kPerFrame, config);
  auto delta = RunMeshopt(Sheet(), MeshoptMode::kDelta, config);
  auto zstd = RunZstdDelta(Sheet(), config);
  ASSERT_TRUE(frame.ok()) << frame.status().ToString();
  ASSERT_TRUE(delta.ok()) << delta.status().ToString();
  ASSERT_TRUE(zstd.ok()) << zstd.status().ToString();
  for (size_t i = 0; i < frame->size(); ++i) {
    // All three are lossless on the same quantisation grid.
    EXPECT_DOUBLE_EQ((*frame)[i].kg, (*delta)[i].kg);
    EXPECT_DOUBLE_EQ((*frame)[i].kg, (*zstd)[i].kg);
    EXPECT_GT((*zstd)[i].bytes, 0u);
  }
  EXPECT_GT(frame->front().kg, frame->back().kg);
}

TEST(Adapters, RejectMoreThanSixteenBitsForUint16Codecs) {
  SweepConfig config = FastConfig();
  config.meshopt_bits = {17};
  config.zstd_bits = {17};
  EXPECT_FALSE(RunMeshopt(Sheet(), MeshoptMode::kPerFrame, config).ok());
  EXPECT_FALSE(RunZstdDelta(Sheet(), config).ok());
}

TEST(Adapters, FamcFrontRisesInRateAndFallsInError) {
  auto points = RunFamc(Sheet(), true, FastConfig());
  ASSERT_TRUE(points.ok()) << points.status().ToString();
  ASSERT_FALSE(points->empty());
  for (size_t i = 1; i < points->size(); ++i) {
    EXPECT_GT((*points)[i].bpfv, (*points)[i - 1].bpfv);
    EXPECT_LT((*points)[i].kg, (*points)[i - 1].kg);
  }
  EXPECT_GT(points->front().decode_seconds, 0);
  EXPECT_GT(points->front().encode_seconds, 0);
}

TEST(DecodeRace, RacesFamcAgainstDracoOnTheSameFrames) {
  const Animation a = Sheet();
  auto famc = RunFamc(a, true, FastConfig());
  SweepConfig config = FastConfig();
  config.draco_bits = {12};
  auto draco = RunDraco(a, DracoMethod::kEdgebreaker, config);
  ASSERT_TRUE(famc.ok()) << famc.status().ToString();
  ASSERT_TRUE(draco.ok()) << draco.status().ToString();
  const BenchPoint* famc_point = FirstPointReachingKg(*famc, 0.5);
  ASSERT_NE(famc_point, nullptr);
  auto race = RaceDecoders(a, *famc_point, draco->front(), DracoMethod::kEdgebreaker, 2);
  ASSERT_TRUE(race.ok()) << race.status().ToString();
  EXPECT_EQ(race->rounds, 2);
  EXPECT_EQ(race->frames, a.frame_count);
  EXPECT_GT(race->famc_seconds, 0);
  EXPECT_GT(race->draco_seconds, 0);
  EXPECT_GT(race->FamcOverDraco(), 0);
  EXPECT_EQ(race->draco_setting, "bits=12");
}

TEST(DecodeRace, PicksTheFirstPointReachingTheKg) {
  const std::vector<BenchPoint> front = {Point("c", 1, 2.0), Point("c", 2, 0.4),
                                         Point("c", 3, 0.1)};
  EXPECT_EQ(FirstPointReachingKg(front, 0.5)->bpfv, 2);
  EXPECT_EQ(FirstPointReachingKg(front, 0.01)->bpfv, 3);
  EXPECT_EQ(FirstPointReachingKg({}, 0.5), nullptr);
}

TEST(Report, WritesCsvAndMarkdownWithEveryCodec) {
  const std::vector<BenchPoint> points = {
      Point("famc-improved", 1, 1.0), Point("famc-improved", 2, 0.05), Point("zstd-delta", 3, 0.8),
      Point("zstd-delta", 6, 0.02)};
  const auto dir = std::filesystem::temp_directory_path() / "famc_bench_test_report";
  std::filesystem::create_directories(dir);
  ASSERT_TRUE(WriteCsv(dir / "r.csv", points).ok());
  DecodeRace race;
  race.sequence = "s";
  race.draco_codec = "draco-edgebreaker";
  race.frames = 10;
  race.vertices = 100;
  race.famc_seconds = 0.5;
  race.draco_seconds = 1.0;
  ASSERT_TRUE(WriteMarkdown(dir / "r.md", points, {race}, "Date: test\n").ok());
  std::ifstream csv(dir / "r.csv"), md(dir / "r.md");
  std::stringstream csv_text, md_text;
  csv_text << csv.rdbuf();
  md_text << md.rdbuf();
  const std::string csv_string = csv_text.str();
  EXPECT_NE(csv_string.find("sequence,codec,setting"), std::string::npos);
  EXPECT_EQ(std::count(csv_string.begin(), csv_string.end(), '\n'), 5);
  EXPECT_NE(md_text.str().find("| zstd-delta |"), std::string::npos);
  EXPECT_NE(md_text.str().find("KG 0.5"), std::string::npos);
  EXPECT_NE(md_text.str().find("| 2.00x |"), std::string::npos);  // FAMC twice as fast
}

}  // namespace
}  // namespace famc::bench

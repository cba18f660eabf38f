// The famc encode / decode / info / rd commands, run as a user would.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "cli_runner.h"
#include "famc/decoder.h"
#include "famc/file_util.h"
#include "famc/io.h"
#include "famc/metrics.h"
#include "famc/vertex_order.h"
#include "test_data.h"

namespace {

namespace fs = std::filesystem;

// stdout and stderr together: the checks below look for messages wherever they are printed.
struct RunResult {
  int exit_code;
  std::string out;
};
RunResult RunCombined(const std::string& args) {
  const famc::testing::CliResult r = famc::testing::RunFamc(args);
  return {r.exit_code, r.out + r.err};
}

nlohmann::json JsonOf(const std::string& out) {
  const size_t b = out.find('{'), e = out.rfind('}');
  if (b == std::string::npos || e == std::string::npos) return {};
  return nlohmann::json::parse(out.substr(b, e - b + 1), nullptr, false);
}

class CodecCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("famc_cli_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
    sample_ = famc::testing::SampleInput().string();
    ASSERT_TRUE(fs::exists(sample_)) << "bundled sample missing: build target famc_sample";
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
  std::string sample_;
};

TEST_F(CodecCli, EncodeJsonReportsRatesAndChunks) {
  const auto r = RunCombined("encode " + sample_ + " -o " + (dir_ / "s.famc").string() +
                             " --clusters 10 --json -q");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const auto j = JsonOf(r.out);
  ASSERT_TRUE(j.is_object()) << r.out;
  for (const char* key :
       {"bytes", "bpfv", "bpfv_no_key", "bytes_per_chunk", "clusters", "encode_s"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["clusters"], 10);
  EXPECT_EQ(j["bytes"].template get<uint64_t>(), fs::file_size(dir_ / "s.famc"));
  EXPECT_LT(j["bpfv_no_key"].template get<double>(), j["bpfv"].template get<double>());
}

TEST_F(CodecCli, EncodeJsonReportsTheSecondsOfEveryStage) {
  const auto r = RunCombined("encode " + sample_ + " -o " + (dir_ / "s.famc").string() +
                             " --clusters 10 --json -q");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const auto j = JsonOf(r.out);
  ASSERT_TRUE(j.contains("stage_seconds")) << r.out;
  double sum = 0;
  for (const char* stage :
       {"key_frame", "segmentation", "transforms", "weights", "residuals", "container"}) {
    ASSERT_TRUE(j["stage_seconds"].contains(stage)) << stage;
    const double seconds = j["stage_seconds"][stage].template get<double>();
    EXPECT_GT(seconds, 0) << stage;  // a fresh encode runs every stage
    sum += seconds;
  }
  EXPECT_LE(sum, j["encode_s"].template get<double>());
}

// The default keeps the vertex order and writes the input's triangles in Draco's order;
// `--triangle-order keep` writes the input's list exactly.
TEST_F(CodecCli, DecodeWritesEveryFrameWithTheInputConnectivity) {
  for (const std::string triangle_order : {"codec", "keep"}) {
    const fs::path stream = dir_ / "s.famc";
    ASSERT_EQ(RunCombined("encode " + sample_ + " -o " + stream.string() +
                          " --clusters 8 -q --triangle-order " + triangle_order)
                  .exit_code,
              0);
    const auto r = RunCombined("decode " + stream.string() + " -o " + (dir_ / "out").string() +
                               " --format obj -q");
    ASSERT_EQ(r.exit_code, 0) << r.out;
    auto original = famc::ReadAnimation(sample_);
    auto decoded = famc::ReadAnimation(dir_ / "out");
    ASSERT_TRUE(original.ok() && decoded.ok()) << decoded.status().ToString();
    EXPECT_EQ(decoded->frame_count, original->frame_count);
    if (triangle_order == "keep")
      EXPECT_EQ(decoded->triangles, original->triangles);
    else
      EXPECT_TRUE(famc::SameTriangleSet(decoded->triangles, original->triangles));
    auto m = famc::MeasureError(*original, *decoded);
    ASSERT_TRUE(m.ok());
    EXPECT_LT(m->kg, 5.0);
  }
}

TEST_F(CodecCli, HighBitCountsRoundTripBelowKg001) {
  const fs::path stream = dir_ / "s.famc";
  ASSERT_EQ(RunCombined("encode " + sample_ + " -o " + stream.string() +
                        " --qt 16 --qw 16 --qr 16 --key-bits 20 --clusters 20 -q")
                .exit_code,
            0);
  ASSERT_EQ(RunCombined("decode " + stream.string() + " -o " + (dir_ / "d.pc2").string() +
                        " --format pc2 -q")
                .exit_code,
            0);
  auto original = famc::ReadAnimation(sample_);
  auto decoded = famc::ReadAnimation(dir_ / "d.pc2");
  ASSERT_TRUE(decoded.ok()) << decoded.status().ToString();
  auto m = famc::MeasureError(*original, *decoded);
  ASSERT_TRUE(m.ok());
  EXPECT_LT(m->kg, 0.01);
}

TEST_F(CodecCli, DecodeToPc2WritesExactlyTheDecodersFrames) {
  const fs::path stream = dir_ / "s.famc";
  ASSERT_EQ(
      RunCombined("encode " + sample_ + " -o " + stream.string() + " --clusters 12 -q").exit_code,
      0);
  const auto r = RunCombined("decode " + stream.string() + " -o " + (dir_ / "d.pc2").string() +
                             " --format pc2 -q");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  auto bytes = famc::ReadFileBytes(stream);
  ASSERT_TRUE(bytes.ok());
  auto expected = famc::Decode(*bytes);
  ASSERT_TRUE(expected.ok());
  auto written = famc::ReadAnimation(dir_ / "d.pc2");  // the connectivity from d.obj beside it
  ASSERT_TRUE(written.ok()) << written.status().ToString();
  EXPECT_EQ(written->positions, expected->animation.positions);
  EXPECT_EQ(written->triangles, expected->animation.triangles);
}

TEST_F(CodecCli, DecodeBenchmarkReportsFramesPerSecondWithAllThreadsAndOne) {
  const fs::path stream = dir_ / "s.famc";
  ASSERT_EQ(
      RunCombined("encode " + sample_ + " -o " + stream.string() + " --clusters 8 -q").exit_code,
      0);
  const auto r =
      RunCombined("decode " + stream.string() + " --benchmark --benchmark-seconds 0 --json");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const auto j = JsonOf(r.out);
  ASSERT_TRUE(j.is_object()) << r.out;
  EXPECT_EQ(j["frames"], 60);
  EXPECT_EQ(j["vertices"], 2204);
  EXPECT_GE(j["runs"].get<int>(), 3);
  EXPECT_GE(j["runs_one_thread"].get<int>(), 3);
  EXPECT_GE(j["threads"].get<int>(), 1);
  for (const char* key : {"best_s", "best_s_one_thread"}) EXPECT_GT(j[key].get<double>(), 0) << key;
  EXPECT_DOUBLE_EQ(j["frames_per_s"].get<double>(), 60 / j["best_s"].get<double>());
  EXPECT_DOUBLE_EQ(j["frames_per_s_one_thread"].get<double>(),
                   60 / j["best_s_one_thread"].get<double>());
  EXPECT_FALSE(fs::exists(dir_ / "d.pc2"));
}

TEST_F(CodecCli, DecodeNeedsAnOutputUnlessBenchmarking) {
  const fs::path stream = dir_ / "s.famc";
  ASSERT_EQ(
      RunCombined("encode " + sample_ + " -o " + stream.string() + " --clusters 8 -q").exit_code,
      0);
  const auto r = RunCombined("decode " + stream.string());
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.out.find("-o OUT"), std::string::npos) << r.out;
}

TEST_F(CodecCli, InfoOnAStreamPrintsItsHeader) {
  const fs::path stream = dir_ / "s.famc";
  ASSERT_EQ(RunCombined("encode " + sample_ + " -o " + stream.string() + " --clusters 8 --qr 0 -q")
                .exit_code,
            0);
  const auto r = RunCombined("info " + stream.string() + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const auto j = JsonOf(r.out);
  EXPECT_EQ(j["vertices"], 2204);
  EXPECT_EQ(j["frames"], 60);
  EXPECT_EQ(j["clusters"], 8);
  EXPECT_EQ(j["stream_options"]["qr"], 0);
  EXPECT_EQ(j["stream_options"]["residual_mode"], "dct");
  EXPECT_EQ(j["stream_options"]["renormalise"], true);
  EXPECT_FALSE(j["stream_options"].contains("seed"));  // an encoder-side choice: not recorded
  EXPECT_EQ(j["bytes_per_chunk"]["residuals"], 0);
}

TEST_F(CodecCli, InfoNamesTheFormatAndItsTools) {
  const fs::path dct = dir_ / "dct.famc", ld = dir_ / "ld.famc";
  const std::string common = " --clusters 8 --qr 6 -q";
  ASSERT_EQ(RunCombined("encode " + sample_ + " -o " + dct.string() + common).exit_code, 0);
  ASSERT_EQ(RunCombined("encode " + sample_ + " -o " + ld.string() + common +
                        " --residual-mode ld --barycentre-removal on")
                .exit_code,
            0);
  const auto v1 = RunCombined("info " + dct.string());
  ASSERT_EQ(v1.exit_code, 0) << v1.out;
  EXPECT_NE(v1.out.find("famc version 1"), std::string::npos) << v1.out;
  EXPECT_EQ(v1.out.find("format 2"), std::string::npos) << v1.out;
  const auto v2 = RunCombined("info " + ld.string());
  ASSERT_EQ(v2.exit_code, 0) << v2.out;
  EXPECT_NE(v2.out.find("famc version 2"), std::string::npos) << v2.out;
  EXPECT_NE(v2.out.find("barycentre removal on"), std::string::npos) << v2.out;
  EXPECT_NE(v2.out.find("ld layers 8"), std::string::npos) << v2.out;
}

TEST_F(CodecCli, RejectsTruncatedStream) {
  const fs::path stream = dir_ / "s.famc";
  ASSERT_EQ(
      RunCombined("encode " + sample_ + " -o " + stream.string() + " --clusters 8 -q").exit_code,
      0);
  fs::resize_file(stream, fs::file_size(stream) / 2);
  const auto d = RunCombined("decode " + stream.string() + " -o " + (dir_ / "o").string() + " -q");
  EXPECT_EQ(d.exit_code, 1);
  EXPECT_NE(d.out.find("CorruptData"), std::string::npos) << d.out;
  const auto i = RunCombined("info " + stream.string());
  EXPECT_EQ(i.exit_code, 1);
  EXPECT_FALSE(fs::exists(dir_ / "o"));
}

TEST_F(CodecCli, RejectsWrongMagic) {
  const fs::path bogus = dir_ / "bogus.famc";
  std::ofstream(bogus) << "NOTAFAMCSTREAM, just text";
  const auto d = RunCombined("decode " + bogus.string() + " -o " + (dir_ / "o").string() + " -q");
  EXPECT_EQ(d.exit_code, 1);
  EXPECT_NE(d.out.find("magic"), std::string::npos) << d.out;
}

TEST_F(CodecCli, RejectsBadOptions) {
  const auto r =
      RunCombined("encode " + sample_ + " -o " + (dir_ / "s.famc").string() + " --qt 0 -q");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.out.find("qt"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(dir_ / "s.famc"));
  const auto m = RunCombined("encode " + sample_ + " -o " + (dir_ / "s.famc").string() +
                             " --improvements bogus -q");
  EXPECT_EQ(m.exit_code, 1);
  EXPECT_NE(m.out.find("bogus"), std::string::npos);
}

TEST_F(CodecCli, EncodeNeverLeavesAHalfWrittenOutputOnFailure) {
  const fs::path out = dir_ / "keep.famc";
  std::ofstream(out) << "previous contents";
  const auto r =
      RunCombined("encode " + (dir_ / "missing").string() + " -o " + out.string() + " -q");
  EXPECT_EQ(r.exit_code, 1);
  std::ifstream in(out);
  std::string s((std::istreambuf_iterator<char>(in)), {});
  EXPECT_EQ(s, "previous contents");
}

TEST_F(CodecCli, DecodeRefusesToOverwriteItsInput) {
  const fs::path stream = dir_ / "s.famc";
  ASSERT_EQ(
      RunCombined("encode " + sample_ + " -o " + stream.string() + " --clusters 8 -q").exit_code,
      0);
  const auto before = fs::file_size(stream);
  const auto r =
      RunCombined("decode " + stream.string() + " -o " + stream.string() + " --format pc2 -q");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(fs::file_size(stream), before);
}

TEST_F(CodecCli, RdPrintsAParetoFrontSortedByRate) {
  const auto r =
      RunCombined("rd " + sample_ + " --json -q --no-sted --cluster-counts 8 --points 3");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const auto j = JsonOf(r.out);
  ASSERT_TRUE(j.contains("front")) << r.out;
  const auto& front = j["front"];
  ASSERT_GE(front.size(), 2u);
  for (size_t i = 1; i < front.size(); ++i) {
    EXPECT_GT(front[i]["bpfv_no_key"].template get<double>(),
              front[i - 1]["bpfv_no_key"].template get<double>());
    EXPECT_LT(front[i]["kg"].template get<double>(), front[i - 1]["kg"].template get<double>());
  }
  EXPECT_TRUE(front[0].contains("params"));
}

TEST_F(CodecCli, TargetBpfvStaysAtOrUnderTheTarget) {
  const double target = 1.2;
  const fs::path stream = dir_ / "t.famc";
  const auto r =
      RunCombined("encode " + sample_ + " -o " + stream.string() + " --target-bpfv 1.2 --json -q");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const auto j = JsonOf(r.out);
  EXPECT_LE(j["bpfv"].template get<double>(), target);
  EXPECT_LE(8.0 * fs::file_size(stream) / (2204.0 * 60), target);
}

}  // namespace

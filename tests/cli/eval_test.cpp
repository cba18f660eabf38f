// `famc eval`: the bundled sample against itself, against a perturbed copy, and bad inputs.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "cli_runner.h"
#include "famc/io.h"
#include "synthetic.h"
#include "test_data.h"

namespace {

namespace fs = std::filesystem;

using famc::testing::CliResult;
using famc::testing::ReadFileText;
using famc::testing::RunFamc;

std::string Quoted(const fs::path& p) { return "'" + p.string() + "'"; }

class EvalCliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    sample_ = famc::testing::SampleInput();
    ASSERT_TRUE(fs::exists(sample_)) << sample_ << " missing: build the famc_sample target";
    dir_ = fs::temp_directory_path() /
           ("famc_eval_test_" + std::to_string(getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // A copy of the sample as dir_/NAME.pc2 + NAME.obj, with `edit` applied to the PC2 bytes.
  template <typename Edit>
  fs::path CopyOfSample(const std::string& name, Edit edit) {
    std::string bytes = ReadFileText(sample_);
    edit(bytes);
    const fs::path pc2 = dir_ / (name + ".pc2");
    std::ofstream(pc2, std::ios::binary) << bytes;
    fs::copy_file(fs::path(sample_).replace_extension(".obj"), dir_ / (name + ".obj"));
    return pc2;
  }

  fs::path sample_, dir_;
};

// PC2: 12-byte magic, then int32 version, vertices; float start, rate; int32 frames; floats.
constexpr size_t kPc2Header = 32;

int32_t Pc2Int(const std::string& bytes, size_t offset) {
  int32_t v;
  std::memcpy(&v, bytes.data() + offset, 4);
  return v;
}

TEST_F(EvalCliTest, SampleAgainstItselfGivesZeros) {
  const CliResult r = RunFamc("eval " + Quoted(sample_) + " " + Quoted(sample_) + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* key : {"kg", "sted", "sted_s", "sted_t", "rms", "max"}) {
    ASSERT_TRUE(j.contains(key)) << key;
    EXPECT_EQ(j[key].get<double>(), 0.0) << key;
  }
  EXPECT_EQ(j.size(), 6u);
}

TEST_F(EvalCliTest, PerturbedCopyGivesPositiveErrors) {
  const fs::path perturbed = CopyOfSample("perturbed", [](std::string& bytes) {
    const int32_t vertices = Pc2Int(bytes, 16);
    // Frame 10: move the first 50 vertices by 0.05 in x.
    for (int32_t v = 0; v < 50; ++v) {
      const size_t at = kPc2Header + (static_cast<size_t>(10) * vertices + v) * 12;
      float x;
      std::memcpy(&x, bytes.data() + at, 4);
      x += 0.05f;
      std::memcpy(bytes.data() + at, &x, 4);
    }
  });
  const fs::path csv = dir_ / "frames.csv";
  const CliResult r = RunFamc("eval " + Quoted(sample_) + " " + Quoted(perturbed) +
                              " --json --per-frame " + Quoted(csv));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_GT(j["kg"].get<double>(), 0.0);
  EXPECT_GT(j["sted_s"].get<double>(), 0.0);
  EXPECT_GT(j["sted_t"].get<double>(), 0.0);
  EXPECT_GT(j["max"].get<double>(), j["rms"].get<double>());

  const std::string text = ReadFileText(csv);
  ASSERT_EQ(text.rfind("frame,kg,rms,max,sted_s\n", 0), 0u) << text.substr(0, 80);
  EXPECT_NE(text.find("\n9,0,0,0,0\n"), std::string::npos);   // untouched frame
  EXPECT_EQ(text.find("\n10,0,0,0,0\n"), std::string::npos);  // perturbed frame
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 61);  // header + 60 frames
}

TEST_F(EvalCliTest, HumanOutputNamesEveryMeasure) {
  const CliResult r = RunFamc("eval " + Quoted(sample_) + " " + Quoted(sample_));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* label : {"KG", "STED ", "STED_s", "STED_t", "max", "RMS"})
    EXPECT_NE(r.out.find(label), std::string::npos) << label << " in\n" << r.out;
}

// `--vertex-order codec` decodes in the codec's vertex order and `--triangle-order codec` (the
// default) in Draco's triangle order; eval maps both back, so a high-bit round trip measures as
// small an error as with the orders kept. info names the orders. Parameter: vertex order,
// triangle order.
class EvalVertexOrderTest
    : public EvalCliTest,
      public ::testing::WithParamInterface<std::pair<const char*, const char*>> {};

// The bundled sample makes Draco split vertices (the codec then keeps the order), so these use
// a wavy sheet, which it does not split.
TEST_P(EvalVertexOrderTest, HighBitRoundTripGivesSmallKg) {
  const std::string order = GetParam().first, triangle_order = GetParam().second;
  const fs::path input = dir_ / "sheet.pc2", stream = dir_ / "s.famc", decoded = dir_ / "d.glb";
  ASSERT_TRUE(famc::WritePc2(famc::testing::WavySheet(16, 12, false), input).ok());
  ASSERT_TRUE(
      famc::WriteMeshFrame(famc::testing::WavySheet(16, 12, false), 0, dir_ / "sheet.obj").ok());
  CliResult r = RunFamc("encode " + Quoted(input) + " -q --qt 16 --qw 12 --qr 16 --key-bits 20" +
                        " --vertex-order " + order + " --triangle-order " + triangle_order +
                        " -o " + Quoted(stream));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = RunFamc("info " + Quoted(stream) + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto info = nlohmann::json::parse(r.out);
  EXPECT_EQ(info["key_frame"]["vertex_order"], order);
  EXPECT_EQ(info["key_frame"]["triangle_order"], order == "codec" ? "codec" : triangle_order);
  EXPECT_EQ(info["key_frame"]["order_bytes"].get<int>() == 0, order == "codec");
  EXPECT_EQ(info["key_frame"]["order_triangle_bytes"].get<int>() > 0,
            order == "keep" && triangle_order == "keep");
  r = RunFamc("info " + Quoted(stream));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("vertex order " + order), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("draco (connectivity + positions)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("order side information"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("triangles in the codec's order") != std::string::npos,
            order == "keep" && triangle_order == "codec")
      << r.out;
  // glb carries the decoded triangle list, which eval checks against the original's.
  r = RunFamc("decode -q " + Quoted(stream) + " --format glb -o " + Quoted(decoded));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = RunFamc("eval " + Quoted(input) + " " + Quoted(decoded) + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_LT(nlohmann::json::parse(r.out)["kg"].get<double>(), 0.01);
}

INSTANTIATE_TEST_SUITE_P(Orders, EvalVertexOrderTest,
                         ::testing::Values(std::pair{"keep", "codec"}, std::pair{"keep", "keep"},
                                           std::pair{"codec", "codec"}),
                         [](const auto& info) {
                           return std::string(info.param.first) + "_triangles_" + info.param.second;
                         });

TEST_F(EvalCliTest, MissingInputFailsWithMessage) {
  const CliResult r = RunFamc("eval " + Quoted(sample_) + " " + Quoted(dir_ / "missing.pc2"));
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("decoded"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("missing.pc2"), std::string::npos) << r.err;
}

TEST_F(EvalCliTest, FrameCountMismatchFailsWithMessage) {
  const fs::path shorter = CopyOfSample("shorter", [](std::string& bytes) {
    const int32_t vertices = Pc2Int(bytes, 16);
    const int32_t frames = 30;
    std::memcpy(bytes.data() + 28, &frames, 4);
    bytes.resize(kPc2Header + static_cast<size_t>(frames) * vertices * 12);
  });
  const CliResult r = RunFamc("eval " + Quoted(sample_) + " " + Quoted(shorter));
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("frame count"), std::string::npos) << r.err;
}

TEST_F(EvalCliTest, TruncatedInputFailsWithMessage) {
  const fs::path truncated =
      CopyOfSample("truncated", [](std::string& bytes) { bytes.resize(bytes.size() / 2); });
  const CliResult r = RunFamc("eval " + Quoted(truncated) + " " + Quoted(sample_));
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("original"), std::string::npos) << r.err;
}

TEST_F(EvalCliTest, MissingArgumentIsAUsageError) {
  const CliResult r = RunFamc("eval " + Quoted(sample_));
  EXPECT_NE(r.exit_code, 0);
  EXPECT_FALSE(r.err.empty());
}

}  // namespace

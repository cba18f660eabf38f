// glTF on the command line: `famc info` on the Khronos samples, --fps and --animation, and
// encode -> decode --format glb|gltf -> eval against the original .gltf.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "cli_runner.h"
#include "gltf_samples.h"
#include "scratch_dir.h"
#include "test_data.h"

namespace {
namespace fs = std::filesystem;
using famc::testing::CliResult;
using famc::testing::RunFamc;

std::string Quoted(const fs::path& p) { return "'" + p.string() + "'"; }

nlohmann::json Json(const CliResult& r) {
  EXPECT_EQ(r.exit_code, 0) << r.err;
  nlohmann::json j = nlohmann::json::parse(r.out, nullptr, false);
  EXPECT_FALSE(j.is_discarded()) << "not JSON: " << r.out;
  return j;
}

using SharedGltf = famc::testing::KhronosGltf;

class GltfCliSharedTest : public famc::testing::ScratchDirTest,
                          public ::testing::WithParamInterface<SharedGltf> {};

TEST_P(GltfCliSharedTest, InfoJsonPrintsVerticesFramesAndRate) {
  FAMC_REQUIRE_SHARED_SEQUENCE(dir, "gltf");
  const SharedGltf& e = GetParam();
  const nlohmann::json j =
      Json(RunFamc("info --json " + Quoted(dir / (std::string(e.stem) + ".gltf"))));
  EXPECT_EQ(j.at("vertices").get<int>(), e.vertices);
  EXPECT_EQ(j.at("frames").get<int>(), e.frames);
  EXPECT_EQ(j.at("triangles").get<int>(), e.triangles);
  EXPECT_DOUBLE_EQ(j.at("frame_rate").get<double>(), e.frame_rate);
}

// The high-bit encode of the done-criterion; the decoded .glb keeps the counts, the
// rate and the vertex order (KG compares vertex v with vertex v).
TEST_P(GltfCliSharedTest, EncodeDecodeGlbEvalKeepsKgBelowOneHundredth) {
  FAMC_REQUIRE_SHARED_SEQUENCE(dir, "gltf");
  const SharedGltf& e = GetParam();
  const fs::path original = dir / (std::string(e.stem) + ".gltf");
  const fs::path famc = Path("x.famc"), glb = Path("x.glb");
  CliResult r = RunFamc("encode " + Quoted(original) + " -o " + Quoted(famc) +
                        " --qt 20 --qw 16 --qr 20 --key-bits 20 -q");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = RunFamc("decode " + Quoted(famc) + " -o " + Quoted(glb) + " --format glb -q");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json kg = Json(RunFamc("eval --json " + Quoted(original) + " " + Quoted(glb)));
  EXPECT_LT(kg.at("kg").get<double>(), 0.01);
  const nlohmann::json back = Json(RunFamc("info --json " + Quoted(glb)));
  EXPECT_EQ(back.at("vertices").get<int>(), e.vertices);
  EXPECT_EQ(back.at("frames").get<int>(), e.frames);
  EXPECT_EQ(back.at("triangles").get<int>(), e.triangles);
  EXPECT_DOUBLE_EQ(back.at("frame_rate").get<double>(), e.frame_rate);
}

INSTANTIATE_TEST_SUITE_P(Khronos, GltfCliSharedTest,
                         ::testing::ValuesIn(famc::testing::kKhronosGltf),
                         [](const auto& info) { return std::string(info.param.stem); });

class GltfCliTest : public famc::testing::ScratchDirTest {};

TEST_F(GltfCliTest, FpsAndAnimationChooseTheSampling) {
  FAMC_REQUIRE_SHARED_SEQUENCE(dir, "gltf");
  const std::string skin = Quoted(dir / "SimpleSkin.gltf");
  const nlohmann::json j = Json(RunFamc("info --json --fps 3 --animation 0 " + skin));
  EXPECT_EQ(j.at("frames").get<int>(), 17);
  EXPECT_DOUBLE_EQ(j.at("frame_rate").get<double>(), 3.0);
  const CliResult unknown = RunFamc("info --animation walk " + skin);
  EXPECT_EQ(unknown.exit_code, 1);
  EXPECT_NE(unknown.err.find("no animation 'walk'"), std::string::npos) << unknown.err;
  EXPECT_NE(RunFamc("info --fps 0 " + skin).exit_code, 0);
  EXPECT_NE(RunFamc("info --fps -2 " + skin).exit_code, 0);
}

TEST_F(GltfCliTest, EvalSamplesTheOriginalAtTheRequestedRate) {
  FAMC_REQUIRE_SHARED_SEQUENCE(dir, "gltf");
  const fs::path original = dir / "SimpleSkin.gltf";
  ASSERT_EQ(RunFamc("encode " + Quoted(original) + " --fps 4 -o " + Quoted(Path("s.famc")) +
                    " --qt 18 --qr 18 -q")
                .exit_code,
            0);
  ASSERT_EQ(RunFamc("decode " + Quoted(Path("s.famc")) + " -o " + Quoted(Path("s.glb")) +
                    " --format glb -q")
                .exit_code,
            0);
  // The decoded file has 23 frames at 4 fps; the original read at its keys has 12.
  EXPECT_NE(RunFamc("eval " + Quoted(original) + " " + Quoted(Path("s.glb"))).exit_code, 0);
  const nlohmann::json kg =
      Json(RunFamc("eval --json --fps 4 " + Quoted(original) + " " + Quoted(Path("s.glb"))));
  EXPECT_LT(kg.at("kg").get<double>(), 0.01);
}

TEST_F(GltfCliTest, DecodeWritesGltfTextAndSparseGlbThatReadBack) {
  FAMC_REQUIRE_SHARED_SEQUENCE(dir, "gltf");
  const fs::path original = dir / "RiggedSimple.gltf";
  ASSERT_EQ(
      RunFamc("encode " + Quoted(original) + " -o " + Quoted(Path("r.famc")) + " -q").exit_code, 0);
  // Without the extension the output gets it; --morph sparse stores sparse accessors.
  const CliResult text = RunFamc("decode " + Quoted(Path("r.famc")) + " -o " +
                                 Quoted(Path("text")) + " --format gltf -q");
  ASSERT_EQ(text.exit_code, 0) << text.err;
  EXPECT_NE(text.out.find("-> " + Path("text.gltf").string()), std::string::npos) << text.out;
  ASSERT_EQ(RunFamc("decode " + Quoted(Path("r.famc")) + " -o " + Quoted(Path("sparse.glb")) +
                    " --format glb --morph sparse -q")
                .exit_code,
            0);
  ASSERT_TRUE(fs::exists(Path("text.gltf")));
  for (const char* out : {"text.gltf", "sparse.glb"}) {
    const nlohmann::json j = Json(RunFamc("info --json " + Quoted(Path(out))));
    EXPECT_EQ(j.at("vertices").get<int>(), 160) << out;
    EXPECT_EQ(j.at("frames").get<int>(), 50) << out;
  }
  EXPECT_NE(RunFamc("decode " + Quoted(Path("r.famc")) + " -o " + Quoted(Path("y.glb")) +
                    " --format glb --morph packed")
                .exit_code,
            0);
}

}  // namespace

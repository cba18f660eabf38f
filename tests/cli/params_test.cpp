// The encoder options on the command line and in JSON, run as a user would: every flag of the
// option table, the "params" object of `famc encode --json`, `--params FILE.json` round trips
// (identical bytes), precedence of flags over the file, malformed parameter files, `famc options`.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>

#include "cli_runner.h"
#include "famc/option_table.h"
#include "test_data.h"

namespace {

namespace fs = std::filesystem;
using famc::testing::CliResult;
using famc::testing::ReadFileText;
using famc::testing::RunFamc;

nlohmann::json JsonOfValue(const famc::OptionValue& value) {
  return std::visit([](const auto& v) { return nlohmann::json(v); }, value);
}

// The JSON of a command's stdout (null when it is not JSON).
nlohmann::json JsonOf(const CliResult& r) { return nlohmann::json::parse(r.out, nullptr, false); }

class ParamsCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("famc_params_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
    sample_ = "'" + famc::testing::SampleInput().string() + "'";
    ASSERT_TRUE(fs::exists(famc::testing::SampleInput())) << "build the famc_sample target";
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string Path(const std::string& name) const { return "'" + (dir_ / name).string() + "'"; }
  void Write(const std::string& name, const std::string& text) const {
    std::ofstream(dir_ / name, std::ios::binary) << text;
  }
  // `famc encode INPUT -o NAME ARGS --json -q`; the JSON printed (null on failure).
  nlohmann::json Encode(const std::string& input, const std::string& name,
                        const std::string& args) const {
    const CliResult r =
        RunFamc("encode " + input + " -o " + Path(name) + " " + args + " --json -q");
    EXPECT_EQ(r.exit_code, 0) << args << "\n" << r.err;
    return JsonOf(r);
  }
  // The error of `famc encode SAMPLE -o x.famc ARGS`, which must fail without writing x.famc.
  std::string EncodeError(const std::string& args) const {
    const CliResult r = RunFamc("encode " + sample_ + " -o " + Path("x.famc") + " " + args + " -q");
    EXPECT_EQ(r.exit_code, 1) << args << "\n" << r.out;
    EXPECT_FALSE(fs::exists(dir_ / "x.famc"));
    return r.err;
  }

  // The issue's round trip: an encode with many options and --json, then --params of its output.
  void ExpectParamsRoundTripIsIdentical(const std::string& input) const {
    const nlohmann::json a =
        Encode(input, "a.famc",
               "--clusters 40 --qt 10 --qw 9 --qr 7 --basis origin "
               "--cross-scale radius --improvements virtual-edges,renormalise");
    ASSERT_TRUE(a.is_object());
    std::ofstream(dir_ / "a.json") << a.dump(2);
    const nlohmann::json b = Encode(input, "b.famc", "--params " + Path("a.json"));
    ASSERT_TRUE(b.is_object());
    EXPECT_EQ(b["params"], a["params"]);
    EXPECT_EQ(fs::file_size(dir_ / "a.famc"), a["bytes"].get<uint64_t>());
    EXPECT_EQ(ReadFileText(dir_ / "a.famc"), ReadFileText(dir_ / "b.famc")) << "the streams differ";
  }

  fs::path dir_;
  std::string sample_;
};

TEST_F(ParamsCli, EncodeJsonRecordsEveryOptionUnderItsKey) {
  const nlohmann::json j = Encode(sample_, "s.famc", "--clusters 12 --basis origin --seed 9");
  ASSERT_TRUE(j.is_object());
  const nlohmann::json& params = j["params"];
  EXPECT_EQ(params.size(), famc::OptionTable().size());
  for (const famc::OptionSpec& spec : famc::OptionTable())
    EXPECT_TRUE(params.contains(spec.key)) << spec.key;
  EXPECT_EQ(params["target_clusters"], 12);
  EXPECT_EQ(params["basis"], "origin");
  EXPECT_EQ(params["cross_product_scale"], "geometric");
  EXPECT_EQ(params["seed"], 9);
  EXPECT_EQ(params["virtual_edges"], true);
}

// Each flag alone with its row's example: the "params" of --json and, for the rows the header
// records, the "stream_options" of `famc info` on the stream.
TEST_F(ParamsCli, EveryFlagOfTheTableSetsItsKey) {
  for (const famc::OptionSpec& spec : famc::OptionTable()) {
    SCOPED_TRACE(spec.key);
    // 8 clusters (fast) unless the row is the cluster count itself.
    const bool clusters_row = spec.key == std::string("target_clusters");
    // A row that only a format-2 header records is checked in a format-2 stream (LD residuals).
    const std::string format2 = spec.header_version > 1 ? "--residual-mode ld " : "";
    const nlohmann::json j = Encode(sample_, "s.famc",
                                    std::string(clusters_row ? "" : "--clusters 8 ") + format2 +
                                        "--" + spec.flag + " " + spec.example);
    ASSERT_TRUE(j.is_object());
    famc::EncoderOptions expected;
    if (!clusters_row) expected.target_clusters = 8;
    ASSERT_TRUE(famc::SetOptionFromText(expected, spec, spec.example).ok());
    EXPECT_EQ(j["params"][spec.key], JsonOfValue(spec.get(expected)));
    EXPECT_NE(j["params"][spec.key], JsonOfValue(spec.DefaultValue()));
    // The stream's header gives the value back (famc info), or does not record the row.
    const nlohmann::json info = JsonOf(RunFamc("info " + Path("s.famc") + " --json"));
    ASSERT_TRUE(info.is_object());
    EXPECT_GE(info["version"].get<int>(), spec.header_version);
    if (spec.in_stream_header)
      EXPECT_EQ(info["stream_options"][spec.key], JsonOfValue(spec.get(expected)));
    else
      EXPECT_FALSE(info["stream_options"].contains(spec.key));
  }
}

TEST_F(ParamsCli, ParamsOfEncodeJsonGiveIdenticalBytesOnTheSample) {
  ExpectParamsRoundTripIsIdentical(sample_);
}

TEST_F(ParamsCli, ParamsOfEncodeJsonGiveIdenticalBytesOnCow) {
  FAMC_REQUIRE_SHARED_SEQUENCE(cow, "cow");
  ExpectParamsRoundTripIsIdentical("'" + cow.string() + "'");
}

// Every point of `famc rd --json` records its options: one given to --params gives its stream.
TEST_F(ParamsCli, ParamsOfAnRdPointGiveItsBytes) {
  const CliResult r = RunFamc("rd " + sample_ +
                              " --json -q --no-sted --cluster-counts 8 --points 2 --basis origin");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json rd = JsonOf(r);
  ASSERT_TRUE(rd.is_object());
  EXPECT_EQ(rd["params"].size(), famc::OptionTable().size());
  EXPECT_EQ(rd["params"]["basis"], "origin");
  ASSERT_FALSE(rd["front"].empty());
  const nlohmann::json& point = rd["front"].back();
  EXPECT_EQ(point["params"]["basis"], "origin");
  Write("point.json", point.dump());
  const nlohmann::json encoded = Encode(sample_, "p.famc", "--params " + Path("point.json"));
  ASSERT_TRUE(encoded.is_object());
  EXPECT_EQ(encoded["bytes"], point["bytes"]);
  EXPECT_EQ(encoded["params"], point["params"]);
}

// famc rd sweeps qt, qw, qr and the cluster count: --qw and --clusters fix theirs, --qt is refused.
TEST_F(ParamsCli, RdFlagsOfSweptOptionsFixThem) {
  const CliResult r =
      RunFamc("rd " + sample_ + " --json -q --no-sted --all --points 2 --qw 9 --clusters 6");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json rd = JsonOf(r);
  ASSERT_TRUE(rd.is_object());
  ASSERT_FALSE(rd["points"].empty());
  for (const auto& p : rd["points"]) {
    EXPECT_EQ(p["params"]["qw"], 9);
    EXPECT_EQ(p["params"]["target_clusters"], 6);
  }
  const CliResult qt = RunFamc("rd " + sample_ + " --json -q --no-sted --qt 10");
  EXPECT_EQ(qt.exit_code, 1);
  EXPECT_NE(qt.err.find("qt is swept"), std::string::npos) << qt.err;
}

TEST_F(ParamsCli, FlagsGivenWithParamsOverrideTheFile) {
  Write("p.json", R"({"params": {"qt": 9, "qr": 4, "residual_mode": "temporal"}})");
  const nlohmann::json j = Encode(
      sample_, "s.famc", "--clusters 8 --params " + Path("p.json") + " --qr 6 --mode original");
  ASSERT_TRUE(j.is_object());
  EXPECT_EQ(j["params"]["qt"], 9);
  EXPECT_EQ(j["params"]["qr"], 6);
  EXPECT_EQ(j["params"]["residual_mode"], "temporal");
  EXPECT_EQ(j["params"]["cross_product"], false);
}

TEST_F(ParamsCli, SingleImprovementFlagOverridesTheList) {
  const nlohmann::json j =
      Encode(sample_, "s.famc", "--clusters 8 --mode original --renormalise on");
  ASSERT_TRUE(j.is_object());
  EXPECT_EQ(j["params"]["renormalise"], true);
  EXPECT_EQ(j["params"]["virtual_edges"], false);
}

TEST_F(ParamsCli, ParamsAcceptsABareOptionsObject) {
  Write("p.json", R"({"qt": 9, "target_clusters": 8, "threshold": 0, "seed": 9007199254740991})");
  const nlohmann::json j = Encode(sample_, "s.famc", "--params " + Path("p.json"));
  ASSERT_TRUE(j.is_object());
  EXPECT_EQ(j["params"]["qt"], 9);
  EXPECT_EQ(j["params"]["threshold"], 0.0);
  EXPECT_EQ(j["params"]["seed"].get<uint64_t>(), 9007199254740991ull);
  EXPECT_EQ(j["params"]["qw"], famc::EncoderOptions{}.qw);
}

TEST_F(ParamsCli, ParamsReadsTheParamsOfASidecar) {
  // The shape of the inspector's x.json: "params" beside the camera and the measures.
  Write("x.json", R"({"input": "cow", "frame": 3, "camera": {"position": [0, 0, 1]},
                      "measures": {"bytes": 1}, "params": {"qt": 10, "target_clusters": 8}})");
  const nlohmann::json j = Encode(sample_, "s.famc", "--params " + Path("x.json"));
  ASSERT_TRUE(j.is_object());
  EXPECT_EQ(j["params"]["qt"], 10);
  EXPECT_EQ(j["clusters"], 8);
}

TEST_F(ParamsCli, RejectsUnknownKeyNamingItAndTheFile) {
  Write("p.json", R"({"params": {"qt": 9, "warp_factor": 2}})");
  const std::string err = EncodeError("--params " + Path("p.json"));
  EXPECT_NE(err.find("warp_factor"), std::string::npos) << err;
  EXPECT_NE(err.find("p.json"), std::string::npos) << err;
}

TEST_F(ParamsCli, RejectsFlagSpellingAsAJsonKey) {
  Write("p.json", R"({"clusters": 8})");  // the key is target_clusters
  const std::string err = EncodeError("--params " + Path("p.json"));
  EXPECT_NE(err.find("clusters"), std::string::npos) << err;
  EXPECT_NE(err.find("no \"params\""), std::string::npos) << err;
}

TEST_F(ParamsCli, RejectsValuesOfTheWrongTypeOrOutOfRange) {
  const std::pair<const char*, const char*> cases[] = {
      {R"({"qt": "ten"})", "1..24"},         {R"({"qt": 30})", "1..24"},
      {R"({"qt": 9.5})", "integer"},         {R"({"threshold": null})", "threshold"},
      {R"({"renormalise": 1})", "on | off"}, {R"({"basis": "middle"})", "centroid | origin"},
      {R"({"seed": -1})", "seed"},
  };
  for (const auto& [text, expected] : cases) {
    Write("p.json", text);
    const std::string err = EncodeError("--params " + Path("p.json"));
    EXPECT_NE(err.find(expected), std::string::npos) << text << " gave: " << err;
  }
}

TEST_F(ParamsCli, RejectsMalformedOrMissingParamsFile) {
  Write("p.json", "{\"params\": {\"qt\": 9");
  std::string err = EncodeError("--params " + Path("p.json"));
  EXPECT_NE(err.find("not a JSON object"), std::string::npos) << err;
  Write("p.json", "[1, 2]");
  err = EncodeError("--params " + Path("p.json"));
  EXPECT_NE(err.find("not a JSON object"), std::string::npos) << err;
  err = EncodeError("--params " + Path("missing.json"));
  EXPECT_NE(err.find("missing.json"), std::string::npos) << err;
}

TEST_F(ParamsCli, RejectsBadFlagValuesNamingTheOptionAndTheAllowedValues) {
  const std::pair<const char*, const char*> cases[] = {
      {"--virtual-edges maybe", "on | off"},
      {"--basis middle", "centroid | origin"},
      {"--cross-scale huge", "radius | geometric"},
      {"--qr -1", "0..24"},
      {"--threshold nan", "0..1"},
      {"--seed 12abc", "seed"},
      {"--mode some", "--mode"},
  };
  for (const auto& [args, expected] : cases) {
    const std::string err = EncodeError(std::string("--clusters 8 ") + args);
    EXPECT_NE(err.find(expected), std::string::npos) << args << " gave: " << err;
  }
}

TEST_F(ParamsCli, OldImprovementSpellingsAreStillAccepted) {
  const nlohmann::json j =
      Encode(sample_, "s.famc", "--clusters 8 --improvements sum-to-one,neighbor-inclusion");
  ASSERT_TRUE(j.is_object());
  EXPECT_EQ(j["params"]["renormalise"], true);
  EXPECT_EQ(j["params"]["neighbour_inclusion"], true);
  EXPECT_EQ(j["params"]["cross_product"], false);
}

TEST_F(ParamsCli, OptionsListsEveryFlagAndKey) {
  const CliResult r = RunFamc("options");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const famc::OptionSpec& spec : famc::OptionTable()) {
    EXPECT_NE(r.out.find(std::string("--") + spec.flag + " "), std::string::npos) << spec.flag;
    EXPECT_NE(r.out.find(std::string(" ") + spec.key + " "), std::string::npos) << spec.key;
  }
  const CliResult md = RunFamc("options --markdown");
  ASSERT_EQ(md.exit_code, 0) << md.err;
  EXPECT_EQ(md.out.rfind("# Encoder options", 0), 0u);
  for (const famc::OptionSpec& spec : famc::OptionTable())
    EXPECT_NE(md.out.find(std::string("| `") + spec.key + "` |"), std::string::npos) << spec.key;
}

}  // namespace

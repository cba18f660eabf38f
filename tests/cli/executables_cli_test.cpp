// Every executable's command line (app/common/cli_conventions.h, the inspector's own parser):
// --help and --version answer on stdout with exit 0; an unknown option or a missing value is an
// error with a usage line; and nothing is written before the arguments are valid (each run
// happens in an empty folder that must stay empty, with arguments that would write there).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "test_paths.h"

namespace {

namespace fs = std::filesystem;
namespace paths = famc::testing::paths;

struct Executable {
  std::string name;
  std::string path;
  std::string missing_value;  // arguments ending with an option that lacks its value
  std::string writing_args;   // valid arguments that would write into the current folder
};

std::vector<Executable> Executables() {
  std::vector<Executable> list = {
      {"famc", paths::FamcCli(), "encode in.pc2 --output", "encode in.pc2 --output out.famc"},
      {"famc-make-sample", paths::MakeSample(), "", "out.pc2"},
      {"famc-inspector", paths::Inspector(), "--frame", "--screenshot shot.png"},
      {"famc-play", paths::Player(), "in.famc --size", "in.famc --capture 0 out.png"},
      {"famc-bench", paths::Bench(), "--out", "--sequences sample --out results"},
  };
  // An executable that this configuration does not build has no path.
  std::erase_if(list, [](const Executable& exe) { return exe.path.empty(); });
  return list;
}

struct RunResult {
  int exit_code = -1;
  std::string out, err;
  std::vector<std::string> written;  // what appeared in the folder
};

// Runs `exe args` in a new empty folder (removed afterwards) with no display.
RunResult RunIn(const Executable& exe, const std::string& args) {
  static int serial = 0;
  const fs::path dir = fs::temp_directory_path() / ("famc_exe_cli_" + std::to_string(getpid()) +
                                                    "_" + std::to_string(serial++));
  const fs::path err_file = dir.string() + ".err";
  fs::create_directories(dir);
  const std::string command = "cd '" + dir.string() + "' && env -u DISPLAY -u WAYLAND_DISPLAY '" +
                              exe.path + "' " + args + " 2>'" + err_file.string() + "'";
  RunResult run;
  if (FILE* pipe = popen(command.c_str(), "r")) {
    char buffer[4096];
    for (size_t n; (n = fread(buffer, 1, sizeof buffer, pipe)) > 0;) run.out.append(buffer, n);
    const int status = pclose(pipe);
    run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  std::ifstream in(err_file, std::ios::binary);
  run.err.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  for (const auto& entry : fs::directory_iterator(dir))
    run.written.push_back(entry.path().filename().string());
  fs::remove_all(dir);
  fs::remove(err_file);
  return run;
}

class ExecutableCliTest : public ::testing::TestWithParam<Executable> {};

TEST_P(ExecutableCliTest, HelpPrintsUsageAndWritesNothing) {
  const RunResult run = RunIn(GetParam(), "--help");
  EXPECT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("sage: "), std::string::npos) << run.out;  // "Usage: " / "usage: "
  EXPECT_NE(run.out.find("--version"), std::string::npos) << run.out;
  EXPECT_TRUE(run.written.empty()) << run.written.front();
}

TEST_P(ExecutableCliTest, VersionPrintsNameAndVersion) {
  const RunResult run = RunIn(GetParam(), "--version");
  EXPECT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find(GetParam().name + " 0."), std::string::npos) << run.out;
  EXPECT_TRUE(run.written.empty());
}

TEST_P(ExecutableCliTest, RejectsAnUnknownOptionWithAUsageLineBeforeWriting) {
  const RunResult run = RunIn(GetParam(), GetParam().writing_args + " --no-such-option");
  EXPECT_NE(run.exit_code, 0);
  EXPECT_NE(run.err.find("no-such-option"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("Usage: "), std::string::npos) << run.err;
  EXPECT_TRUE(run.written.empty()) << run.written.front();
}

TEST_P(ExecutableCliTest, RejectsAMissingValueWithAUsageLine) {
  const Executable& exe = GetParam();
  // famc-make-sample has no option with a value: its missing value is the output itself.
  const RunResult run = RunIn(exe, exe.missing_value);
  EXPECT_NE(run.exit_code, 0);
  EXPECT_NE(run.err.find("Usage: "), std::string::npos) << run.err;
  EXPECT_TRUE(run.written.empty()) << run.written.front();
}

INSTANTIATE_TEST_SUITE_P(AllExecutables, ExecutableCliTest, ::testing::ValuesIn(Executables()),
                         [](const ::testing::TestParamInfo<Executable>& info) {
                           std::string name = info.param.name;
                           for (char& c : name)
                             if (c == '-') c = '_';
                           return name;
                         });

TEST(MakeSampleCliTest, HelpDoesNotCreateAFolderNamedHelp) {
  // The old famc-make-sample took any first argument as its output path.
  const Executable exe{"famc-make-sample", paths::MakeSample(), "", ""};
  const RunResult run = RunIn(exe, "--help");
  EXPECT_EQ(run.exit_code, 0);
  EXPECT_TRUE(run.written.empty()) << run.written.front();
}

TEST(MakeSampleCliTest, WritesTheSampleWhenTheArgumentsAreValid) {
  // The counterpart of the refusals: the same folder check sees what a valid run writes.
  const Executable exe{"famc-make-sample", paths::MakeSample(), "", ""};
  const RunResult run = RunIn(exe, "out.pc2");
  EXPECT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(run.written.size(), 2u);  // out.pc2 and out.obj
}

}  // namespace

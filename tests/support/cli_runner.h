// Running the real `famc` executable (paths::FamcCli()) from CLI tests, as a user would.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "test_paths.h"

namespace famc::testing {

// The whole content of a file ("" when it cannot be read).
inline std::string ReadFileText(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

struct CliResult {
  int exit_code = -1;  // -1: could not run, or killed by a signal
  std::string out, err;
};

// Runs `famc ARGS` (ARGS is passed to the shell as is) and captures stdout and stderr.
inline CliResult RunFamc(const std::string& args) {
  namespace fs = std::filesystem;
  static int serial = 0;
  const fs::path err_file =
      fs::temp_directory_path() /
      ("famc_cli_err_" + std::to_string(getpid()) + "_" + std::to_string(serial++));
  const std::string command =
      std::string("'") + paths::FamcCli() + "' " + args + " 2>'" + err_file.string() + "'";
  CliResult result;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return result;
  char buffer[4096];
  size_t n;
  while ((n = fread(buffer, 1, sizeof(buffer), pipe)) > 0) result.out.append(buffer, n);
  const int status = pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  result.err = ReadFileText(err_file);
  fs::remove(err_file);
  return result;
}

}  // namespace famc::testing

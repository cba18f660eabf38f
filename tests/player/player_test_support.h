// Shared helpers of the player tests: encoding test streams, a hidden GL window, running
// famc-play.
#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "famc/encoder.h"
#include "famc/io.h"
#include "test_data.h"

namespace famc::testing {

// The bundled sample encoded with default options (fatal failure when it cannot be read).
inline std::vector<uint8_t> EncodeFile(const std::filesystem::path& input,
                                       EncoderOptions options = {}) {
  auto animation = ReadAnimation(input);
  EXPECT_TRUE(animation.ok()) << animation.status().ToString();
  if (!animation.ok()) return {};
  auto encoded = EncodeAnimation(*animation, options);
  EXPECT_TRUE(encoded.ok()) << encoded.status().ToString();
  if (!encoded.ok()) return {};
  return encoded->bytes;
}

inline std::filesystem::path WriteTemp(const std::string& name, const std::vector<uint8_t>& bytes) {
  const std::filesystem::path path = std::filesystem::temp_directory_path() / name;
  std::ofstream(path, std::ios::binary)
      .write(reinterpret_cast<const char*>(bytes.data()),
             static_cast<std::streamsize>(bytes.size()));
  return path;
}

struct CommandResult {
  int exit_code = -1;
  std::string output;  // stdout and stderr
};

// Runs famc-play with `args` (already shell-quoted where needed).
inline CommandResult RunPlayer(const std::string& args) {
  const std::string command = std::string("'") + paths::Player() + "' " + args + " 2>&1";
  CommandResult r;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return r;
  char buffer[4096];
  size_t n = 0;
  while ((n = fread(buffer, 1, sizeof buffer, pipe)) > 0) r.output.append(buffer, n);
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

inline std::string Quoted(const std::filesystem::path& p) { return "'" + p.string() + "'"; }

}  // namespace famc::testing

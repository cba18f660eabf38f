// Locating test data: the bundled fixtures (tests/fixtures), the generated sample, and the real
// sequences of ../shared/data (unpacked into the build tree by the `shared_data` CTest fixture).
#pragma once

#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>

#include "test_paths.h"

namespace famc::testing {

inline std::filesystem::path FixturesDir() { return paths::FixturesDir(); }
inline std::filesystem::path BuildDir() { return paths::BuildDir(); }
inline std::filesystem::path SampleInput() { return BuildDir() / "sample" / "sample.pc2"; }
inline std::filesystem::path SharedDataDir() {
  if (const char* env = std::getenv("FAMC_SHARED_DATA")) return env;
  return paths::SharedDataDir();
}

// Path of a shared sequence: the unpacked folder for .tar.xz sequences (build/data/NAME), or the
// folder/file as stored in ../shared/data for the others. nullopt when it is not available.
inline std::optional<std::filesystem::path> SharedSequence(const std::string& name) {
  namespace fs = std::filesystem;
  // FAMC_UNPACKED_DATA points at an already unpacked copy (e.g. shared between build trees).
  const char* env = std::getenv("FAMC_UNPACKED_DATA");
  const fs::path unpacked = (env ? fs::path(env) : BuildDir() / "data") / name;
  if (fs::exists(unpacked / ".unpacked")) return unpacked;
  const fs::path stored = SharedDataDir() / name;
  if (fs::exists(stored) && !fs::exists(stored / (name + ".tar.xz"))) return stored;
  return std::nullopt;
}

// Whether a missing prerequisite (shared data, the built sample, a tool) fails the test instead of
// skipping it: under CI (CI=true) nothing may pass by skipping, except in a stage that says its
// data is deliberately absent (FAMC_SHARED_DATA_ABSENT=1: the sanitizer stage, whose data tests
// ran in the main suite).
inline bool MissingPrerequisiteFails() {
  const char* ci = std::getenv("CI");
  const char* absent = std::getenv("FAMC_SHARED_DATA_ABSENT");
  const bool under_ci = ci != nullptr && std::string(ci) == "true";
  const bool declared_absent = absent != nullptr && std::string(absent) == "1";
  return under_ci && !declared_absent;
}

}  // namespace famc::testing

// Skips the current test (fails it under CI, see MissingPrerequisiteFails) with MESSAGE.
#define FAMC_SKIP_OR_FAIL(message)                                                      \
  do {                                                                                  \
    if (::famc::testing::MissingPrerequisiteFails()) FAIL() << message << " (CI=true)"; \
    GTEST_SKIP() << message;                                                            \
  } while (false)

// Skips (under CI: fails) the current test with a message naming the missing sequence.
#define FAMC_REQUIRE_SHARED_SEQUENCE(var, name)                                                 \
  auto var##_opt = ::famc::testing::SharedSequence(name);                                       \
  if (!var##_opt)                                                                               \
    FAMC_SKIP_OR_FAIL("../shared/data/" << name << " is not available (set FAMC_SHARED_DATA)"); \
  const std::filesystem::path var = *var##_opt

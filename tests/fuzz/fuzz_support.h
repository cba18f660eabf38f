// Helpers shared by the libFuzzer targets: a per-process scratch file for the readers that take
// a path, and a check that aborts (so libFuzzer records the input) when an invariant fails.
#pragma once

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "famc/animation.h"

namespace famc::fuzz {

// Aborts with a message: libFuzzer then saves the input as a crash.
#define FAMC_FUZZ_CHECK(condition)                                                       \
  do {                                                                                   \
    if (!(condition)) {                                                                  \
      std::fprintf(stderr, "FAMC_FUZZ_CHECK failed: %s (%s:%d)\n", #condition, __FILE__, \
                   __LINE__);                                                            \
      std::abort();                                                                      \
    }                                                                                    \
  } while (0)

// A file in $TMPDIR (default /tmp) unique to this process, with extension `ext` (".pc2").
inline std::filesystem::path ScratchFile(const std::string& ext) {
  const char* dir = std::getenv("TMPDIR");
  return std::filesystem::path(dir && *dir ? dir : "/tmp") /
         ("famc-fuzz-" + std::to_string(::getpid()) + ext);
}

// Replaces `file`'s content with the fuzzer's input.
inline void WriteScratch(const std::filesystem::path& file, const uint8_t* data, size_t size) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  FAMC_FUZZ_CHECK(out.good());
}

// A successful read or decode must be self-consistent.
// A 32-bit count read from a fuzz input at `offset` (little- or big-endian), used as the size of
// the fixed point cloud when it is small (<= 4096), so inputs get past the count check; 3
// otherwise.
inline int32_t SmallHeaderCount(const uint8_t* data, size_t size, size_t offset, bool big_endian) {
  if (size < offset + 4) return 3;
  const uint8_t* p = data + offset;
  const uint32_t n = big_endian
                         ? uint32_t{p[0]} << 24 | uint32_t{p[1]} << 16 | uint32_t{p[2]} << 8 | p[3]
                         : uint32_t{p[3]} << 24 | uint32_t{p[2]} << 16 | uint32_t{p[1]} << 8 | p[0];
  return n <= 4096 ? static_cast<int32_t>(n) : 3;
}

inline void CheckAnimationShape(const Animation& a) {
  FAMC_FUZZ_CHECK(a.vertex_count >= 0 && a.frame_count >= 0);
  FAMC_FUZZ_CHECK(a.positions.size() ==
                  static_cast<size_t>(a.frame_count) * static_cast<size_t>(a.vertex_count) * 3);
  for (const Triangle& t : a.triangles)
    for (int32_t v : t) FAMC_FUZZ_CHECK(v >= 0 && v < a.vertex_count);
}

}  // namespace famc::fuzz

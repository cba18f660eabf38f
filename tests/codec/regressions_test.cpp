// Malformed-input regressions: every file in tests/fixtures/malformed/ must be refused with a
// clear error (never a crash, a hang or an OK result). The reader is chosen by the extension:
// .famc -> ProbeStream and Decode; .obj/.off/.ply/.wrl/.pc2/.mdd/.gltf/.glb -> the matching
// reader (point caches get a point cloud with the header's point count, as in the fuzzers).
// Adding a regression is one step: drop the file into that folder (name it after the bug).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "famc/decoder.h"
#include "famc/file_util.h"
#include "famc/io.h"
#include "io/io_mesh.h"
#include "test_data.h"

namespace famc {
namespace {
namespace fs = std::filesystem;

fs::path MalformedDir() { return testing::FixturesDir() / "malformed"; }

std::vector<fs::path> MalformedFiles() {
  std::vector<fs::path> files;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(MalformedDir(), ec))
    if (entry.is_regular_file() && entry.path().filename() != "README.md")
      files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  return files;
}

// The point count in a PC2 (little-endian, offset 16) or MDD (big-endian, offset 4) header,
// when it is small; otherwise 3.
int32_t CachePoints(const std::vector<uint8_t>& b, bool mdd) {
  const size_t at = mdd ? 4 : 16;
  if (b.size() < at + 4) return 3;
  const uint32_t n =
      mdd ? uint32_t{b[at]} << 24 | uint32_t{b[at + 1]} << 16 | uint32_t{b[at + 2]} << 8 | b[at + 3]
          : uint32_t{b[at + 3]} << 24 | uint32_t{b[at + 2]} << 16 | uint32_t{b[at + 1]} << 8 |
                b[at];
  return n <= 4096 ? static_cast<int32_t>(n) : 3;
}

// Reads or decodes `file` with the reader its extension names; returns the result's status.
Status ReadMalformed(const fs::path& file) {
  const std::string ext = io::LowerExtension(file);
  auto bytes = ReadFileBytes(file);
  if (!bytes.ok()) return InternalError("cannot read the fixture " + file.string());
  if (ext == ".famc") {
    const auto probe = ProbeStream(*bytes);
    const auto decoded = Decode(*bytes);
    if (probe.ok() && !decoded.ok()) return decoded.status();
    if (!probe.ok() && decoded.ok())
      return InternalError("probe refuses what decode accepts: " + probe.status().ToString());
    return decoded.ok() ? Status::Ok() : decoded.status();
  }
  const std::string_view text(reinterpret_cast<const char*>(bytes->data()), bytes->size());
  if (ext == ".obj") return io::ParseObj(file, text, Limits{}).status();
  if (ext == ".off") return io::ParseOff(file, text, Limits{}).status();
  if (ext == ".ply") return io::ParsePly(file, text, Limits{}).status();
  if (ext == ".wrl") return io::ReadWrl(file, ReadOptions{}).status();
  if (ext == ".gltf" || ext == ".glb") return ReadAnimation(file).status();
  if (ext == ".pc2" || ext == ".mdd") {
    io::MeshData mesh;
    mesh.vertex_count = CachePoints(*bytes, ext == ".mdd");
    mesh.positions.assign(static_cast<size_t>(mesh.vertex_count) * 3, 0.0f);
    if (ext == ".pc2") return io::ReadPc2(file, mesh, "cloud.obj", ReadOptions{}).status();
    return io::ReadMdd(file, mesh, "cloud.obj", ReadOptions{}).status();
  }
  return InternalError("no reader for the extension of " + file.string() +
                       " (use .famc, .obj, .off, .ply, .wrl, .pc2, .mdd, .gltf or .glb)");
}

TEST(RegressionsTest, MalformedFolderHoldsRegressions) {
  EXPECT_GE(MalformedFiles().size(), 3u) << MalformedDir();
}

TEST(RegressionsTest, EveryMalformedFileIsAClearError) {
  for (const fs::path& file : MalformedFiles()) {
    SCOPED_TRACE(file.filename().string());
    const Status status = ReadMalformed(file);
    EXPECT_FALSE(status.ok()) << "accepted";
    EXPECT_NE(status.code(), StatusCode::kInternal) << status.ToString();
    EXPECT_FALSE(status.message().empty());
  }
}

TEST(RegressionsTest, ErrorsNameTheFileOrTheStreamPart) {
  for (const fs::path& file : MalformedFiles()) {
    if (io::LowerExtension(file) == ".famc") continue;  // the decoder gets bytes, not a path
    SCOPED_TRACE(file.filename().string());
    EXPECT_NE(ReadMalformed(file).message().find(file.filename().string()), std::string::npos);
  }
}

}  // namespace
}  // namespace famc

// Resource limits (famc/limits.h): one Limits value for the readers, the decoder and the key-frame
// codec. Every reader and decoder accepts a size equal to its limit and refuses one above it with
// kResourceExhausted naming the size, the limit and the Limits member, before allocating; the
// defaults accept every sequence of the shared data with a wide margin.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include "famc/decoder.h"
#include "famc/encoder.h"
#include "famc/io.h"
#include "famc/limits.h"
#include "io/io_mesh.h"
#include "keyframe/keyframe_codec.h"
#include "synthetic.h"
#include "test_data.h"

namespace famc {
namespace {
namespace fs = std::filesystem;

// One limit to probe: the member and the size of the input in that dimension.
struct Probe {
  const char* field;
  int64_t Limits::*member;
  int64_t size;
};

void ExpectRefused(const Status& status, const Probe& probe, int64_t limit) {
  EXPECT_EQ(status.code(), StatusCode::kResourceExhausted) << status.ToString();
  const std::string& m = status.message();
  EXPECT_NE(m.find(std::string("(Limits::") + probe.field + ")"), std::string::npos) << m;
  EXPECT_NE(m.find("limit of " + std::to_string(limit) + " "), std::string::npos) << m;
}

// For each probe: the limit equal to the size is accepted, one below is refused by name.
void ExpectEachLimitHolds(const std::function<Status(const Limits&)>& read,
                          const std::vector<Probe>& probes) {
  ASSERT_TRUE(read(Limits{}).ok()) << read(Limits{}).ToString();
  for (const Probe& probe : probes) {
    SCOPED_TRACE(probe.field);
    Limits limits;
    limits.*probe.member = probe.size;
    EXPECT_TRUE(read(limits).ok()) << read(limits).ToString();
    limits.*probe.member = probe.size - 1;
    ExpectRefused(read(limits), probe, probe.size - 1);
  }
}

TEST(LimitExceededErrorTest, NamesTheSizeTheLimitAndTheMember) {
  const Status s = LimitExceededError("a.off:2", "5000 vertices", 1000, "max_vertices");
  EXPECT_EQ(s.code(), StatusCode::kResourceExhausted);
  EXPECT_EQ(s.message(), "a.off:2: 5000 vertices, above the limit of 1000 (Limits::max_vertices)");
}

// ---------------------------------------------------------------------------------------------
// The decoder and the key-frame codec.

const EncodeResult& SheetEncoding() {  // 36 vertices, 6 frames, 50 triangles
  static const EncodeResult result = [] {
    EncoderOptions options;
    options.threads = 1;
    options.target_clusters = 4;
    auto encoded = EncodeAnimation(testing::WavySheet(6, 6, false), options);
    return encoded.ok() ? std::move(encoded).value() : EncodeResult{};
  }();
  return result;
}

std::vector<Probe> SheetDecoderProbes() {
  const auto bytes = static_cast<int64_t>(SheetEncoding().bytes.size());
  const int64_t positions = 36 * 6 * 3;
  return {
      {"max_vertices", &Limits::max_vertices, 36},
      {"max_frames", &Limits::max_frames, 6},
      {"max_triangles", &Limits::max_triangles, 50},
      {"max_position_floats", &Limits::max_position_floats, positions},
      {"max_clusters", &Limits::max_clusters, 4},
      {"max_positions_per_byte", &Limits::max_positions_per_byte, (positions + bytes - 1) / bytes}};
}

TEST(DecoderLimitsTest, DecodeHoldsEveryLimit) {
  ASSERT_FALSE(SheetEncoding().bytes.empty());
  ExpectEachLimitHolds(
      [](const Limits& limits) {
        DecoderOptions options;
        options.limits = limits;
        return Decode(SheetEncoding().bytes, options).status();
      },
      SheetDecoderProbes());
}

TEST(DecoderLimitsTest, ProbeStreamHoldsEveryLimit) {
  ExpectEachLimitHolds(
      [](const Limits& limits) { return ProbeStream(SheetEncoding().bytes, limits).status(); },
      SheetDecoderProbes());
}

TEST(DecoderLimitsTest, KeyFrameDecoderHoldsTheVertexAndTriangleLimits) {
  const Animation sheet = testing::WavySheet(6, 6, false);
  const auto key = EncodeKeyFrame(sheet.vertex_count, sheet.triangles, sheet.frame(0), {});
  ASSERT_TRUE(key.ok()) << key.status().ToString();
  ExpectEachLimitHolds(
      [&](const Limits& limits) { return DecodeKeyFrame(key->bytes, limits).status(); },
      {{"max_vertices", &Limits::max_vertices, 36}, {"max_triangles", &Limits::max_triangles, 50}});
}

// ---------------------------------------------------------------------------------------------
// The readers, on the same 4-vertex, 2-triangle quad in every format (3 frames where the format
// animates).

class ReaderLimitsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("famc-limits-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
            "-" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path Write(const std::string& name, const std::string& content) {
    const fs::path file = dir_ / name;
    std::ofstream(file, std::ios::binary) << content;
    return file;
  }
  // ReadAnimation(path) under the limits.
  static std::function<Status(const Limits&)> Reader(const fs::path& path) {
    return [path](const Limits& limits) {
      ReadOptions options;
      options.limits = limits;
      return ReadAnimation(path, options).status();
    };
  }
  // The probes of the quad with `frames` frames.
  static std::vector<Probe> QuadProbes(int64_t frames) {
    return {{"max_vertices", &Limits::max_vertices, 4},
            {"max_triangles", &Limits::max_triangles, 2},
            {"max_frames", &Limits::max_frames, frames},
            {"max_position_floats", &Limits::max_position_floats, frames * 4 * 3}};
  }
  fs::path dir_;
};

const std::string kQuadObj = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf 1 2 3\nf 2 4 3\n";
const std::string kQuadOff = "OFF\n4 2 0\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n3 0 1 2\n3 1 3 2\n";
const std::string kQuadPly =
    "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
    "property float z\nelement face 2\nproperty list uchar int vertex_indices\nend_header\n"
    "0 0 0\n1 0 0\n0 1 0\n1 1 0\n3 0 1 2\n3 1 3 2\n";
const std::string kQuadWrl =
    "#VRML V2.0 utf8\nShape { geometry IndexedFaceSet {\n"
    "  coord DEF co Coordinate { point [ 0 0 0, 1 0 0, 0 1 0, 1 1 0 ] }\n"
    "  coordIndex [ 0 1 2 -1 1 3 2 -1 ] } }\n"
    "DEF ci CoordinateInterpolator { key [ 0 0.5 1 ]\n"
    "  keyValue [ 0 0 0, 1 0 0, 0 1 0, 1 1 0,  0 0 1, 1 0 1, 0 1 1, 1 1 1,\n"
    "             0 0 2, 1 0 2, 0 1 2, 1 1 2 ] }\n";

TEST_F(ReaderLimitsTest, ObjHoldsEveryLimit) {
  ExpectEachLimitHolds(Reader(Write("quad.obj", kQuadObj)), QuadProbes(1));
}

TEST_F(ReaderLimitsTest, OffHoldsEveryLimit) {
  ExpectEachLimitHolds(Reader(Write("quad.off", kQuadOff)), QuadProbes(1));
}

TEST_F(ReaderLimitsTest, PlyHoldsEveryLimit) {
  ExpectEachLimitHolds(Reader(Write("quad.ply", kQuadPly)), QuadProbes(1));
}

TEST_F(ReaderLimitsTest, VrmlHoldsEveryLimit) {
  ExpectEachLimitHolds(Reader(Write("quad.wrl", kQuadWrl)), QuadProbes(3));
}

TEST_F(ReaderLimitsTest, FolderHoldsEveryLimit) {
  fs::create_directories(dir_ / "frames");
  for (int f = 1; f <= 3; ++f) Write("frames/" + std::to_string(f) + ".obj", kQuadObj);
  ExpectEachLimitHolds(Reader(dir_ / "frames"), QuadProbes(3));
}

// Little-endian PC2 (version 1) and big-endian MDD point caches of `frames` frames.
std::string Pc2(int32_t points, int32_t samples, size_t payload_floats) {
  std::string b = std::string("POINTCACHE2") + '\0';
  auto put = [&](const void* p) { b.append(static_cast<const char*>(p), 4); };
  const int32_t version = 1;
  const float start = 0, step = 1;
  put(&version);
  put(&points);
  put(&start);
  put(&step);
  put(&samples);
  b.append(payload_floats * 4, '\0');
  return b;
}

std::string Mdd(int32_t points, int32_t frames) {
  std::string b;
  auto put_be = [&](uint32_t v) {
    for (int i = 3; i >= 0; --i) b.push_back(static_cast<char>(v >> (8 * i)));
  };
  put_be(static_cast<uint32_t>(frames));
  put_be(static_cast<uint32_t>(points));
  for (int f = 0; f < frames; ++f) put_be(std::bit_cast<uint32_t>(0.04f * f));
  for (int i = 0; i < frames * points * 3; ++i) put_be(std::bit_cast<uint32_t>(0.5f * (i % 7)));
  return b;
}

TEST_F(ReaderLimitsTest, Pc2HoldsEveryLimit) {
  Write("cache.obj", kQuadObj);
  ExpectEachLimitHolds(Reader(Write("cache.pc2", Pc2(4, 3, 3 * 4 * 3))), QuadProbes(3));
}

TEST_F(ReaderLimitsTest, MddHoldsEveryLimit) {
  Write("cache.obj", kQuadObj);
  ExpectEachLimitHolds(Reader(Write("cache.mdd", Mdd(4, 3))), QuadProbes(3));
}

TEST_F(ReaderLimitsTest, FileBytesLimitHoldsForEveryTextFormat) {
  for (const auto& [name, content] : {std::pair{"quad.obj", kQuadObj},
                                      {"quad.off", kQuadOff},
                                      {"quad.ply", kQuadPly},
                                      {"quad.wrl", kQuadWrl}}) {
    SCOPED_TRACE(name);
    ExpectEachLimitHolds(Reader(Write(name, content)), {{"max_file_bytes", &Limits::max_file_bytes,
                                                         static_cast<int64_t>(content.size())}});
  }
}

TEST_F(ReaderLimitsTest, OffRefusesAHugeDeclaredVertexCountBeforeAllocating) {
  Limits limits;
  limits.max_vertices = 1000;
  ExpectRefused(io::ParseOff("a.off", "OFF\n5000 0 0\n", limits).status(),
                {"max_vertices", &Limits::max_vertices, 5000}, 1000);
  // Within the limit but more than the text can hold: refused too, without a 5000-vertex array.
  EXPECT_FALSE(io::ParseOff("a.off", "OFF\n900 0 0\n0 0 0\n", limits).ok());
}

TEST_F(ReaderLimitsTest, PlyRefusesAHugeVertexElement) {
  const std::string header =
      "ply\nformat ascii 1.0\nelement vertex 3000000000\nproperty float x\nproperty float y\n"
      "property float z\nend_header\n0 0 0\n";
  const auto mesh = io::ParsePly("a.ply", header, Limits{});
  EXPECT_FALSE(mesh.ok());
  EXPECT_NE(mesh.status().code(), StatusCode::kInternal);
}

TEST_F(ReaderLimitsTest, Pc2RefusesAHugeDeclaredSampleCountBeforeAllocating) {
  Write("cache.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  // 2^31 - 1 samples x 3 points exceeds the default position limit: refused, not allocated.
  const auto anim = ReadAnimation(Write("cache.pc2", Pc2(3, 0x7fffffff, 9)));
  EXPECT_EQ(anim.status().code(), StatusCode::kResourceExhausted) << anim.status().ToString();
}

// The shared sequences' sizes against the default limits: frame count from the files, vertex
// and triangle counts from the first frame (reading every frame is the I/O tests' job).
void ExpectWithinDefaults(const fs::path& folder) {
  std::vector<fs::path> meshes;
  for (const auto& e : fs::directory_iterator(folder))
    if (io::IsMeshExtension(e.path())) meshes.push_back(e.path());
  ASSERT_FALSE(meshes.empty()) << folder;
  std::sort(meshes.begin(), meshes.end());
  const Limits limits;
  const auto first = io::ReadMeshFile(meshes.front(), limits);
  ASSERT_TRUE(first.ok()) << first.status().ToString();
  const int64_t frames = static_cast<int64_t>(meshes.size());
  const int64_t vertices = first->vertex_count;
  // A wide margin: ten times the sequence in every dimension still fits.
  EXPECT_LE(10 * vertices, limits.max_vertices) << folder;
  EXPECT_LE(10 * frames, limits.max_frames) << folder;
  EXPECT_LE(10 * static_cast<int64_t>(first->triangles.size()), limits.max_triangles) << folder;
  EXPECT_LE(10 * frames * vertices * 3, limits.max_position_floats) << folder;
}

TEST(DefaultLimitsTest, AcceptTheUnpackedSharedSequences) {
  int checked = 0;
  for (const char* name :
       {"cow", "dance", "chicken-crossing", "horse-gallop", "crane", "face-poses"}) {
    auto path = testing::SharedSequence(name);
    if (!path) continue;
    SCOPED_TRACE(name);
    ExpectWithinDefaults(*path);
    ++checked;
  }
  if (checked == 0) GTEST_SKIP() << "no unpacked shared sequence (set FAMC_UNPACKED_DATA)";
}

TEST(DefaultLimitsTest, AcceptTheStoredSharedFolders) {
  int checked = 0;
  for (const char* name : {"openfamc-dance", "openfamc-dog", "openfamc-handstand", "walking-cat"}) {
    auto path = testing::SharedSequence(name);
    if (!path) continue;
    SCOPED_TRACE(name);
    ExpectWithinDefaults(*path);
    ++checked;
  }
  if (checked == 0) GTEST_SKIP() << "../shared/data is not available (set FAMC_SHARED_DATA)";
}

TEST(DefaultLimitsTest, AcceptTheSharedVrml) {
  FAMC_REQUIRE_SHARED_SEQUENCE(eagle, "eagle");
  const auto anim = ReadAnimation(eagle / "eagle.wrl");
  ASSERT_TRUE(anim.ok()) << anim.status().ToString();
  EXPECT_GT(anim->frame_count, 1);
}

}  // namespace
}  // namespace famc

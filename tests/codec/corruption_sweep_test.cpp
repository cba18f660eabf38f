// Corruption sweep on golden streams (WavySheet(6, 6, false) encoded by the real encoder, with
// the default options and with every format-2 tool):
// every truncation length, seeded random bit flips and byte overwrites. Each decode must return
// the right frames or a clear error, within a per-case time bound and allocating at most a fixed
// multiple of the input size. A second pass recomputes the container CRCs after corrupting, so
// that the damage reaches the chunk decoders instead of stopping at the CRC check.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <new>
#include <random>
#include <span>
#include <vector>

#include "bitstream/crc32.h"
#include "famc/decoder.h"
#include "famc/encoder.h"
#include "heap_counter.h"
#include "synthetic.h"

namespace famc {
namespace {

using Bytes = std::vector<uint8_t>;

constexpr int kBitFlips = 10000;
constexpr int kOverwrites = 10000;
constexpr int kRepairedCases = 3000;  // per kind, with the CRCs recomputed
// Decoding may allocate at most this multiple of the input size (plus a fixed allowance for the
// decoder's own tables): Limits::max_positions_per_byte coordinates per input byte, at
// 4 bytes of output + 8 of prediction + a share of the transforms each. The largest peak seen is
// printed; the golden stream itself needs far less (checked below).
const int64_t kAllocationPerInputByte = 48 * Limits{}.max_positions_per_byte;
constexpr int64_t kAllocationAllowance = int64_t{1} << 20;
constexpr double kSecondsPerCase = 2.0;

struct Golden {
  Bytes bytes;
  DecodedAnimation decoded;
};

// The streams swept: the default options, and every format-2 tool at once (auto residual modes
// over short blocks so that several modes occur, trajectory-coded transforms, barycentres).
enum class GoldenKind { kDefault, kAllTools };

Golden MakeGolden(GoldenKind kind) {
  EncoderOptions options;
  options.threads = 1;
  if (kind == GoldenKind::kAllTools) {
    options.residual_mode = ResidualMode::kAuto;
    options.transform_ld = true;
    options.barycentre_removal = true;
    options.dct_block = 2;
  }
  auto encoded = EncodeAnimation(testing::WavySheet(6, 6, false), options);
  if (!encoded.ok()) std::abort();
  auto decoded = Decode(encoded->bytes);
  if (!decoded.ok()) std::abort();
  return Golden{std::move(encoded->bytes), std::move(decoded).value()};
}

GoldenKind g_kind = GoldenKind::kDefault;  // the stream of the running test

const Golden& GoldenStream(GoldenKind kind) {
  static const Golden* golden[2] = {new Golden(MakeGolden(GoldenKind::kDefault)),
                                    new Golden(MakeGolden(GoldenKind::kAllTools))};
  return *golden[static_cast<int>(kind)];
}
const Golden& GoldenStream() { return GoldenStream(g_kind); }

class CorruptionSweepTest : public ::testing::TestWithParam<GoldenKind> {
 protected:
  void SetUp() override { g_kind = GetParam(); }
};

// Recomputes the header CRC and each chunk's CRC (layout in container.h) as far as the lengths
// are consistent, so that a corrupted payload is decoded rather than refused by its CRC.
void RepairContainerCrcs(Bytes& b) {
  auto u32 = [&](size_t at) {
    return uint32_t{b[at]} | uint32_t{b[at + 1]} << 8 | uint32_t{b[at + 2]} << 16 |
           uint32_t{b[at + 3]} << 24;
  };
  auto put32 = [&](size_t at, uint32_t v) {
    for (int i = 0; i < 4; ++i) b[at + i] = static_cast<uint8_t>(v >> (8 * i));
  };
  if (b.size() < 12) return;
  const uint64_t header_end = 12 + uint64_t{u32(8)};
  if (header_end + 8 > b.size()) return;
  put32(header_end, Crc32(std::span<const uint8_t>(b).first(header_end)));
  const uint32_t chunks = u32(header_end + 4);
  uint64_t at = header_end + 8;
  for (uint32_t i = 0; i < chunks && at + 12 <= b.size(); ++i) {
    const uint64_t length = u32(at + 4);
    if (at + 12 + length > b.size()) return;
    const std::span<const uint8_t> all(b);
    put32(at + 8, Crc32Update(Crc32(all.subspan(at, 8)), all.subspan(at + 12, length)));
    at += 12 + length;
  }
}

struct SweepTotals {
  int cases = 0, errors = 0, exact = 0, other_ok = 0;
  double max_seconds = 0;
  int64_t max_peak_bytes = 0;
};

// Decodes `bytes` and checks the contract; `must_be_exact` requires an OK result to equal the
// golden frames (true when the CRCs are intact).
void CheckDecode(const Bytes& bytes, bool must_be_exact, const std::string& what,
                 SweepTotals& totals) {
  const testing::HeapPeakScope heap;
  const auto start = std::chrono::steady_clock::now();
  auto decoded = Decode(bytes);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const int64_t peak = heap.peak_bytes();
  ++totals.cases;
  totals.max_seconds = std::max(totals.max_seconds, seconds);
  totals.max_peak_bytes = std::max(totals.max_peak_bytes, peak);
  ASSERT_LT(seconds, kSecondsPerCase) << what;
  ASSERT_LE(peak, kAllocationAllowance + kAllocationPerInputByte * int64_t(bytes.size())) << what;
  if (!decoded.ok()) {
    ++totals.errors;
    const StatusCode code = decoded.status().code();
    ASSERT_TRUE(code == StatusCode::kCorruptData || code == StatusCode::kUnsupported ||
                code == StatusCode::kResourceExhausted)
        << what << ": " << decoded.status().ToString();
    ASSERT_FALSE(decoded.status().message().empty()) << what;
    return;
  }
  const Animation& a = decoded->animation;
  const Animation& g = GoldenStream().decoded.animation;
  if (a.positions == g.positions && a.triangles == g.triangles) {
    ++totals.exact;
    return;
  }
  ASSERT_FALSE(must_be_exact) << what << ": decoded without error but the frames differ";
  ++totals.other_ok;
  ASSERT_EQ(a.positions.size(), size_t(a.frame_count) * size_t(a.vertex_count) * 3) << what;
  for (const Triangle& t : a.triangles)
    for (int32_t v : t) ASSERT_TRUE(v >= 0 && v < a.vertex_count) << what;
}

void Report(const char* name, const SweepTotals& t, double seconds) {
  std::printf(
      "[ sweep    ] %s: %d cases (%d errors, %d exact, %d other decodes) in %.2f s; "
      "slowest case %.4f s, largest peak allocation %lld bytes\n",
      name, t.cases, t.errors, t.exact, t.other_ok, seconds, t.max_seconds,
      static_cast<long long>(t.max_peak_bytes));
}

double Since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

TEST_P(CorruptionSweepTest, GoldenStreamDecodesWithinTheAllocationBound) {
  if (FAMC_UNDER_ASAN) GTEST_SKIP() << "allocations are not counted under AddressSanitizer";
  const Golden& golden = GoldenStream();
  SweepTotals totals;
  CheckDecode(golden.bytes, true, "golden", totals);
  EXPECT_EQ(totals.exact, 1);
  // The bound must not be vacuous: the honest decode uses well under a quarter of it.
  EXPECT_LT(totals.max_peak_bytes * 4,
            kAllocationAllowance + kAllocationPerInputByte * int64_t(golden.bytes.size()));
}

TEST_P(CorruptionSweepTest, EveryTruncationIsAClearError) {
  const Bytes& golden = GoldenStream().bytes;
  const auto start = std::chrono::steady_clock::now();
  SweepTotals totals;
  for (size_t length = 0; length < golden.size(); ++length) {
    const Bytes cut(golden.begin(), golden.begin() + static_cast<std::ptrdiff_t>(length));
    CheckDecode(cut, true, "truncated to " + std::to_string(length) + " bytes", totals);
    EXPECT_FALSE(ProbeStream(cut).ok()) << "probe of " << length << " bytes";
    if (HasFatalFailure()) return;
  }
  EXPECT_EQ(totals.errors, static_cast<int>(golden.size()));
  Report("truncations", totals, Since(start));
}

TEST_P(CorruptionSweepTest, SeededBitFlipsGiveTheRightFramesOrAClearError) {
  const Bytes& golden = GoldenStream().bytes;
  std::mt19937_64 rng(6001);
  const auto start = std::chrono::steady_clock::now();
  SweepTotals totals;
  for (int i = 0; i < kBitFlips; ++i) {
    Bytes b = golden;
    const size_t bit = rng() % (b.size() * 8);
    b[bit / 8] ^= static_cast<uint8_t>(1u << (bit % 8));
    CheckDecode(b, true, "bit flip " + std::to_string(bit), totals);
    if (HasFatalFailure()) return;
  }
  EXPECT_EQ(totals.cases, kBitFlips);
  EXPECT_GT(totals.errors, kBitFlips * 9 / 10);  // the CRCs catch single-bit errors
  Report("bit flips", totals, Since(start));
}

// Overwrites 1..4 consecutive bytes with random or boundary values (0x00, 0xFF, 0x7F, 0x80).
void Overwrite(Bytes& b, std::mt19937_64& rng) {
  static constexpr uint8_t kBoundary[] = {0x00, 0xFF, 0x7F, 0x80};
  const size_t at = rng() % b.size();
  const size_t count = std::min<size_t>(1 + rng() % 4, b.size() - at);
  const bool boundary = rng() % 2 == 0;
  const uint8_t fill = kBoundary[rng() % 4];
  for (size_t k = 0; k < count; ++k) b[at + k] = boundary ? fill : static_cast<uint8_t>(rng());
}

TEST_P(CorruptionSweepTest, SeededByteOverwritesGiveTheRightFramesOrAClearError) {
  const Bytes& golden = GoldenStream().bytes;
  std::mt19937_64 rng(6002);
  const auto start = std::chrono::steady_clock::now();
  SweepTotals totals;
  for (int i = 0; i < kOverwrites; ++i) {
    Bytes b = golden;
    Overwrite(b, rng);
    CheckDecode(b, true, "overwrite case " + std::to_string(i), totals);
    if (HasFatalFailure()) return;
  }
  EXPECT_EQ(totals.cases, kOverwrites);
  Report("byte overwrites", totals, Since(start));
}

TEST_P(CorruptionSweepTest, BitFlipsBehindRepairedCrcsNeverCrashOrBlowUp) {
  const Bytes& golden = GoldenStream().bytes;
  std::mt19937_64 rng(6003);
  const auto start = std::chrono::steady_clock::now();
  SweepTotals totals;
  for (int i = 0; i < kRepairedCases; ++i) {
    Bytes b = golden;
    const size_t bit = rng() % (b.size() * 8);
    b[bit / 8] ^= static_cast<uint8_t>(1u << (bit % 8));
    RepairContainerCrcs(b);
    CheckDecode(b, false, "bit flip " + std::to_string(bit) + " with repaired CRCs", totals);
    if (HasFatalFailure()) return;
  }
  // The repair works: some damage now gets past the container into the chunk decoders.
  EXPECT_GT(totals.other_ok + totals.exact, 0);
  Report("bit flips, CRCs repaired", totals, Since(start));
}

TEST_P(CorruptionSweepTest, ByteOverwritesBehindRepairedCrcsNeverCrashOrBlowUp) {
  const Bytes& golden = GoldenStream().bytes;
  std::mt19937_64 rng(6004);
  const auto start = std::chrono::steady_clock::now();
  SweepTotals totals;
  for (int i = 0; i < kRepairedCases; ++i) {
    Bytes b = golden;
    Overwrite(b, rng);
    RepairContainerCrcs(b);
    CheckDecode(b, false, "overwrite case " + std::to_string(i) + " with repaired CRCs", totals);
    if (HasFatalFailure()) return;
  }
  EXPECT_EQ(totals.cases, kRepairedCases);
  Report("byte overwrites, CRCs repaired", totals, Since(start));
}

TEST_P(CorruptionSweepTest, RepairedCrcsLeaveTheGoldenStreamUnchanged) {
  Bytes b = GoldenStream().bytes;
  RepairContainerCrcs(b);
  EXPECT_EQ(b, GoldenStream().bytes);
}

INSTANTIATE_TEST_SUITE_P(Streams, CorruptionSweepTest,
                         ::testing::Values(GoldenKind::kDefault, GoldenKind::kAllTools),
                         [](const auto& info) {
                           return info.param == GoldenKind::kDefault ? "Default" : "AllTools";
                         });

}  // namespace
}  // namespace famc

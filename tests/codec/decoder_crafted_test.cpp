// Crafted streams against the decoder's memory contract (famc/decoder.h): every chunk CRC is
// valid and every chunk is well-formed, but the counts are hostile. Each test builds its stream
// from the codec's own chunk writers, decodes it, checks the error names what is wrong, and
// bounds the peak heap (tests/support/heap_counter.h) while printing it ("[ peak     ]" lines).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "bitstream/byte_io.h"
#include "bitstream/container.h"
#include "bitstream/stream_format.h"
#include "entropy/binarization.h"
#include "entropy/cabac.h"
#include "famc/decoder.h"
#include "famc/encoder.h"
#include "famc/io.h"
#include "heap_counter.h"
#include "keyframe/keyframe_codec.h"
#include "partition/partition_coder.h"
#include "test_data.h"

namespace famc {
namespace {

using Bytes = std::vector<uint8_t>;
constexpr int64_t kMiB = int64_t{1} << 20;
// The contract's working allowance: a hostile stream is refused within it.
constexpr int64_t kHostilePeakBound = 64 * kMiB;

// A strip of triangles (i, i+1, i+2) over `vertex_count` vertices on a helix.
struct Mesh {
  std::vector<Triangle> triangles;
  std::vector<float> positions;
};

Mesh Helix(int32_t vertex_count) {
  Mesh m;
  for (int32_t v = 0; v < vertex_count; ++v) {
    const double t = 0.05 * v;
    m.positions.insert(m.positions.end(),
                       {static_cast<float>(std::cos(t)), static_cast<float>(std::sin(t)),
                        static_cast<float>(0.01 * v)});
  }
  for (int32_t v = 0; v + 2 < vertex_count; ++v) m.triangles.push_back({v, v + 1, v + 2});
  return m;
}

// A stream whose every chunk is what the encoder would write for these counts and values.
struct CraftedStream {
  StreamHeader header;
  Mesh mesh;
  std::vector<int32_t> partition;
  std::vector<std::array<int32_t, 2>> virtual_edges;
  Bytes weights;                  // WGHT payload
  std::vector<Bytes> transforms;  // TRNS payload per segment (after the segment index)
  Bytes key_frame;                // empty: encode `mesh`
};

Bytes SegmentPayload(int32_t segment, const Bytes& coded) {
  ByteWriter w;
  w.PutVarint(static_cast<uint64_t>(segment));
  Bytes out = w.Take();
  out.insert(out.end(), coded.begin(), coded.end());
  return out;
}

Bytes Serialise(const CraftedStream& s) {
  Bytes key = s.key_frame;
  if (key.empty()) {
    auto encoded = EncodeKeyFrame(static_cast<int32_t>(s.mesh.positions.size() / 3),
                                  s.mesh.triangles, s.mesh.positions, KeyFrameOptions{});
    EXPECT_TRUE(encoded.ok()) << encoded.status().ToString();
    if (encoded.ok()) key = encoded->bytes;
  }
  std::vector<std::pair<uint32_t, Bytes>> chunks;
  chunks.emplace_back(kTagKeyFrame, key);
  chunks.emplace_back(kTagPartition, EncodePartition(s.partition, s.header.cluster_count));
  chunks.emplace_back(kTagVirtualEdges, EncodeVirtualEdges(s.virtual_edges));
  chunks.emplace_back(kTagWeights, s.weights);
  for (size_t i = 0; i < s.transforms.size(); ++i)
    chunks.emplace_back(kTagTransforms, SegmentPayload(static_cast<int32_t>(i), s.transforms[i]));
  return WriteContainer(kFormatVersion, SerializeHeader(s.header, kFormatVersion), chunks);
}

StreamHeader Header(int32_t vertices, int32_t frames, int32_t triangles, int32_t clusters) {
  StreamHeader h;
  h.vertex_count = vertices;
  h.frame_count = frames;
  h.triangle_count = triangles;
  h.cluster_count = clusters;
  h.segment_frames = std::max(1, frames - 1);
  h.frame_rate = 25;
  h.qt = 12;
  h.qw = 8;
  h.qr = 0;  // no residual chunks
  h.key_position_bits = 14;
  return h;
}

// Transforms of `frames` x `clusters` all equal to their prediction (a valid, static segment):
// the cheapest TRNS payload the coder can make for these counts.
Bytes StaticTransforms(int32_t frames, int32_t clusters) {
  BinEncoder e;
  std::vector<SignedCoder> coders(4, SignedCoder(14, 0));
  for (int64_t i = 0; i < int64_t{frames} * clusters; ++i)
    for (int point = 0; point < 4; ++point)
      for (int r = 0; r < 3; ++r) coders[point].Encode(e, 0);
  return e.Finish();
}

// The WGHT payload in which every vertex with neighbour clusters (candidates > 1) keeps its
// weights, all of them quantised to 0, or (keep false) none does. Mirrors DecodeWeights'
// contexts: a flag per vertex with neighbours, then one value per candidate cluster.
Bytes ZeroWeights(const std::vector<int32_t>& candidates_per_vertex, bool keep = true) {
  BinEncoder e;
  BinModel has_weights[2];
  SignedCoder own(14, 0), neighbour(14, 0);
  int previous = 0;
  for (int32_t candidates : candidates_per_vertex) {
    if (candidates <= 1) continue;
    e.Encode(keep ? 1 : 0, has_weights[previous]);
    previous = keep ? 1 : 0;
    if (!keep) continue;
    own.Encode(e, 0);
    for (int32_t k = 1; k < candidates; ++k) neighbour.Encode(e, 0);
  }
  return e.Finish();
}

// One big cluster 0 (the first `big` vertices) next to `singles` one-vertex clusters, each joined
// to it by a virtual edge: cluster 0 has `singles` neighbours, so each of its vertices codes
// singles + 1 weights. The strip adds neighbours i-2..i+2 to the single clusters.
CraftedStream StarOfClusters(int32_t big, int32_t singles) {
  const int32_t n = big + singles;
  CraftedStream s;
  s.mesh = Helix(n);
  s.header = Header(n, 2, static_cast<int32_t>(s.mesh.triangles.size()), singles + 1);
  s.partition.assign(n, 0);
  for (int32_t i = 0; i < singles; ++i) s.partition[big + i] = 1 + i;
  for (int32_t i = 0; i < singles; ++i) s.virtual_edges.push_back({0, big + i});
  // Candidate clusters per vertex, as ClusterAdjacency finds them.
  std::vector<int32_t> candidates(n, singles + 1);
  for (int32_t i = 0; i < singles; ++i) {
    const int32_t c = 1 + i;
    int32_t neighbours = 1;  // cluster 0
    for (int32_t d : {-2, -1, 1, 2})
      if (c + d >= 1 && c + d <= singles) ++neighbours;
    candidates[big + i] = neighbours + 1;
  }
  // The strip also touches cluster 0 from the first single clusters (already counted: cluster 0).
  s.weights = ZeroWeights(candidates);
  s.transforms.push_back(StaticTransforms(1, singles + 1));
  return s;
}

// `n` one-vertex clusters over `frames` frames in one segment, no vertex keeping neighbour
// weights; the caller adds the TRNS payload.
CraftedStream OneVertexClusters(int32_t n, int32_t frames) {
  CraftedStream s;
  s.mesh = Helix(n);
  s.header = Header(n, frames, static_cast<int32_t>(s.mesh.triangles.size()), n);
  for (int32_t v = 0; v < n; ++v) s.partition.push_back(v);
  s.weights = ZeroWeights(std::vector<int32_t>(n, 2), false);
  return s;
}

struct Measured {
  StatusOr<DecodedAnimation> result;
  int64_t peak_bytes;
};

Measured DecodeMeasured(const Bytes& bytes, const DecoderOptions& options, const char* name) {
  const testing::HeapPeakScope heap;
  StatusOr<DecodedAnimation> result = Decode(bytes, options);
  const int64_t peak = heap.peak_bytes();
  if (testing::heap_counting_enabled())
    std::printf("[ peak     ] %s: %zu-byte stream, peak heap %.2f MiB (%s)\n", name, bytes.size(),
                static_cast<double>(peak) / kMiB,
                result.ok() ? "decoded" : result.status().ToString().c_str());
  return {std::move(result), peak};
}

void ExpectPeakBelow(const Measured& m, int64_t bound) {
  if (testing::heap_counting_enabled()) EXPECT_LT(m.peak_bytes, bound);
}

TEST(DecoderCraftedTest, StarOfClustersDecodesWhenItsWeightsAreFew) {
  // The construction is a valid stream: with the weight limit out of the way it decodes, and
  // cluster 0's vertices carry all singles + 1 weights (so the refusal below is about the count
  // against the chunk's bytes, not about the bytes being wrong).
  const CraftedStream s = StarOfClusters(40, 40);
  DecoderOptions options;
  options.limits.max_weights_per_byte = int64_t{1} << 40;
  const Measured m = DecodeMeasured(Serialise(s), options, "star 40 + 40, limit raised");
  ASSERT_TRUE(m.result.ok()) << m.result.status().ToString();
  const VertexWeights& w = m.result->weights;
  EXPECT_EQ(w.offset[1] - w.offset[0], 41);
  EXPECT_EQ(m.result->cluster_adjacency[0].size(), 40u);
}

TEST(DecoderCraftedTest, RejectsWeightsOfOneClusterNextToManyBeforeAllocatingThem) {
  // 3000 vertices x 3001 candidate clusters = 9M weights (72 MB of CSR, and as much work) from a
  // WGHT chunk of a few hundred bytes.
  const CraftedStream s = StarOfClusters(3000, 3000);
  const Bytes bytes = Serialise(s);
  ASSERT_LT(s.weights.size(), 2000u);
  const Measured m = DecodeMeasured(bytes, {}, "star 3000 + 3000");
  ASSERT_FALSE(m.result.ok());
  EXPECT_EQ(m.result.status().code(), StatusCode::kResourceExhausted);
  EXPECT_NE(m.result.status().message().find("WGHT"), std::string::npos);
  EXPECT_NE(m.result.status().message().find("max_weights_per_byte"), std::string::npos);
  ExpectPeakBelow(m, kHostilePeakBound);
}

TEST(DecoderCraftedTest, StopsDecodingWeightsAtTheEndOfATruncatedChunk) {
  // The WGHT payload of the 3000 + 3000 star cut to 8 bytes: with the limit raised out of the way
  // the decoder must stop at the overrun, not decode 9M values of zero padding.
  CraftedStream s = StarOfClusters(3000, 3000);
  s.weights.resize(8);
  DecoderOptions options;
  options.limits.max_weights_per_byte = int64_t{1} << 40;
  const Measured m = DecodeMeasured(Serialise(s), options, "star, WGHT cut to 8 bytes");
  ASSERT_FALSE(m.result.ok());
  EXPECT_EQ(m.result.status().code(), StatusCode::kCorruptData);
  EXPECT_NE(m.result.status().message().find("WGHT"), std::string::npos);
  ExpectPeakBelow(m, kHostilePeakBound);
}

TEST(DecoderCraftedTest, RejectsASegmentOfMoreTransformsThanItsChunkCanCode) {
  // 2000 one-vertex clusters x 600 frames in one segment: 1.2M transforms (115 MB) coded in a
  // few hundred bytes as "equal to the prediction"; the output itself is 14 MB.
  CraftedStream s = OneVertexClusters(2000, 601);
  s.transforms.push_back(StaticTransforms(600, 2000));
  const Bytes bytes = Serialise(s);
  ASSERT_LT(s.transforms[0].size(), 4000u);
  const Measured m = DecodeMeasured(bytes, {}, "2000 clusters x 600 frames");
  ASSERT_FALSE(m.result.ok());
  EXPECT_EQ(m.result.status().code(), StatusCode::kResourceExhausted);
  EXPECT_NE(m.result.status().message().find("TRNS"), std::string::npos);
  EXPECT_NE(m.result.status().message().find("max_transforms_per_byte"), std::string::npos);
  ExpectPeakBelow(m, kHostilePeakBound);
}

TEST(DecoderCraftedTest, StopsDecodingTransformsAtTheEndOfATruncatedChunk) {
  CraftedStream s = OneVertexClusters(2000, 601);
  s.transforms.push_back(Bytes(8, 0x00));
  DecoderOptions options;
  options.limits.max_transforms_per_byte = int64_t{1} << 40;
  const Measured m = DecodeMeasured(Serialise(s), options, "TRNS cut to 8 bytes");
  ASSERT_FALSE(m.result.ok());
  EXPECT_EQ(m.result.status().code(), StatusCode::kCorruptData);
  EXPECT_NE(m.result.status().message().find("TRNS"), std::string::npos);
  // The 600 x 2000 transforms would take 110 MiB: decoding stopped at the chunk's end.
  ExpectPeakBelow(m, kHostilePeakBound);
}

TEST(DecoderCraftedTest, RejectsAKeyFrameLargerThanTheHeaderBeforeDracoParsesIt) {
  // The header says 100 vertices; the key frame chunk holds 20000 (Draco would decode them all
  // before the counts were compared).
  CraftedStream s;
  s.mesh = Helix(100);
  s.header = Header(100, 2, static_cast<int32_t>(s.mesh.triangles.size()), 1);
  s.partition.assign(100, 0);
  s.weights = ZeroWeights(std::vector<int32_t>(100, 1));
  s.transforms.push_back(StaticTransforms(1, 1));
  const Mesh big = Helix(20000);
  auto key = EncodeKeyFrame(20000, big.triangles, big.positions, KeyFrameOptions{});
  ASSERT_TRUE(key.ok()) << key.status().ToString();
  s.key_frame = key->bytes;
  const Measured m = DecodeMeasured(Serialise(s), {}, "key frame 20000 vs header 100");
  ASSERT_FALSE(m.result.ok());
  EXPECT_EQ(m.result.status().code(), StatusCode::kCorruptData);
  EXPECT_NE(m.result.status().message().find("chunk KEYF declares 20000 vertices"),
            std::string::npos)
      << m.result.status().ToString();
  ExpectPeakBelow(m, 4 * kMiB);
}

TEST(DecoderCraftedTest, AllocationFailureIsAResourceExhaustedError) {
  // With every limit raised, 10000 vertices x 2^31 - 1 frames ask for 234 TB of output, more than
  // any 64-bit address space maps (so it fails whatever the overcommit policy): the allocation
  // fails and Decode must say so instead of throwing.
  if (!testing::heap_counting_enabled())
    GTEST_SKIP() << "AddressSanitizer aborts on an allocation this size instead of throwing";
  CraftedStream s;
  s.mesh = Helix(10000);
  s.header = Header(10000, INT32_MAX, static_cast<int32_t>(s.mesh.triangles.size()), 1);
  s.partition.assign(10000, 0);
  s.weights = ZeroWeights(std::vector<int32_t>(10000, 1));
  s.transforms.push_back(StaticTransforms(1, 1));
  DecoderOptions options;
  options.limits.max_frames = INT32_MAX;
  options.limits.max_position_floats = INT64_MAX;
  options.limits.max_positions_per_byte = INT64_MAX / (int64_t{1} << 32);
  options.limits.max_transforms_per_byte = INT64_MAX / (int64_t{1} << 32);
  const Measured m = DecodeMeasured(Serialise(s), options, "234 TB of output");
  ASSERT_FALSE(m.result.ok());
  EXPECT_EQ(m.result.status().code(), StatusCode::kResourceExhausted);
  EXPECT_NE(m.result.status().message().find("out of memory"), std::string::npos)
      << m.result.status().ToString();
}

TEST(DecoderCraftedTest, LargestSharedSequenceDecodesWithinOutputPlus64MiB) {
  // crane: 10002 vertices x 175 frames, the most vertex-frames of the shared sequences. Its
  // stream shows the limits' margin: coded transforms and weights per chunk byte far below them.
  FAMC_REQUIRE_SHARED_SEQUENCE(path, "crane");
  auto animation = ReadAnimation(path);
  ASSERT_TRUE(animation.ok()) << animation.status().ToString();
  auto encoded = EncodeAnimation(*animation, EncoderOptions{});
  ASSERT_TRUE(encoded.ok()) << encoded.status().ToString();
  animation = Status(StatusCode::kInternal, "released");  // only the stream stays in memory
  const Measured m = DecodeMeasured(encoded->bytes, {}, "crane (largest shared sequence)");
  ASSERT_TRUE(m.result.ok()) << m.result.status().ToString();
  const DecodedAnimation& d = *m.result;
  const int64_t output_bytes = static_cast<int64_t>(d.animation.positions.size() * sizeof(float));
  ExpectPeakBelow(m, output_bytes + kHostilePeakBound);
  int64_t coded_weights = 0;
  for (size_t v = 0; v + 1 < d.weights.offset.size(); ++v) {
    const int32_t n = d.weights.offset[v + 1] - d.weights.offset[v];
    if (n > 1) coded_weights += n;
  }
  const double transforms_per_byte =
      double(d.info.frame_count - 1) * d.info.cluster_count / double(d.info.chunk_bytes.transforms);
  const double weights_per_byte = double(coded_weights) / double(d.info.chunk_bytes.weights);
  std::printf(
      "[ margin   ] crane: output %.2f MiB; %.3f transforms per TRNS byte, %.3f weights "
      "per WGHT byte\n",
      double(output_bytes) / kMiB, transforms_per_byte, weights_per_byte);
  const Limits limits;
  EXPECT_LT(transforms_per_byte, limits.max_transforms_per_byte / 100.0);
  EXPECT_LT(weights_per_byte, limits.max_weights_per_byte / 100.0);
}

}  // namespace
}  // namespace famc

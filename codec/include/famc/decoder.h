// famc/decoder.h: decoding .famc streams.
//
// The decoder is safe on untrusted input: every chunk's CRC is verified, and any inconsistency
// is a kCorruptData / kUnsupported / kResourceExhausted error naming the chunk; never a crash, a
// hang or a huge allocation. Functions are thread-safe (no shared state); results own their data.
//
// The memory and work contract, for ANY input (including crafted streams with valid CRCs):
// - Every count is checked against the Limits (famc/limits.h) and against the bytes that code it
// before
//   anything is allocated for it or looped over: the output (frames x vertices x 3 floats, at most
//   max_positions_per_byte per stream byte), the key frame's vertices and triangles (at most the
//   header's, checked before Draco parses the chunk), the transforms of a segment (at most
//   max_transforms_per_byte per byte of its TRNS chunk), the neighbour weights (at most
//   max_weights_per_byte per byte of the WGHT chunk).
// - The decoder's peak heap is the decoded output plus one segment's working set (its transforms,
//   96 bytes each, and its prediction, frames x vertices x 3 doubles) plus the weights (8 bytes per
//   vertex and per neighbour weight) plus tables linear in the header's counts. So peak memory is
//   O(output + input), with the constants above; tests/codec/decoder_crafted_test.cpp measures
//   it on hostile streams (each stays under 64 MiB) and states the figures.
// - Work is proportional to the same counts: a loop over coded values stops at the first value
//   the entropy decoder cannot have produced or that lies past the end of its chunk.
// - An allocation failure anywhere (std::bad_alloc) is a kResourceExhausted error, never an
//   exception out of these functions.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "famc/animation.h"
#include "famc/limits.h"
#include "famc/options.h"
#include "famc/progress.h"
#include "famc/status.h"

namespace famc {

// The newest .famc format version; the library decodes every version from 1 to this one. It
// writes version 1 unless the options choose a format-2 tool (a residual mode other than DCT and
// temporal, transform_ld or barycentre_removal): version 1 decodes several times faster.
inline constexpr uint16_t kFormatVersion = 2;

// Bytes of the stream by what they code (container overhead counted under `header`).
struct ChunkBytes {
  uint64_t header = 0;
  uint64_t key_frame = 0;
  uint64_t partition = 0;
  uint64_t virtual_edges = 0;
  uint64_t transforms = 0;
  uint64_t weights = 0;
  uint64_t residuals = 0;
  uint64_t total() const {
    return header + key_frame + partition + virtual_edges + transforms + weights + residuals;
  }
};

// The key-frame chunk's coding: how it keeps the order, and its parts in bytes.
struct KeyFrameInfo {
  // 0 Draco sequential (order kept by Draco), 1 edgebreaker + symbol-coded order, 2 edgebreaker
  // + context-coded order (CABAC), 3 edgebreaker in the codec's order (no order information),
  // 4 edgebreaker + context-coded vertex order (version 2), with the triangle order or not,
  // 5 the same for the mesh without its unused vertices and degenerate triangles, which follow.
  int variant = 0;
  VertexOrder vertex_order = VertexOrder::kKeep;        // kCodec for variant 3
  TriangleOrder triangle_order = TriangleOrder::kKeep;  // kCodec for 3, and 4 without it
  uint64_t draco_bytes = 0;           // connectivity + frame-0 positions (one Draco stream)
  uint64_t order_bytes = 0;           // order side information (variants 1, 2, 4, 5; 5: with
                                      // the unused vertices and degenerate triangles)
  uint64_t order_vertex_bytes = 0;    // variants 2 and 4: vertex order, of order_bytes
  uint64_t order_triangle_bytes = 0;  // variants 2 and 4: triangle order and corners
};

// What the header says, plus the chunk table's byte counts.
struct StreamInfo {
  uint16_t version = 0;
  int32_t vertex_count = 0;
  int32_t frame_count = 0;
  int32_t triangle_count = 0;
  int32_t cluster_count = 0;
  int32_t segment_frames = 0;  // frames per segment (every segment but the last)
  int32_t segment_count = 0;
  double frame_rate = 0;
  double bbox_diagonal = 0;  // of the key frame: the unit of the quantisation steps
  int qt = 0, qw = 0, qr = 0, key_position_bits = 0;
  ResidualMode residual_mode = ResidualMode::kDct;
  int32_t dct_block = 0;
  ControlPointBasis basis = ControlPointBasis::kCentroidRadius;
  CrossProductScale cross_product_scale = CrossProductScale::kRadius;
  // The decoding-side improvements recorded in the header (3.3 renormalise, 3.4, 3.5); the
  // encoder-only ones (3.1, 3.2) are recorded too, for information.
  Improvements improvements;
  int32_t ld_layers = 1;  // version 2: layers of the LD modes
  LdWeights ld_weights = LdWeights::kUniform;
  bool barycentre_removal = false;  // version 2: per-frame barycentres removed before skinning
  bool transform_ld = false;        // version 2: control points coded as trajectories
  bool neighbour_contexts = true;   // version 2: residual contexts from decoded neighbours
  int qr_quarters = 0;              // version 2: quarter bits of the residual step
  ChunkBytes chunk_bytes;
  uint64_t total_bytes = 0;
  // From the key-frame chunk (the decoded animation is in the codec's vertex order when
  // key_frame.vertex_order is kCodec; see famc/vertex_order.h).
  KeyFrameInfo key_frame;
};

// Residual blocks coded by each mode (index = ResidualMode, kDct .. kLiftLd).
using ResidualBlockCounts = std::array<int32_t, kCodedResidualModeCount>;

// Per-vertex skinning weights in CSR form: vertex v uses clusters
// cluster[offset[v] .. offset[v+1]) with weights weight[...]; the first entry is its own cluster.
struct VertexWeights {
  std::vector<int32_t> offset;  // vertex_count + 1
  std::vector<int32_t> cluster;
  std::vector<float> weight;
};

struct DecodedAnimation {
  Animation animation;
  std::vector<int32_t> partition;  // cluster id per vertex
  std::vector<std::vector<int32_t>> cluster_adjacency;
  std::vector<std::array<int32_t, 2>> virtual_edges;
  VertexWeights weights;
  StreamInfo info;
  ResidualBlockCounts residual_blocks{};   // version 2; all 0 for version 1 or qr == 0
  ResidualBlockCounts transform_blocks{};  // version 2 with transform_ld; else all 0
  // Version 2 with barycentre removal: the decoded barycentre ĝ_f of every frame (F x 3; ĝ_0 the
  // key frame's mean), around which the transforms apply (y = A (x - ĝ_0) + ĝ_f); else empty.
  std::vector<double> barycentres;
};

// The decoder's former name for Limits (famc/limits.h); kept so that older code compiles.
using DecoderLimits = Limits;

struct DecoderOptions {
  Limits limits;
  ProgressContext progress;
  // Worker threads (0 = hardware concurrency); the output never depends on it. Independent
  // segments decode in parallel; within a segment the residuals' entropy decoding runs beside the
  // skinning prediction.
  int threads = 0;
};

// Reads the header and chunk table only (cheap; validates the container and CRCs).
StatusOr<StreamInfo> ProbeStream(std::span<const uint8_t> bytes, const Limits& limits = {});
StatusOr<DecodedAnimation> Decode(std::span<const uint8_t> bytes,
                                  const DecoderOptions& options = {});

// Receives decoded frames in order: frames [first, first + k), k >= 1, as k * V * 3 floats (valid
// only during the call). Frame 0 (the key frame) comes first and alone. An error stops decoding
// and is returned by DecodeToSink.
using FrameSink = std::function<Status(int32_t first, std::span<const float> frames)>;

// famc::Decode, but the frames go to `sink` block by block (at most dct_block frames, 8 for a
// format-1 temporal stream or 32 without residuals, each; every residual mode of format 2 too)
// instead of into memory, so the decoder holds about two blocks of frames whatever the length:
// for writing a file frame by frame. The result has no positions (animation.positions is
// empty; its counts, connectivity, partition and weights are set). Same errors as Decode, plus
// the sink's; kInvalidArgument for an empty sink. Called on the calling thread.
StatusOr<DecodedAnimation> DecodeToSink(std::span<const uint8_t> bytes,
                                        const DecoderOptions& options, const FrameSink& sink);

}  // namespace famc

// famc/decoder.h: decoding .famc streams.
//
// The decoder is safe on untrusted input: every count is checked against the Limits
// (famc/limits.h) and the bytes left before anything is allocated, every chunk's CRC is verified,
// and any inconsistency is a kCorruptData / kUnsupported / kResourceExhausted error naming the
// chunk; never a crash, a hang or a huge allocation. Functions are thread-safe (no shared state);
// results own their data.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "famc/animation.h"
#include "famc/limits.h"
#include "famc/options.h"
#include "famc/progress.h"
#include "famc/status.h"

namespace famc {

// The .famc format this library writes; it decodes every version from 1 to this one.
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
  ChunkBytes chunk_bytes;
  uint64_t total_bytes = 0;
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
};

// The decoder's former name for Limits (famc/limits.h); kept so that older code compiles.
using DecoderLimits = Limits;

struct DecoderOptions {
  Limits limits;
  ProgressContext progress;
};

// Reads the header and chunk table only (cheap; validates the container and CRCs).
StatusOr<StreamInfo> ProbeStream(std::span<const uint8_t> bytes, const Limits& limits = {});
StatusOr<DecodedAnimation> Decode(std::span<const uint8_t> bytes,
                                  const DecoderOptions& options = {});

}  // namespace famc

// The .famc stream header and chunk tags (docs/DESIGN.md 4.7), format versions 1 and 2.
//
// Version 2 adds to the header the LD layer count, the LD weights and a flag byte (barycentre
// removal, trajectory coding, neighbour contexts off, and in bits 3-4 the residual step's quarter
// bits: streams with them set are refused by the decoders written before them), allows
// every ResidualMode, and codes RESI payloads per block of frames (residuals/residual_segment.h)
// with CENT, the per-frame barycentres, when the flag is set.
//
// Chunks, in this order: KEYF (key frame: connectivity + frame 0, Draco), PART (cluster id per
// vertex), VEDG (virtual edges between components), WGHT (skinning weights), then per segment s
// TRNS (control points of the segment's frames) and, when qr > 0, RESI (residuals). TRNS and RESI
// payloads start with the segment index as a varint. Segment s holds frames
// [1 + s*S, min(F, 1 + (s+1)*S)), S = segment_frames; frame 0 is the key frame.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "bitstream/container.h"
#include "famc/decoder.h"
#include "famc/options.h"

namespace famc {

inline constexpr uint32_t kTagKeyFrame = FourCC('K', 'E', 'Y', 'F');
inline constexpr uint32_t kTagPartition = FourCC('P', 'A', 'R', 'T');
inline constexpr uint32_t kTagVirtualEdges = FourCC('V', 'E', 'D', 'G');
inline constexpr uint32_t kTagWeights = FourCC('W', 'G', 'H', 'T');
inline constexpr uint32_t kTagTransforms = FourCC('T', 'R', 'N', 'S');
inline constexpr uint32_t kTagResiduals = FourCC('R', 'E', 'S', 'I');
inline constexpr uint32_t kTagBarycentres = FourCC('C', 'E', 'N', 'T');

struct StreamHeader {
  int32_t vertex_count = 0;
  int32_t frame_count = 0;
  int32_t triangle_count = 0;
  int32_t cluster_count = 0;
  int32_t segment_frames = 0;  // > 0 (the encoder resolves 0 to F - 1)
  double frame_rate = 0;
  double bbox_diagonal = 1;
  uint8_t qt = 0, qw = 0, qr = 0, key_position_bits = 0;
  ResidualMode residual_mode = ResidualMode::kDct;
  int32_t dct_block = 32;
  double residual_rounding = 0.3;
  ControlPointBasis basis = ControlPointBasis::kCentroidRadius;
  CrossProductScale cross_product_scale = CrossProductScale::kRadius;
  Improvements improvements;
  // Version 2.
  int32_t ld_layers = 1;
  LdWeights ld_weights = LdWeights::kUniform;
  bool barycentre_removal = false;
  bool transform_ld = false;  // TRNS payloads are trajectory_coder.h segments
  bool neighbour_contexts = true;
  uint8_t qr_quarters = 0;  // 0..3, only with qr > 0 (flag bits 3-4)

  int32_t segment_count() const {
    const int32_t coded = frame_count - 1;
    return coded <= 0 ? 0 : (coded + segment_frames - 1) / segment_frames;
  }
  double transform_step() const;
  double weight_step() const;
  double residual_step() const;  // ResidualStep(bbox_diagonal, qr, qr_quarters)
};

// The residual quantiser's step: d / 2^(qr + quarters / 4) (famc/options.h), for the encoder and
// the header alike.
double ResidualStep(double bbox_diagonal, int qr, int quarters);

// bytes x per_byte, saturated at INT64_MAX: how many coded items Limits' *_per_byte
// fields allow a chunk of `bytes` bytes (per_byte < 0 counts as 0).
inline int64_t PerByteAllowance(uint64_t bytes, int64_t per_byte) {
  if (per_byte <= 0) return 0;
  if (bytes > static_cast<uint64_t>(INT64_MAX / per_byte)) return INT64_MAX;
  return static_cast<int64_t>(bytes) * per_byte;
}

// `version` 1 or 2 (1 drops the version-2 fields; its residual mode must be kDct or kTemporal).
std::vector<uint8_t> SerializeHeader(const StreamHeader& header, uint16_t version);
// Validates every field (ranges, limits, consistency) and names the first bad one.
StatusOr<StreamHeader> ParseHeader(std::span<const uint8_t> bytes, uint16_t version,
                                   const Limits& limits);

// Fills the header part of a StreamInfo and the per-chunk byte counts.
StreamInfo MakeStreamInfo(const StreamHeader& header, const ContainerView& container,
                          uint64_t total_bytes);

}  // namespace famc

// encoder_stages.h: the six stages of Encoder::Encode (docs/DESIGN.md 4.8), one function each
// (internal header).
//
// key frame -> segmentation -> transforms -> weights -> residuals -> container. A stage reads the
// encoder options only through its key, a named struct holding every option the stage uses, built
// by one Make*Key function from EncoderOptions; its other inputs are the results of the stages
// before it. So an equal key and unchanged upstream results mean an equal result: Encoder caches
// each result with its key and drops every later stage when one reruns. The container stage is
// not cached (it only concatenates) and writes the header from the keys, so the header says what
// the stages used. `threads` never changes a result, so it is not part of any key.
//
// The functions are reentrant; cancellation (StageContext::progress) gives kCancelled.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "famc/animation.h"
#include "famc/decoder.h"
#include "famc/options.h"
#include "famc/progress.h"
#include "famc/status.h"
#include "keyframe/keyframe_codec.h"
#include "partition/segmentation.h"
#include "transforms/cluster_transforms.h"

namespace famc {

// What a stage may use besides its key and the upstream results.
struct StageContext {
  int threads = 0;           // 0 = hardware concurrency; never changes the output
  ProgressContext progress;  // fractions of this stage's share of the encode
};

// 1. Key frame: connectivity and frame 0, Draco (keyframe/keyframe_codec.h).
struct KeyFrameKey {
  int position_bits = 0;
  bool codec_order = false;
  bool operator==(const KeyFrameKey&) const = default;
};
struct KeyFrameStage {
  KeyFrameEncoding encoding;  // chunk bytes and the decoded positions every later stage uses
  double bbox_diagonal = 1;   // of the decoded key frame (> 0): the unit of the quantisers
  // In codec order (encoding.input_of_coded not empty): the input in the stream's vertex order,
  // which every later stage codes; null when the order is kept.
  std::shared_ptr<const Animation> coded;
};
KeyFrameKey MakeKeyFrameKey(const EncoderOptions& options);
StatusOr<KeyFrameStage> RunKeyFrameStage(const Animation& animation, const KeyFrameKey& key,
                                         const StageContext& context);

// 2. Segmentation into clusters (improvements 3.1, 3.2), the partition and virtual-edge chunks.
struct SegmentationKey {
  double threshold = 0;
  int32_t target_clusters = 0;
  bool virtual_edges = false;        // 3.1
  bool neighbour_inclusion = false;  // 3.2
  uint64_t seed = 0;
  bool operator==(const SegmentationKey&) const = default;
};
struct SegmentationStage {
  Segmentation segmentation;  // cluster ids renumbered by first appearance
  std::vector<std::vector<int32_t>> adjacency;
  std::vector<uint8_t> partition_payload, virtual_edges_payload;
};
SegmentationKey MakeSegmentationKey(const EncoderOptions& options);
StatusOr<SegmentationStage> RunSegmentationStage(const Animation& animation,
                                                 const KeyFrameStage& key_frame,
                                                 const SegmentationKey& key,
                                                 const StageContext& context);

// 3. Cluster transforms: fitted, then coded segment by segment in closed loop (3.5).
struct TransformsKey {
  int qt = 0;
  ControlPointBasis basis = ControlPointBasis::kCentroidRadius;
  bool cross_product = false;  // 3.5
  CrossProductScale cross_product_scale = CrossProductScale::kRadius;
  int32_t segment_frames = 1;  // resolved: 1..max(1, F - 1)
  bool operator==(const TransformsKey&) const = default;
};
struct TransformsStage {
  ClusterGeometry geometry;
  double step = 0;                             // control-point quantisation step (position units)
  int32_t segment_frames = 1;                  // the key's, for the stages after this one
  std::vector<Affine> transforms;              // decoded, frames 1..F-1: [(f - 1) * K + c]
  std::vector<std::vector<uint8_t>> payloads;  // one TRNS payload per segment
};
// `frame_count`: the animation's, to resolve segment_frames (0 = one segment).
TransformsKey MakeTransformsKey(const EncoderOptions& options, int32_t frame_count);
StatusOr<TransformsStage> RunTransformsStage(const Animation& animation,
                                             const KeyFrameStage& key_frame,
                                             const SegmentationStage& segmentation,
                                             const TransformsKey& key, const StageContext& context);

// 4. Skinning weights (3.3, 3.4) on the decoded transforms, then the skinning prediction.
struct WeightsKey {
  int qw = 0;
  bool renormalise = false;   // 3.3
  bool one_minus_w0 = false;  // 3.4
  bool operator==(const WeightsKey&) const = default;
};
struct WeightsStage {
  VertexWeights weights;
  std::vector<uint8_t> payload;
  std::vector<double> prediction;  // frames 1..F-1, V * 3 each
};
WeightsKey MakeWeightsKey(const EncoderOptions& options);
StatusOr<WeightsStage> RunWeightsStage(const Animation& animation, const KeyFrameStage& key_frame,
                                       const SegmentationStage& segmentation,
                                       const TransformsStage& transforms, const WeightsKey& key,
                                       const StageContext& context);

// 5. Residuals against the prediction, segment by segment (none when qr == 0).
struct ResidualsKey {
  int qr = 0;
  ResidualMode mode = ResidualMode::kDct;
  int32_t dct_block = 0;
  bool operator==(const ResidualsKey&) const = default;
};
struct ResidualsStage {
  std::vector<std::vector<uint8_t>> payloads;  // one RESI payload per segment; empty if qr == 0
  std::vector<float> reconstruction;           // frames 1..F-1, what the decoder will produce
};
ResidualsKey MakeResidualsKey(const EncoderOptions& options);
StatusOr<ResidualsStage> RunResidualsStage(const Animation& animation,
                                           const KeyFrameStage& key_frame,
                                           const TransformsStage& transforms,
                                           const WeightsStage& weights, const ResidualsKey& key,
                                           const StageContext& context);

// Every stage's key for one set of options.
struct EncoderKeys {
  KeyFrameKey key_frame;
  SegmentationKey segmentation;
  TransformsKey transforms;
  WeightsKey weights;
  ResidualsKey residuals;
  bool operator==(const EncoderKeys&) const = default;
};
EncoderKeys MakeEncoderKeys(const EncoderOptions& options, int32_t frame_count);

// 6. Container: the header (from the keys) and the chunks in stream order (stream_format.h).
struct StageResults {
  const KeyFrameStage& key_frame;
  const SegmentationStage& segmentation;
  const TransformsStage& transforms;
  const WeightsStage& weights;
  const ResidualsStage& residuals;
};
struct ContainerStage {
  std::vector<uint8_t> bytes;  // the .famc stream
  ChunkBytes chunk_bytes;
  KeyFrameInfo key_frame;
};
StatusOr<ContainerStage> RunContainerStage(const Animation& animation, const EncoderKeys& keys,
                                           const StageResults& stages);

}  // namespace famc

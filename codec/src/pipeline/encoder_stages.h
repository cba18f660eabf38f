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
#include <span>
#include <vector>

#include "famc/animation.h"
#include "famc/decoder.h"
#include "famc/options.h"
#include "famc/progress.h"
#include "famc/status.h"
#include "keyframe/keyframe_codec.h"
#include "partition/segmentation.h"
#include "residuals/residual_segment.h"
#include "transforms/cluster_transforms.h"
#include "weights/skinning_prediction.h"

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
  bool keep_triangle_order = true;
  bool operator==(const KeyFrameKey&) const = default;
};
struct KeyFrameStage {
  KeyFrameEncoding encoding;  // chunk bytes and the decoded positions every later stage uses
  double bbox_diagonal = 1;   // of the decoded key frame (> 0): the unit of the quantisers
  // In codec order (encoding.input_of_coded not empty): the input in the stream's vertex order,
  // which every later stage codes; null when the order is kept.
  std::shared_ptr<const Animation> coded;
  // The stream's triangle list (what the decoder returns and derives its tools from), over the
  // coded animation's vertices.
  std::span<const Triangle> Triangles(const Animation& coded_animation) const {
    return encoding.coded_triangles.empty() ? std::span<const Triangle>(coded_animation.triangles)
                                            : std::span<const Triangle>(encoding.coded_triangles);
  }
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
  bool barycentre_removal = false;
  bool transform_ld = false;
  // Of the trajectory coders; 0 / false unless transform_ld (the DPCM coder reads neither).
  int32_t trajectory_block = 0;
  bool trajectory_neighbour_contexts = false;
  bool operator==(const TransformsKey&) const = default;
};
struct TransformsStage {
  ClusterGeometry geometry;
  double step = 0;                             // control-point quantisation step (position units)
  int32_t segment_frames = 1;                  // the key's, for the stages after this one
  std::vector<Affine> transforms;              // decoded, frames 1..F-1: [(f - 1) * K + c]
  std::vector<std::vector<uint8_t>> payloads;  // one TRNS payload per segment
  ResidualBlockCounts blocks{};                // trajectory blocks per mode (transform_ld)
  // Barycentre removal: the decoded barycentres (F x 3), their CENT payload, and the frames
  // centred on them (frame 0 = the decoded key frame centred), which the transforms were fitted
  // to and the weights are fitted to. All empty without barycentre removal.
  std::vector<double> barycentres;
  std::vector<uint8_t> barycentre_payload;
  Animation centred;
};
// The frames and key frame the transforms and weights are fitted to: the input and its decoded
// key frame, or both centred on the decoded barycentres (barycentre removal).
const Animation& FitAnimation(const Animation& animation, const TransformsStage& transforms);
std::span<const float> FitKeyFrame(const KeyFrameStage& key_frame,
                                   const TransformsStage& transforms);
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
  SkinningPredictor predictor;  // the weights applied to the fitting key frame
  // Frames 1..F-1 of the skinning prediction, V * 3 each, when the stage keeps it (else empty:
  // PredictionOf computes the frames the residual stage asks for).
  std::vector<double> prediction;
};
WeightsKey MakeWeightsKey(const EncoderOptions& options);
// `keep_prediction`: store every frame's prediction (8 bytes per coordinate) for the residual
// stage, which a change of qr alone then re-runs without predicting again.
StatusOr<WeightsStage> RunWeightsStage(const Animation& animation, const KeyFrameStage& key_frame,
                                       const SegmentationStage& segmentation,
                                       const TransformsStage& transforms, const WeightsKey& key,
                                       bool keep_prediction, const StageContext& context);

// 5. Residuals against the prediction, segment by segment (none when qr == 0).
// The prediction of coded frames [first, first + frames) (first >= 1): a view of the weights
// stage's stored frames, or computed into `scratch` when the stage did not keep them.
std::span<const double> PredictionOf(const TransformsStage& transforms, const WeightsStage& weights,
                                     int32_t first, int32_t frames, int threads,
                                     std::vector<double>& scratch);
struct ResidualsKey {
  int qr = 0;
  ResidualMode mode = ResidualMode::kDct;
  int32_t dct_block = 0;
  int32_t ld_layers = 1;
  LdWeights ld_weights = LdWeights::kUniform;
  bool neighbour_contexts = true;
  int qr_quarters = 0;  // 0 when qr == 0
  // The stream's format version (StreamFormatFor): 1 codes each segment with the format-1 coder
  // (residual_coder.h, EncodeResiduals), 2 with the block coder of residual_segment.h.
  uint16_t format_version = 1;
  bool operator==(const ResidualsKey&) const = default;
};
struct ResidualsStage {
  std::vector<std::vector<uint8_t>> payloads;  // one RESI payload per segment; empty if qr == 0
  std::vector<float> reconstruction;           // frames 0..F-1, what the decoder will produce
  ResidualBlockCounts blocks{};                // residual blocks coded per mode
};
ResidualsKey MakeResidualsKey(const EncoderOptions& options);
// The oldest format version that can hold a stream of `options`: 1 unless a format-2 tool is
// chosen (a residual mode other than kDct and kTemporal, transform_ld or barycentre_removal).
// Format 1 decodes several times faster (its DCT levels are decoded in one pass per segment
// beside the transforms), so streams that need nothing of format 2 stay in format 1;
// ld_layers, ld_weights and neighbour_contexts then have no effect.
uint16_t StreamFormatFor(const EncoderOptions& options);
// The layered decomposition and LD weights of the residual modes (residual_segment.h), built
// from the decoded key frame; Encoder caches them under this key with the key frame.
struct ResidualToolsKey {
  int32_t ld_layers = 1;
  LdWeights ld_weights = LdWeights::kUniform;
  bool operator==(const ResidualToolsKey&) const = default;
};
// Whether `key`'s residuals need the tools (qr > 0 and an LD-ordered mode).
bool ResidualsNeedTools(const ResidualsKey& key);
ResidualToolsKey MakeResidualToolsKey(const ResidualsKey& key);
ResidualTools RunResidualToolsStage(const Animation& animation, const KeyFrameStage& key_frame,
                                    const ResidualToolsKey& key);
// `tools`: non-null when ResidualsNeedTools(key).
StatusOr<ResidualsStage> RunResidualsStage(const Animation& animation,
                                           const KeyFrameStage& key_frame,
                                           const TransformsStage& transforms,
                                           const WeightsStage& weights, const ResidualsKey& key,
                                           const ResidualTools* tools, const StageContext& context);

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

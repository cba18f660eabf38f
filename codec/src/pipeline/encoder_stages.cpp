#include "pipeline/encoder_stages.h"

#include "famc/vertex_order.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "bitstream/byte_io.h"
#include "bitstream/container.h"
#include "bitstream/stream_format.h"
#include "entropy/cabac.h"
#include "partition/cluster_graph.h"
#include "partition/partition_coder.h"
#include "residuals/residual_coder.h"
#include "weights/skinning_prediction.h"
#include "weights/skinning_weights.h"

namespace famc {

namespace {

// Segment s holds frames [first, first + frames), first = 1 + s * segment_frames.
struct FrameSegment {
  int32_t index = 0, first = 1, frames = 0;
};

std::vector<FrameSegment> FrameSegments(int32_t frame_count, int32_t segment_frames) {
  std::vector<FrameSegment> segments;
  for (int32_t first = 1, s = 0; first < frame_count; first += segment_frames, ++s)
    segments.push_back({s, first, std::min(segment_frames, frame_count - first)});
  return segments;
}

// TRNS and RESI payloads start with their segment index.
std::vector<uint8_t> SegmentPayload(int32_t segment, std::vector<uint8_t> coded) {
  ByteWriter w;
  w.PutVarint(static_cast<uint64_t>(segment));
  w.PutBytes(coded);
  return w.Take();
}

Status Cancelled() { return CancelledError("encoding cancelled"); }

}  // namespace

KeyFrameKey MakeKeyFrameKey(const EncoderOptions& o) {
  return {o.key_position_bits, o.vertex_order == VertexOrder::kCodec};
}

StatusOr<KeyFrameStage> RunKeyFrameStage(const Animation& anim, const KeyFrameKey& key,
                                         const StageContext& context) {
  context.progress.Report(0.0, "key frame");
  KeyFrameOptions options;
  options.position_bits = key.position_bits;
  options.codec_order = key.codec_order;
  KeyFrameStage out;
  FAMC_ASSIGN_OR_RETURN(out.encoding,
                        EncodeKeyFrame(anim.vertex_count, anim.triangles, anim.frame(0), options));
  if (!out.encoding.input_of_coded.empty()) {
    out.coded = std::make_shared<const Animation>(
        ToCodecOrder(anim, out.encoding.input_of_coded, out.encoding.coded_triangles));
  }
  Animation key_only;
  key_only.vertex_count = anim.vertex_count;
  key_only.frame_count = 1;
  key_only.positions = out.encoding.decoded_positions;
  out.bbox_diagonal = BoundingBoxDiagonal(key_only);
  if (!(out.bbox_diagonal > 0)) out.bbox_diagonal = 1;
  return out;
}

SegmentationKey MakeSegmentationKey(const EncoderOptions& o) {
  return {o.threshold, o.target_clusters, o.improvements.virtual_edges,
          o.improvements.neighbour_inclusion, o.seed};
}

StatusOr<SegmentationStage> RunSegmentationStage(const Animation& anim,
                                                 const KeyFrameStage& key_frame,
                                                 const SegmentationKey& key,
                                                 const StageContext& context) {
  SegmentationOptions so;
  so.threshold = key.threshold;
  so.target_clusters = key.target_clusters;
  so.virtual_edges =
      key.virtual_edges ? VirtualEdgeMode::kClosestAveragePair : VirtualEdgeMode::kRandomPair;
  so.neighbour_inclusion = key.neighbour_inclusion;
  so.seed = key.seed;
  so.threads = context.threads;
  SegmentationStage out;
  FAMC_ASSIGN_OR_RETURN(
      out.segmentation,
      SegmentAnimation(anim, key_frame.encoding.decoded_positions, so, context.progress));
  Segmentation& s = out.segmentation;
  RenumberByFirstAppearance(s.cluster_of_vertex);
  out.adjacency =
      ClusterAdjacency(s.cluster_of_vertex, s.cluster_count, anim.triangles, s.virtual_edges);
  out.partition_payload = EncodePartition(s.cluster_of_vertex, s.cluster_count);
  out.virtual_edges_payload = EncodeVirtualEdges(s.virtual_edges);
  return out;
}

TransformsKey MakeTransformsKey(const EncoderOptions& o, int32_t frame_count) {
  const int32_t coded_frames = std::max(1, frame_count - 1);
  const int32_t segment_frames =
      o.segment_frames > 0 ? std::min(o.segment_frames, coded_frames) : coded_frames;
  return {o.qt, o.basis, o.improvements.cross_product, o.cross_product_scale, segment_frames};
}

StatusOr<TransformsStage> RunTransformsStage(const Animation& anim, const KeyFrameStage& key_frame,
                                             const SegmentationStage& segmentation,
                                             const TransformsKey& key,
                                             const StageContext& context) {
  context.progress.Report(0.0, "transforms");
  const std::span<const float> key_positions = key_frame.encoding.decoded_positions;
  const Segmentation& s = segmentation.segmentation;
  TransformsStage out;
  out.geometry =
      BuildClusterGeometry(key_positions, s.cluster_of_vertex, s.cluster_count, key.basis);
  out.step = key_frame.bbox_diagonal / std::ldexp(1.0, key.qt);
  out.segment_frames = key.segment_frames;
  out.transforms.assign(static_cast<size_t>(anim.frame_count - 1) * s.cluster_count, Affine{});
  const TransformCodingParams tp{out.step, key.cross_product, key.cross_product_scale};
  for (const FrameSegment& seg : FrameSegments(anim.frame_count, key.segment_frames)) {
    const std::vector<Affine> fitted = FitClusterTransforms(
        anim, key_positions, out.geometry, seg.first, seg.first + seg.frames, context.threads);
    BinEncoder enc;
    const std::vector<Affine> decoded =
        EncodeTransformSegment(enc, fitted, out.geometry, seg.frames, tp);
    std::copy(decoded.begin(), decoded.end(),
              out.transforms.begin() + static_cast<size_t>(seg.first - 1) * s.cluster_count);
    out.payloads.push_back(SegmentPayload(seg.index, enc.Finish()));
    if (context.progress.cancelled()) return Cancelled();
  }
  return out;
}

WeightsKey MakeWeightsKey(const EncoderOptions& o) {
  return {o.qw, o.improvements.renormalise, o.improvements.one_minus_w0};
}

StatusOr<WeightsStage> RunWeightsStage(const Animation& anim, const KeyFrameStage& key_frame,
                                       const SegmentationStage& segmentation,
                                       const TransformsStage& transforms, const WeightsKey& key,
                                       const StageContext& context) {
  context.progress.Report(0.0, "weights");
  // Keep a vertex's neighbour weights when the squared error they remove exceeds λ per bit,
  // λ = (ln 2 / 6) Δ_T² (high-rate slope of a uniform quantiser of step Δ_T).
  const WeightCodingParams wp{1.0 / std::ldexp(1.0, key.qw), key.renormalise, key.one_minus_w0,
                              std::numbers::ln2 / 6 * transforms.step * transforms.step};
  const std::span<const float> key_positions = key_frame.encoding.decoded_positions;
  const Segmentation& s = segmentation.segmentation;
  WeightsStage out;
  BinEncoder enc;
  out.weights = EncodeWeights(enc, anim, key_positions, s.cluster_of_vertex, segmentation.adjacency,
                              transforms.transforms, wp, context.threads);
  out.payload = enc.Finish();
  const int32_t coded_frames = anim.frame_count - 1;
  out.prediction.assign(static_cast<size_t>(coded_frames) * anim.vertex_count * 3, 0.0);
  PredictFrames(key_positions, out.weights, transforms.transforms, s.cluster_count, coded_frames,
                out.prediction, context.threads);
  return out;
}

ResidualsKey MakeResidualsKey(const EncoderOptions& o) {
  return {o.qr, o.residual_mode, o.dct_block};
}

StatusOr<ResidualsStage> RunResidualsStage(const Animation& anim, const KeyFrameStage& key_frame,
                                           const TransformsStage& transforms,
                                           const WeightsStage& weights, const ResidualsKey& key,
                                           const StageContext& context) {
  context.progress.Report(0.0, "residuals");
  ResidualsStage out;
  out.reconstruction.assign(weights.prediction.size(), 0.0f);
  const ResidualCodingParams rp{key_frame.bbox_diagonal / std::ldexp(1.0, key.qr), key.mode,
                                key.dct_block};
  const size_t frame_floats = static_cast<size_t>(anim.vertex_count) * 3;
  for (const FrameSegment& seg : FrameSegments(anim.frame_count, transforms.segment_frames)) {
    const size_t offset = static_cast<size_t>(seg.first - 1) * frame_floats;
    const size_t count = static_cast<size_t>(seg.frames) * frame_floats;
    const std::span<const double> prediction(weights.prediction.data() + offset, count);
    const std::span<float> reconstruction(out.reconstruction.data() + offset, count);
    if (key.qr == 0) {
      ReconstructWithoutResiduals(prediction, reconstruction);
    } else {
      BinEncoder enc;
      EncodeResiduals(enc, anim, seg.first, seg.frames, prediction, rp, reconstruction,
                      context.threads);
      out.payloads.push_back(SegmentPayload(seg.index, enc.Finish()));
    }
    if (context.progress.cancelled()) return Cancelled();
  }
  return out;
}

EncoderKeys MakeEncoderKeys(const EncoderOptions& o, int32_t frame_count) {
  return {MakeKeyFrameKey(o), MakeSegmentationKey(o), MakeTransformsKey(o, frame_count),
          MakeWeightsKey(o), MakeResidualsKey(o)};
}

namespace {

StreamHeader HeaderOf(const Animation& anim, const EncoderKeys& keys, const StageResults& stages) {
  StreamHeader h;
  h.vertex_count = anim.vertex_count;
  h.frame_count = anim.frame_count;
  h.triangle_count = static_cast<int32_t>(anim.triangles.size());
  h.cluster_count = stages.segmentation.segmentation.cluster_count;
  h.segment_frames = keys.transforms.segment_frames;
  h.frame_rate = anim.frame_rate;
  h.bbox_diagonal = stages.key_frame.bbox_diagonal;
  h.qt = static_cast<uint8_t>(keys.transforms.qt);
  h.qw = static_cast<uint8_t>(keys.weights.qw);
  h.qr = static_cast<uint8_t>(keys.residuals.qr);
  h.key_position_bits = static_cast<uint8_t>(keys.key_frame.position_bits);
  h.residual_mode = keys.residuals.mode;
  h.dct_block = keys.residuals.dct_block;
  h.residual_rounding = ResidualCodingParams{}.rounding;
  h.basis = keys.transforms.basis;
  h.cross_product_scale = keys.transforms.cross_product_scale;
  h.improvements.virtual_edges = keys.segmentation.virtual_edges;
  h.improvements.neighbour_inclusion = keys.segmentation.neighbour_inclusion;
  h.improvements.renormalise = keys.weights.renormalise;
  h.improvements.one_minus_w0 = keys.weights.one_minus_w0;
  h.improvements.cross_product = keys.transforms.cross_product;
  return h;
}

}  // namespace

StatusOr<ContainerStage> RunContainerStage(const Animation& anim, const EncoderKeys& keys,
                                           const StageResults& stages) {
  const StreamHeader header = HeaderOf(anim, keys, stages);
  std::vector<std::pair<uint32_t, std::vector<uint8_t>>> chunks;
  chunks.emplace_back(kTagKeyFrame, stages.key_frame.encoding.bytes);
  chunks.emplace_back(kTagPartition, stages.segmentation.partition_payload);
  chunks.emplace_back(kTagVirtualEdges, stages.segmentation.virtual_edges_payload);
  chunks.emplace_back(kTagWeights, stages.weights.payload);
  for (size_t s = 0; s < stages.transforms.payloads.size(); ++s) {
    chunks.emplace_back(kTagTransforms, stages.transforms.payloads[s]);
    if (keys.residuals.qr > 0) chunks.emplace_back(kTagResiduals, stages.residuals.payloads[s]);
  }
  ContainerStage out;
  out.bytes = WriteContainer(kFormatVersion, SerializeHeader(header), chunks);
  FAMC_ASSIGN_OR_RETURN(const ContainerView view, ParseContainer(out.bytes, kFormatVersion));
  const StreamInfo info = MakeStreamInfo(header, view, out.bytes.size());
  out.chunk_bytes = info.chunk_bytes;
  out.key_frame = info.key_frame;
  return out;
}

}  // namespace famc

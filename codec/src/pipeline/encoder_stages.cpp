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
#include "transforms/barycentres.h"
#include "transforms/trajectory_coder.h"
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
  return {o.key_position_bits, o.vertex_order == VertexOrder::kCodec,
          o.triangle_order == TriangleOrder::kKeep};
}

StatusOr<KeyFrameStage> RunKeyFrameStage(const Animation& anim, const KeyFrameKey& key,
                                         const StageContext& context) {
  context.progress.Report(0.0, "key frame");
  KeyFrameOptions options;
  options.position_bits = key.position_bits;
  options.codec_order = key.codec_order;
  options.keep_triangle_order = key.keep_triangle_order;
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
  out.adjacency = ClusterAdjacency(s.cluster_of_vertex, s.cluster_count, key_frame.Triangles(anim),
                                   s.virtual_edges);
  out.partition_payload = EncodePartition(s.cluster_of_vertex, s.cluster_count);
  out.virtual_edges_payload = EncodeVirtualEdges(s.virtual_edges);
  return out;
}

TransformsKey MakeTransformsKey(const EncoderOptions& o, int32_t frame_count) {
  const int32_t coded_frames = std::max(1, frame_count - 1);
  const int32_t segment_frames =
      o.segment_frames > 0 ? std::min(o.segment_frames, coded_frames) : coded_frames;
  TransformsKey key{o.qt, o.basis, o.improvements.cross_product, o.cross_product_scale,
                    segment_frames};
  key.barycentre_removal = o.barycentre_removal;
  key.transform_ld = o.transform_ld;
  if (o.transform_ld) {
    key.trajectory_block = o.dct_block;
    key.trajectory_neighbour_contexts = o.neighbour_contexts;
  }
  return key;
}

namespace {

// Barycentre removal (transforms/barycentres.h): codes the barycentres with step Δ_T / 4 and
// centres every frame on them, the key frame replaced by its decoded positions.
void RemoveBarycentres(const Animation& anim, std::span<const float> key_positions, double step,
                       TransformsStage& out) {
  const int32_t n = anim.vertex_count, frames = anim.frame_count;
  std::vector<double> g = FrameBarycentres(anim.positions, n, frames);
  const std::vector<double> g0 = FrameBarycentres(key_positions, n, 1);
  std::copy(g0.begin(), g0.end(), g.begin());
  out.barycentre_payload = EncodeBarycentres(g, step / 4, out.barycentres);
  std::vector<float> with_key(anim.positions);
  std::copy(key_positions.begin(), key_positions.end(), with_key.begin());
  out.centred.vertex_count = n;
  out.centred.frame_count = frames;
  out.centred.positions = CentredPositions(with_key, n, frames, out.barycentres);
}

}  // namespace

StatusOr<TransformsStage> RunTransformsStage(const Animation& anim, const KeyFrameStage& key_frame,
                                             const SegmentationStage& segmentation,
                                             const TransformsKey& key,
                                             const StageContext& context) {
  context.progress.Report(0.0, "transforms");
  const Segmentation& s = segmentation.segmentation;
  TransformsStage out;
  out.step = key_frame.bbox_diagonal / std::ldexp(1.0, key.qt);
  out.segment_frames = key.segment_frames;
  if (key.barycentre_removal)
    RemoveBarycentres(anim, key_frame.encoding.decoded_positions, out.step, out);
  const Animation& fit = FitAnimation(anim, out);
  const std::span<const float> fit_key = FitKeyFrame(key_frame, out);
  out.geometry = BuildClusterGeometry(fit_key, s.cluster_of_vertex, s.cluster_count, key.basis);
  out.transforms.assign(static_cast<size_t>(anim.frame_count - 1) * s.cluster_count, Affine{});
  TransformCodingParams tp{out.step, key.cross_product, key.cross_product_scale};
  TrajectoryTools trajectory_tools;
  if (key.transform_ld) {
    tp.block_frames = key.trajectory_block;
    tp.neighbour_contexts = key.trajectory_neighbour_contexts;
    trajectory_tools =
        BuildTrajectoryTools(s.cluster_count, segmentation.adjacency, key.cross_product);
  }
  for (const FrameSegment& seg : FrameSegments(anim.frame_count, key.segment_frames)) {
    const std::vector<Affine> fitted = FitClusterTransforms(
        fit, fit_key, out.geometry, seg.first, seg.first + seg.frames, context.threads);
    std::vector<Affine> decoded;
    std::vector<uint8_t> payload;
    if (key.transform_ld) {
      payload = EncodeTrajectorySegment(fitted, out.geometry, seg.frames, tp, trajectory_tools,
                                        decoded, &out.blocks);
    } else {
      BinEncoder enc;
      decoded = EncodeTransformSegment(enc, fitted, out.geometry, seg.frames, tp);
      payload = enc.Finish();
    }
    std::copy(decoded.begin(), decoded.end(),
              out.transforms.begin() + static_cast<size_t>(seg.first - 1) * s.cluster_count);
    out.payloads.push_back(SegmentPayload(seg.index, std::move(payload)));
    if (context.progress.cancelled()) return Cancelled();
  }
  return out;
}

const Animation& FitAnimation(const Animation& animation, const TransformsStage& transforms) {
  return transforms.barycentres.empty() ? animation : transforms.centred;
}

std::span<const float> FitKeyFrame(const KeyFrameStage& key_frame,
                                   const TransformsStage& transforms) {
  return transforms.barycentres.empty()
             ? std::span<const float>(key_frame.encoding.decoded_positions)
             : transforms.centred.frame(0);
}

WeightsKey MakeWeightsKey(const EncoderOptions& o) {
  return {o.qw, o.improvements.renormalise, o.improvements.one_minus_w0};
}

StatusOr<WeightsStage> RunWeightsStage(const Animation& anim, const KeyFrameStage& key_frame,
                                       const SegmentationStage& segmentation,
                                       const TransformsStage& transforms, const WeightsKey& key,
                                       bool keep_prediction, const StageContext& context) {
  context.progress.Report(0.0, "weights");
  // Keep a vertex's neighbour weights when the squared error they remove exceeds λ per bit,
  // λ = (ln 2 / 6) Δ_T² (high-rate slope of a uniform quantiser of step Δ_T).
  const WeightCodingParams wp{1.0 / std::ldexp(1.0, key.qw), key.renormalise, key.one_minus_w0,
                              std::numbers::ln2 / 6 * transforms.step * transforms.step};
  const Animation& fit = FitAnimation(anim, transforms);
  const std::span<const float> fit_key = FitKeyFrame(key_frame, transforms);
  const Segmentation& s = segmentation.segmentation;
  WeightsStage out;
  BinEncoder enc;
  out.weights = EncodeWeights(enc, fit, fit_key, s.cluster_of_vertex, segmentation.adjacency,
                              transforms.transforms, wp, context.threads);
  out.payload = enc.Finish();
  out.predictor = SkinningPredictor(fit_key, out.weights, s.cluster_count);
  // out.prediction is still empty, so PredictionOf computes every frame into it (its scratch).
  if (keep_prediction)
    PredictionOf(transforms, out, 1, anim.frame_count - 1, context.threads, out.prediction);
  return out;
}

std::span<const double> PredictionOf(const TransformsStage& transforms, const WeightsStage& weights,
                                     int32_t first, int32_t frames, int threads,
                                     std::vector<double>& scratch) {
  const int32_t n = weights.predictor.vertex_count();
  const size_t frame_floats = static_cast<size_t>(n) * 3;
  const size_t count = static_cast<size_t>(frames) * frame_floats;
  if (!weights.prediction.empty())
    return std::span<const double>(weights.prediction).subspan((first - 1) * frame_floats, count);
  const size_t k = static_cast<size_t>(weights.predictor.cluster_count());
  scratch.resize(count);
  weights.predictor.Predict(
      std::span<const Affine>(transforms.transforms).subspan((first - 1) * k, frames * k), frames,
      scratch, threads);
  if (!transforms.barycentres.empty())
    AddBarycentres(scratch, n, first, frames, transforms.barycentres);
  return scratch;
}

uint16_t StreamFormatFor(const EncoderOptions& o) {
  const bool format1_mode =
      o.residual_mode == ResidualMode::kDct || o.residual_mode == ResidualMode::kTemporal;
  const bool quarters = o.qr > 0 && o.qr_quarters != 0;
  return format1_mode && !o.transform_ld && !o.barycentre_removal && !quarters ? 1 : 2;
}

ResidualsKey MakeResidualsKey(const EncoderOptions& o) {
  ResidualsKey key{o.qr,        o.residual_mode, o.dct_block,
                   o.ld_layers, o.ld_weights,    o.neighbour_contexts};
  key.qr_quarters = o.qr > 0 ? o.qr_quarters : 0;
  key.format_version = StreamFormatFor(o);
  if (key.format_version == 1) {  // the format-2 fields do not change a format-1 stream
    const ResidualsKey format1{};
    key.ld_layers = format1.ld_layers;
    key.ld_weights = format1.ld_weights;
    key.neighbour_contexts = format1.neighbour_contexts;
  }
  return key;
}

bool ResidualsNeedTools(const ResidualsKey& key) { return key.qr > 0 && ModeNeedsTools(key.mode); }

ResidualToolsKey MakeResidualToolsKey(const ResidualsKey& key) {
  return {key.ld_layers, key.ld_weights};
}

ResidualTools RunResidualToolsStage(const Animation& anim, const KeyFrameStage& key_frame,
                                    const ResidualToolsKey& key) {
  return BuildResidualTools(anim.vertex_count, key_frame.Triangles(anim),
                            key_frame.encoding.decoded_positions, key.ld_layers, key.ld_weights);
}

namespace {

// Frames predicted at a time when the residual stage has no residuals to code.
constexpr int32_t kPredictionBlockFrames = 16;

// Format 1: one segment block by block (ResidualBlockFrames frames each), predicting each block
// just before it is coded so that a weights stage without stored prediction needs one block.
std::vector<uint8_t> EncodeFormat1Segment(const Animation& anim, const TransformsStage& transforms,
                                          const WeightsStage& weights, const FrameSegment& seg,
                                          const ResidualCodingParams& params,
                                          std::span<float> reconstruction, int threads) {
  ResidualEncoder coder(anim.vertex_count, params);
  BinEncoder enc;
  std::vector<double> scratch;
  const size_t frame_floats = static_cast<size_t>(anim.vertex_count) * 3;
  const int32_t block = ResidualBlockFrames(params);
  for (int32_t b0 = 0; b0 < seg.frames; b0 += block) {
    const int32_t n = std::min(block, seg.frames - b0);
    const auto prediction = PredictionOf(transforms, weights, seg.first + b0, n, threads, scratch);
    coder.EncodeBlock(enc, anim, seg.first + b0, n, prediction,
                      reconstruction.subspan(b0 * frame_floats, n * frame_floats), threads);
  }
  return enc.Finish();
}

}  // namespace

StatusOr<ResidualsStage> RunResidualsStage(const Animation& anim, const KeyFrameStage& key_frame,
                                           const TransformsStage& transforms,
                                           const WeightsStage& weights, const ResidualsKey& key,
                                           const ResidualTools* tools,
                                           const StageContext& context) {
  context.progress.Report(0.0, "residuals");
  if (ResidualsNeedTools(key) && !tools)
    return InternalError("residuals: the LD modes need the residual tools");
  ResidualsStage out;
  const size_t frame_floats = static_cast<size_t>(anim.vertex_count) * 3;
  out.reconstruction.assign(static_cast<size_t>(anim.frame_count) * frame_floats, 0.0f);
  const std::vector<float>& key_positions = key_frame.encoding.decoded_positions;
  std::copy(key_positions.begin(), key_positions.end(), out.reconstruction.begin());
  ResidualSegmentParams rp;
  rp.step = ResidualStep(key_frame.bbox_diagonal, key.qr, key.qr_quarters);
  rp.block_frames = key.dct_block;
  rp.mode = key.mode;
  rp.neighbour_contexts = key.neighbour_contexts;
  std::vector<double> target, decoded, scratch;
  for (const FrameSegment& seg : FrameSegments(anim.frame_count, transforms.segment_frames)) {
    const size_t count = static_cast<size_t>(seg.frames) * frame_floats;
    const std::span<float> reconstruction(
        out.reconstruction.data() + static_cast<size_t>(seg.first) * frame_floats, count);
    if (key.qr > 0 && key.format_version == 1) {
      const ResidualCodingParams params{rp.step, key.mode, key.dct_block};
      out.payloads.push_back(
          SegmentPayload(seg.index, EncodeFormat1Segment(anim, transforms, weights, seg, params,
                                                         reconstruction, context.threads)));
      out.blocks[static_cast<int>(key.mode)] += (seg.frames + key.dct_block - 1) / key.dct_block;
    } else if (key.qr == 0) {
      for (int32_t b0 = 0; b0 < seg.frames; b0 += kPredictionBlockFrames) {
        const int32_t n = std::min(kPredictionBlockFrames, seg.frames - b0);
        ReconstructWithoutResiduals(
            PredictionOf(transforms, weights, seg.first + b0, n, context.threads, scratch),
            reconstruction.subspan(b0 * frame_floats, n * frame_floats));
      }
    } else {
      const auto prediction =
          PredictionOf(transforms, weights, seg.first, seg.frames, context.threads, scratch);
      target.resize(count);
      const float* original = anim.positions.data() + static_cast<size_t>(seg.first) * frame_floats;
      for (size_t i = 0; i < count; ++i) target[i] = original[i] - prediction[i];
      decoded.resize(count);
      out.payloads.push_back(SegmentPayload(
          seg.index,
          EncodeResidualSegment(anim.vertex_count, seg.frames, target, prediction, rp,
                                ResidualsNeedTools(key) ? tools : nullptr, decoded, &out.blocks)));
      ReconstructWithResiduals(prediction, decoded, reconstruction);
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
  h.qr_quarters = static_cast<uint8_t>(keys.residuals.qr_quarters);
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
  h.ld_layers = keys.residuals.ld_layers;
  h.ld_weights = keys.residuals.ld_weights;
  h.transform_ld = keys.transforms.transform_ld;
  h.barycentre_removal = keys.transforms.barycentre_removal;
  h.neighbour_contexts = keys.residuals.neighbour_contexts;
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
  if (keys.transforms.barycentre_removal)
    chunks.emplace_back(kTagBarycentres, stages.transforms.barycentre_payload);
  chunks.emplace_back(kTagWeights, stages.weights.payload);
  for (size_t s = 0; s < stages.transforms.payloads.size(); ++s) {
    chunks.emplace_back(kTagTransforms, stages.transforms.payloads[s]);
    if (keys.residuals.qr > 0) chunks.emplace_back(kTagResiduals, stages.residuals.payloads[s]);
  }
  ContainerStage out;
  const uint16_t version = keys.residuals.format_version;
  out.bytes = WriteContainer(version, SerializeHeader(header, version), chunks);
  FAMC_ASSIGN_OR_RETURN(const ContainerView view, ParseContainer(out.bytes, kFormatVersion));
  const StreamInfo info = MakeStreamInfo(header, view, out.bytes.size());
  out.chunk_bytes = info.chunk_bytes;
  out.key_frame = info.key_frame;
  return out;
}

}  // namespace famc

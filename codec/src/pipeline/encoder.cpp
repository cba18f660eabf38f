#include "famc/encoder.h"

#include <chrono>
#include <cmath>
#include <numbers>
#include <optional>
#include <tuple>

#include "bitstream/byte_io.h"
#include "entropy/cabac.h"
#include "partition/cluster_graph.h"
#include "transforms/barycentres.h"
#include "transforms/cluster_transforms.h"
#include "transforms/trajectory_coder.h"
#include "bitstream/container.h"
#include "keyframe/keyframe_codec.h"
#include "partition/partition_coder.h"
#include "residuals/residual_coder.h"
#include "residuals/residual_segment.h"
#include "partition/segmentation.h"
#include "weights/skinning_prediction.h"
#include "weights/skinning_weights.h"
#include "bitstream/stream_format.h"

namespace famc {

namespace {

// Per-stage cache keys: every option a stage reads (upstream stages are tracked by generation).
using KeyStageKey = std::tuple<int>;
using SegStageKey = std::tuple<double, int32_t, bool, bool, uint64_t>;
using TransformStageKey = std::tuple<int, int, bool, int, int32_t, bool, int32_t, bool, bool>;
using WeightStageKey = std::tuple<int, bool, bool>;
using ResidualStageKey = std::tuple<int, int, int32_t, int32_t, int, bool>;
using ToolsKey = std::tuple<int32_t, int>;

std::vector<uint8_t> SegmentPayload(int32_t segment, std::vector<uint8_t> coded) {
  ByteWriter w;
  w.PutVarint(static_cast<uint64_t>(segment));
  w.PutBytes(coded);
  return w.Take();
}

}  // namespace

struct Encoder::Cache {
  std::shared_ptr<const Animation> animation;
  bool validated = false;
  StageRuns runs;

  std::optional<KeyStageKey> key_key;
  KeyFrameEncoding key;
  double bbox_diagonal = 1;

  std::optional<SegStageKey> seg_key;
  Segmentation segmentation;
  std::vector<std::vector<int32_t>> adjacency;
  std::vector<uint8_t> partition_payload, edges_payload;

  std::optional<TransformStageKey> transform_key;
  ClusterGeometry geometry;
  std::vector<Affine> transforms;  // decoded, frames 1..F-1: [(f-1)*K + c]
  std::vector<std::vector<uint8_t>> transform_payloads;
  ResidualBlockCounts transform_blocks{};
  // Barycentre removal: decoded barycentres (F x 3), their chunk, and the frames centred on them
  // (frame 0 = the decoded key frame centred), which the transforms and weights are fitted to.
  std::vector<double> barycentres;
  std::vector<uint8_t> barycentre_payload;
  Animation centred;

  std::optional<WeightStageKey> weight_key;
  VertexWeights weights;
  std::vector<uint8_t> weight_payload;
  std::vector<double> prediction;  // frames 1..F-1

  std::optional<ToolsKey> tools_key;  // reset with the key frame
  ResidualTools tools;
  std::optional<ResidualStageKey> residual_key;
  ResidualBlockCounts residual_blocks{};
  std::vector<std::vector<uint8_t>> residual_payloads;
  std::vector<float> reconstruction;  // frames 1..F-1
};

Encoder::Encoder(std::shared_ptr<const Animation> animation) : cache_(std::make_unique<Cache>()) {
  cache_->animation = std::move(animation);
}
Encoder::~Encoder() = default;
const StageRuns& Encoder::last_runs() const { return cache_->runs; }
const Animation& Encoder::animation() const { return *cache_->animation; }

StatusOr<EncodeResult> Encoder::Encode(const EncoderOptions& o, const ProgressContext& progress) {
  const auto start = std::chrono::steady_clock::now();
  FAMC_RETURN_IF_ERROR(o.Validate());
  Cache& c = *cache_;
  const Animation& anim = *c.animation;
  if (anim.vertex_count < 1 || anim.frame_count < 1)
    return InvalidArgumentError("cannot encode an empty animation");
  if (!c.validated) {
    FAMC_RETURN_IF_ERROR(anim.Validate());
    c.validated = true;
  }
  const int32_t n_vertices = anim.vertex_count, n_frames = anim.frame_count;
  c.runs = {};
  auto cancelled = [&] { return progress.cancelled(); };
  auto sub_progress = [&](double lo, double hi) {
    ProgressContext p;
    p.cancel = progress.cancel;
    if (progress.progress)
      p.progress = [&, lo, hi](double f, std::string_view stage) {
        progress.Report(lo + (hi - lo) * f, stage);
      };
    return p;
  };

  // 1. Key frame (Draco).
  const KeyStageKey key_key{o.key_position_bits};
  if (c.key_key != key_key) {
    progress.Report(0.0, "key frame");
    KeyFrameOptions ko;
    ko.position_bits = o.key_position_bits;
    FAMC_ASSIGN_OR_RETURN(c.key, EncodeKeyFrame(n_vertices, anim.triangles, anim.frame(0), ko));
    Animation key_only;
    key_only.vertex_count = n_vertices;
    key_only.frame_count = 1;
    key_only.positions = c.key.decoded_positions;
    c.bbox_diagonal = BoundingBoxDiagonal(key_only);
    if (!(c.bbox_diagonal > 0)) c.bbox_diagonal = 1;
    c.key_key = key_key;
    c.seg_key.reset();
    c.tools_key.reset();
    c.runs.key_frame = true;
  }
  if (cancelled()) return CancelledError("encoding cancelled");

  // 2. Segmentation (improvements 3.1, 3.2).
  const SegStageKey seg_key{o.threshold, o.target_clusters, o.improvements.closest_virtual_edges,
                            o.improvements.neighbour_inclusion, o.seed};
  if (c.seg_key != seg_key) {
    SegmentationOptions so;
    so.threshold = o.threshold;
    so.target_clusters = o.target_clusters;
    so.virtual_edges = o.improvements.closest_virtual_edges ? VirtualEdgeMode::kClosestAveragePair
                                                            : VirtualEdgeMode::kRandomPair;
    so.neighbour_inclusion = o.improvements.neighbour_inclusion;
    so.seed = o.seed;
    so.threads = o.threads;
    FAMC_ASSIGN_OR_RETURN(c.segmentation, SegmentAnimation(anim, c.key.decoded_positions, so,
                                                           sub_progress(0.05, 0.6)));
    RenumberByFirstAppearance(c.segmentation.cluster_of_vertex);
    c.adjacency = ClusterAdjacency(c.segmentation.cluster_of_vertex, c.segmentation.cluster_count,
                                   anim.triangles, c.segmentation.virtual_edges);
    c.partition_payload =
        EncodePartition(c.segmentation.cluster_of_vertex, c.segmentation.cluster_count);
    c.edges_payload = EncodeVirtualEdges(c.segmentation.virtual_edges);
    c.seg_key = seg_key;
    c.transform_key.reset();
    c.runs.segmentation = true;
  }
  if (cancelled()) return CancelledError("encoding cancelled");
  const int32_t k_count = c.segmentation.cluster_count;
  const std::span<const float> key = c.key.decoded_positions;

  // 3. Transforms: fit, then code segment by segment (closed loop).
  const int32_t coded_frames = n_frames - 1;
  const int32_t segment_frames = o.segment_frames > 0
                                     ? std::min(o.segment_frames, std::max(1, coded_frames))
                                     : std::max(1, coded_frames);
  const TransformStageKey transform_key{o.qt,
                                        static_cast<int>(o.basis),
                                        o.improvements.cross_product,
                                        static_cast<int>(o.cross_product_scale),
                                        segment_frames,
                                        o.transform_ld,
                                        o.dct_block,
                                        o.barycentre_removal,
                                        o.neighbour_contexts};
  if (c.transform_key != transform_key) {
    progress.Report(0.6, "transforms");
    c.barycentres.clear();
    c.barycentre_payload.clear();
    c.centred = Animation{};
    if (o.barycentre_removal) {
      std::vector<double> g = FrameBarycentres(anim.positions, n_vertices, n_frames);
      const std::vector<double> g0 = FrameBarycentres(key, n_vertices, 1);
      std::copy(g0.begin(), g0.end(), g.begin());
      c.barycentre_payload = EncodeBarycentres(g, c.bbox_diagonal / std::ldexp(1.0, o.qt) / 4,
                                               c.barycentres);
      std::vector<float> with_key(anim.positions);
      std::copy(key.begin(), key.end(), with_key.begin());
      c.centred.vertex_count = n_vertices;
      c.centred.frame_count = n_frames;
      c.centred.positions = CentredPositions(with_key, n_vertices, n_frames, c.barycentres);
    }
  }
  const Animation& fit_animation = o.barycentre_removal ? c.centred : anim;
  const std::span<const float> fit_key =
      o.barycentre_removal ? c.centred.frame(0) : std::span<const float>(key);
  if (c.transform_key != transform_key) {
    c.geometry = BuildClusterGeometry(fit_key, c.segmentation.cluster_of_vertex, k_count, o.basis);
    c.transforms.assign(static_cast<size_t>(std::max(0, coded_frames)) * k_count, Affine{});
    c.transform_payloads.clear();
    c.transform_blocks = {};
    TransformCodingParams tp{c.bbox_diagonal / std::ldexp(1.0, o.qt),
                             o.improvements.cross_product, o.cross_product_scale};
    tp.block_frames = o.dct_block;
    tp.neighbour_contexts = o.neighbour_contexts;
    TrajectoryTools trajectory_tools;
    if (o.transform_ld)
      trajectory_tools =
          BuildTrajectoryTools(k_count, c.adjacency, o.improvements.cross_product);
    for (int32_t first = 1, s = 0; first < n_frames; first += segment_frames, ++s) {
      const int32_t frames = std::min(segment_frames, n_frames - first);
      const std::vector<Affine> fitted =
          FitClusterTransforms(fit_animation, fit_key, c.geometry, first, first + frames,
                               o.threads);
      std::vector<Affine> decoded;
      std::vector<uint8_t> payload;
      if (o.transform_ld) {
        payload = EncodeTrajectorySegment(fitted, c.geometry, frames, tp, trajectory_tools,
                                          decoded, &c.transform_blocks);
      } else {
        BinEncoder enc;
        decoded = EncodeTransformSegment(enc, fitted, c.geometry, frames, tp);
        payload = enc.Finish();
      }
      std::copy(decoded.begin(), decoded.end(),
                c.transforms.begin() + static_cast<size_t>(first - 1) * k_count);
      c.transform_payloads.push_back(SegmentPayload(s, std::move(payload)));
      if (cancelled()) return CancelledError("encoding cancelled");
    }
    c.transform_key = transform_key;
    c.weight_key.reset();
    c.runs.transforms = true;
  }

  // 4. Weights (improvements 3.3, 3.4) on the decoded transforms; then the skinning prediction.
  const WeightStageKey weight_key{o.qw, o.improvements.sum_to_one_weights,
                                  o.improvements.one_minus_w0};
  if (c.weight_key != weight_key) {
    progress.Report(0.7, "weights");
    // Keep a vertex's neighbour weights when the squared error they remove exceeds λ per bit,
    // λ = (ln 2 / 6) Δ_T² (high-rate slope of a uniform quantiser of step Δ_T).
    const double step_t = c.bbox_diagonal / std::ldexp(1.0, o.qt);
    const WeightCodingParams wp{1.0 / std::ldexp(1.0, o.qw), o.improvements.sum_to_one_weights,
                                o.improvements.one_minus_w0,
                                std::numbers::ln2 / 6 * step_t * step_t};
    BinEncoder enc;
    c.weights = EncodeWeights(enc, fit_animation, fit_key, c.segmentation.cluster_of_vertex,
                              c.adjacency, c.transforms, wp, o.threads);
    c.weight_payload = enc.Finish();
    c.prediction.assign(static_cast<size_t>(std::max(0, coded_frames)) * n_vertices * 3, 0.0);
    PredictFrames(fit_key, c.weights, c.transforms, k_count, std::max(0, coded_frames),
                  c.prediction, o.threads);
    if (o.barycentre_removal)
      AddBarycentres(c.prediction, n_vertices, 1, std::max(0, coded_frames), c.barycentres);
    c.weight_key = weight_key;
    c.residual_key.reset();
    c.runs.weights = true;
  }
  if (cancelled()) return CancelledError("encoding cancelled");

  // 5. Residuals, segment by segment.
  const ResidualStageKey residual_key{o.qr,        static_cast<int>(o.residual_mode),
                                      o.dct_block, o.ld_layers,
                                      static_cast<int>(o.ld_weights), o.neighbour_contexts};
  if (c.residual_key != residual_key) {
    progress.Report(0.8, "residuals");
    const ToolsKey tools_key{o.ld_layers, static_cast<int>(o.ld_weights)};
    if (o.qr > 0 && ModeNeedsTools(o.residual_mode) && c.tools_key != tools_key) {
      c.tools = BuildResidualTools(n_vertices, anim.triangles, key, o.ld_layers, o.ld_weights);
      c.tools_key = tools_key;
    }
    c.reconstruction.assign(c.prediction.size(), 0.0f);
    c.residual_payloads.clear();
    c.residual_blocks = {};
    ResidualSegmentParams rp;
    rp.step = c.bbox_diagonal / std::ldexp(1.0, o.qr);
    rp.block_frames = o.dct_block;
    rp.mode = o.residual_mode;
    rp.neighbour_contexts = o.neighbour_contexts;
    std::vector<double> target, decoded;
    for (int32_t first = 1, s = 0; first < n_frames; first += segment_frames, ++s) {
      const int32_t frames = std::min(segment_frames, n_frames - first);
      const size_t offset = static_cast<size_t>(first - 1) * n_vertices * 3;
      const size_t count = static_cast<size_t>(frames) * n_vertices * 3;
      std::span<const double> pred(c.prediction.data() + offset, count);
      std::span<float> recon(c.reconstruction.data() + offset, count);
      if (o.qr == 0) {
        ReconstructWithoutResiduals(pred, recon);
      } else {
        target.resize(count);
        const float* original = anim.positions.data() + static_cast<size_t>(first) * n_vertices * 3;
        for (size_t i = 0; i < count; ++i) target[i] = original[i] - pred[i];
        decoded.resize(count);
        c.residual_payloads.push_back(SegmentPayload(
            s, EncodeResidualSegment(n_vertices, frames, target, pred, rp,
                                     ModeNeedsTools(o.residual_mode) ? &c.tools : nullptr,
                                     decoded, &c.residual_blocks)));
        ReconstructWithResiduals(pred, decoded, recon);
      }
      if (cancelled()) return CancelledError("encoding cancelled");
    }
    c.residual_key = residual_key;
    c.runs.residuals = true;
  }

  // 6. Container.
  StreamHeader h;
  h.vertex_count = n_vertices;
  h.frame_count = n_frames;
  h.triangle_count = static_cast<int32_t>(anim.triangles.size());
  h.cluster_count = k_count;
  h.segment_frames = segment_frames;
  h.frame_rate = anim.frame_rate;
  h.bbox_diagonal = c.bbox_diagonal;
  h.qt = static_cast<uint8_t>(o.qt);
  h.qw = static_cast<uint8_t>(o.qw);
  h.qr = static_cast<uint8_t>(o.qr);
  h.key_position_bits = static_cast<uint8_t>(o.key_position_bits);
  h.residual_mode = o.residual_mode;
  h.dct_block = o.dct_block;
  h.residual_rounding = ResidualCodingParams{}.rounding;
  h.basis = o.basis;
  h.cross_product_scale = o.cross_product_scale;
  h.improvements = o.improvements;
  h.ld_layers = o.ld_layers;
  h.ld_weights = o.ld_weights;
  h.transform_ld = o.transform_ld;
  h.barycentre_removal = o.barycentre_removal;
  h.neighbour_contexts = o.neighbour_contexts;
  std::vector<std::pair<uint32_t, std::vector<uint8_t>>> chunks;
  chunks.emplace_back(kTagKeyFrame, c.key.bytes);
  chunks.emplace_back(kTagPartition, c.partition_payload);
  chunks.emplace_back(kTagVirtualEdges, c.edges_payload);
  if (o.barycentre_removal) chunks.emplace_back(kTagBarycentres, c.barycentre_payload);
  chunks.emplace_back(kTagWeights, c.weight_payload);
  for (size_t s = 0; s < c.transform_payloads.size(); ++s) {
    chunks.emplace_back(kTagTransforms, c.transform_payloads[s]);
    if (o.qr > 0) chunks.emplace_back(kTagResiduals, c.residual_payloads[s]);
  }
  EncodeResult result;
  result.bytes = WriteContainer(kFormatVersion, SerializeHeader(h, kFormatVersion), chunks);
  FAMC_ASSIGN_OR_RETURN(const ContainerView view, ParseContainer(result.bytes, kFormatVersion));
  const StreamInfo info = MakeStreamInfo(h, view, result.bytes.size());

  result.reconstruction.vertex_count = n_vertices;
  result.reconstruction.frame_count = n_frames;
  result.reconstruction.frame_rate = anim.frame_rate;
  result.reconstruction.triangles = anim.triangles;
  result.reconstruction.name = anim.name;
  result.reconstruction.positions.reserve(static_cast<size_t>(n_frames) * n_vertices * 3);
  result.reconstruction.positions.assign(key.begin(), key.end());
  result.reconstruction.positions.insert(result.reconstruction.positions.end(),
                                         c.reconstruction.begin(), c.reconstruction.end());

  EncodeStats& st = result.stats;
  st.bytes = result.bytes.size();
  st.chunk_bytes = info.chunk_bytes;
  const double vf = static_cast<double>(n_vertices) * n_frames;
  st.bpfv = 8.0 * st.bytes / vf;
  st.bpfv_no_key = 8.0 * (st.bytes - st.chunk_bytes.key_frame) / vf;
  st.clusters = k_count;
  st.residual_blocks = c.residual_blocks;
  st.transform_blocks = c.transform_blocks;
  st.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  progress.Report(1.0, "done");
  return result;
}

StatusOr<EncodeResult> EncodeAnimation(const Animation& animation, const EncoderOptions& options,
                                       const ProgressContext& progress) {
  Encoder encoder(std::make_shared<const Animation>(animation));
  return encoder.Encode(options, progress);
}

}  // namespace famc

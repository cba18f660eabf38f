#include "famc/decoder.h"

#include <algorithm>
#include <memory>
#include <optional>
#include <string>

#include "bitstream/byte_io.h"
#include "bitstream/container.h"
#include "bitstream/stream_format.h"
#include "core/out_of_memory.h"
#include "core/thread_pool.h"
#include "entropy/cabac.h"
#include "keyframe/keyframe_codec.h"
#include "partition/cluster_graph.h"
#include "partition/partition_coder.h"
#include "pipeline/decoder_segments.h"
#include "pipeline/segment_decoder.h"
#include "residuals/residual_coder.h"
#include "residuals/residual_segment.h"
#include "transforms/barycentres.h"
#include "transforms/cluster_transforms.h"
#include "transforms/trajectory_coder.h"
#include "weights/skinning_prediction.h"
#include "weights/skinning_weights.h"

namespace famc {

namespace {

struct Parsed {
  ContainerView container;
  StreamHeader header;
};

StatusOr<Parsed> ParseStream(std::span<const uint8_t> bytes, const Limits& limits) {
  Parsed p;
  FAMC_ASSIGN_OR_RETURN(p.container, ParseContainer(bytes, kFormatVersion));
  FAMC_ASSIGN_OR_RETURN(p.header, ParseHeader(p.container.header, p.container.version, limits));
  // The output must stay within a fixed multiple of the input (a corrupt frame or vertex count
  // must not allocate gigabytes from a few hundred bytes).
  const int64_t positions = int64_t{p.header.frame_count} * p.header.vertex_count * 3;
  if (positions > limits.max_positions_per_byte * static_cast<int64_t>(bytes.size()))
    return LimitExceededError(
        "FAMC header",
        std::to_string(p.header.frame_count) + " frames x " +
            std::to_string(p.header.vertex_count) + " vertices x 3 = " + std::to_string(positions) +
            " coordinates from a " + std::to_string(bytes.size()) + "-byte stream (per byte)",
        limits.max_positions_per_byte, "max_positions_per_byte");
  return p;
}

StatusOr<std::span<const uint8_t>> RequireChunk(const ContainerView& c, uint32_t tag) {
  const ChunkView* chunk = FindChunk(c, tag);
  if (!chunk) return CorruptDataError("missing chunk " + FourCCName(tag));
  return chunk->payload;
}

}  // namespace

StatusOr<StreamInfo> ProbeStream(std::span<const uint8_t> bytes, const Limits& limits) {
  return ReturnOutOfMemoryAsError("probing the stream", [&]() -> StatusOr<StreamInfo> {
    FAMC_ASSIGN_OR_RETURN(const Parsed p, ParseStream(bytes, limits));
    return MakeStreamInfo(p.header, p.container, bytes.size());
  });
}

namespace {

// Everything but the frames: header, connectivity, key frame, partition, weights.
struct DecodeSetup {
  Parsed parsed;
  DecodedAnimation out;
  std::vector<float> key_frame;
  ClusterGeometry geometry;
  SkinningPredictor predictor;
  // Format 2: the LD tools (an LD-ordered residual mode) and the trajectory tools (transform_ld);
  // the decoded barycentres are out.barycentres.
  std::optional<ResidualTools> residual_tools;
  std::optional<TrajectoryTools> trajectory_tools;
};

StatusOr<std::unique_ptr<DecodeSetup>> Prepare(std::span<const uint8_t> bytes,
                                               const DecoderOptions& options) {
  auto setup = std::make_unique<DecodeSetup>();
  FAMC_ASSIGN_OR_RETURN(setup->parsed, ParseStream(bytes, options.limits));
  const Parsed& p = setup->parsed;
  const StreamHeader& h = p.header;
  const int32_t n_vertices = h.vertex_count;
  DecodedAnimation& out = setup->out;
  out.info = MakeStreamInfo(h, p.container, bytes.size());

  FAMC_ASSIGN_OR_RETURN(const auto key_bytes, RequireChunk(p.container, kTagKeyFrame));
  // The key frame's counts must be the header's before Draco parses (and allocates for) them.
  FAMC_ASSIGN_OR_RETURN(const KeyFrameCounts key_counts, PeekKeyFrameCounts(key_bytes));
  if (key_counts.vertex_count != static_cast<uint64_t>(n_vertices) ||
      key_counts.triangle_count != static_cast<uint64_t>(h.triangle_count))
    return CorruptDataError("chunk KEYF declares " + std::to_string(key_counts.vertex_count) +
                            " vertices and " + std::to_string(key_counts.triangle_count) +
                            " triangles; header says " + std::to_string(n_vertices) + " and " +
                            std::to_string(h.triangle_count));
  FAMC_ASSIGN_OR_RETURN(DecodedKeyFrame key, DecodeKeyFrame(key_bytes, options.limits));
  if (key.vertex_count != n_vertices ||
      static_cast<int64_t>(key.triangles.size()) != h.triangle_count)
    return CorruptDataError("key frame has " + std::to_string(key.vertex_count) + " vertices and " +
                            std::to_string(key.triangles.size()) + " triangles; header says " +
                            std::to_string(n_vertices) + " and " +
                            std::to_string(h.triangle_count));
  FAMC_ASSIGN_OR_RETURN(const auto part_bytes, RequireChunk(p.container, kTagPartition));
  FAMC_ASSIGN_OR_RETURN(out.partition, DecodePartition(part_bytes, n_vertices, h.cluster_count));
  FAMC_ASSIGN_OR_RETURN(const auto edge_bytes, RequireChunk(p.container, kTagVirtualEdges));
  FAMC_ASSIGN_OR_RETURN(out.virtual_edges, DecodeVirtualEdges(edge_bytes, n_vertices));
  out.cluster_adjacency =
      ClusterAdjacency(out.partition, h.cluster_count, key.triangles, out.virtual_edges);
  // Barycentre removal: the transforms and weights work on the key frame centred on ĝ_0.
  std::vector<float> centred_key;
  if (h.barycentre_removal) {
    FAMC_ASSIGN_OR_RETURN(const auto cent_bytes, RequireChunk(p.container, kTagBarycentres));
    const std::vector<double> g0 = FrameBarycentres(key.positions, n_vertices, 1);
    if (!DecodeBarycentres(cent_bytes, g0.data(), h.frame_count, h.transform_step() / 4,
                           out.barycentres))
      return CorruptDataError("chunk CENT: entropy-coded barycentres are corrupt");
    centred_key = CentredPositions(key.positions, n_vertices, 1, out.barycentres);
  }
  const std::span<const float> fit_key =
      h.barycentre_removal ? std::span<const float>(centred_key) : key.positions;
  setup->geometry = BuildClusterGeometry(fit_key, out.partition, h.cluster_count, h.basis);

  FAMC_ASSIGN_OR_RETURN(const auto weight_bytes, RequireChunk(p.container, kTagWeights));
  {
    BinDecoder dec(weight_bytes);
    WeightCodingParams wp{h.weight_step(), h.improvements.renormalise, h.improvements.one_minus_w0,
                          0};
    FAMC_ASSIGN_OR_RETURN(
        out.weights,
        DecodeWeights(dec, out.partition, out.cluster_adjacency, wp,
                      PerByteAllowance(weight_bytes.size(), options.limits.max_weights_per_byte)));
  }
  setup->predictor = SkinningPredictor(fit_key, out.weights, h.cluster_count);
  if (h.transform_ld)
    setup->trajectory_tools =
        BuildTrajectoryTools(h.cluster_count, out.cluster_adjacency, h.improvements.cross_product);
  if (p.container.version >= 2 && h.qr > 0 && ModeNeedsTools(h.residual_mode))
    setup->residual_tools =
        BuildResidualTools(n_vertices, key.triangles, key.positions, h.ld_layers, h.ld_weights);

  Animation& anim = out.animation;
  anim.vertex_count = n_vertices;
  anim.frame_count = h.frame_count;
  anim.frame_rate = h.frame_rate;
  anim.triangles = std::move(key.triangles);
  setup->key_frame = std::move(key.positions);
  return setup;
}

// Decodes every segment: into `positions` (all frames) when `sink` is empty, else block by block
// into a scratch buffer handed to `sink`. Segments run in parallel when decoding to memory
// without an observer.
Status DecodeSegments(DecodeSetup& setup, const DecoderOptions& options,
                      const SegmentObserver& observer, const FrameSink& sink) {
  const StreamHeader& h = setup.parsed.header;
  const SegmentDecodeModel model{h,
                                 setup.parsed.container,
                                 setup.geometry,
                                 setup.predictor,
                                 options.limits.max_transforms_per_byte,
                                 setup.residual_tools ? &*setup.residual_tools : nullptr,
                                 setup.trajectory_tools ? &*setup.trajectory_tools : nullptr,
                                 setup.out.barycentres};
  const int32_t segments = h.segment_count();
  const size_t frame_size = static_cast<size_t>(h.vertex_count) * 3;
  std::vector<float>& positions = setup.out.animation.positions;
  std::vector<float> scratch;
  int64_t frames_done = 1;
  BlockTarget target;
  target.buffer = [&](int32_t first, int32_t frames) {
    if (!sink) return std::span<float>(positions).subspan(first * frame_size, frames * frame_size);
    scratch.resize(frames * frame_size);
    return std::span<float>(scratch);
  };
  target.done = [&](int32_t first, int32_t frames, std::span<const Affine> transforms,
                    std::span<const double> prediction) -> Status {
    if (sink) FAMC_RETURN_IF_ERROR(sink(first, scratch));
    if (observer) observer(setup.out, first, frames, transforms, prediction);
    frames_done += frames;
    options.progress.Report(static_cast<double>(frames_done) / h.frame_count, "decode");
    return Status::Ok();
  };
  // Blocks per mode, per segment (segments may run in parallel), summed at the end.
  std::vector<SegmentBlockCounts> counts(segments);
  auto add_counts = [&] {
    for (const SegmentBlockCounts& c : counts)
      for (int m = 0; m < kCodedResidualModeCount; ++m) {
        setup.out.residual_blocks[m] += c.residual[m];
        setup.out.transform_blocks[m] += c.transform[m];
      }
  };
  if (sink || observer || segments < 2 || ResolveThreadCount(options.threads) < 2) {
    for (int32_t s = 0; s < segments; ++s)
      FAMC_RETURN_IF_ERROR(
          DecodeSegment(model, s, target, options.threads, options.progress, &counts[s]));
    add_counts();
    return Status::Ok();
  }
  // Independent segments on separate threads (each one serial inside), writing disjoint frames.
  BlockTarget quiet{target.buffer, [](int32_t, int32_t, std::span<const Affine>,
                                      std::span<const double>) { return Status::Ok(); }};
  std::vector<Status> status(segments);
  ParallelFor(segments, options.threads, [&](int64_t begin, int64_t end) {
    for (int64_t s = begin; s < end; ++s)
      status[s] =
          DecodeSegment(model, static_cast<int32_t>(s), quiet, 1, options.progress, &counts[s]);
  });
  for (const Status& st : status) FAMC_RETURN_IF_ERROR(st);
  add_counts();
  options.progress.Report(1.0, "decode");
  return Status::Ok();
}

}  // namespace

StatusOr<DecodedAnimation> Decode(std::span<const uint8_t> bytes, const DecoderOptions& options) {
  return ReturnOutOfMemoryAsError("decoding",
                                  [&] { return DecodeObservingSegments(bytes, options, {}); });
}

StatusOr<DecodedAnimation> DecodeObservingSegments(std::span<const uint8_t> bytes,
                                                   const DecoderOptions& options,
                                                   const SegmentObserver& observer) {
  FAMC_ASSIGN_OR_RETURN(auto setup, Prepare(bytes, options));
  Animation& anim = setup->out.animation;
  anim.positions.resize(static_cast<size_t>(anim.frame_count) * anim.vertex_count * 3);
  std::copy(setup->key_frame.begin(), setup->key_frame.end(), anim.positions.begin());
  FAMC_RETURN_IF_ERROR(DecodeSegments(*setup, options, observer, {}));
  return std::move(setup->out);
}

StatusOr<DecodedAnimation> DecodeToSink(std::span<const uint8_t> bytes,
                                        const DecoderOptions& options, const FrameSink& sink) {
  if (!sink) return InvalidArgumentError("DecodeToSink needs a sink");
  return ReturnOutOfMemoryAsError("decoding", [&]() -> StatusOr<DecodedAnimation> {
    FAMC_ASSIGN_OR_RETURN(auto setup, Prepare(bytes, options));
    FAMC_RETURN_IF_ERROR(sink(0, setup->key_frame));
    FAMC_RETURN_IF_ERROR(DecodeSegments(*setup, options, {}, sink));
    return std::move(setup->out);
  });
}

}  // namespace famc

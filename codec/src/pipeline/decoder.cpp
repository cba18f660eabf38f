#include "famc/decoder.h"

#include <algorithm>
#include <optional>

#include "bitstream/byte_io.h"
#include "transforms/barycentres.h"
#include "transforms/trajectory_coder.h"
#include "bitstream/container.h"
#include "bitstream/stream_format.h"
#include "entropy/cabac.h"
#include "keyframe/keyframe_codec.h"
#include "partition/cluster_graph.h"
#include "partition/partition_coder.h"
#include "pipeline/decoder_segments.h"
#include "residuals/residual_coder.h"
#include "residuals/residual_segment.h"
#include "transforms/cluster_transforms.h"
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
  FAMC_ASSIGN_OR_RETURN(p.header,
                        ParseHeader(p.container.header, p.container.version, limits));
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

// Payload of the TRNS/RESI chunk of segment `s` (after its segment-index varint).
StatusOr<std::span<const uint8_t>> SegmentChunk(const ContainerView& c, uint32_t tag, int32_t s) {
  for (const ChunkView& chunk : c.chunks) {
    if (chunk.tag != tag) continue;
    ByteReader r(chunk.payload, FourCCName(tag));
    FAMC_ASSIGN_OR_RETURN(const uint64_t index, r.GetVarint());
    if (index == static_cast<uint64_t>(s)) return chunk.payload.subspan(r.offset());
  }
  return CorruptDataError("missing chunk " + FourCCName(tag) + " of segment " + std::to_string(s));
}

}  // namespace

StatusOr<StreamInfo> ProbeStream(std::span<const uint8_t> bytes, const Limits& limits) {
  FAMC_ASSIGN_OR_RETURN(const Parsed p, ParseStream(bytes, limits));
  return MakeStreamInfo(p.header, p.container, bytes.size());
}

StatusOr<DecodedAnimation> Decode(std::span<const uint8_t> bytes, const DecoderOptions& options) {
  return DecodeObservingSegments(bytes, options, {});
}

StatusOr<DecodedAnimation> DecodeObservingSegments(std::span<const uint8_t> bytes,
                                                   const DecoderOptions& options,
                                                   const SegmentObserver& observer) {
  FAMC_ASSIGN_OR_RETURN(const Parsed p, ParseStream(bytes, options.limits));
  const StreamHeader& h = p.header;
  const int32_t n_vertices = h.vertex_count;
  DecodedAnimation out;
  out.info = MakeStreamInfo(h, p.container, bytes.size());

  FAMC_ASSIGN_OR_RETURN(const auto key_bytes, RequireChunk(p.container, kTagKeyFrame));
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
  std::vector<double> barycentres;
  std::vector<float> centred_key;
  if (h.barycentre_removal) {
    FAMC_ASSIGN_OR_RETURN(const auto cent_bytes, RequireChunk(p.container, kTagBarycentres));
    const std::vector<double> g0 = FrameBarycentres(key.positions, n_vertices, 1);
    if (!DecodeBarycentres(cent_bytes, g0.data(), h.frame_count, h.transform_step() / 4,
                           barycentres))
      return CorruptDataError("chunk CENT: entropy-coded barycentres are corrupt");
    centred_key = CentredPositions(key.positions, n_vertices, 1, barycentres);
  }
  const std::span<const float> fit_key =
      h.barycentre_removal ? std::span<const float>(centred_key) : key.positions;
  const ClusterGeometry geometry =
      BuildClusterGeometry(fit_key, out.partition, h.cluster_count, h.basis);

  FAMC_ASSIGN_OR_RETURN(const auto weight_bytes, RequireChunk(p.container, kTagWeights));
  {
    BinDecoder dec(weight_bytes);
    WeightCodingParams wp{h.weight_step(), h.improvements.sum_to_one_weights,
                          h.improvements.one_minus_w0, 0};
    out.weights = DecodeWeights(dec, out.partition, out.cluster_adjacency, wp);
    if (dec.failed()) return CorruptDataError("chunk WGHT: entropy-coded weights are corrupt");
  }

  Animation& anim = out.animation;
  anim.vertex_count = n_vertices;
  anim.frame_count = h.frame_count;
  anim.frame_rate = h.frame_rate;
  anim.triangles = std::move(key.triangles);
  anim.positions.resize(static_cast<size_t>(h.frame_count) * n_vertices * 3);
  std::copy(key.positions.begin(), key.positions.end(), anim.positions.begin());

  TransformCodingParams tp{h.transform_step(), h.improvements.cross_product,
                           h.cross_product_scale};
  tp.block_frames = h.dct_block;
  tp.neighbour_contexts = h.neighbour_contexts;
  TrajectoryTools trajectory_tools;
  if (h.transform_ld)
    trajectory_tools =
        BuildTrajectoryTools(h.cluster_count, out.cluster_adjacency, h.improvements.cross_product);
  const bool version1 = p.container.version == 1;
  const ResidualCodingParams rp{h.residual_step(), h.residual_mode, h.dct_block,
                                h.residual_rounding};
  ResidualSegmentParams sp;
  sp.step = h.residual_step();
  sp.rounding = h.residual_rounding;
  sp.block_frames = h.dct_block;
  sp.mode = h.residual_mode;
  sp.neighbour_contexts = h.neighbour_contexts;
  std::optional<ResidualTools> tools;
  if (!version1 && h.qr > 0 && ModeNeedsTools(h.residual_mode))
    tools = BuildResidualTools(n_vertices, anim.triangles,
                               std::span<const float>(anim.positions.data(),
                                                      static_cast<size_t>(n_vertices) * 3),
                               h.ld_layers, h.ld_weights);
  const int32_t segments = h.segment_count();
  std::vector<double> prediction, decoded;
  for (int32_t s = 0; s < segments; ++s) {
    if (options.progress.cancelled()) return CancelledError("decoding cancelled");
    const int32_t first = 1 + s * h.segment_frames;
    const int32_t frames = std::min(h.segment_frames, h.frame_count - first);
    FAMC_ASSIGN_OR_RETURN(const auto trns, SegmentChunk(p.container, kTagTransforms, s));
    std::vector<Affine> transforms;
    if (h.transform_ld) {
      auto decoded = DecodeTrajectorySegment(trns, geometry, frames, tp, trajectory_tools,
                                             &out.transform_blocks);
      if (!decoded.ok())
        return CorruptDataError("chunk TRNS of segment " + std::to_string(s) + ": " +
                                decoded.status().message());
      transforms = std::move(decoded).value();
    } else {
      BinDecoder tdec(trns);
      transforms = DecodeTransformSegment(tdec, geometry, frames, tp);
      if (tdec.failed())
        return CorruptDataError("chunk TRNS of segment " + std::to_string(s) + " is corrupt");
    }
    prediction.assign(static_cast<size_t>(frames) * n_vertices * 3, 0.0);
    PredictFrames(fit_key, out.weights, transforms, h.cluster_count, frames, prediction, 0);
    if (h.barycentre_removal)
      AddBarycentres(prediction, n_vertices, first, frames, barycentres);
    std::span<float> dst(anim.positions.data() + static_cast<size_t>(first) * n_vertices * 3,
                         prediction.size());
    if (h.qr == 0) {
      ReconstructWithoutResiduals(prediction, dst);
    } else {
      FAMC_ASSIGN_OR_RETURN(const auto resi, SegmentChunk(p.container, kTagResiduals, s));
      if (version1) {
        BinDecoder rdec(resi);
        DecodeResiduals(rdec, n_vertices, frames, prediction, rp, dst);
        if (rdec.failed())
          return CorruptDataError("chunk RESI of segment " + std::to_string(s) + " is corrupt");
      } else {
        decoded.resize(prediction.size());
        if (Status st = DecodeResidualSegment(resi, n_vertices, frames, prediction, sp,
                                              tools ? &*tools : nullptr, decoded,
                                              &out.residual_blocks);
            !st.ok())
          return CorruptDataError("segment " + std::to_string(s) + ": " + st.message());
        ReconstructWithResiduals(prediction, decoded, dst);
      }
    }
    if (observer) observer(out, first, frames, transforms, prediction);
    options.progress.Report(static_cast<double>(s + 1) / segments, "decode");
  }
  return out;
}

}  // namespace famc

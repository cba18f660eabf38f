#include "bitstream/stream_format.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "bitstream/byte_io.h"
#include "famc/option_table.h"
#include "keyframe/keyframe_codec.h"

namespace famc {

double StreamHeader::transform_step() const { return bbox_diagonal / std::ldexp(1.0, qt); }
double StreamHeader::weight_step() const { return 1.0 / std::ldexp(1.0, qw); }
double ResidualStep(double bbox_diagonal, int qr, int quarters) {
  return bbox_diagonal / std::exp2(qr + quarters / 4.0);
}
double StreamHeader::residual_step() const { return ResidualStep(bbox_diagonal, qr, qr_quarters); }

namespace {
uint8_t ImprovementBits(const Improvements& i) {
  return static_cast<uint8_t>(i.virtual_edges << 0 | i.neighbour_inclusion << 1 |
                              i.renormalise << 2 | i.one_minus_w0 << 3 | i.cross_product << 4);
}
Improvements ImprovementsFromBits(uint8_t b) {
  Improvements i;
  i.virtual_edges = b & 1;
  i.neighbour_inclusion = b & 2;
  i.renormalise = b & 4;
  i.one_minus_w0 = b & 8;
  i.cross_product = b & 16;
  return i;
}
}  // namespace

std::vector<uint8_t> SerializeHeader(const StreamHeader& h, uint16_t version) {
  ByteWriter w;
  w.PutU32(static_cast<uint32_t>(h.vertex_count));
  w.PutU32(static_cast<uint32_t>(h.frame_count));
  w.PutU32(static_cast<uint32_t>(h.triangle_count));
  w.PutU32(static_cast<uint32_t>(h.cluster_count));
  w.PutU32(static_cast<uint32_t>(h.segment_frames));
  w.PutF64(h.frame_rate);
  w.PutF64(h.bbox_diagonal);
  w.PutU8(h.qt);
  w.PutU8(h.qw);
  w.PutU8(h.qr);
  w.PutU8(h.key_position_bits);
  w.PutU8(static_cast<uint8_t>(h.residual_mode));
  w.PutU16(static_cast<uint16_t>(h.dct_block));
  w.PutF64(h.residual_rounding);
  w.PutU8(static_cast<uint8_t>(h.basis));
  w.PutU8(static_cast<uint8_t>(h.cross_product_scale));
  w.PutU8(ImprovementBits(h.improvements));
  if (version >= 2) {
    w.PutU8(static_cast<uint8_t>(h.ld_layers));
    w.PutU8(static_cast<uint8_t>(h.ld_weights));
    w.PutU8(static_cast<uint8_t>((h.barycentre_removal ? 1 : 0) | (h.transform_ld ? 2 : 0) |
                                 (h.neighbour_contexts ? 0 : 4) | (h.qr_quarters & 3) << 3));
  }
  return w.Take();
}

StatusOr<StreamHeader> ParseHeader(std::span<const uint8_t> bytes, uint16_t version,
                                   const Limits& limits) {
  ByteReader r(bytes, "header");
  StreamHeader h;
  // A count: kCorruptData outside [min_value, max_value] (what a valid stream can hold), then
  // kResourceExhausted above `limit` (the Limits member `field`; none when null).
  auto get_count = [&](const char* name, int64_t min_value, int64_t max_value, int64_t limit,
                       const char* field, int32_t* out) -> Status {
    FAMC_ASSIGN_OR_RETURN(const uint32_t v, r.GetU32());
    const int64_t value = v;
    if (value < min_value || value > max_value)
      return r.Error(std::string(name) + " = " + std::to_string(v) + " is outside [" +
                     std::to_string(min_value) + ", " + std::to_string(max_value) + "]");
    if (field && value > limit)
      return LimitExceededError("header", std::string(name) + " " + std::to_string(v), limit,
                                field);
    *out = static_cast<int32_t>(v);
    return Status::Ok();
  };
  constexpr int64_t kMaxCount = INT32_MAX;
  FAMC_RETURN_IF_ERROR(get_count("vertex count", 1, kMaxCount, limits.max_vertices, "max_vertices",
                                 &h.vertex_count));
  FAMC_RETURN_IF_ERROR(
      get_count("frame count", 1, kMaxCount, limits.max_frames, "max_frames", &h.frame_count));
  FAMC_RETURN_IF_ERROR(get_count("triangle count", 0, kMaxCount, limits.max_triangles,
                                 "max_triangles", &h.triangle_count));
  FAMC_RETURN_IF_ERROR(get_count("cluster count", 1, h.vertex_count, limits.max_clusters,
                                 "max_clusters", &h.cluster_count));
  FAMC_RETURN_IF_ERROR(
      get_count("segment frames", 1, std::max(1, h.frame_count), 0, nullptr, &h.segment_frames));
  const int64_t positions = static_cast<int64_t>(h.frame_count) * h.vertex_count * 3;
  if (positions > limits.max_position_floats)
    return LimitExceededError("header",
                              std::to_string(h.frame_count) + " frames x " +
                                  std::to_string(h.vertex_count) + " vertices x 3 coordinates",
                              limits.max_position_floats, "max_position_floats");
  FAMC_ASSIGN_OR_RETURN(h.frame_rate, r.GetF64());
  FAMC_ASSIGN_OR_RETURN(h.bbox_diagonal, r.GetF64());
  FAMC_ASSIGN_OR_RETURN(h.qt, r.GetU8());
  FAMC_ASSIGN_OR_RETURN(h.qw, r.GetU8());
  FAMC_ASSIGN_OR_RETURN(h.qr, r.GetU8());
  FAMC_ASSIGN_OR_RETURN(h.key_position_bits, r.GetU8());
  FAMC_ASSIGN_OR_RETURN(const uint8_t mode, r.GetU8());
  FAMC_ASSIGN_OR_RETURN(const uint16_t block, r.GetU16());
  FAMC_ASSIGN_OR_RETURN(h.residual_rounding, r.GetF64());
  FAMC_ASSIGN_OR_RETURN(const uint8_t basis, r.GetU8());
  FAMC_ASSIGN_OR_RETURN(const uint8_t cross, r.GetU8());
  FAMC_ASSIGN_OR_RETURN(const uint8_t imp, r.GetU8());
  if (!std::isfinite(h.frame_rate) || h.frame_rate < 0 || h.frame_rate > 1e6)
    return CorruptDataError("header: frame rate " + std::to_string(h.frame_rate) + " is invalid");
  if (!std::isfinite(h.bbox_diagonal) || !(h.bbox_diagonal > 0))
    return CorruptDataError("header: bounding-box diagonal is not a positive number");
  // The coding parameters are values the encoder accepts: the option table's ranges.
  EncoderOptions coded;
  coded.qt = h.qt;
  coded.qw = h.qw;
  coded.qr = h.qr;
  coded.key_position_bits = h.key_position_bits;
  coded.dct_block = block;
  for (const char* key : {"qt", "qw", "qr", "key_position_bits", "dct_block"})
    if (const Status s = CheckOption(coded, *FindOption(key)); !s.ok())
      return CorruptDataError("header: " + s.message());
  const int max_mode = version >= 2 ? static_cast<int>(ResidualMode::kAuto) : 1;
  if (mode > max_mode)
    return UnsupportedError("header: unknown residual mode " + std::to_string(mode) +
                            " for format version " + std::to_string(version));
  h.residual_mode = static_cast<ResidualMode>(mode);
  h.dct_block = block;
  if (!(h.residual_rounding >= 0 && h.residual_rounding <= 0.5))
    return CorruptDataError("header: residual rounding offset out of range");
  if (basis > 1) return UnsupportedError("header: unknown control-point basis");
  h.basis = static_cast<ControlPointBasis>(basis);
  if (cross > 1) return UnsupportedError("header: unknown cross-product scale");
  h.cross_product_scale = static_cast<CrossProductScale>(cross);
  if (imp >= 32) return UnsupportedError("header: unknown improvement flags");
  h.improvements = ImprovementsFromBits(imp);
  if (version >= 2) {
    FAMC_ASSIGN_OR_RETURN(const uint8_t layers, r.GetU8());
    FAMC_ASSIGN_OR_RETURN(const uint8_t weights, r.GetU8());
    FAMC_ASSIGN_OR_RETURN(const uint8_t flags, r.GetU8());
    coded.ld_layers = layers;
    if (const Status s = CheckOption(coded, *FindOption("ld_layers")); !s.ok())
      return CorruptDataError("header: " + s.message());
    if (weights > 1)
      return UnsupportedError("header: unknown LD weights " + std::to_string(weights));
    if (flags > 31) return UnsupportedError("header: unknown flags " + std::to_string(flags));
    h.ld_layers = layers;
    h.ld_weights = static_cast<LdWeights>(weights);
    h.barycentre_removal = flags & 1;
    h.transform_ld = flags & 2;
    h.neighbour_contexts = !(flags & 4);
    h.qr_quarters = static_cast<uint8_t>(flags >> 3 & 3);
    if (h.qr_quarters != 0 && h.qr == 0)
      return CorruptDataError("header: residual quarter bits without residuals (qr = 0)");
  }
  if (!r.at_end())
    return CorruptDataError("header: " + std::to_string(r.remaining()) + " unexpected bytes");
  return h;
}

StreamInfo MakeStreamInfo(const StreamHeader& h, const ContainerView& container,
                          uint64_t total_bytes) {
  StreamInfo info;
  info.version = container.version;
  info.vertex_count = h.vertex_count;
  info.frame_count = h.frame_count;
  info.triangle_count = h.triangle_count;
  info.cluster_count = h.cluster_count;
  info.segment_frames = h.segment_frames;
  info.segment_count = h.segment_count();
  info.frame_rate = h.frame_rate;
  info.bbox_diagonal = h.bbox_diagonal;
  info.qt = h.qt;
  info.qw = h.qw;
  info.qr = h.qr;
  info.key_position_bits = h.key_position_bits;
  info.residual_mode = h.residual_mode;
  info.dct_block = h.dct_block;
  info.basis = h.basis;
  info.cross_product_scale = h.cross_product_scale;
  info.improvements = h.improvements;
  info.ld_layers = h.ld_layers;
  info.ld_weights = h.ld_weights;
  info.barycentre_removal = h.barycentre_removal;
  info.transform_ld = h.transform_ld;
  info.neighbour_contexts = h.neighbour_contexts;
  info.qr_quarters = h.qr_quarters;
  info.total_bytes = total_bytes;
  ChunkBytes& b = info.chunk_bytes;
  uint64_t payload = 0;
  for (const ChunkView& c : container.chunks) {
    const uint64_t n = c.payload.size();
    payload += n;
    if (c.tag == kTagKeyFrame) {
      b.key_frame += n;
      if (auto parts = PeekKeyFrameParts(c.payload); parts.ok()) {
        KeyFrameInfo& k = info.key_frame;
        k.variant = static_cast<int>(parts->variant);
        k.vertex_order = parts->variant == KeyFrameVariant::kCodecOrder ? VertexOrder::kCodec
                                                                        : VertexOrder::kKeep;
        k.triangle_order =
            parts->variant == KeyFrameVariant::kCodecOrder || parts->codec_triangle_order
                ? TriangleOrder::kCodec
                : TriangleOrder::kKeep;
        k.draco_bytes = static_cast<uint64_t>(parts->draco_bytes);
        k.order_bytes = static_cast<uint64_t>(parts->order_bytes + parts->leftover_bytes);
        k.order_vertex_bytes = static_cast<uint64_t>(parts->order_vertex_bytes);
        k.order_triangle_bytes = static_cast<uint64_t>(parts->order_triangle_bytes);
      }
    } else if (c.tag == kTagPartition)
      b.partition += n;
    else if (c.tag == kTagVirtualEdges)
      b.virtual_edges += n;
    else if (c.tag == kTagWeights)
      b.weights += n;
    else if (c.tag == kTagTransforms)
      b.transforms += n;
    else if (c.tag == kTagResiduals)
      b.residuals += n;
    else if (c.tag == kTagBarycentres)
      b.transforms += n;  // global motion: counted with the transforms
    else
      payload -= n;  // unknown chunks count as container overhead
  }
  b.header = total_bytes - payload;
  return info;
}

}  // namespace famc

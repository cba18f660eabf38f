#include <algorithm>
#include <cmath>
#include <cstdint>
#include <exception>
#include <new>
#include <string>
#include <utility>

#include "bitstream/byte_io.h"
#include "keyframe/draco_bridge.h"
#include "keyframe/keyframe_chunk.h"
#include "keyframe/keyframe_codec.h"
#include "keyframe/mesh_leftovers.h"
#include "keyframe/order_context_coding.h"
#include "keyframe/order_side_info.h"

namespace famc {
namespace {

StatusOr<DecodedKeyFrame> DecodeKeyFrameImpl(std::span<const uint8_t> bytes, const Limits& limits) {
  ByteReader reader(bytes, "key frame");
  FAMC_ASSIGN_OR_RETURN(const uint8_t variant_byte, reader.GetU8());
  if (variant_byte > static_cast<uint8_t>(kLastKeyFrameVariant))
    return UnsupportedError("key frame: unknown variant " + std::to_string(variant_byte));
  const auto variant = static_cast<KeyFrameVariant>(variant_byte);
  FAMC_ASSIGN_OR_RETURN(const uint64_t vertex_count, reader.GetVarint());
  FAMC_ASSIGN_OR_RETURN(const uint64_t triangle_count, reader.GetVarint());
  // Counts are int32 in memory, so INT32_MAX caps any limit.
  const int64_t max_vertices = std::min<int64_t>(limits.max_vertices, INT32_MAX);
  const int64_t max_triangles = std::min<int64_t>(limits.max_triangles, INT32_MAX);
  if (vertex_count > static_cast<uint64_t>(max_vertices))
    return LimitExceededError("key frame", std::to_string(vertex_count) + " vertices", max_vertices,
                              "max_vertices");
  if (triangle_count > static_cast<uint64_t>(max_triangles))
    return LimitExceededError("key frame", std::to_string(triangle_count) + " triangles",
                              max_triangles, "max_triangles");
  DecodedKeyFrame out;
  out.vertex_count = static_cast<int32_t>(vertex_count);
  if (vertex_count == 0) {
    if (triangle_count != 0 || !reader.at_end())
      return CorruptDataError("key frame: an empty mesh carries triangles or extra bytes");
    return out;
  }
  FAMC_ASSIGN_OR_RETURN(const std::span<const uint8_t> draco, GetCheckedBlock(reader, "draco"));
  // kEdgebreakerCleaned: Draco and the order cover the clean mesh only.
  MeshLeftovers leftovers;
  int64_t coded_vertices = static_cast<int64_t>(vertex_count);
  int64_t coded_triangles = static_cast<int64_t>(triangle_count);
  if (variant == KeyFrameVariant::kEdgebreakerCleaned) {
    FAMC_ASSIGN_OR_RETURN(const std::span<const uint8_t> block,
                          GetCheckedBlock(reader, "leftovers"));
    FAMC_ASSIGN_OR_RETURN(leftovers, DecodeLeftovers(block, coded_vertices, coded_triangles));
    coded_vertices -= static_cast<int64_t>(leftovers.unused.size());
    coded_triangles -= static_cast<int64_t>(leftovers.degenerate.size());
  }
  OrderSideInfo order{coded_vertices, {}};
  if (variant != KeyFrameVariant::kSequential && variant != KeyFrameVariant::kCodecOrder) {
    FAMC_ASSIGN_OR_RETURN(const std::span<const uint8_t> extra,
                          GetCheckedBlock(reader, "permutations"));
    FAMC_ASSIGN_OR_RETURN(
        order, ParseOrderSideInfo(extra, coded_vertices, coded_triangles, limits.max_vertices));
  }
  if (!reader.at_end()) {
    return CorruptDataError("key frame: " + std::to_string(reader.remaining()) +
                            " unexpected bytes after the chunk");
  }
  FAMC_ASSIGN_OR_RETURN(DracoArrays decoded,
                        DecodeDracoMesh(draco, order.point_count, coded_triangles));
  for (float x : decoded.positions) {
    if (!std::isfinite(x)) return CorruptDataError("key frame: a decoded position is not finite");
  }
  if (variant == KeyFrameVariant::kCodecOrder && triangle_count == 0)
    return CorruptDataError("key frame: codec order without triangles");
  if (variant == KeyFrameVariant::kSequential || variant == KeyFrameVariant::kCodecOrder) {
    out.codec_order = variant == KeyFrameVariant::kCodecOrder;
    out.triangles = std::move(decoded.triangles);
    out.positions = std::move(decoded.positions);
    return out;
  }
  if (variant == KeyFrameVariant::kEdgebreakerContext) {
    FAMC_RETURN_IF_ERROR(DecodeContextOrder(order.symbols, decoded, out));
  } else if (variant == KeyFrameVariant::kEdgebreakerVertexOrder) {
    FAMC_RETURN_IF_ERROR(DecodeVertexOrder(order.symbols, decoded, out));
  } else if (variant == KeyFrameVariant::kEdgebreakerCleaned) {
    out.vertex_count = static_cast<int32_t>(coded_vertices);
    FAMC_RETURN_IF_ERROR(DecodeVertexOrder(order.symbols, decoded, out));
    FAMC_RETURN_IF_ERROR(RestoreLeftovers(leftovers, static_cast<int32_t>(vertex_count), out));
  } else {
    FAMC_RETURN_IF_ERROR(ApplyOrderSideInfo(order, decoded, out));
  }
  return out;
}

}  // namespace

StatusOr<KeyFrameCounts> PeekKeyFrameCounts(std::span<const uint8_t> bytes) {
  ByteReader reader(bytes, "key frame");
  KeyFrameCounts counts;
  FAMC_RETURN_IF_ERROR(reader.GetU8().status());
  FAMC_ASSIGN_OR_RETURN(counts.vertex_count, reader.GetVarint());
  FAMC_ASSIGN_OR_RETURN(counts.triangle_count, reader.GetVarint());
  return counts;
}

StatusOr<KeyFrameParts> PeekKeyFrameParts(std::span<const uint8_t> bytes) {
  ByteReader reader(bytes, "key frame");
  KeyFrameParts parts;
  FAMC_ASSIGN_OR_RETURN(const uint8_t variant, reader.GetU8());
  if (variant > static_cast<uint8_t>(kLastKeyFrameVariant))
    return UnsupportedError("key frame: unknown variant " + std::to_string(variant));
  parts.variant = static_cast<KeyFrameVariant>(variant);
  FAMC_ASSIGN_OR_RETURN(const uint64_t vertex_count, reader.GetVarint());
  FAMC_RETURN_IF_ERROR(reader.GetVarint().status());
  if (vertex_count > 0) {
    FAMC_ASSIGN_OR_RETURN(const std::span<const uint8_t> draco, GetCheckedBlock(reader, "draco"));
    parts.draco_bytes = static_cast<int64_t>(draco.size());
  }
  int64_t leftover_bytes = 0;
  if (parts.variant == KeyFrameVariant::kEdgebreakerCleaned) {
    FAMC_ASSIGN_OR_RETURN(const std::span<const uint8_t> block,
                          GetCheckedBlock(reader, "leftovers"));
    leftover_bytes = static_cast<int64_t>(block.size());
  }
  if (!reader.at_end()) {
    FAMC_ASSIGN_OR_RETURN(const std::span<const uint8_t> order, GetCheckedBlock(reader, "order"));
    parts.order_bytes = static_cast<int64_t>(order.size());
    if (parts.variant == KeyFrameVariant::kEdgebreakerContext ||
        parts.variant == KeyFrameVariant::kEdgebreakerVertexOrder ||
        parts.variant == KeyFrameVariant::kEdgebreakerCleaned) {
      FAMC_ASSIGN_OR_RETURN(const ContextOrderSizes sizes,
                            parts.variant == KeyFrameVariant::kEdgebreakerContext
                                ? PeekContextOrderSizes(order)
                                : PeekVertexOrderSizes(order));
      parts.order_vertex_bytes = sizes.vertex_bytes;
      parts.order_triangle_bytes = sizes.triangle_bytes;
      parts.codec_triangle_order = !sizes.triangle_order;
    }
  }
  parts.leftover_bytes = leftover_bytes;
  parts.framing_bytes =
      static_cast<int64_t>(bytes.size()) - parts.draco_bytes - parts.order_bytes - leftover_bytes;
  return parts;
}

StatusOr<DecodedKeyFrame> DecodeKeyFrame(std::span<const uint8_t> bytes, const Limits& limits) {
  try {
    return DecodeKeyFrameImpl(bytes, limits);
  } catch (const std::bad_alloc&) {
    return ResourceExhaustedError("key frame: out of memory while decoding");
  } catch (const std::exception& e) {
    return CorruptDataError(std::string("key frame: decoder exception: ") + e.what());
  }
}

}  // namespace famc

#include "keyframe/order_side_info.h"

#include <algorithm>
#include <cstring>
#include <string>
#include <utility>

#include "bitstream/byte_io.h"

namespace famc {
namespace {

uint32_t ZigZag(int64_t v) { return static_cast<uint32_t>((v << 1) ^ (v >> 63)); }
int64_t UnZigZag(uint32_t u) { return static_cast<int64_t>(u >> 1) ^ -static_cast<int64_t>(u & 1); }

// Decoders refuse (and the encoder avoids) vertices with more incident triangles, which bounds
// the work of the triangle-order scan.
constexpr int64_t kMaxIncidentTriangles = 1024;

}  // namespace

bool BuildIncidentTriangles(int64_t vertex_count, std::span<const Triangle> triangles,
                            IncidentTriangles* out, int64_t max_per_vertex) {
  out->offset.assign(vertex_count + 1, 0);
  for (const Triangle& t : triangles) {
    for (int32_t v : t) ++out->offset[v + 1];
  }
  for (int64_t v = 0; v < vertex_count; ++v) {
    if (out->offset[v + 1] > max_per_vertex) return false;
    out->offset[v + 1] += out->offset[v];
  }
  out->list.resize(out->offset[vertex_count]);
  std::vector<int64_t> fill(out->offset.begin(), out->offset.end() - 1);
  for (size_t j = 0; j < triangles.size(); ++j) {
    for (int32_t v : triangles[j]) out->list[fill[v]++] = static_cast<int32_t>(j);
  }
  return true;
}

Triangle StartingAt(const Triangle& t, int32_t a) {
  const int r = t[0] == a ? 0 : (t[1] == a ? 1 : 2);
  return {t[r], t[(r + 1) % 3], t[(r + 2) % 3]};
}

namespace {

Triangle Canonical(const Triangle& t, int* rotation) {
  int r = 0;
  if (t[1] < t[r]) r = 1;
  if (t[2] < t[r]) r = 2;
  if (rotation) *rotation = r;
  return {t[r], t[(r + 1) % 3], t[(r + 2) % 3]};
}

// Predecessor (see above) of every decoded point, from the decoded connectivity.
std::vector<int64_t> VertexPredecessors(int64_t point_count, std::span<const Triangle> triangles) {
  std::vector<int64_t> pred(point_count, -1);
  for (const Triangle& t : triangles) {
    for (int a = 0; a < 3; ++a) {
      for (int b = 0; b < 3; ++b) {
        if (t[b] < t[a]) pred[t[a]] = std::max<int64_t>(pred[t[a]], t[b]);
      }
    }
  }
  for (int64_t d = 0; d < point_count; ++d) {
    if (pred[d] < 0) pred[d] = d - 1;
  }
  return pred;
}

// Decoded triangle indices sorted by canonical original form (ties by decoded index).
std::vector<int32_t> CanonicalTriangleOrder(std::span<const Triangle> canonical) {
  std::vector<int32_t> order(canonical.size());
  for (size_t j = 0; j < order.size(); ++j) order[j] = static_cast<int32_t>(j);
  std::sort(order.begin(), order.end(), [&](int32_t a, int32_t b) {
    return canonical[a] != canonical[b] ? canonical[a] < canonical[b] : a < b;
  });
  return order;
}

}  // namespace

std::vector<Triangle> Relabelled(std::span<const Triangle> triangles,
                                 std::span<const int32_t> orig) {
  std::vector<Triangle> out(triangles.size());
  for (size_t j = 0; j < out.size(); ++j) {
    const Triangle& t = triangles[j];
    out[j] = {orig[t[0]], orig[t[1]], orig[t[2]]};
  }
  return out;
}

namespace {

// Encoder: the input vertex of each decoded point, as zigzag residuals from the prediction.
StatusOr<std::vector<uint32_t>> VertexMapSymbols(const DracoArrays& decoded, int32_t vertex_count) {
  const int64_t n = decoded.point_count;
  const std::vector<int32_t>& orig = decoded.tags;
  std::vector<uint8_t> seen(vertex_count, 0);
  for (int32_t o : orig) {
    if (o < 0 || o >= vertex_count) return InternalError("key frame: tag out of range");
    seen[o] = 1;
  }
  if (!std::all_of(seen.begin(), seen.end(), [](uint8_t u) { return u != 0; })) {
    return InternalError("key frame: edgebreaker dropped a vertex");
  }
  const std::vector<int64_t> pred = VertexPredecessors(n, decoded.triangles);
  std::vector<uint32_t> symbols(n);
  for (int64_t d = 0; d < n; ++d) {
    const int64_t predicted = pred[d] < 0 ? -1 : orig[pred[d]];
    symbols[d] = ZigZag(orig[d] - predicted - 1);
  }
  return symbols;
}

}  // namespace

StatusOr<std::vector<int32_t>> MatchInputTriangles(std::span<const Triangle> mapped,
                                                   std::span<const Triangle> input) {
  std::vector<Triangle> canonical(mapped.size());
  for (size_t j = 0; j < canonical.size(); ++j) canonical[j] = Canonical(mapped[j], nullptr);
  const std::vector<int32_t> order = CanonicalTriangleOrder(canonical);
  std::vector<std::pair<Triangle, int32_t>> sorted_input(input.size());
  for (size_t t = 0; t < input.size(); ++t)
    sorted_input[t] = {Canonical(input[t], nullptr), static_cast<int32_t>(t)};
  std::sort(sorted_input.begin(), sorted_input.end());
  std::vector<int32_t> decoded_of_input(input.size(), -1);
  for (size_t k = 0; k < order.size(); ++k) {
    if (canonical[order[k]] != sorted_input[k].first)
      return InternalError("key frame: edgebreaker changed the triangle set");
    decoded_of_input[sorted_input[k].second] = order[k];
  }
  return decoded_of_input;
}

namespace {

struct TriangleOrderSymbols {
  std::vector<uint32_t> corner, local;  // per input triangle
};

// Encoder: each input triangle's first corner and its rank among the unused triangles there.
StatusOr<TriangleOrderSymbols> EncodeTriangleOrder(std::span<const Triangle> mapped,
                                                   int32_t vertex_count,
                                                   std::span<const Triangle> input,
                                                   std::span<const int32_t> decoded_of_input) {
  IncidentTriangles incident;
  if (!BuildIncidentTriangles(vertex_count, mapped, &incident, kMaxIncidentTriangles)) {
    return InternalError("key frame: a vertex has too many triangles for the edgebreaker variant");
  }
  TriangleOrderSymbols symbols{std::vector<uint32_t>(input.size()),
                               std::vector<uint32_t>(input.size())};
  std::vector<uint8_t> used(mapped.size(), 0);
  int64_t previous_corner = 0;
  for (size_t t = 0; t < input.size(); ++t) {
    const int32_t a = input[t][0], j = decoded_of_input[t];
    symbols.corner[t] = ZigZag(a - previous_corner);
    previous_corner = a;
    uint32_t local = 0;
    int64_t i = incident.offset[a];
    for (; i < incident.offset[a + 1] && incident.list[i] != j; ++i)
      local += used[incident.list[i]] ? 0 : 1;
    if (i == incident.offset[a + 1] || StartingAt(mapped[j], a) != input[t]) {
      return InternalError("key frame: edgebreaker changed a triangle's orientation");
    }
    symbols.local[t] = local;
    used[j] = 1;
  }
  return symbols;
}

// Decoder: the input vertex of each decoded point; every vertex must be hit.
StatusOr<std::vector<int32_t>> DecodeVertexMap(std::span<const uint32_t> symbols,
                                               const DracoArrays& decoded, int64_t vertex_count) {
  const int64_t n = decoded.point_count;
  const std::vector<int64_t> pred = VertexPredecessors(n, decoded.triangles);
  std::vector<int32_t> orig(n);
  std::vector<uint8_t> seen(vertex_count, 0);
  for (int64_t d = 0; d < n; ++d) {
    const int64_t predicted = pred[d] < 0 ? -1 : orig[pred[d]];
    const int64_t o = predicted + 1 + UnZigZag(symbols[d]);
    if (o < 0 || o >= vertex_count) {
      return CorruptDataError("key frame: vertex permutation is invalid at decoded vertex " +
                              std::to_string(d));
    }
    seen[o] = 1;
    orig[d] = static_cast<int32_t>(o);
  }
  if (!std::all_of(seen.begin(), seen.end(), [](uint8_t u) { return u != 0; })) {
    return CorruptDataError("key frame: vertex permutation does not cover every vertex");
  }
  return orig;
}

// Decoder: the input triangles in input order and rotation, from the relabelled decoded ones.
Status DecodeTriangleOrder(const TriangleOrderSymbols& symbols, std::span<const Triangle> mapped,
                           int64_t vertex_count, std::vector<Triangle>& triangles) {
  IncidentTriangles incident;
  if (!BuildIncidentTriangles(vertex_count, mapped, &incident, kMaxIncidentTriangles)) {
    return CorruptDataError("key frame: a vertex has more than " +
                            std::to_string(kMaxIncidentTriangles) + " triangles");
  }
  std::vector<uint8_t> used(mapped.size(), 0);
  triangles.resize(mapped.size());
  int64_t previous_corner = 0;
  for (size_t t = 0; t < mapped.size(); ++t) {
    const int64_t a = previous_corner + UnZigZag(symbols.corner[t]);
    if (a < 0 || a >= vertex_count) {
      return CorruptDataError("key frame: first corner out of range at triangle " +
                              std::to_string(t));
    }
    previous_corner = a;
    int64_t j = -1;
    uint32_t local = symbols.local[t];
    for (int64_t i = incident.offset[a]; i < incident.offset[a + 1]; ++i) {
      if (used[incident.list[i]]) continue;
      if (local-- == 0) {
        j = incident.list[i];
        break;
      }
    }
    if (j < 0) {
      return CorruptDataError("key frame: triangle order is invalid at triangle " +
                              std::to_string(t));
    }
    used[j] = 1;
    triangles[t] = StartingAt(mapped[j], static_cast<int32_t>(a));
  }
  return Status::Ok();
}

}  // namespace

StatusOr<std::vector<uint8_t>> EncodeOrderSideInfo(const DracoArrays& decoded, int32_t vertex_count,
                                                   std::span<const Triangle> input,
                                                   int64_t* vertex_bytes) {
  FAMC_ASSIGN_OR_RETURN(const std::vector<uint32_t> vertex_symbols,
                        VertexMapSymbols(decoded, vertex_count));
  const std::vector<Triangle> mapped = Relabelled(decoded.triangles, decoded.tags);
  FAMC_ASSIGN_OR_RETURN(const std::vector<int32_t> decoded_of_input,
                        MatchInputTriangles(mapped, input));
  FAMC_ASSIGN_OR_RETURN(const TriangleOrderSymbols order,
                        EncodeTriangleOrder(mapped, vertex_count, input, decoded_of_input));
  ByteWriter writer;
  writer.PutVarint(static_cast<uint64_t>(decoded.point_count));
  std::vector<uint8_t> out = writer.Take();
  const bool vertices_ok = AppendDracoSymbols(vertex_symbols, out);
  if (vertex_bytes) *vertex_bytes = static_cast<int64_t>(out.size());
  if (!vertices_ok || !AppendDracoSymbols(order.corner, out) ||
      !AppendDracoSymbols(order.local, out)) {
    return InternalError("key frame: Draco symbol encoding failed");
  }
  return out;
}

StatusOr<OrderSideInfo> ParseOrderSideInfo(std::span<const uint8_t> block, int64_t vertex_count,
                                           int64_t triangle_count, int64_t max_points) {
  ByteReader reader(block, "key frame permutations");
  FAMC_ASSIGN_OR_RETURN(const uint64_t points, reader.GetVarint());
  if (points < static_cast<uint64_t>(vertex_count) ||
      points > 3 * static_cast<uint64_t>(triangle_count) ||
      points > static_cast<uint64_t>(max_points)) {
    return CorruptDataError("key frame: point_count " + std::to_string(points) +
                            " is inconsistent with " + std::to_string(vertex_count) +
                            " vertices and " + std::to_string(triangle_count) + " triangles");
  }
  return OrderSideInfo{static_cast<int64_t>(points), block.subspan(reader.offset())};
}

Status ApplyOrderSideInfo(const OrderSideInfo& info, const DracoArrays& decoded,
                          DecodedKeyFrame& out) {
  const int64_t vertex_count = out.vertex_count;
  const size_t triangle_count = decoded.triangles.size();
  std::vector<uint32_t> vertex_symbols;
  TriangleOrderSymbols order;
  const DracoSymbolStream streams[] = {
      {"vertex permutation", static_cast<size_t>(decoded.point_count), &vertex_symbols},
      {"first corner", triangle_count, &order.corner},
      {"triangle order", triangle_count, &order.local}};
  FAMC_RETURN_IF_ERROR(ReadDracoSymbolStreams(info.symbols, streams));
  FAMC_ASSIGN_OR_RETURN(const std::vector<int32_t> orig,
                        DecodeVertexMap(vertex_symbols, decoded, vertex_count));
  out.positions.assign(static_cast<size_t>(vertex_count) * 3, 0.0f);
  for (int64_t d = 0; d < decoded.point_count; ++d) {
    std::memcpy(&out.positions[static_cast<size_t>(orig[d]) * 3], &decoded.positions[d * 3],
                sizeof(float) * 3);
  }
  return DecodeTriangleOrder(order, Relabelled(decoded.triangles, orig), vertex_count,
                             out.triangles);
}

}  // namespace famc

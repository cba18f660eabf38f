#include "keyframe/mesh_leftovers.h"

#include <cmath>
#include <string>

#include "bitstream/byte_io.h"

namespace famc {

void SplitLeftovers(int32_t vertex_count, std::span<const Triangle> triangles,
                    std::span<const float> positions, CleanMesh* clean, MeshLeftovers* leftovers) {
  *clean = {};
  *leftovers = {};
  std::vector<int32_t> clean_of_input(vertex_count, -1);
  for (size_t t = 0; t < triangles.size(); ++t) {
    const Triangle& tri = triangles[t];
    if (IsDegenerate(tri)) {
      leftovers->degenerate_at.push_back(static_cast<int64_t>(t));
      leftovers->degenerate.push_back(tri);
    } else {
      for (const int32_t v : tri) clean_of_input[v] = 0;
    }
  }
  for (int32_t v = 0; v < vertex_count; ++v) {
    const float* p = &positions[static_cast<size_t>(v) * 3];
    if (clean_of_input[v] < 0) {
      leftovers->unused.push_back(v);
      leftovers->unused_positions.insert(leftovers->unused_positions.end(), p, p + 3);
      continue;
    }
    clean_of_input[v] = clean->vertex_count++;
    clean->input_of_clean.push_back(v);
    clean->positions.insert(clean->positions.end(), p, p + 3);
  }
  for (const Triangle& tri : triangles) {
    if (IsDegenerate(tri)) continue;
    clean->triangles.push_back(
        {clean_of_input[tri[0]], clean_of_input[tri[1]], clean_of_input[tri[2]]});
  }
}

std::vector<uint8_t> EncodeLeftovers(const MeshLeftovers& leftovers) {
  ByteWriter w;
  w.PutVarint(leftovers.unused.size());
  int64_t previous = -1;
  for (const int32_t v : leftovers.unused) {
    w.PutVarint(static_cast<uint64_t>(v - previous));
    previous = v;
  }
  for (const float x : leftovers.unused_positions) w.PutF32(x);
  w.PutVarint(leftovers.degenerate.size());
  previous = -1;
  for (const int64_t t : leftovers.degenerate_at) {
    w.PutVarint(static_cast<uint64_t>(t - previous));
    previous = t;
  }
  for (const Triangle& tri : leftovers.degenerate)
    for (const int32_t v : tri) w.PutVarint(static_cast<uint64_t>(v));
  return w.Take();
}

namespace {

// `count` strictly increasing values in [0, limit) sent as gaps from -1.
StatusOr<std::vector<int64_t>> GetIncreasing(ByteReader& r, uint64_t count, int64_t limit,
                                             const char* what) {
  std::vector<int64_t> out;
  out.reserve(count);
  int64_t previous = -1;
  for (uint64_t i = 0; i < count; ++i) {
    FAMC_ASSIGN_OR_RETURN(const uint64_t gap, r.GetVarint());
    if (gap == 0 || gap > static_cast<uint64_t>(limit - previous - 1))
      return CorruptDataError(std::string("key frame: ") + what + " out of order or range");
    previous += static_cast<int64_t>(gap);
    out.push_back(previous);
  }
  return out;
}

}  // namespace

StatusOr<MeshLeftovers> DecodeLeftovers(std::span<const uint8_t> block, int64_t vertex_count,
                                        int64_t triangle_count) {
  ByteReader r(block, "key frame leftovers");
  MeshLeftovers out;
  FAMC_ASSIGN_OR_RETURN(const uint64_t unused, r.GetVarint());
  if (unused >= static_cast<uint64_t>(vertex_count) || unused * 13 > r.remaining())
    return CorruptDataError("key frame: " + std::to_string(unused) + " unused vertices of " +
                            std::to_string(vertex_count));
  FAMC_ASSIGN_OR_RETURN(const std::vector<int64_t> ids,
                        GetIncreasing(r, unused, vertex_count, "unused vertex"));
  out.unused.assign(ids.begin(), ids.end());
  out.unused_positions.resize(unused * 3);
  for (float& x : out.unused_positions) {
    FAMC_ASSIGN_OR_RETURN(x, r.GetF32());
    if (!std::isfinite(x))
      return CorruptDataError("key frame: an unused vertex has a non-finite position");
  }
  FAMC_ASSIGN_OR_RETURN(const uint64_t degenerate, r.GetVarint());
  if (degenerate >= static_cast<uint64_t>(triangle_count) || degenerate * 4 > r.remaining())
    return CorruptDataError("key frame: " + std::to_string(degenerate) +
                            " degenerate triangles of " + std::to_string(triangle_count));
  FAMC_ASSIGN_OR_RETURN(out.degenerate_at,
                        GetIncreasing(r, degenerate, triangle_count, "degenerate triangle"));
  out.degenerate.resize(degenerate);
  for (Triangle& tri : out.degenerate) {
    for (int32_t& v : tri) {
      FAMC_ASSIGN_OR_RETURN(const uint64_t id, r.GetVarint());
      if (id >= static_cast<uint64_t>(vertex_count))
        return CorruptDataError("key frame: a degenerate triangle's vertex is out of range");
      v = static_cast<int32_t>(id);
    }
    if (!IsDegenerate(tri))
      return CorruptDataError("key frame: a leftover triangle is not degenerate");
  }
  if (!r.at_end()) return CorruptDataError("key frame: bytes after the leftovers");
  return out;
}

Status RestoreLeftovers(const MeshLeftovers& leftovers, int32_t vertex_count,
                        DecodedKeyFrame& decoded) {
  const size_t clean_count = static_cast<size_t>(vertex_count) - leftovers.unused.size();
  if (static_cast<size_t>(decoded.vertex_count) != clean_count)
    return CorruptDataError("key frame: the clean mesh has " +
                            std::to_string(decoded.vertex_count) + " vertices, expected " +
                            std::to_string(clean_count));
  // Input id of each clean id: the ids that are not unused, in increasing order.
  std::vector<int32_t> input_of_clean;
  input_of_clean.reserve(clean_count);
  size_t next_unused = 0;
  for (int32_t v = 0; v < vertex_count; ++v) {
    if (next_unused < leftovers.unused.size() && leftovers.unused[next_unused] == v)
      ++next_unused;
    else
      input_of_clean.push_back(v);
  }
  std::vector<float> positions(static_cast<size_t>(vertex_count) * 3);
  for (size_t c = 0; c < clean_count; ++c)
    for (int k = 0; k < 3; ++k)
      positions[static_cast<size_t>(input_of_clean[c]) * 3 + k] = decoded.positions[c * 3 + k];
  for (size_t u = 0; u < leftovers.unused.size(); ++u)
    for (int k = 0; k < 3; ++k)
      positions[static_cast<size_t>(leftovers.unused[u]) * 3 + k] =
          leftovers.unused_positions[u * 3 + k];
  const size_t total = decoded.triangles.size() + leftovers.degenerate.size();
  std::vector<Triangle> triangles;
  triangles.reserve(total);
  size_t next_clean = 0, next_degenerate = 0;
  for (size_t t = 0; t < total; ++t) {
    if (next_degenerate < leftovers.degenerate.size() &&
        leftovers.degenerate_at[next_degenerate] == static_cast<int64_t>(t)) {
      triangles.push_back(leftovers.degenerate[next_degenerate++]);
      continue;
    }
    if (next_clean == decoded.triangles.size())
      return CorruptDataError("key frame: a degenerate triangle lies past the list's end");
    const Triangle& c = decoded.triangles[next_clean++];
    triangles.push_back({input_of_clean[c[0]], input_of_clean[c[1]], input_of_clean[c[2]]});
  }
  decoded.vertex_count = vertex_count;
  decoded.positions = std::move(positions);
  decoded.triangles = std::move(triangles);
  return Status::Ok();
}

}  // namespace famc

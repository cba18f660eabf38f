#include <meshoptimizer.h>

#include <cstring>
#include <string>
#include <vector>

#include "adapters.h"
#include "grid_quantizer.h"

namespace famc::bench {
namespace {

// One vertex as the codec sees it: x, y, z levels and a zero pad (vertex size must be 4k bytes).
struct QuantizedVertex {
  uint16_t x, y, z, pad;
};

struct MeshoptStream {
  std::vector<uint8_t> indices;              // meshopt_encodeIndexBuffer, once
  std::vector<std::vector<uint8_t>> frames;  // one encoded vertex buffer per frame
  uint64_t Bytes() const {
    uint64_t total = GridQuantizer::kHeaderBytes + 4 + 4 + indices.size();  // + V, F
    for (const auto& f : frames) total += 4 + f.size();                     // + length
    return total;
  }
};

MeshoptStream Encode(const Animation& animation, const GridQuantizer& grid, MeshoptMode mode) {
  const size_t v_count = static_cast<size_t>(animation.vertex_count);
  MeshoptStream stream;
  std::vector<uint32_t> indices;
  indices.reserve(animation.triangles.size() * 3);
  for (const Triangle& t : animation.triangles)
    for (int32_t i : t) indices.push_back(static_cast<uint32_t>(i));
  stream.indices.resize(meshopt_encodeIndexBufferBound(indices.size(), v_count));
  stream.indices.resize(meshopt_encodeIndexBuffer(stream.indices.data(), stream.indices.size(),
                                                  indices.data(), indices.size()));
  const std::vector<uint32_t> levels = grid.Quantize(animation);
  std::vector<QuantizedVertex> buffer(v_count);
  const size_t bound = meshopt_encodeVertexBufferBound(v_count, sizeof(QuantizedVertex));
  for (int32_t f = 0; f < animation.frame_count; ++f) {
    const uint32_t* cur = levels.data() + size_t(f) * v_count * 3;
    const uint32_t* prev = cur - v_count * 3;
    const bool delta = mode == MeshoptMode::kDelta && f > 0;
    for (size_t v = 0; v < v_count; ++v) {
      uint16_t q[3];
      for (int a = 0; a < 3; ++a)
        q[a] = static_cast<uint16_t>(delta ? cur[v * 3 + a] - prev[v * 3 + a] : cur[v * 3 + a]);
      buffer[v] = {q[0], q[1], q[2], 0};
    }
    std::vector<uint8_t> out(bound);
    out.resize(meshopt_encodeVertexBuffer(out.data(), out.size(), buffer.data(), v_count,
                                          sizeof(QuantizedVertex)));
    stream.frames.push_back(std::move(out));
  }
  return stream;
}

Status Decode(const MeshoptStream& stream, const Animation& animation, const GridQuantizer& grid,
              MeshoptMode mode, std::vector<float>& positions) {
  const size_t v_count = static_cast<size_t>(animation.vertex_count);
  std::vector<uint32_t> indices(animation.triangles.size() * 3);
  if (meshopt_decodeIndexBuffer(indices.data(), indices.size(), sizeof(uint32_t),
                                stream.indices.data(), stream.indices.size()) != 0)
    return InternalError("meshopt: index buffer does not decode");
  positions.resize(v_count * 3 * stream.frames.size());
  std::vector<QuantizedVertex> buffer(v_count), level(v_count);
  for (size_t f = 0; f < stream.frames.size(); ++f) {
    if (meshopt_decodeVertexBuffer(buffer.data(), v_count, sizeof(QuantizedVertex),
                                   stream.frames[f].data(), stream.frames[f].size()) != 0)
      return InternalError("meshopt: vertex buffer of frame " + std::to_string(f) +
                           " does not decode");
    float* out = positions.data() + f * v_count * 3;
    for (size_t v = 0; v < v_count; ++v) {
      QuantizedVertex& l = level[v];
      if (mode == MeshoptMode::kDelta && f > 0) {
        l.x = uint16_t(l.x + buffer[v].x);
        l.y = uint16_t(l.y + buffer[v].y);
        l.z = uint16_t(l.z + buffer[v].z);
      } else {
        l = buffer[v];
      }
      out[v * 3 + 0] = grid.Dequantize(l.x, 0);
      out[v * 3 + 1] = grid.Dequantize(l.y, 1);
      out[v * 3 + 2] = grid.Dequantize(l.z, 2);
    }
  }
  return Status::Ok();
}

}  // namespace

StatusOr<std::vector<BenchPoint>> RunMeshopt(const Animation& animation, MeshoptMode mode,
                                             const SweepConfig& config) {
  const std::string codec = mode == MeshoptMode::kDelta ? "meshopt-delta" : "meshopt-frame";
  std::vector<BenchPoint> points;
  for (int bits : config.meshopt_bits) {
    if (bits < 1 || bits > 16) return InvalidArgumentError(codec + ": bits must be 1..16");
    const GridQuantizer grid = GridQuantizer::ForAnimation(animation, bits);
    MeshoptStream stream;
    BenchPoint point;
    point.encode_seconds = FastestOf(
        [&] {
          Stopwatch watch;
          stream = Encode(animation, grid, mode);
          return watch.Seconds();
        },
        config.min_timing_seconds, config.max_timing_repeats);
    std::vector<float> decoded;
    Status decode_status;
    point.decode_seconds = FastestOf(
        [&] {
          Stopwatch watch;
          decode_status = Decode(stream, animation, grid, mode, decoded);
          return watch.Seconds();
        },
        config.min_timing_seconds, config.max_timing_repeats);
    if (!decode_status.ok()) return decode_status;
    point.sequence = animation.name;
    point.codec = codec;
    point.setting = "bits=" + std::to_string(bits);
    point.bits = bits;
    FAMC_RETURN_IF_ERROR(FinishPoint(animation, std::move(decoded), stream.Bytes(), point));
    points.push_back(point);
  }
  return points;
}

}  // namespace famc::bench

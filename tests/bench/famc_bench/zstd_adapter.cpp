#include <zstd.h>

#include <cstring>
#include <string>
#include <vector>

#include "adapters.h"
#include "grid_quantizer.h"

namespace famc::bench {
namespace {

// Zig-zag of a 16-bit wrap-around difference: small magnitudes of either sign give small codes.
uint16_t ZigZag(uint16_t d) {
  const int16_t s = static_cast<int16_t>(d);
  return static_cast<uint16_t>((uint16_t(s) << 1) ^ uint16_t(s >> 15));
}
uint16_t UnZigZag(uint16_t z) { return static_cast<uint16_t>((z >> 1) ^ (0u - (z & 1u))); }

// The uncompressed payload: triangles (int32 LE), then per frame the zig-zagged deltas of each
// axis plane, low bytes of the frame first, then high bytes (byte planes compress far better).
std::vector<uint8_t> Serialize(const Animation& animation, const GridQuantizer& grid) {
  const size_t v_count = static_cast<size_t>(animation.vertex_count);
  const size_t n = v_count * 3;
  std::vector<uint8_t> out(animation.triangles.size() * 12 + 2 * n * animation.frame_count);
  std::memcpy(out.data(), animation.triangles.data(), animation.triangles.size() * 12);
  uint8_t* frame_bytes = out.data() + animation.triangles.size() * 12;
  const std::vector<uint32_t> levels = grid.Quantize(animation);
  for (int32_t f = 0; f < animation.frame_count; ++f, frame_bytes += 2 * n) {
    const uint32_t* cur = levels.data() + size_t(f) * n;
    for (int a = 0; a < 3; ++a) {
      for (size_t v = 0; v < v_count; ++v) {
        const uint32_t prev = f > 0 ? cur[v * 3 + a - n] : 0;
        const uint16_t z = ZigZag(static_cast<uint16_t>(cur[v * 3 + a] - prev));
        frame_bytes[a * v_count + v] = static_cast<uint8_t>(z);
        frame_bytes[n + a * v_count + v] = static_cast<uint8_t>(z >> 8);
      }
    }
  }
  return out;
}

StatusOr<std::vector<uint8_t>> Compress(const std::vector<uint8_t>& raw, int level) {
  std::vector<uint8_t> out(ZSTD_compressBound(raw.size()));
  const size_t size = ZSTD_compress(out.data(), out.size(), raw.data(), raw.size(), level);
  if (ZSTD_isError(size)) return InternalError(std::string("zstd: ") + ZSTD_getErrorName(size));
  out.resize(size);
  return out;
}

Status Decode(const std::vector<uint8_t>& compressed, const Animation& animation,
              const GridQuantizer& grid, std::vector<float>& positions) {
  const size_t v_count = static_cast<size_t>(animation.vertex_count);
  const size_t n = v_count * 3;
  const size_t tri_bytes = animation.triangles.size() * 12;
  std::vector<uint8_t> raw(tri_bytes + 2 * n * animation.frame_count);
  const size_t size = ZSTD_decompress(raw.data(), raw.size(), compressed.data(), compressed.size());
  if (ZSTD_isError(size) || size != raw.size())
    return InternalError("zstd: the stream does not decompress to the expected size");
  std::vector<Triangle> triangles(animation.triangles.size());
  std::memcpy(triangles.data(), raw.data(), tri_bytes);
  positions.resize(n * animation.frame_count);
  std::vector<uint16_t> level(n, 0);
  const uint8_t* frame_bytes = raw.data() + tri_bytes;
  for (int32_t f = 0; f < animation.frame_count; ++f, frame_bytes += 2 * n) {
    float* out = positions.data() + size_t(f) * n;
    for (int a = 0; a < 3; ++a) {
      for (size_t v = 0; v < v_count; ++v) {
        const size_t i = a * v_count + v;
        const uint16_t z = static_cast<uint16_t>(frame_bytes[i] | (frame_bytes[n + i] << 8));
        uint16_t& l = level[v * 3 + a];
        l = static_cast<uint16_t>(l + UnZigZag(z));
        out[v * 3 + a] = grid.Dequantize(l, a);
      }
    }
  }
  return Status::Ok();
}

}  // namespace

StatusOr<std::vector<BenchPoint>> RunZstdDelta(const Animation& animation,
                                               const SweepConfig& config) {
  std::vector<BenchPoint> points;
  for (int bits : config.zstd_bits) {
    if (bits < 1 || bits > 16) return InvalidArgumentError("zstd-delta: bits must be 1..16");
    const GridQuantizer grid = GridQuantizer::ForAnimation(animation, bits);
    std::vector<uint8_t> compressed;
    Status status;
    BenchPoint point;
    // zstd -19 is slow: one timed encode only.
    Stopwatch encode_watch;
    auto encoded = Compress(Serialize(animation, grid), config.zstd_level);
    point.encode_seconds = encode_watch.Seconds();
    if (!encoded.ok()) return encoded.status();
    compressed = std::move(encoded).value();
    std::vector<float> decoded;
    point.decode_seconds = FastestOf(
        [&] {
          Stopwatch watch;
          status = Decode(compressed, animation, grid, decoded);
          return watch.Seconds();
        },
        config.min_timing_seconds, config.max_timing_repeats);
    FAMC_RETURN_IF_ERROR(status);
    point.sequence = animation.name;
    point.codec = "zstd-delta";
    point.setting = "bits=" + std::to_string(bits) + " level=" + std::to_string(config.zstd_level);
    point.bits = bits;
    const uint64_t bytes = compressed.size() + GridQuantizer::kHeaderBytes + 12;  // + V, F, T
    FAMC_RETURN_IF_ERROR(FinishPoint(animation, std::move(decoded), bytes, point));
    points.push_back(point);
  }
  return points;
}

}  // namespace famc::bench

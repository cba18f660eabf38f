#include <string>
#include <vector>

#include "adapters.h"
#include "draco_codec.h"

namespace famc::bench {

StatusOr<std::vector<BenchPoint>> RunDraco(const Animation& animation, DracoMethod method,
                                           const SweepConfig& config) {
  const std::string codec =
      method == DracoMethod::kSequential ? "draco-sequential" : "draco-edgebreaker";
  DracoPointMap map;
  if (method == DracoMethod::kEdgebreaker) {
    auto learnt = LearnDracoPointMap(animation);
    if (!learnt.ok()) return learnt.status().WithContext(codec + " point map");
    map = std::move(learnt).value();
  }
  const DracoPointMap* map_used = method == DracoMethod::kEdgebreaker ? &map : nullptr;
  std::vector<BenchPoint> points;
  for (int bits : config.draco_bits) {
    if (bits < 1 || bits > 24) return InvalidArgumentError(codec + ": bits must be 1..24");
    const std::string setting = "bits=" + std::to_string(bits);
    if (map_used) FAMC_RETURN_IF_ERROR(CheckDracoPointMap(animation, map, bits));
    BenchPoint point;
    std::vector<std::vector<uint8_t>> frames;
    Status status;
    point.encode_seconds = FastestOf(
        [&] {
          Stopwatch watch;
          auto encoded = EncodeDracoFrames(animation, method, bits);
          if (!encoded.ok())
            status = encoded.status();
          else
            frames = std::move(encoded).value();
          return watch.Seconds();
        },
        config.min_timing_seconds, config.max_timing_repeats);
    FAMC_RETURN_IF_ERROR(status.WithContext(codec + " " + setting));
    std::vector<float> decoded;
    point.decode_seconds = FastestOf(
        [&] {
          Stopwatch watch;
          status = DecodeDracoFrames(frames, animation.vertex_count, map_used, decoded);
          return watch.Seconds();
        },
        config.min_timing_seconds, config.max_timing_repeats);
    FAMC_RETURN_IF_ERROR(status.WithContext(codec + " " + setting));
    uint64_t bytes = 0;
    for (const auto& f : frames) bytes += f.size() + 4;  // + a length per frame file
    point.sequence = animation.name;
    point.codec = codec;
    point.setting = setting;
    point.bits = bits;
    FAMC_RETURN_IF_ERROR(FinishPoint(animation, std::move(decoded), bytes, point));
    points.push_back(point);
  }
  return points;
}

}  // namespace famc::bench

#include <memory>
#include <string>
#include <vector>

#include "adapters.h"
#include "famc/decoder.h"
#include "famc/encoder.h"
#include "famc/rd_sweep.h"

namespace famc::bench {
namespace {

std::string Describe(const RdPoint& p) {
  const EncoderOptions& o = p.options;
  return "clusters=" + std::to_string(o.target_clusters) + " qt=" + std::to_string(o.qt) +
         " qw=" + std::to_string(o.qw) + " qr=" + std::to_string(o.qr);
}

}  // namespace

StatusOr<std::vector<BenchPoint>> RunFamc(const Animation& animation, bool improved,
                                          const SweepConfig& config) {
  const std::string codec = improved ? "famc-improved" : "famc-original";
  auto shared = std::make_shared<const Animation>(animation);
  RdSweepOptions sweep;
  sweep.base = improved ? EncoderOptions{} : EncoderOptions::Original();
  sweep.base.threads = config.famc_threads;
  sweep.cluster_counts = config.famc_clusters;
  sweep.qr_values = config.famc_qr;
  sweep.qt_offsets = config.famc_qt_offsets;
  sweep.qw_values = config.famc_qw;
  sweep.measure_sted = false;  // measured below on the front only
  Encoder sweeper(shared);
  auto swept = RunRdSweep(sweeper, sweep);
  if (!swept.ok()) return swept.status().WithContext(codec + " rd sweep");
  const std::vector<RdPoint> front = RdParetoFront(swept->points, /*whole_file=*/true);

  std::vector<BenchPoint> points;
  for (const RdPoint& rd : front) {
    BenchPoint point;
    point.sequence = animation.name;
    point.codec = codec;
    point.setting = Describe(rd);
    // Cold encode: a fresh Encoder, so segmentation and every stage are counted.
    Encoder encoder(shared);
    auto encoded = encoder.Encode(rd.options);
    if (!encoded.ok()) return encoded.status().WithContext(codec + " " + point.setting);
    point.encode_seconds = encoded->stats.seconds;
    const std::vector<uint8_t> bytes = std::move(encoded->bytes);
    std::vector<float> decoded;
    Status status;
    point.decode_seconds = FastestOf(
        [&] {
          Stopwatch watch;
          auto result = Decode(bytes);
          const double seconds = watch.Seconds();
          if (!result.ok())
            status = result.status();
          else
            decoded = std::move(result->animation.positions);
          return seconds;
        },
        config.min_timing_seconds, config.max_timing_repeats);
    FAMC_RETURN_IF_ERROR(status.WithContext(codec + " decode " + point.setting));
    FAMC_RETURN_IF_ERROR(FinishPoint(animation, std::move(decoded), bytes.size(), point));
    points.push_back(point);
  }
  return points;
}

}  // namespace famc::bench

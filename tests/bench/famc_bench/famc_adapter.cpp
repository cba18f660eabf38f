#include <algorithm>
#include <atomic>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "adapters.h"
#include "famc/decoder.h"
#include "famc/encoder.h"
#include "famc/rd_curve.h"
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
  sweep.cluster_counts = config.famc_clusters.empty() ? DefaultClusterCounts(animation.vertex_count)
                                                      : config.famc_clusters;
  sweep.qr_values = config.famc_qr;
  sweep.search = RdSearch::kGrid;
  sweep.qt_offsets = config.famc_qt_offsets;
  sweep.qw_values = config.famc_qw;
  sweep.measure_sted = false;  // measured below on the front only
  // One sweep (its own Encoder, so segmentation is done once per cluster count and reused for
  // every qr/qt/qw) per cluster count, `threads` of them at a time, each encoding on one thread.
  const size_t counts = sweep.cluster_counts.size();
  const int threads = config.famc_threads > 0
                          ? config.famc_threads
                          : int(std::max(1u, std::thread::hardware_concurrency()));
  std::vector<StatusOr<RdSweepResult>> results(counts, InternalError("not run"));
  std::atomic<size_t> next{0};
  auto sweep_some = [&] {
    for (size_t i = next++; i < counts; i = next++) {
      RdSweepOptions one = sweep;
      one.cluster_counts = {sweep.cluster_counts[i]};
      one.base.threads = threads > 1 ? 1 : config.famc_threads;
      Encoder sweeper(shared);
      results[i] = RunRdSweep(sweeper, one);
    }
  };
  std::vector<std::thread> pool;
  for (int t = 0; t < std::min<int>(threads, int(counts)); ++t) pool.emplace_back(sweep_some);
  for (auto& t : pool) t.join();
  std::vector<RdPoint> swept;
  for (auto& r : results) {
    if (!r.ok()) return r.status().WithContext(codec + " rd sweep");
    swept.insert(swept.end(), r->points.begin(), r->points.end());
  }
  std::vector<RdPoint> front = ParetoFront(swept, &RdPoint::bpfv, &RdPoint::kg);

  std::vector<BenchPoint> points;
  for (RdPoint& rd : front) {
    BenchPoint point;
    point.sequence = animation.name;
    point.codec = codec;
    point.setting = Describe(rd);
    // Cold encode: a fresh Encoder, so segmentation and every stage are counted.
    rd.options.threads = config.famc_threads;
    point.famc_options = rd.options;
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

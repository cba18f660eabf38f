// decode_race.h: FAMC against Draco decode speed, measured back to back in one process so that
// the load of a shared machine hits both alike.
#pragma once

#include <string>
#include <vector>

#include "bench_point.h"
#include "draco_codec.h"
#include "famc/animation.h"
#include "famc/status.h"

namespace famc::bench {

struct DecodeRace {
  std::string sequence;
  std::string famc_setting;                // the famc-improved point raced
  std::string draco_codec, draco_setting;  // e.g. "draco-edgebreaker", "bits=12"
  int32_t vertices = 0, frames = 0;
  int rounds = 0;
  double famc_seconds = 0, draco_seconds = 0;  // whole sequence, fastest of the rounds
  double load_before = 0, load_after = 0;      // 1-minute load average around the race

  double FamcFps() const { return frames / famc_seconds; }
  double DracoFps() const { return frames / draco_seconds; }
  double FamcMBps() const { return 12.0 * vertices * frames / 1e6 / famc_seconds; }
  double DracoMBps() const { return 12.0 * vertices * frames / 1e6 / draco_seconds; }
  // FAMC decode throughput / Draco decode throughput (> 1: FAMC decodes faster).
  double FamcOverDraco() const { return draco_seconds / famc_seconds; }
};

// The first point of a front sorted by rising bpfv whose KG is at most `kg`, else the last one;
// nullptr for an empty front.
const BenchPoint* FirstPointReachingKg(const std::vector<BenchPoint>& front, double kg);

// Encodes the sequence once with FAMC at `famc_point.famc_options` and once with Draco `method`
// at `draco_point.bits`, then decodes both whole sequences alternately, FAMC, Draco, FAMC, ...
// `rounds` times each (to float positions in the input's vertex order) and keeps the fastest of
// each. Errors name the codec that failed.
StatusOr<DecodeRace> RaceDecoders(const Animation& animation, const BenchPoint& famc_point,
                                  const BenchPoint& draco_point, DracoMethod method, int rounds);

// 1-minute load average from /proc/loadavg (-1 when unreadable).
double LoadAverage();

}  // namespace famc::bench

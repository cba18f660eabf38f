// bench_point.h: one measured point of a codec on a sequence, and what all adapters share.
#pragma once

#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

#include "famc/animation.h"
#include "famc/metrics.h"
#include "famc/options.h"
#include "famc/status.h"

namespace famc::bench {

// One encode + decode of a whole sequence at one setting.
struct BenchPoint {
  std::string sequence;
  std::string codec;    // e.g. "famc-improved", "draco-edgebreaker"
  std::string setting;  // the swept parameters, e.g. "bits=12"
  int32_t vertices = 0;
  int32_t frames = 0;
  uint64_t bytes = 0;  // whole file: connectivity + every frame
  double bpfv = 0;     // 8 * bytes / (V * F)
  double kg = 0;
  double sted = 0, sted_s = 0, sted_t = 0;
  double encode_seconds = 0;    // whole sequence
  double decode_seconds = 0;    // whole sequence, to float positions in the input's vertex order
  int bits = 0;                 // quantisation bits of the Draco / meshopt / zstd points
  EncoderOptions famc_options;  // the FAMC points' encoder options

  double EncodeFps() const { return encode_seconds > 0 ? frames / encode_seconds : 0; }
  double DecodeFps() const { return decode_seconds > 0 ? frames / decode_seconds : 0; }
  // MB (1e6 bytes) of decoded float positions per second.
  double DecodeMBps() const {
    return decode_seconds > 0 ? 12.0 * vertices * frames / 1e6 / decode_seconds : 0;
  }
};

// Fills the rate and error fields of `point` from the stream size and the decoded positions.
Status FinishPoint(const Animation& original, std::vector<float> decoded_positions, uint64_t bytes,
                   BenchPoint& point);

class Stopwatch {
 public:
  Stopwatch() : start_(std::chrono::steady_clock::now()) {}
  double Seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

 private:
  std::chrono::steady_clock::time_point start_;
};

// Repeats `run` (which returns its own seconds) until `min_seconds` of total time have passed
// (at most `max_repeats` times) and returns the fastest time: stable figures on a shared machine.
template <typename Run>
double FastestOf(Run&& run, double min_seconds, int max_repeats) {
  double best = 1e300, total = 0;
  for (int i = 0; i < max_repeats && (i == 0 || total < min_seconds); ++i) {
    const double s = run();
    best = s < best ? s : best;
    total += s;
  }
  return best;
}

}  // namespace famc::bench

// adapters.h: each codec under comparison, driven over a sweep of its quality parameter.
//
// Every adapter encodes the whole sequence (connectivity + all frames), decodes it back to float
// positions in the input's vertex order, times both, and measures KG/STED against the original.
// Rates are whole file. Errors name the codec, the setting and what failed.
#pragma once

#include <string>
#include <vector>

#include "bench_point.h"
#include "draco_codec.h"
#include "famc/animation.h"
#include "famc/status.h"

namespace famc::bench {

struct SweepConfig {
  // 8..14 bits span KG 0.5 and 0.1 on the default sequences for every quantising codec.
  std::vector<int> draco_bits = {8, 10, 12, 14};
  std::vector<int> meshopt_bits = {8, 10, 12, 14};
  std::vector<int> zstd_bits = {8, 10, 12, 14};
  int zstd_level = 15;
  // FAMC (RunRdSweep grid, one sweep per cluster count); empty cluster counts: the codec's
  // default set. The default grid spans KG 0.1 and 0.5 on all five default sequences.
  std::vector<int32_t> famc_clusters = {16, 48, 96};
  std::vector<int> famc_qr = {0, 6, 8, 10, 11, 12};
  std::vector<int> famc_qt_offsets = {3};
  std::vector<int> famc_qw = {6};
  int famc_threads = 0;  // sweeps run at once (0: hardware threads); also the encode threads
  // Timing: each decode (and each non-FAMC encode) repeats until this much time has passed.
  double min_timing_seconds = 0.3;
  int max_timing_repeats = 5;
};

// Draco, every frame an independent mesh file (connectivity in every frame, as a user shipping
// one .drc per frame would). For kEdgebreaker the decoded points are mapped back to input
// vertices through the exact map of LearnDracoPointMap (learnt once per sequence with a vertex-id
// attribute that is not in the measured streams; checked at every swept bit count).
StatusOr<std::vector<BenchPoint>> RunDraco(const Animation& animation, DracoMethod method,
                                           const SweepConfig& config);

// meshoptimizer's vertex codec (meshopt_encodeVertexBuffer) on positions quantised to a grid over
// the sequence's bounding box, 4 x uint16 per vertex. kPerFrame: each frame coded alone;
// kDelta: frame 0 alone, then the per-vertex wrap-around difference to the previous frame.
// Connectivity: meshopt_encodeIndexBuffer, counted once.
enum class MeshoptMode { kPerFrame, kDelta };
StatusOr<std::vector<BenchPoint>> RunMeshopt(const Animation& animation, MeshoptMode mode,
                                             const SweepConfig& config);

// Quantised positions, frame-to-frame delta, zig-zag, split in byte planes, one zstd frame at
// config.zstd_level with the triangle list in front.
StatusOr<std::vector<BenchPoint>> RunZstdDelta(const Animation& animation,
                                               const SweepConfig& config);

// FAMC: RunRdSweep over the config's grid, then the Pareto front (whole-file bpfv, KG) is
// re-encoded with a fresh Encoder per point (cold encode time, segmentation included) and
// decoded with famc::Decode (timed).
StatusOr<std::vector<BenchPoint>> RunFamc(const Animation& animation, bool improved,
                                          const SweepConfig& config);

}  // namespace famc::bench

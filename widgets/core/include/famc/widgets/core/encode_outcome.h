// famc/widgets/core/encode_outcome.h: everything one finished re-encode of the inspector produced.
//
// Produced by EncodeController (famc/widgets/encode_controller.h) on a worker thread, then
// shared read-only between the InspectionSession and every view and dock: immutable once
// delivered, so any thread may read it.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "famc/animation.h"
#include "famc/encoder.h"
#include "famc/metrics.h"
#include "famc/options.h"

namespace famc::widgets {

// What an encode aims at: the options as given, or what the rate or quality control searches
// for (famc/rate_control.h).
struct EncodeTarget {
  enum class Kind {
    kNone,  // encode the options as given
    kRate,  // the lowest KG at or under `value` bpfv (whole file, key frame included)
    kKg,    // the lowest rate with KG (percent) at or under `value`
    kSted,  // the lowest rate with STED at or under `value`
  };
  Kind kind = Kind::kNone;
  double value = 0;

  // A rate target for bpfv > 0, none otherwise.
  static EncodeTarget Rate(double bpfv) {
    return bpfv > 0 ? EncodeTarget{Kind::kRate, bpfv} : EncodeTarget{};
  }
  bool operator==(const EncodeTarget&) const = default;
};

// Whole-animation statistics of one per-vertex, per-frame error map (finite values only): what
// the heat map's every-frame range policies need, found once on the worker thread so that the
// GUI thread does not pass over every vertex-frame at each outcome (famc/widgets/core/
// heatmap_values.h, SummariseMaps).
struct ErrorMapSummary {
  bool valid = false;  // false: not computed (HeatmapRange then scans the map itself)
  double min = 0;      // smallest finite value (0 when there is none)
  double max = 1;      // largest finite value (1 when there is none)
  double p99 = 0;      // Quantile(map, 0.99)
};

struct EncodeOutcome {
  EncoderOptions options;                    // as requested (threads as run)
  EncodeStats stats;                         // bytes, bpfv with/without key frame, chunks, clusters
  std::vector<uint8_t> bytes;                // the .famc stream
  std::shared_ptr<const Animation> decoded;  // = Decode(bytes).animation (encoder's closed loop)
  std::vector<int32_t> partition;            // cluster id per vertex
  std::vector<float> own_weight;             // w0: the weight of each vertex's own cluster
  ErrorMeasures measures;                    // KG, STED (s, t), RMS/max vs the original
  VertexErrorMaps maps;                      // per-frame, per-vertex displacement / sigma / ted
  std::vector<FrameError> frames;            // per-frame KG, RMS/max displacement, sigma
  // Summaries of maps.displacement, maps.local_sted and maps.temporal_ted, in that order.
  std::array<ErrorMapSummary, 3> map_summaries;
  double decode_seconds = 0;   // wall time of Decode(bytes); 0 when not decoded (live loop)
  double measure_seconds = 0;  // wall time of AnalyzeError
  int64_t request_id = 0;      // the requestEncode() call this answers
  EncodeTarget target;         // what the encode aimed at (kNone: the options as given)
  double target_bpfv = 0;      // the rate-control target (whole file), 0 without a rate target
  int rate_candidates = 0;     // encodes the rate or quality control evaluated (0 without one)
};

}  // namespace famc::widgets

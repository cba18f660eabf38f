// famc/widgets/core/heatmap_values.h: what the heatmap colours by and over which range (no
// widgets).
//
// The per-vertex values come from an EncodeOutcome: the error maps of famc::AnalyzeError
// (displacement |p - p̂| / bounding-box diagonal, local STED sigma_v, temporal ted; all
// dimensionless, one value per frame and vertex), the cluster id and the own-cluster weight w0
// (one value per vertex, the same in every frame). Functions are pure and thread-safe.
#pragma once

#include <QString>
#include <cstdint>
#include <vector>

namespace famc {
struct VertexErrorMaps;
}

namespace famc::widgets {

struct EncodeOutcome;

enum class HeatmapQuantity {
  kNone = 0,       // plain surface
  kDisplacement,   // |p - p̂| / bbox diagonal
  kLocalSted,      // sigma_v of the spatial STED
  kTemporalError,  // ted = |t_d - t_o| / speed
  kClusterId,      // categorical colours
  kOwnWeight,      // w0
};

enum class RangePolicy {
  kGlobal = 0,  // min..max over every frame (the default)
  kPerFrame,    // min..max of the frame shown
  kFixed,       // HeatmapSettings::fixed_min .. fixed_max
  kSymmetric,   // -m..m, m = the largest |value| over every frame
};

struct HeatmapSettings {
  HeatmapQuantity quantity = HeatmapQuantity::kNone;
  RangePolicy range = RangePolicy::kGlobal;
  double fixed_min = 0.0;
  double fixed_max = 0.01;
  bool reversed = false;         // swap the colour map's ends (red = low)
  bool cluster_borders = false;  // draw cluster borders on both views
  bool operator==(const HeatmapSettings&) const = default;
};

struct ScalarRange {
  double min = 0;
  double max = 1;
  bool operator==(const ScalarRange&) const = default;
};

// True for the quantities that change from frame to frame.
bool IsPerFrame(HeatmapQuantity quantity);
// The quantity the inspection docks analyse (histogram, range read-out): the heatmap's, or the
// displacement error while the heatmap shows none.
HeatmapQuantity InspectedQuantity(const HeatmapSettings& settings);
// True when the range of `settings` depends on the frame shown (a per-frame quantity under the
// per-frame policy).
bool RangeFollowsFrame(const HeatmapSettings& settings);
// The values of frame `frame` (clamped), one per vertex; empty for kNone or when the outcome
// lacks the data.
std::vector<float> HeatmapValues(const EncodeOutcome& outcome, HeatmapQuantity quantity, int frame);
// The range to map over. Cluster ids always use [-0.5, clusters - 0.5] (one colour per id). An
// empty range (min == max) is widened so that min < max always holds.
ScalarRange HeatmapRange(const EncodeOutcome& outcome, const HeatmapSettings& settings, int frame);
// The colour bar title with units, e.g. "Displacement |p - p̂| / bbox diagonal".
QString HeatmapTitle(HeatmapQuantity quantity);
// "none", "displacement", "local_sted", "temporal_error", "cluster_id", "weight_w0".
const char* HeatmapQuantityName(HeatmapQuantity quantity);
// "global", "per_frame", "fixed", "symmetric".
const char* RangePolicyName(RangePolicy policy);

// The per-frame RMS of the displacement map (|p - p̂| / bbox diagonal), one value per frame;
// empty when the maps are empty or inconsistent.
std::vector<double> PerFrameRmsDisplacement(const VertexErrorMaps& maps);

}  // namespace famc::widgets

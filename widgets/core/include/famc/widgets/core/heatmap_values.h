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
#include <span>
#include <vector>

#include "famc/status.h"
#include "famc/widgets/core/colour_maps.h"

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
  kRobust = 0,  // min .. 99th percentile over every frame (the default): a few outliers do not
                // squeeze every other value into one colour; values above show the out-of-range
                // colour and are counted
  kGlobal,      // min..max over every frame
  kPerFrame,    // min..max of the frame shown
  kFixed,       // HeatmapSettings::fixed_min .. fixed_max
  kSymmetric,   // -m..m, m = the largest |value| over every frame (diverging colours)
};

struct HeatmapSettings {
  HeatmapQuantity quantity = HeatmapQuantity::kDisplacement;
  RangePolicy range = RangePolicy::kRobust;
  double fixed_min = 0.0;
  double fixed_max = 0.01;
  bool log_scale = false;        // colours by log10(value) over the range (its min made > 0)
  bool reversed = false;         // swap the colour map's ends
  bool cluster_borders = false;  // draw cluster borders on both views
  bool both_views = false;       // the heat map on the original view too (default: decoded only)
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
// Fills outcome.map_summaries from outcome.maps (a few linear passes per map). The encode
// controller calls it on its worker; HeatmapRange gives the same ranges with or without it.
void SummariseMaps(EncodeOutcome& outcome);
// The range to map over. Cluster ids always use [-0.5, clusters - 0.5] (one colour per id). An
// empty range (min == max) is widened so that min < max always holds. With log_scale the min is
// made positive: the smallest positive value in range, at least max / 10^4.
ScalarRange HeatmapRange(const EncodeOutcome& outcome, const HeatmapSettings& settings, int frame);
// The colour bar title with units, e.g. "Displacement |p - p̂| / bbox diagonal".
QString HeatmapTitle(HeatmapQuantity quantity);
// "none", "displacement", "local_sted", "temporal_error", "cluster_id", "weight_w0".
const char* HeatmapQuantityName(HeatmapQuantity quantity);
// "robust", "global", "per_frame", "fixed", "symmetric".
const char* RangePolicyName(RangePolicy policy);
// "none", "displacement", "sted", "temporal", "cluster", "w0" or any HeatmapQuantityName;
// InvalidArgument naming the text and the choices otherwise.
StatusOr<HeatmapQuantity> ParseHeatmapQuantity(const QString& text);
// "robust", "global", "frame" (or "per_frame"), "fixed", "symmetric"; InvalidArgument otherwise.
StatusOr<RangePolicy> ParseRangePolicy(const QString& text);
// The colour map of `settings`: categorical for cluster ids, diverging under the symmetric
// policy, sequential otherwise.
ColourMap ColourMapFor(const HeatmapSettings& settings);
// The colour-map coordinate in [0, 1] of `value` over `range` (log10 when `log_scale`; reversed
// swaps the ends); NaN when the value lies outside the range or is not finite.
double ColourMapPosition(double value, const ScalarRange& range, bool log_scale, bool reversed);
// How many of `values` lie outside `range` (below min or above max; non-finite ones too).
int64_t CountOutOfRange(std::span<const float> values, const ScalarRange& range);
// The `q`-quantile (0..1) of the finite values: the value of rank round(q (n - 1)), exact; 0 when
// there are none. Histogram passes narrow the search to a small part of the values, so a map of
// every vertex and frame costs a few linear passes, not a sort of a copy.
double Quantile(std::span<const float> values, double q);

// The per-frame RMS of the displacement map (|p - p̂| / bbox diagonal), one value per frame;
// empty when the maps are empty or inconsistent.
std::vector<double> PerFrameRmsDisplacement(const VertexErrorMaps& maps);
// The per-frame KG of the outcome (percent, one value per frame; EncodeOutcome::frames); empty
// when the outcome has none.
std::vector<double> PerFrameKg(const EncodeOutcome& outcome);
// The frame with the largest finite value (the first of equals); -1 when there is none.
int WorstFrame(std::span<const double> values);
// The frame whose finite value is the median (the lower median for an even count); -1 when there
// is none.
int MedianFrame(std::span<const double> values);

}  // namespace famc::widgets

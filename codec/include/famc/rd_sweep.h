// famc/rd_sweep.h: rate-distortion sweeps over the encoder's parameters, sharing cached stages.
//
// The sweep runs the staged Encoder for every cluster count (segmentation outermost) and residual
// level qr, measures every point against the original (KG, and STED when asked), and returns all
// points. The default search (RdSearch::kJoint) finds qt and qw jointly with qr: for each cluster
// count and qr it descends from the previous qr's best (qt, qw) one step at a time (qw +-1 first,
// which reuses the cached transforms, then qt +-1) while the Lagrangian cost
//   J = SSE + λ bits,  SSE = Σ |A - Â|² (= (KG / 100)² |A - E(A)|²),  λ = (ln 2 / 6) Δ_R²
// (the high-rate slope of the residual quantiser of step Δ_R) decreases, within the qt and qw
// bounds. qr = 0 (no residuals) tries a few qt at the best qw. RdSearch::kGrid is the fixed grid
// qt = qr + offset x qw values. Not thread-safe per Encoder; cancel through the ProgressContext.
#pragma once

#include <cstdint>
#include <vector>

#include "famc/encoder.h"
#include "famc/options.h"
#include "famc/progress.h"
#include "famc/status.h"

namespace famc {

enum class RdSearch : uint8_t {
  kJoint = 0,  // coordinate descent over (qt, qw) per cluster count and qr (see above)
  kGrid = 1,   // qt = qr + offset for every offset x every qw value
};

struct RdSweepOptions {
  EncoderOptions base;                  // improvements, modes, seed, threads, key bits
  std::vector<int32_t> cluster_counts;  // empty: a default set derived from the vertex count
  std::vector<int> qr_values;           // empty: 5..13 (0 is always tried too)
  // Quarter bits (1..3) also tried with every qr > 0 swept: qr + q / 4 (EncoderOptions::
  // qr_quarters), residual steps between the integer ones. Empty: integer qr only.
  std::vector<int> qr_quarters;
  RdSearch search = RdSearch::kJoint;
  // kGrid only:
  std::vector<int> qt_offsets;  // qt = qr + offset (for qr = 0: qt = 8 + offset); empty: {2, 4}
  std::vector<int> qw_values;   // empty: {5, 7}
  // kJoint only: bounds of the descent (clamped to the options' ranges) and its steps per qr.
  int qt_min = 4, qt_max = 20;
  int qw_min = 6, qw_max = 12;
  int max_descent_steps = 6;
  bool measure_sted = true;  // STED (s, t) of every point, not only KG
};

struct RdPoint {
  EncoderOptions options;
  uint64_t bytes = 0;
  double bpfv = 0, bpfv_no_key = 0;
  double kg = 0;
  double sted = -1, sted_s = -1, sted_t = -1;  // -1: not measured
  int32_t clusters = 0;
  double encode_seconds = 0;
};

struct RdSweepResult {
  std::vector<RdPoint> points;  // every point tried, in sweep order
  // ParetoFront(points, &RdPoint::bpfv_no_key, &RdPoint::kg) (famc/rd_curve.h).
  std::vector<RdPoint> front;
};

// Encodes one parameter set through `encoder` (cached stages) and measures it: KG always, STED
// (s, t) when `measure_sted`.
StatusOr<RdPoint> EvaluateRdPoint(Encoder& encoder, const EncoderOptions& options,
                                  bool measure_sted);

// The Lagrangian cost of a point (see above): SSE + λ bits with λ = (ln 2 / 6) step², where
// `energy` = |A - E(A)|² of the original (OriginalEnergy).
double RdLagrangianCost(const RdPoint& point, double energy, double step);
// |A - E(A)|²: the squared distance of every position to its frame's centroid, summed.
double OriginalEnergy(const Animation& animation);

// The default cluster counts for an animation with `vertex_count` vertices.
std::vector<int32_t> DefaultClusterCounts(int32_t vertex_count);

StatusOr<RdSweepResult> RunRdSweep(Encoder& encoder, const RdSweepOptions& options,
                                   const ProgressContext& progress = {});

}  // namespace famc

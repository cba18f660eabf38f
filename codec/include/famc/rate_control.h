// famc/rate_control.h: encoding at a target rate or a target quality (docs/DESIGN.md 4.9).
//
// EncodeAtTargetRate searches the encoder's parameters (cluster count, qt, qw, qr including "no
// residuals", residual mode) for the lowest KG whose WHOLE-FILE rate (key frame included) is at
// or under the target: first the rd sweep of `sweep` (RunRdSweep: the joint search of famc rd by
// default, or its grid), then a local refinement around the best point (one parameter at a
// time, while it improves). Every candidate is encoded through the same
// staged Encoder, so most stages come from its cache. The result's rate is never above the
// target; kInvalidArgument when no parameters reach it. Not thread-safe per Encoder.
#pragma once

#include "famc/encoder.h"
#include "famc/rd_sweep.h"

namespace famc {

struct RateControlOptions {
  double target_bpfv = 1.0;  // whole file
  RdSweepOptions sweep;      // base options (improvements, modes) and the initial sweep
  int max_refinement_steps = 24;
};

struct RateControlResult {
  RdPoint best;          // the chosen parameters and their measures
  EncodeResult encoded;  // the stream for them
  int candidates = 0;    // encodes evaluated
};

StatusOr<RateControlResult> EncodeAtTargetRate(Encoder& encoder, const RateControlOptions& options,
                                               const ProgressContext& progress = {});

// The quality measure a target quality is given in.
enum class QualityMeasure {
  kKg,    // Karni-Gotsman error, percent
  kSted,  // STED, dimensionless
};
const char* QualityMeasureName(QualityMeasure measure);  // "KG", "STED"

struct QualityControlOptions {
  QualityMeasure measure = QualityMeasure::kKg;
  double target = 0.2;   // the chosen point's measure is at or under it (same units)
  RdSweepOptions sweep;  // base options (improvements, modes) and the initial sweep
  int max_refinement_steps = 24;
};

// The mirror of EncodeAtTargetRate: the LOWEST WHOLE-FILE rate whose measure (KG, or STED, which
// every candidate then also pays for) is at or under the target: the same sweep, then the same
// local refinement, accepting a neighbour that reaches the target at a lower rate. The result's
// measure is never above the target; kInvalidArgument for a target that is not positive and
// finite or that no parameters reach (the message gives the lowest value found).
StatusOr<RateControlResult> EncodeAtTargetQuality(Encoder& encoder,
                                                  const QualityControlOptions& options,
                                                  const ProgressContext& progress = {});

}  // namespace famc

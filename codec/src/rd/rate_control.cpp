#include "famc/rate_control.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <set>
#include <string>

#include "famc/metrics.h"
#include "famc/option_table.h"
#include "rd/parameter_search.h"

namespace famc {

namespace {

using rd_internal::KeyOf;
using rd_internal::ParamKey;

// The initial sweep, `sweep.search` as given (famc rd's joint search by default, so that rate
// control starts from the points that famc rd's front is made of), reporting the first 80 % of
// `progress`.
StatusOr<RdSweepResult> SweepGrid(Encoder& encoder, RdSweepOptions sweep, bool measure_sted,
                                  const ProgressContext& progress) {
  sweep.measure_sted = measure_sted;
  ProgressContext sweep_progress;
  sweep_progress.cancel = progress.cancel;
  if (progress.progress)
    sweep_progress.progress = [&](double f, std::string_view s) { progress.Report(0.8 * f, s); };
  return RunRdSweep(encoder, sweep, sweep_progress);
}

using Feasible = std::function<bool(const RdPoint&)>;

// The grid's best point by `prefers` among those `feasible`; null when none is.
const RdPoint* BestFeasible(const RdSweepResult& grid, const Feasible& feasible,
                            const rd_internal::Prefers& prefers) {
  const RdPoint* best = nullptr;
  for (const RdPoint& p : grid.points) {
    if (feasible(p) && (!best || prefers(p, *best))) best = &p;
  }
  return best;
}

// From `best` of the grid, the local refinement, then the final encode and its full measures.
StatusOr<RateControlResult> SearchFrom(Encoder& encoder, const RdSweepResult& grid,
                                       const RdPoint& best, const Feasible& feasible,
                                       const rd_internal::Prefers& prefers, bool measure_sted,
                                       int max_steps, const ProgressContext& progress) {
  RateControlResult result;
  result.candidates = static_cast<int>(grid.points.size());
  std::set<ParamKey> tried;
  for (const RdPoint& p : grid.points) tried.insert(KeyOf(p.options));
  auto accept = [&](const RdPoint& candidate, const RdPoint& current) {
    return feasible(candidate) && prefers(candidate, current);
  };
  FAMC_ASSIGN_OR_RETURN(const RdPoint chosen,
                        rd_internal::RefineLocally(encoder, best, accept, measure_sted, max_steps,
                                                   tried, result.candidates, progress, 0.8));
  FAMC_ASSIGN_OR_RETURN(result.encoded, encoder.Encode(chosen.options));
  FAMC_ASSIGN_OR_RETURN(result.best, EvaluateRdPoint(encoder, chosen.options, true));
  progress.Report(1.0, "rate control");
  return result;
}

double MeasureOf(const RdPoint& point, QualityMeasure measure) {
  return measure == QualityMeasure::kKg ? point.kg : point.sted;
}

}  // namespace

StatusOr<RateControlResult> EncodeAtTargetRate(Encoder& encoder, const RateControlOptions& options,
                                               const ProgressContext& progress) {
  if (!(options.target_bpfv > 0) || !std::isfinite(options.target_bpfv)) {
    return InvalidArgumentError("target bpfv must be positive");
  }
  FAMC_ASSIGN_OR_RETURN(const RdSweepResult grid,
                        SweepGrid(encoder, options.sweep, false, progress));
  const double target = options.target_bpfv;
  const Feasible feasible = [target](const RdPoint& p) { return p.bpfv <= target; };
  const rd_internal::Prefers lower_kg = [](const RdPoint& a, const RdPoint& b) {
    return a.kg < b.kg;
  };
  const RdPoint* best = BestFeasible(grid, feasible, lower_kg);
  if (best == nullptr) {
    double lowest = 1e300;
    for (const RdPoint& p : grid.points) lowest = std::min(lowest, p.bpfv);
    return InvalidArgumentError("no parameters reach " + std::to_string(target) +
                                " bpfv (the lowest rate found is " + std::to_string(lowest) +
                                " bpfv, key frame included)");
  }
  return SearchFrom(encoder, grid, *best, feasible, lower_kg, false, options.max_refinement_steps,
                    progress);
}

const char* QualityMeasureName(QualityMeasure measure) {
  return measure == QualityMeasure::kKg ? "KG" : "STED";
}

StatusOr<RateControlResult> EncodeAtTargetQuality(Encoder& encoder,
                                                  const QualityControlOptions& options,
                                                  const ProgressContext& progress) {
  if (!(options.target > 0) || !std::isfinite(options.target)) {
    return InvalidArgumentError(std::string("target ") + QualityMeasureName(options.measure) +
                                " must be positive and finite");
  }
  const bool sted = options.measure == QualityMeasure::kSted;
  FAMC_ASSIGN_OR_RETURN(const RdSweepResult grid,
                        SweepGrid(encoder, options.sweep, sted, progress));
  const double target = options.target;
  const QualityMeasure measure = options.measure;
  const Feasible feasible = [=](const RdPoint& p) { return MeasureOf(p, measure) <= target; };
  const rd_internal::Prefers lower_rate = [=](const RdPoint& a, const RdPoint& b) {
    return a.bpfv != b.bpfv ? a.bpfv < b.bpfv : MeasureOf(a, measure) < MeasureOf(b, measure);
  };
  const RdPoint* best = BestFeasible(grid, feasible, lower_rate);
  if (best == nullptr) {
    double lowest = 1e300;
    for (const RdPoint& p : grid.points) lowest = std::min(lowest, MeasureOf(p, measure));
    return InvalidArgumentError(std::string("no parameters reach ") + QualityMeasureName(measure) +
                                " " + std::to_string(target) + " (the lowest found is " +
                                std::to_string(lowest) + ")");
  }
  return SearchFrom(encoder, grid, *best, feasible, lower_rate, sted, options.max_refinement_steps,
                    progress);
}

}  // namespace famc

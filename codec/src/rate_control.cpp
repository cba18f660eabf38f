#include "famc/rate_control.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <tuple>

#include "famc/metrics.h"

namespace famc {

namespace {

using ParamKey = std::tuple<int32_t, int, int, int, int>;
ParamKey KeyOf(const EncoderOptions& o) {
  return {o.target_clusters, o.qt, o.qw, o.qr, static_cast<int>(o.residual_mode)};
}

}  // namespace

StatusOr<RateControlResult> EncodeAtTargetRate(Encoder& encoder, const RateControlOptions& options,
                                               const ProgressContext& progress) {
  if (!(options.target_bpfv > 0))
    return InvalidArgumentError("target bpfv must be positive");
  RdSweepOptions sweep = options.sweep;
  sweep.measure_sted = false;
  ProgressContext sweep_progress;
  sweep_progress.cancel = progress.cancel;
  if (progress.progress)
    sweep_progress.progress = [&](double f, std::string_view s) { progress.Report(0.8 * f, s); };
  FAMC_ASSIGN_OR_RETURN(const RdSweepResult grid, RunRdSweep(encoder, sweep, sweep_progress));

  RateControlResult result;
  result.candidates = static_cast<int>(grid.points.size());
  std::set<ParamKey> tried;
  const RdPoint* best = nullptr;
  for (const RdPoint& p : grid.points) {
    tried.insert(KeyOf(p.options));
    if (p.bpfv <= options.target_bpfv && (!best || p.kg < best->kg)) best = &p;
  }
  if (!best) {
    double lowest = 1e300;
    for (const RdPoint& p : grid.points) lowest = std::min(lowest, p.bpfv);
    return InvalidArgumentError("no parameters reach " + std::to_string(options.target_bpfv) +
                                " bpfv (the lowest rate found is " + std::to_string(lowest) +
                                " bpfv, key frame included)");
  }
  RdPoint current = *best;

  // Local refinement: one parameter at a time, accept any improvement that stays under the target.
  auto evaluate = [&](const EncoderOptions& eo) -> StatusOr<RdPoint> {
    FAMC_ASSIGN_OR_RETURN(EncodeResult enc, encoder.Encode(eo));
    FAMC_ASSIGN_OR_RETURN(const ErrorMeasures m, MeasureError(encoder.animation(), enc.reconstruction));
    RdPoint p;
    p.options = eo;
    p.bytes = enc.stats.bytes;
    p.bpfv = enc.stats.bpfv;
    p.bpfv_no_key = enc.stats.bpfv_no_key;
    p.kg = m.kg;
    p.sted = m.sted;
    p.sted_s = m.sted_s;
    p.sted_t = m.sted_t;
    p.clusters = enc.stats.clusters;
    p.encode_seconds = enc.stats.seconds;
    return p;
  };
  for (int step = 0; step < options.max_refinement_steps; ++step) {
    if (progress.cancelled()) return CancelledError("rate control cancelled");
    progress.Report(0.8 + 0.2 * step / options.max_refinement_steps, "rate control");
    std::vector<EncoderOptions> moves;
    const EncoderOptions& o = current.options;
    for (int d : {-1, 1}) {
      EncoderOptions m = o;
      m.qr = std::clamp(o.qr + d, 0, 24);
      moves.push_back(m);
      m = o;
      m.qt = std::clamp(o.qt + d, 1, 24);
      moves.push_back(m);
      m = o;
      m.qw = std::clamp(o.qw + d, 1, 20);
      moves.push_back(m);
      m = o;
      m.qr = std::clamp(o.qr + d, 0, 24);
      m.qt = std::clamp(o.qt + d, 1, 24);
      moves.push_back(m);
    }
    for (double f : {0.7, 1.4}) {
      EncoderOptions m = o;
      m.target_clusters = std::clamp<int32_t>(static_cast<int32_t>(std::lround(o.target_clusters * f)), 1,
                                              encoder.animation().vertex_count);
      moves.push_back(m);
    }
    {
      EncoderOptions m = o;
      m.residual_mode = o.residual_mode == ResidualMode::kDct ? ResidualMode::kTemporal : ResidualMode::kDct;
      if (o.qr > 0) moves.push_back(m);
    }
    bool improved = false;
    for (const EncoderOptions& m : moves) {
      if (!tried.insert(KeyOf(m)).second) continue;
      FAMC_ASSIGN_OR_RETURN(const RdPoint p, evaluate(m));
      ++result.candidates;
      if (p.bpfv <= options.target_bpfv && p.kg < current.kg) {
        current = p;
        improved = true;
      }
    }
    if (!improved) break;
  }
  FAMC_ASSIGN_OR_RETURN(result.encoded, encoder.Encode(current.options));
  FAMC_ASSIGN_OR_RETURN(result.best, evaluate(current.options));
  progress.Report(1.0, "rate control");
  return result;
}

}  // namespace famc

#include "rd/parameter_search.h"

#include <algorithm>
#include <cmath>

#include "famc/option_table.h"

namespace famc::rd_internal {

ParamKey KeyOf(const EncoderOptions& o) {
  return {o.target_clusters, o.qt, o.qw, o.qr, static_cast<int>(o.residual_mode)};
}

std::vector<EncoderOptions> NeighbourOptions(const EncoderOptions& o, int32_t vertex_count) {
  auto apply = [&](EncoderOptions m, int param, int d) {
    switch (param) {
      case 0:
        m.qr = ClampToOptionRange("qr", m.qr + d);
        break;
      case 1:
        m.qt = ClampToOptionRange("qt", m.qt + d);
        break;
      case 2:
        m.qw = ClampToOptionRange("qw", m.qw + d);
        break;
      default:
        m.target_clusters = std::clamp<int32_t>(
            static_cast<int32_t>(std::lround(m.target_clusters * (d > 0 ? 1.4 : 0.7))), 1,
            vertex_count);
    }
    return m;
  };
  std::vector<EncoderOptions> moves;
  for (int a = 0; a < 4; ++a)
    for (int d : {-1, 1}) {
      moves.push_back(apply(o, a, d));
      for (int b = a + 1; b < 4; ++b) moves.push_back(apply(apply(o, a, d), b, -d));
    }
  EncoderOptions both = o;
  both.qr = ClampToOptionRange("qr", o.qr + 1);
  both.qt = ClampToOptionRange("qt", o.qt + 1);
  moves.push_back(both);
  // dct <-> temporal; the format-2 modes (lift, the LD modes, auto) are the caller's choice.
  if (o.qr > 0 &&
      (o.residual_mode == ResidualMode::kDct || o.residual_mode == ResidualMode::kTemporal)) {
    EncoderOptions other = o;
    other.residual_mode =
        o.residual_mode == ResidualMode::kDct ? ResidualMode::kTemporal : ResidualMode::kDct;
    moves.push_back(other);
  }
  return moves;
}

StatusOr<RdPoint> RefineLocally(Encoder& encoder, RdPoint current, const Prefers& prefers,
                                bool measure_sted, int max_steps, std::set<ParamKey>& tried,
                                int& candidates, const ProgressContext& progress,
                                double progress_begin) {
  const int32_t vertex_count = encoder.animation().vertex_count;
  for (int step = 0; step < max_steps; ++step) {
    if (progress.cancelled()) return CancelledError("rate control cancelled");
    progress.Report(progress_begin + (1 - progress_begin) * step / max_steps, "rate control");
    bool improved = false;
    for (const EncoderOptions& m : NeighbourOptions(current.options, vertex_count)) {
      if (!tried.insert(KeyOf(m)).second) continue;
      FAMC_ASSIGN_OR_RETURN(const RdPoint p, EvaluateRdPoint(encoder, m, measure_sted));
      ++candidates;
      if (prefers(p, current)) {
        current = p;
        improved = true;
      }
    }
    if (!improved) break;
  }
  return current;
}

}  // namespace famc::rd_internal

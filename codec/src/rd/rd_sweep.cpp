#include "famc/rd_sweep.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>

#include "bitstream/stream_format.h"
#include "famc/metrics.h"
#include "famc/option_table.h"
#include "famc/rd_curve.h"

namespace famc {

std::vector<int32_t> DefaultClusterCounts(int32_t vertex_count) {
  std::vector<int32_t> out;
  for (int32_t k : {8, 24, 64})
    out.push_back(std::clamp<int32_t>(k, 1, std::max(1, vertex_count / 4)));
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

StatusOr<RdPoint> EvaluateRdPoint(Encoder& encoder, const EncoderOptions& options,
                                  bool measure_sted) {
  FAMC_ASSIGN_OR_RETURN(EncodeResult enc, encoder.Encode(options));
  RdPoint p;
  if (measure_sted) {
    FAMC_ASSIGN_OR_RETURN(const ErrorMeasures m,
                          MeasureError(encoder.animation(), enc.reconstruction));
    p.kg = m.kg;
    p.sted = m.sted;
    p.sted_s = m.sted_s;
    p.sted_t = m.sted_t;
  } else {
    FAMC_ASSIGN_OR_RETURN(p.kg, KarniGotsmanError(encoder.animation(), enc.reconstruction));
  }
  p.options = options;
  p.bytes = enc.stats.bytes;
  p.bpfv = enc.stats.bpfv;
  p.bpfv_no_key = enc.stats.bpfv_no_key;
  p.clusters = enc.stats.clusters;
  p.encode_seconds = enc.stats.seconds;
  return p;
}

double OriginalEnergy(const Animation& a) {
  double energy = 0;
  for (int32_t f = 0; f < a.frame_count; ++f) {
    double c[3] = {0, 0, 0};
    for (int32_t v = 0; v < a.vertex_count; ++v)
      for (int k = 0; k < 3; ++k) c[k] += a.position(f, v)[k];
    for (double& x : c) x /= std::max(1, a.vertex_count);
    for (int32_t v = 0; v < a.vertex_count; ++v)
      for (int k = 0; k < 3; ++k) {
        const double d = a.position(f, v)[k] - c[k];
        energy += d * d;
      }
  }
  return energy;
}

double RdLagrangianCost(const RdPoint& p, double energy, double step) {
  const double sse = (p.kg / 100.0) * (p.kg / 100.0) * energy;
  return sse + std::numbers::ln2 / 6 * step * step * 8.0 * static_cast<double>(p.bytes);
}

namespace {

// A residual level: qr and its quarter bits, in increasing step fineness.
struct Level {
  int qr = 0, quarters = 0;
  auto operator<=>(const Level&) const = default;
};

std::vector<Level> QrLevels(const RdSweepOptions& o) {
  std::vector<int> qrs = o.qr_values;
  if (qrs.empty())
    for (int q = 5; q <= 13; ++q) qrs.push_back(q);
  if (std::find(qrs.begin(), qrs.end(), 0) == qrs.end()) qrs.insert(qrs.begin(), 0);
  std::vector<Level> levels;
  for (int qr : qrs) {
    levels.push_back({qr, 0});
    if (qr == 0) continue;
    for (int q : o.qr_quarters)
      if (q >= 1 && q <= 3) levels.push_back({qr, q});
  }
  return levels;
}

// One point of the sweep, evaluated through the shared Encoder.
struct Setting {
  int32_t k;
  int qt, qw;
  Level level;
  auto operator<=>(const Setting&) const = default;
};

class Sweeper {
 public:
  Sweeper(Encoder& encoder, const RdSweepOptions& o, const ProgressContext& progress,
          size_t expected)
      : encoder_(encoder), o_(o), progress_(progress), expected_(std::max<size_t>(1, expected)) {}

  // The point of `s`, encoding it unless it was evaluated already.
  StatusOr<RdPoint> Evaluate(const Setting& s) {
    auto it = index_.find(s);
    if (it != index_.end()) return result_.points[it->second];
    if (progress_.cancelled()) return CancelledError("rate-distortion sweep cancelled");
    progress_.Report(std::min(0.99, static_cast<double>(result_.points.size()) / expected_),
                     "rd sweep");
    EncoderOptions eo = o_.base;
    eo.target_clusters = s.k;
    eo.qt = s.qt;
    eo.qw = s.qw;
    eo.qr = s.level.qr;
    eo.qr_quarters = s.level.quarters;
    FAMC_ASSIGN_OR_RETURN(RdPoint p, EvaluateRdPoint(encoder_, eo, o_.measure_sted));
    index_.emplace(s, result_.points.size());
    result_.points.push_back(p);
    return p;
  }
  RdSweepResult Take() {
    result_.front = ParetoFront(result_.points, &RdPoint::bpfv_no_key, &RdPoint::kg);
    progress_.Report(1.0, "rd sweep");
    return std::move(result_);
  }

 private:
  Encoder& encoder_;
  const RdSweepOptions& o_;
  const ProgressContext& progress_;
  size_t expected_;
  std::map<Setting, size_t> index_;
  RdSweepResult result_;
};

Status RunGrid(Sweeper& sweeper, const RdSweepOptions& o, const std::vector<int32_t>& counts) {
  const std::vector<Level> levels = QrLevels(o);
  const std::vector<int> offsets = o.qt_offsets.empty() ? std::vector<int>{2, 4} : o.qt_offsets;
  const std::vector<int> qws = o.qw_values.empty() ? std::vector<int>{5, 7} : o.qw_values;
  // Cache-friendly order: for each cluster count and qt, qw, every qr.
  for (int32_t k : counts)
    for (int off : offsets) {
      auto qt_of = [&](int qr) { return ClampToOptionRange("qt", qr == 0 ? 8 + off : qr + off); };
      std::vector<int> qts;
      for (const Level& l : levels) qts.push_back(qt_of(l.qr));
      std::sort(qts.begin(), qts.end());
      qts.erase(std::unique(qts.begin(), qts.end()), qts.end());
      for (int qt : qts)
        for (int qw : qws)
          for (const Level& l : levels)
            if (qt_of(l.qr) == qt) FAMC_RETURN_IF_ERROR(sweeper.Evaluate({k, qt, qw, l}).status());
    }
  return Status::Ok();
}

// Coordinate descent of RdLagrangianCost over (qt, qw) for every cluster count and qr > 0, each
// qr starting from the previous one's best offsets; qr = 0 tries qt in {best qt - 2 .. + 2} of
// the lowest qr at its qw.
Status RunJoint(Sweeper& sweeper, const RdSweepOptions& o, const std::vector<int32_t>& counts,
                double diagonal, double energy) {
  std::vector<Level> levels = QrLevels(o);
  std::sort(levels.begin(), levels.end());
  const int qt_lo = ClampToOptionRange("qt", o.qt_min);
  const int qt_hi = std::max(qt_lo, ClampToOptionRange("qt", o.qt_max));
  const int qw_lo = ClampToOptionRange("qw", o.qw_min);
  const int qw_hi = std::max(qw_lo, ClampToOptionRange("qw", o.qw_max));
  for (int32_t k : counts) {
    int qt_offset = 2, qw = std::clamp(7, qw_lo, qw_hi);
    Setting lowest{k, 0, 0, {-1, 0}};
    for (const Level& level : levels) {
      if (level.qr == 0) continue;
      const int qr = level.qr;
      const double step = ResidualStep(diagonal, qr, level.quarters);
      Setting best{k, std::clamp(qr + qt_offset, qt_lo, qt_hi), qw, level};
      FAMC_ASSIGN_OR_RETURN(const RdPoint first, sweeper.Evaluate(best));
      double best_cost = RdLagrangianCost(first, energy, step);
      for (int step_count = 0; step_count < o.max_descent_steps; ++step_count) {
        const Setting around = best;
        const Setting moves[4] = {{k, around.qt, around.qw - 1, level},
                                  {k, around.qt, around.qw + 1, level},
                                  {k, around.qt - 1, around.qw, level},
                                  {k, around.qt + 1, around.qw, level}};
        for (const Setting& m : moves) {
          if (m.qt < qt_lo || m.qt > qt_hi || m.qw < qw_lo || m.qw > qw_hi) continue;
          FAMC_ASSIGN_OR_RETURN(const RdPoint q, sweeper.Evaluate(m));
          const double cost = RdLagrangianCost(q, energy, step);
          if (cost < best_cost) {
            best_cost = cost;
            best = m;
          }
        }
        if (best == around) break;
      }
      qt_offset = best.qt - qr;
      qw = best.qw;
      if (lowest.level.qr < 0) lowest = best;
    }
    if (!levels.empty() && levels.front().qr == 0) {
      const bool found = lowest.level.qr > 0;
      const int base_qt = found ? lowest.qt : 10, base_qw = found ? lowest.qw : qw;
      for (int qt = base_qt - 2; qt <= base_qt + 2; qt += 2)
        if (qt >= qt_lo && qt <= qt_hi)
          FAMC_RETURN_IF_ERROR(sweeper.Evaluate({k, qt, base_qw, Level{}}).status());
    }
  }
  return Status::Ok();
}

}  // namespace

StatusOr<RdSweepResult> RunRdSweep(Encoder& encoder, const RdSweepOptions& o,
                                   const ProgressContext& progress) {
  const Animation& original = encoder.animation();
  const std::vector<int32_t> counts =
      o.cluster_counts.empty() ? DefaultClusterCounts(original.vertex_count) : o.cluster_counts;
  const size_t qr_count = QrLevels(o).size();
  if (o.search == RdSearch::kGrid) {
    const size_t grid = counts.size() * qr_count * std::max<size_t>(1, o.qt_offsets.size()) *
                        std::max<size_t>(1, o.qw_values.size());
    Sweeper sweeper(encoder, o, progress, grid);
    FAMC_RETURN_IF_ERROR(RunGrid(sweeper, o, counts));
    return sweeper.Take();
  }
  Sweeper sweeper(encoder, o, progress, counts.size() * qr_count * 6);
  double diagonal = FrameBoundingBoxDiagonal(original, 0);
  if (!(diagonal > 0)) diagonal = 1;
  FAMC_RETURN_IF_ERROR(RunJoint(sweeper, o, counts, diagonal, OriginalEnergy(original)));
  return sweeper.Take();
}

}  // namespace famc

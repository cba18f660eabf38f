// Support of bench_improvements: the paper's Table 1 figures and rate intervals, curve clipping,
// seed statistics and the comparison of two sweeps (Table 2 measure and BD-rate, KG and STED).
#pragma once

#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "famc/rd_curve.h"
#include "famc/rd_sweep.h"

namespace famc::bench {

// Petřík & Váša, Table 1: six (bpfv, KG) and six (bpfv, STED x 1000) points per sequence for the
// original and the adjusted FAMC.
struct PaperSequence {
  std::vector<RdCurvePoint> original_kg, adjusted_kg, original_sted, adjusted_sted;
};
// "dance", "chicken-crossing" (the paper's "chicken") or "cow"; nullopt otherwise.
std::optional<PaperSequence> PaperData(const std::string& sequence);
// The rate interval both of the paper's curves cover, for KG or STED.
std::pair<double, double> PaperInterval(const PaperSequence& paper, bool sted);

// The part of `curve` (sorted by rate) inside [lo, hi], with interpolated end points where the
// curve crosses the bounds.
std::vector<RdCurvePoint> ClipCurve(const std::vector<RdCurvePoint>& curve, double lo, double hi);
// The curve's distortion at `rate` (piecewise linear), or NaN outside it.
double DistortionAt(const std::vector<RdCurvePoint>& curve, double rate);

// Pareto front of (bpfv_no_key, KG or STED) of a sweep's points.
std::vector<RdCurvePoint> Front(const std::vector<RdPoint>& points, bool sted);

// Table 2 measure and BD-rate of b against a (NaN and a message when not computable).
struct Measures {
  double table2 = NAN, bd_rate = NAN;
  std::string error;
};
Measures Compare(const std::vector<RdCurvePoint>& a, const std::vector<RdCurvePoint>& b);

// Mean, min and max of the finite values.
struct Spread {
  double mean = NAN, min = NAN, max = NAN;
  int count = 0;
};
Spread SpreadOf(const std::vector<double>& values);
// "+12.34" or "+12.34 (+10.1..+14.2)" when there are several values; "n/a" when none.
std::string SpreadText(const Spread& s);
std::string Percent(double x);
std::string CurveText(const std::vector<RdCurvePoint>& curve);

}  // namespace famc::bench

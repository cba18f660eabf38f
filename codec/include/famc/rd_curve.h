// famc/rd_curve.h: rate-distortion curves and how two of them compare.
//
// A curve is a set of (rate, distortion) points in any order, e.g. bpfv and KG or STED. The
// comparisons sort the points by rate themselves. Units are whatever the caller uses, the same
// for both curves. All functions are pure and thread-safe.
//
// Errors (InvalidArgument, naming the curve and point): fewer than 2 points, a non-finite or
// non-positive rate or distortion, two points with the same rate (or, for the BD-rate, the same
// distortion; apply ParetoFront first to clean a sweep), or curves whose ranges do not overlap.
#pragma once

#include <cstddef>
#include <functional>
#include <ranges>
#include <span>
#include <vector>

#include "famc/status.h"

namespace famc {

// One point of a curve. (Not called RdPoint: famc/rd_sweep.h already defines famc::RdPoint, the
// full record of one encoder run; use {p.bpfv_no_key, p.kg} to build a curve from a sweep.)
struct RdCurvePoint {
  double rate = 0;        // e.g. bits per frame and vertex
  double distortion = 0;  // e.g. KG or STED; lower is better
};

// The Pareto front of points i = 0..n-1 at (rates[i], distortions[i]), lower being better in both:
// the indices of the points that no other point beats (lower or equal rate and strictly lower
// distortion), by increasing rate with strictly decreasing distortion. Of several points with
// equal rate only the lowest distortion is kept; of exact duplicates, the first in input order.
// A point whose rate or distortion is NaN, infinite or negative is on no front (skipped: RdPoint
// marks an unmeasured STED with -1). The input needs no order. Precondition: equal sizes.
std::vector<size_t> ParetoFrontIndices(std::span<const double> rates,
                                       std::span<const double> distortions);

// The same front of any points (copies, in front order), the measures read by `rate` and
// `distortion`: member pointers or callables, e.g.
//   ParetoFront(sweep.points, &RdPoint::bpfv_no_key, &RdPoint::sted)
//   ParetoFront(points, &BenchPoint::bpfv, [](const BenchPoint& p) { return p.kg; })
template <std::ranges::random_access_range Points, class Rate, class Distortion>
std::vector<std::ranges::range_value_t<Points>> ParetoFront(const Points& points, Rate rate,
                                                            Distortion distortion) {
  std::vector<double> rates, distortions;
  for (const auto& p : points) {
    rates.push_back(static_cast<double>(std::invoke(rate, p)));
    distortions.push_back(static_cast<double>(std::invoke(distortion, p)));
  }
  std::vector<std::ranges::range_value_t<Points>> front;
  for (size_t i : ParetoFrontIndices(rates, distortions))
    front.push_back(std::ranges::begin(points)[static_cast<std::ptrdiff_t>(i)]);
  return front;
}

// The front of a curve's points by (rate, distortion).
std::vector<RdCurvePoint> ParetoFront(std::span<const RdCurvePoint> points);

// The paper's Table 2 measure: the mean over the shared rate interval [max(min rates),
// min(max rates)] of (D_a(R) - D_b(R)) / D_a(R), both curves interpolated piecewise linearly in
// rate. In percent; positive means curve b has the lower distortion. Integrated piece by piece
// with composite Simpson's rule (error far below 1e-9 for piecewise-linear curves).
StatusOr<double> MeanRelativeDistortionGap(std::span<const RdCurvePoint> a,
                                           std::span<const RdCurvePoint> b);

// Bjøntegaard delta rate of b against a, in percent: exp(mean over the shared quality interval of
// ln R_b(q) - ln R_a(q)) - 1, with quality q = -log10(distortion). ln R(q) is a least-squares
// cubic in q when the curve has at least 4 points, piecewise linear in q otherwise. Negative
// means b needs less rate for the same distortion.
StatusOr<double> BjontegaardDeltaRate(std::span<const RdCurvePoint> a,
                                      std::span<const RdCurvePoint> b);

}  // namespace famc

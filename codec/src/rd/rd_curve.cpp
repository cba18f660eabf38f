#include "famc/rd_curve.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <string>

namespace famc {

namespace {

// A curve as a function y(x), sorted by strictly increasing x.
struct Samples {
  std::vector<double> x, y;
};

Status CheckPoints(std::span<const RdCurvePoint> points, const char* name) {
  if (points.size() < 2)
    return InvalidArgumentError(std::string("RD curve ") + name + " has " +
                                std::to_string(points.size()) + " point(s); at least 2 are needed");
  for (size_t i = 0; i < points.size(); ++i) {
    const RdCurvePoint& p = points[i];
    if (!std::isfinite(p.rate) || !std::isfinite(p.distortion) || p.rate <= 0 || p.distortion <= 0)
      return InvalidArgumentError(std::string("RD curve ") + name + ", point " + std::to_string(i) +
                                  ": rate " + std::to_string(p.rate) + " and distortion " +
                                  std::to_string(p.distortion) + " must be finite and > 0");
  }
  return Status::Ok();
}

StatusOr<Samples> SortedSamples(std::vector<std::pair<double, double>> xy, const char* name,
                                const char* x_name) {
  std::sort(xy.begin(), xy.end());
  Samples s;
  for (size_t i = 0; i < xy.size(); ++i) {
    if (i > 0 && xy[i].first == xy[i - 1].first)
      return InvalidArgumentError(std::string("RD curve ") + name + " has two points with " +
                                  x_name + " " + std::to_string(xy[i].first));
    s.x.push_back(xy[i].first);
    s.y.push_back(xy[i].second);
  }
  return s;
}

// Piecewise-linear value at x; precondition: x within [x.front(), x.back()].
double Interpolate(const Samples& s, double x) {
  size_t hi = std::upper_bound(s.x.begin(), s.x.end(), x) - s.x.begin();
  hi = std::clamp<size_t>(hi, 1, s.x.size() - 1);
  const size_t lo = hi - 1;
  const double t = (x - s.x[lo]) / (s.x[hi] - s.x[lo]);
  return s.y[lo] + t * (s.y[hi] - s.y[lo]);
}

// Exact integral of the piecewise-linear curve over [lo, hi] (trapezoids on the clipped pieces).
double IntegratePiecewiseLinear(const Samples& s, double lo, double hi) {
  double sum = 0;
  for (size_t i = 0; i + 1 < s.x.size(); ++i) {
    const double a = std::max(lo, s.x[i]), b = std::min(hi, s.x[i + 1]);
    if (b <= a) continue;
    sum += (b - a) * (Interpolate(s, a) + Interpolate(s, b)) / 2;
  }
  return sum;
}

StatusOr<std::pair<double, double>> SharedInterval(const Samples& a, const Samples& b,
                                                   const char* x_name) {
  const double lo = std::max(a.x.front(), b.x.front());
  const double hi = std::min(a.x.back(), b.x.back());
  if (!(hi > lo))
    return InvalidArgumentError(
        std::string("the RD curves do not overlap in ") + x_name + ": a covers [" +
        std::to_string(a.x.front()) + ", " + std::to_string(a.x.back()) + "], b covers [" +
        std::to_string(b.x.front()) + ", " + std::to_string(b.x.back()) + "]");
  return std::make_pair(lo, hi);
}

// Integral over [lo, hi] of ln R(q): a least-squares cubic (in q centred on the samples' mean for
// conditioning) when there are at least 4 samples, otherwise piecewise linear.
double IntegrateLogRate(const Samples& s, double lo, double hi) {
  if (s.x.size() < 4) return IntegratePiecewiseLinear(s, lo, hi);
  double centre = 0;
  for (double q : s.x) centre += q;
  centre /= s.x.size();
  const Eigen::Index n = static_cast<Eigen::Index>(s.x.size());
  Eigen::MatrixXd vandermonde(n, 4);
  Eigen::VectorXd values(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double u = s.x[i] - centre;
    vandermonde(i, 0) = 1;
    vandermonde(i, 1) = u;
    vandermonde(i, 2) = u * u;
    vandermonde(i, 3) = u * u * u;
    values(i) = s.y[i];
  }
  const Eigen::Vector4d c = vandermonde.colPivHouseholderQr().solve(values);
  auto antiderivative = [&](double q) {
    const double u = q - centre;
    return u * (c(0) + u * (c(1) / 2 + u * (c(2) / 3 + u * c(3) / 4)));
  };
  return antiderivative(hi) - antiderivative(lo);
}

}  // namespace

std::vector<size_t> ParetoFrontIndices(std::span<const double> rates,
                                       std::span<const double> distortions) {
  auto measured = [](double v) { return std::isfinite(v) && v >= 0; };
  std::vector<size_t> order;
  for (size_t i = 0; i < rates.size() && i < distortions.size(); ++i)
    if (measured(rates[i]) && measured(distortions[i])) order.push_back(i);
  // Stable: exact duplicates keep their input order, and the first of them wins below.
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    return rates[a] != rates[b] ? rates[a] < rates[b] : distortions[a] < distortions[b];
  });
  std::vector<size_t> front;
  for (size_t i : order)
    if (front.empty() || distortions[i] < distortions[front.back()]) front.push_back(i);
  return front;
}

std::vector<RdCurvePoint> ParetoFront(std::span<const RdCurvePoint> points) {
  return ParetoFront(points, &RdCurvePoint::rate, &RdCurvePoint::distortion);
}

StatusOr<double> MeanRelativeDistortionGap(std::span<const RdCurvePoint> a,
                                           std::span<const RdCurvePoint> b) {
  FAMC_RETURN_IF_ERROR(CheckPoints(a, "a"));
  FAMC_RETURN_IF_ERROR(CheckPoints(b, "b"));
  auto by_rate = [](std::span<const RdCurvePoint> points) {
    std::vector<std::pair<double, double>> xy;
    for (const RdCurvePoint& p : points) xy.emplace_back(p.rate, p.distortion);
    return xy;
  };
  FAMC_ASSIGN_OR_RETURN(const Samples curve_a, SortedSamples(by_rate(a), "a", "rate"));
  FAMC_ASSIGN_OR_RETURN(const Samples curve_b, SortedSamples(by_rate(b), "b", "rate"));
  FAMC_ASSIGN_OR_RETURN(const auto interval, SharedInterval(curve_a, curve_b, "rate"));
  const auto [lo, hi] = interval;

  std::vector<double> breaks = {lo, hi};
  for (const Samples* s : {&curve_a, &curve_b})
    for (double x : s->x)
      if (x > lo && x < hi) breaks.push_back(x);
  std::sort(breaks.begin(), breaks.end());
  breaks.erase(std::unique(breaks.begin(), breaks.end()), breaks.end());

  auto gap = [&](double rate) {
    const double da = Interpolate(curve_a, rate);
    return (da - Interpolate(curve_b, rate)) / da;
  };
  // Composite Simpson's rule on each piece, where both curves are linear.
  constexpr int kIntervals = 64;
  double integral = 0;
  for (size_t i = 0; i + 1 < breaks.size(); ++i) {
    const double x0 = breaks[i], h = (breaks[i + 1] - x0) / kIntervals;
    double sum = gap(x0) + gap(breaks[i + 1]);
    for (int k = 1; k < kIntervals; ++k) sum += (k % 2 ? 4.0 : 2.0) * gap(x0 + k * h);
    integral += sum * h / 3;
  }
  return 100.0 * integral / (hi - lo);
}

StatusOr<double> BjontegaardDeltaRate(std::span<const RdCurvePoint> a,
                                      std::span<const RdCurvePoint> b) {
  FAMC_RETURN_IF_ERROR(CheckPoints(a, "a"));
  FAMC_RETURN_IF_ERROR(CheckPoints(b, "b"));
  auto by_quality = [](std::span<const RdCurvePoint> points) {
    std::vector<std::pair<double, double>> xy;
    for (const RdCurvePoint& p : points)
      xy.emplace_back(-std::log10(p.distortion), std::log(p.rate));
    return xy;
  };
  FAMC_ASSIGN_OR_RETURN(const Samples curve_a, SortedSamples(by_quality(a), "a", "quality"));
  FAMC_ASSIGN_OR_RETURN(const Samples curve_b, SortedSamples(by_quality(b), "b", "quality"));
  FAMC_ASSIGN_OR_RETURN(const auto interval, SharedInterval(curve_a, curve_b, "quality"));
  const auto [lo, hi] = interval;
  const double mean_log_ratio =
      (IntegrateLogRate(curve_b, lo, hi) - IntegrateLogRate(curve_a, lo, hi)) / (hi - lo);
  return 100.0 * (std::exp(mean_log_ratio) - 1.0);
}

}  // namespace famc

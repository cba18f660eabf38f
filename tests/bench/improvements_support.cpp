#include "improvements_support.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace famc::bench {

std::optional<PaperSequence> PaperData(const std::string& sequence) {
  // Table 1 of the paper, column by column (R in bpfv without the key frame, D).
  if (sequence == "dance")
    return PaperSequence{
        {{0.25, 2.50}, {0.57, 0.57}, {0.98, 0.22}, {1.30, 0.15}, {2.00, 0.08}, {2.61, 0.05}},
        {{0.25, 1.31}, {0.52, 0.43}, {0.90, 0.18}, {1.29, 0.12}, {1.86, 0.07}, {2.42, 0.04}},
        {{0.23, 0.79}, {0.43, 0.28}, {0.92, 0.17}, {1.50, 0.12}, {3.38, 0.06}, {4.57, 0.03}},
        {{0.22, 0.44}, {0.39, 0.23}, {0.67, 0.14}, {1.35, 0.10}, {3.01, 0.05}, {4.13, 0.03}}};
  if (sequence == "chicken-crossing")
    return PaperSequence{
        {{0.99, 4.33}, {2.52, 1.01}, {3.36, 0.56}, {4.46, 0.32}, {5.85, 0.19}, {7.38, 0.12}},
        {{0.86, 4.30}, {2.28, 0.99}, {3.24, 0.52}, {4.32, 0.27}, {5.75, 0.15}, {7.40, 0.07}},
        {{1.64, 1.70}, {2.30, 1.25}, {3.43, 0.81}, {4.43, 0.53}, {6.39, 0.26}, {7.40, 0.19}},
        {{1.50, 1.38}, {2.06, 1.04}, {2.73, 0.78}, {4.21, 0.37}, {6.05, 0.19}, {7.40, 0.10}}};
  if (sequence == "cow")
    return PaperSequence{
        {{0.49, 3.14}, {1.18, 1.19}, {1.46, 0.96}, {2.11, 0.69}, {3.13, 0.46}, {5.11, 0.26}},
        {{0.54, 2.39}, {1.11, 1.19}, {1.39, 0.96}, {2.01, 0.68}, {3.24, 0.40}, {5.01, 0.23}},
        {{0.68, 1.18}, {1.14, 0.97}, {1.59, 0.86}, {2.20, 0.76}, {3.13, 0.64}, {7.25, 0.36}},
        {{0.66, 1.13}, {1.06, 0.95}, {1.46, 0.84}, {2.04, 0.70}, {2.96, 0.57}, {6.85, 0.35}}};
  return std::nullopt;
}

std::pair<double, double> PaperInterval(const PaperSequence& p, bool sted) {
  const auto& a = sted ? p.original_sted : p.original_kg;
  const auto& b = sted ? p.adjusted_sted : p.adjusted_kg;
  return {std::max(a.front().rate, b.front().rate), std::min(a.back().rate, b.back().rate)};
}

namespace {
double Lerp(const RdCurvePoint& a, const RdCurvePoint& b, double rate) {
  const double t = (rate - a.rate) / (b.rate - a.rate);
  return a.distortion + t * (b.distortion - a.distortion);
}
}  // namespace

std::vector<RdCurvePoint> ClipCurve(const std::vector<RdCurvePoint>& c, double lo, double hi) {
  std::vector<RdCurvePoint> out;
  for (size_t i = 0; i < c.size(); ++i) {
    if (i > 0 && c[i - 1].rate < lo && c[i].rate > lo)
      out.push_back({lo, Lerp(c[i - 1], c[i], lo)});
    if (c[i].rate >= lo && c[i].rate <= hi) out.push_back(c[i]);
    if (i > 0 && c[i - 1].rate < hi && c[i].rate > hi)
      out.push_back({hi, Lerp(c[i - 1], c[i], hi)});
  }
  return out;
}

double DistortionAt(const std::vector<RdCurvePoint>& c, double rate) {
  for (size_t i = 0; i + 1 < c.size(); ++i)
    if (c[i].rate <= rate && rate <= c[i + 1].rate) return Lerp(c[i], c[i + 1], rate);
  return NAN;
}

std::vector<RdCurvePoint> Front(const std::vector<RdPoint>& points, bool sted) {
  std::vector<RdCurvePoint> all;
  for (const RdPoint& p : points) all.push_back({p.bpfv_no_key, sted ? p.sted : p.kg});
  return ParetoFront(all);
}

Measures Compare(const std::vector<RdCurvePoint>& a, const std::vector<RdCurvePoint>& b) {
  Measures m;
  auto table2 = MeanRelativeDistortionGap(a, b);
  auto bd = BjontegaardDeltaRate(a, b);
  if (table2.ok())
    m.table2 = *table2;
  else
    m.error = table2.status().ToString();
  if (bd.ok())
    m.bd_rate = *bd;
  else
    m.error += (m.error.empty() ? "" : "; ") + bd.status().ToString();
  return m;
}

Spread SpreadOf(const std::vector<double>& values) {
  Spread s;
  double sum = 0;
  for (double v : values) {
    if (!std::isfinite(v)) continue;
    s.min = s.count ? std::min(s.min, v) : v;
    s.max = s.count ? std::max(s.max, v) : v;
    sum += v;
    ++s.count;
  }
  if (s.count) s.mean = sum / s.count;
  return s;
}

std::string Percent(double x) {
  if (!std::isfinite(x)) return "n/a";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%+.2f", x);
  return buf;
}

std::string SpreadText(const Spread& s) {
  if (s.count == 0) return "n/a";
  if (s.count == 1) return Percent(s.mean);
  char buf[96];
  std::snprintf(buf, sizeof buf, "%+.2f (%+.1f..%+.1f)", s.mean, s.min, s.max);
  return buf;
}

std::string CurveText(const std::vector<RdCurvePoint>& curve) {
  std::ostringstream s;
  for (size_t i = 0; i < curve.size(); ++i)
    s << (i ? " " : "") << curve[i].rate << ":" << curve[i].distortion;
  return s.str();
}

}  // namespace famc::bench

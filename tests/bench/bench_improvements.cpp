// The improvements benchmark: for dance, chicken-crossing and cow (FAMC_UNPACKED_DATA or the
// shared data; each skipped when absent), rate-distortion sweeps of the original FAMC, the
// improved one and each improvement switched on alone, and the paper's Table 2 measure and the
// Bjontegaard delta rate of each against the original, in KG and in STED (rate = bpfv without
// the key frame). Also, on dance and cow, the 3.5 cross-product scale and the control-point basis
// variants of the improved codec against its defaults. Writes a CSV and a Markdown table.
//
//   bench_improvements [--md PATH] [--csv PATH] [--smoke] [--no-variants]
//
// Defaults: docs/improvements.md and docs/improvements.csv (relative to the working directory).
// In the Markdown file only the part between the "generated" markers is replaced, so notes
// written around it survive a re-run. --smoke: the bundled sample with a tiny grid (CTest).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "famc/io.h"
#include "famc/rd_curve.h"
#include "famc/rd_sweep.h"
#include "test_data.h"

namespace {

namespace fs = std::filesystem;
using famc::RdCurvePoint;
using famc::RdPoint;

constexpr char kBegin[] = "<!-- generated:begin (bench_improvements) -->";
constexpr char kEnd[] = "<!-- generated:end -->";

struct Config {
  std::string name;
  std::string reference;  // the config it is measured against
  std::function<void(famc::EncoderOptions&)> set;
};

std::vector<Config> MainConfigs() {
  using famc::Improvements;
  auto only = [](bool Improvements::*flag) {
    return [flag](famc::EncoderOptions& o) {
      o.improvements = Improvements::None();
      o.improvements.*flag = true;
    };
  };
  return {
      {"original", "", [](famc::EncoderOptions& o) { o.improvements = Improvements::None(); }},
      {"improved", "original",
       [](famc::EncoderOptions& o) { o.improvements = Improvements::All(); }},
      {"3.1 virtual-edges", "original", only(&Improvements::closest_virtual_edges)},
      {"3.2 neighbour-inclusion", "original", only(&Improvements::neighbour_inclusion)},
      {"3.3 renormalise", "original", only(&Improvements::sum_to_one_weights)},
      {"3.4 one-minus-w0", "original", only(&Improvements::one_minus_w0)},
      {"3.5 cross-product", "original", only(&Improvements::cross_product)},
  };
}

// Variants of the improved codec, measured against "improved" (kCentroidRadius, kRadius).
std::vector<Config> VariantConfigs() {
  return {
      {"improved, cross scale geometric", "improved",
       [](famc::EncoderOptions& o) {
         o.improvements = famc::Improvements::All();
         o.cross_product_scale = famc::CrossProductScale::kGeometricMean;
       }},
      {"improved, basis origin axes", "improved",
       [](famc::EncoderOptions& o) {
         o.improvements = famc::Improvements::All();
         o.basis = famc::ControlPointBasis::kOriginAxes;
       }},
  };
}

struct Run {
  std::string sequence, config, reference;
  std::vector<RdPoint> points;
  double seconds = 0;
};

struct Comparison {
  std::string sequence, config, reference, metric;
  double table2 = NAN, bd_rate = NAN;
  std::string error;
  std::vector<RdCurvePoint> curve;
};

double Distortion(const RdPoint& p, bool sted) { return sted ? p.sted : p.kg; }

// Pareto front of (bpfv_no_key, KG or STED) as a curve.
std::vector<RdCurvePoint> Front(const std::vector<RdPoint>& points, bool sted) {
  std::vector<RdCurvePoint> all;
  for (const RdPoint& p : points) all.push_back({p.bpfv_no_key, Distortion(p, sted)});
  return famc::ParetoFront(all);
}

std::string Shell(const char* command) {
  std::string out;
  if (FILE* pipe = popen(command, "r")) {
    char buffer[512];
    while (fgets(buffer, sizeof buffer, pipe)) out += buffer;
    pclose(pipe);
  }
  return out;
}

std::string Percent(double x) {
  if (!std::isfinite(x)) return "n/a";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%+.2f", x);
  return buf;
}

std::string CurveText(const std::vector<RdCurvePoint>& curve) {
  std::ostringstream s;
  for (size_t i = 0; i < curve.size(); ++i)
    s << (i ? " " : "") << curve[i].rate << ":" << curve[i].distortion;
  return s.str();
}

bool WriteCsv(const fs::path& path, const std::vector<Comparison>& rows) {
  if (path.has_parent_path()) fs::create_directories(path.parent_path());
  std::ofstream out(path);
  out << "sequence,config,reference,metric,table2_percent,bd_rate_percent,front_points"
         " (bpfv_no_key:distortion)\n";
  out.precision(6);
  for (const Comparison& c : rows) {
    out << c.sequence << ',' << c.config << ',' << c.reference << ',' << c.metric << ',';
    if (std::isfinite(c.table2)) out << c.table2;
    out << ',';
    if (std::isfinite(c.bd_rate)) out << c.bd_rate;
    out << ',' << CurveText(c.curve) << '\n';
  }
  return static_cast<bool>(out);
}

std::string MarkdownTable(const std::vector<Comparison>& rows, const std::vector<Run>& runs,
                          const std::string& grid, double total_seconds) {
  std::ostringstream md;
  char date[64];
  const std::time_t now = std::time(nullptr);
  std::strftime(date, sizeof date, "%Y-%m-%d %H:%M UTC", std::gmtime(&now));
  md << kBegin << "\n\n";
  md << "Generated by `bench_improvements` on " << date << " in " << std::lround(total_seconds)
     << " s.\n\nMachine: `nproc` = " << Shell("nproc | tr -d '\\n'") << "; `lscpu | head`:\n\n```\n"
     << Shell("lscpu | head") << "```\n\n"
     << "Grid per configuration (one Encoder each, the same grid for all): " << grid << ".\n"
     << "Rate = bpfv without the key frame. Table 2 = mean relative distortion improvement over "
        "the shared rate interval of the Pareto fronts, in percent (positive: better than the "
        "reference). BD-rate = Bjontegaard delta rate in percent (negative: fewer bits for the "
        "same distortion). n/a: the fronts do not overlap or have too few points.\n\n";
  md << "| sequence | configuration | vs | KG Table 2 % | STED Table 2 % | KG BD-rate % | "
        "STED BD-rate % | sweep s |\n|---|---|---|---:|---:|---:|---:|---:|\n";
  for (const Run& run : runs) {
    if (run.reference.empty()) continue;
    const Comparison *kg = nullptr, *sted = nullptr;
    for (const Comparison& c : rows)
      if (c.sequence == run.sequence && c.config == run.config) (c.metric == "kg" ? kg : sted) = &c;
    if (!kg || !sted) continue;
    md << "| " << run.sequence << " | " << run.config << " | " << run.reference << " | "
       << Percent(kg->table2) << " | " << Percent(sted->table2) << " | " << Percent(kg->bd_rate)
       << " | " << Percent(sted->bd_rate) << " | " << std::lround(run.seconds) << " |\n";
  }
  md << "\nPareto fronts (bpfv_no_key:KG) per sequence and configuration:\n\n";
  for (const Comparison& c : rows)
    if (c.metric == "kg")
      md << "- " << c.sequence << ", " << c.config << ": " << CurveText(c.curve) << "\n";
  md << "\n" << kEnd << "\n";
  return md.str();
}

// Replaces the generated block of an existing file (keeping notes around it), or writes it.
bool WriteMarkdown(const fs::path& path, const std::string& block) {
  if (path.has_parent_path()) fs::create_directories(path.parent_path());
  std::string text;
  if (std::ifstream in(path); in)
    text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  const size_t begin = text.find(kBegin), end = text.find(kEnd);
  if (begin != std::string::npos && end != std::string::npos && end > begin) {
    text.replace(begin, end + std::string(kEnd).size() + 1 - begin, block);
  } else {
    text = "# The five improvements, measured\n\n" + block;
  }
  std::ofstream out(path);
  out << text;
  return static_cast<bool>(out);
}

}  // namespace

int main(int argc, char** argv) {
  fs::path md_path = "docs/improvements.md", csv_path = "docs/improvements.csv";
  bool smoke = false, variants = true;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--md" && i + 1 < argc)
      md_path = argv[++i];
    else if (arg == "--csv" && i + 1 < argc)
      csv_path = argv[++i];
    else if (arg == "--smoke")
      smoke = true;
    else if (arg == "--no-variants")
      variants = false;
    else {
      std::fprintf(
          stderr, "usage: bench_improvements [--md PATH] [--csv PATH] [--smoke] [--no-variants]\n");
      return 2;
    }
  }

  famc::RdSweepOptions grid;
  grid.measure_sted = true;
  grid.search = famc::RdSearch::kGrid;
  grid.qt_offsets = {2};
  grid.qw_values = {6};
  std::string grid_text;
  std::vector<std::pair<std::string, fs::path>> sequences;
  if (smoke) {
    grid.cluster_counts = {6, 12};
    grid.qr_values = {7, 10};
    sequences.push_back({"sample", famc::testing::SampleInput()});
    variants = false;
  } else {
    grid.cluster_counts = {24, 64};
    grid.qr_values = {7, 8, 9, 10, 11, 12};
    for (const char* name : {"dance", "chicken-crossing", "cow"}) {
      if (auto path = famc::testing::SharedSequence(name))
        sequences.push_back({name, *path});
      else
        std::fprintf(stderr, "%s: not available, skipped\n", name);
    }
  }
  {
    std::ostringstream g;
    g << "clusters {";
    for (size_t i = 0; i < grid.cluster_counts.size(); ++i)
      g << (i ? ", " : "") << grid.cluster_counts[i];
    g << "} x qr {0";
    for (int q : grid.qr_values) g << ", " << q;
    g << "}, qt = qr + 2 (10 for qr = 0), qw = 6";
    grid_text = g.str();
  }

  const auto start = std::chrono::steady_clock::now();
  std::vector<Run> runs;
  std::vector<Comparison> rows;
  for (const auto& [name, path] : sequences) {
    auto read = famc::ReadAnimation(path);
    if (!read.ok()) {
      std::fprintf(stderr, "%s: %s\n", name.c_str(), read.status().ToString().c_str());
      return 1;
    }
    const auto animation = std::make_shared<const famc::Animation>(std::move(read).value());
    std::vector<Config> configs = MainConfigs();
    if (variants && (name == "dance" || name == "cow"))
      for (Config& c : VariantConfigs()) configs.push_back(std::move(c));
    for (const Config& config : configs) {
      famc::RdSweepOptions options = grid;
      config.set(options.base);
      famc::Encoder encoder(animation);
      const auto t0 = std::chrono::steady_clock::now();
      auto result = famc::RunRdSweep(encoder, options);
      if (!result.ok()) {
        std::fprintf(stderr, "%s, %s: %s\n", name.c_str(), config.name.c_str(),
                     result.status().ToString().c_str());
        return 1;
      }
      const double seconds =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      runs.push_back({name, config.name, config.reference, std::move(result->points), seconds});
      std::fprintf(stderr, "%s, %s: %zu points, %.1f s\n", name.c_str(), config.name.c_str(),
                   runs.back().points.size(), seconds);
    }
    for (const Run& run : runs) {
      if (run.sequence != name) continue;
      const Run* reference = nullptr;
      for (const Run& r : runs)
        if (r.sequence == name && r.config == run.reference) reference = &r;
      for (const bool sted : {false, true}) {
        Comparison c{name, run.config, run.reference, sted ? "sted" : "kg"};
        c.curve = Front(run.points, sted);
        if (reference) {
          const auto ref_curve = Front(reference->points, sted);
          auto table2 = famc::MeanRelativeDistortionGap(ref_curve, c.curve);
          auto bd = famc::BjontegaardDeltaRate(ref_curve, c.curve);
          if (table2.ok())
            c.table2 = *table2;
          else
            c.error = table2.status().ToString();
          if (bd.ok())
            c.bd_rate = *bd;
          else
            c.error += bd.status().ToString();
          if (!c.error.empty())
            std::fprintf(stderr, "%s, %s, %s: %s\n", name.c_str(), run.config.c_str(),
                         c.metric.c_str(), c.error.c_str());
        }
        rows.push_back(std::move(c));
      }
    }
  }
  const double total =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!WriteCsv(csv_path, rows)) {
    std::fprintf(stderr, "cannot write %s\n", csv_path.c_str());
    return 1;
  }
  const std::string block = MarkdownTable(rows, runs, grid_text, total);
  if (!WriteMarkdown(md_path, block)) {
    std::fprintf(stderr, "cannot write %s\n", md_path.c_str());
    return 1;
  }
  std::printf("%s", block.c_str());
  // The smoke run must have produced measures, not only n/a.
  for (const Comparison& c : rows)
    if (!c.reference.empty() && !std::isfinite(c.table2)) return smoke ? 1 : 0;
  return 0;
}

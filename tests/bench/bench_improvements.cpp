// The improvements benchmark: for dance, chicken-crossing and cow (FAMC_UNPACKED_DATA or the
// shared data; each skipped when absent), rate-distortion sweeps of the original FAMC, the
// improved one and each improvement switched on alone, compared by the paper's Table 2 measure
// and the Bjontegaard delta rate (KG and STED; rate = bpfv without the key frame). Two methods:
//
//   fair   each configuration on its own joint search (famc rd's default: qt and qw searched per
//          cluster count and qr, qw in 6..12), the fronts compared over the paper's rate interval
//          of the sequence, original and improved with several seeds (mean and range of the
//          measures); barycentre removal measured alone in both modes; and the improved front's
//          KG at the paper's Table 1 rates as a ratio to the paper's adjusted FAMC;
//   fixed  the earlier method: every configuration on one grid with qw = 6 and qt = qr + 2, over
//          the fronts' whole shared interval (kept for comparison), plus two variants of the
//          improved codec (3.5 scale, control-point basis) on dance and cow.
//
//   bench_improvements [--md PATH] [--csv PATH] [--smoke] [--no-variants] [--no-fixed]
//                      [--no-fair] [--seeds N] [--sequences a,b,...]
//
// Defaults: docs/improvements.md and docs/improvements.csv (relative to the working directory),
// 3 seeds. In the Markdown file only the part between the "generated" markers is replaced, so
// notes written around it survive a re-run. --smoke: the bundled sample with a tiny grid (CTest).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "famc/io.h"
#include "famc/rd_curve.h"
#include "famc/rd_sweep.h"
#include "improvements_support.h"
#include "test_data.h"

namespace {

namespace fs = std::filesystem;
using famc::RdCurvePoint;
using famc::RdPoint;
using namespace famc::bench;

constexpr char kBegin[] = "<!-- generated:begin (bench_improvements) -->";
constexpr char kEnd[] = "<!-- generated:end -->";

struct Config {
  std::string name;
  std::string reference;  // the config it is measured against ("" for none)
  std::function<void(famc::EncoderOptions&)> set;
  bool seeded = false;  // swept with every seed (else the first only)
};

// Barycentre removal is on in every configuration but the two "without" references: the MPEG
// reference removes the barycentres, so the original baseline must too.
std::vector<Config> MainConfigs(bool fair) {
  using famc::Improvements;
  auto with = [](Improvements imp, bool barycentres) {
    return [imp, barycentres](famc::EncoderOptions& o) {
      o.improvements = imp;
      o.barycentre_removal = barycentres;
    };
  };
  auto only = [&](bool Improvements::*flag) {
    Improvements imp = Improvements::None();
    imp.*flag = true;
    return with(imp, true);
  };
  std::vector<Config> configs = {
      {"original", "", with(Improvements::None(), true), true},
      {"improved", "original", with(Improvements::All(), true), true},
      {"3.1 virtual-edges", "original", only(&Improvements::virtual_edges)},
      {"3.2 neighbour-inclusion", "original", only(&Improvements::neighbour_inclusion)},
      {"3.3 renormalise", "original", only(&Improvements::renormalise)},
      {"3.4 one-minus-w0", "original", only(&Improvements::one_minus_w0)},
      {"3.5 cross-product", "original", only(&Improvements::cross_product)},
  };
  if (fair) {
    configs.push_back(
        {"original without barycentre removal", "", with(Improvements::None(), false)});
    configs.push_back(
        {"improved without barycentre removal", "", with(Improvements::All(), false)});
  }
  return configs;
}

// Barycentre removal alone: each mode with it against the same mode without it.
const std::pair<const char*, const char*> kBarycentreRows[] = {
    {"original", "original without barycentre removal"},
    {"improved", "improved without barycentre removal"}};

// Variants of the improved codec, measured against "improved" (kCentroidRadius, kRadius).
std::vector<Config> VariantConfigs() {
  auto improved = [](famc::EncoderOptions& o) {
    o.improvements = famc::Improvements::All();
    o.barycentre_removal = true;
    o.cross_product_scale = famc::CrossProductScale::kRadius;
  };
  return {
      {"improved, cross scale radius", "", improved},
      {"improved, cross scale geometric", "improved, cross scale radius",
       [improved](famc::EncoderOptions& o) {
         improved(o);
         o.cross_product_scale = famc::CrossProductScale::kGeometricMean;
       }},
      {"improved, basis origin axes", "improved, cross scale radius",
       [improved](famc::EncoderOptions& o) {
         improved(o);
         o.basis = famc::ControlPointBasis::kOriginAxes;
       }},
  };
}

struct Run {
  std::string sequence, config;
  uint64_t seed = 1;
  std::vector<RdPoint> points;
  double seconds = 0;
};

// One line of a table: config against reference, each measure over the seeds.
struct Row {
  std::string method, sequence, config, reference;
  Spread kg_table2, sted_table2, kg_bd, sted_bd;
  double seconds = 0;
  std::vector<RdCurvePoint> kg_front;  // of the first seed
};

std::string Shell(const char* command) {
  std::string out;
  if (FILE* pipe = popen(command, "r")) {
    char buffer[512];
    while (fgets(buffer, sizeof buffer, pipe)) out += buffer;
    pclose(pipe);
  }
  return out;
}

const Run* FindRun(const std::vector<Run>& runs, const std::string& sequence,
                   const std::string& config, uint64_t seed) {
  for (const Run& r : runs)
    if (r.sequence == sequence && r.config == config && r.seed == seed) return &r;
  return nullptr;
}

// The rows of one method: every config with a reference, each seed of the config against the
// same seed of the reference, fronts clipped to the paper's interval when given.
std::vector<Row> Compare(const std::string& method, const std::string& sequence,
                         const std::vector<Run>& runs,
                         const std::vector<std::pair<std::string, std::string>>& pairs,
                         const std::optional<PaperSequence>& paper) {
  std::vector<Row> rows;
  for (const auto& [config, reference] : pairs) {
    Row row{method, sequence, config, reference};
    std::vector<double> values[4];
    for (const Run& run : runs) {
      if (run.sequence != sequence || run.config != config) continue;
      const Run* ref = FindRun(runs, sequence, reference, run.seed);
      if (!ref) continue;  // only seed against the same seed
      row.seconds += run.seconds;
      for (const bool sted : {false, true}) {
        std::vector<RdCurvePoint> a = Front(ref->points, sted), b = Front(run.points, sted);
        if (paper) {
          const auto [lo, hi] = PaperInterval(*paper, sted);
          a = ClipCurve(a, lo, hi);
          b = ClipCurve(b, lo, hi);
        }
        const Measures m = famc::bench::Compare(a, b);
        if (!m.error.empty())
          std::fprintf(stderr, "%s, %s vs %s (%s): %s\n", sequence.c_str(), config.c_str(),
                       reference.c_str(), sted ? "STED" : "KG", m.error.c_str());
        values[sted ? 1 : 0].push_back(m.table2);
        values[sted ? 3 : 2].push_back(m.bd_rate);
        if (!sted && row.kg_front.empty()) row.kg_front = Front(run.points, false);
      }
    }
    row.kg_table2 = SpreadOf(values[0]);
    row.sted_table2 = SpreadOf(values[1]);
    row.kg_bd = SpreadOf(values[2]);
    row.sted_bd = SpreadOf(values[3]);
    rows.push_back(std::move(row));
  }
  return rows;
}

bool WriteCsv(const fs::path& path, const std::vector<Row>& rows) {
  if (path.has_parent_path()) fs::create_directories(path.parent_path());
  std::ofstream out(path);
  out << "method,sequence,config,reference,seeds,kg_table2_percent,sted_table2_percent,"
         "kg_bd_rate_percent,sted_bd_rate_percent,kg_front (bpfv_no_key:KG, first seed)\n";
  out.precision(6);
  auto value = [&](const Spread& s) {
    if (s.count) out << s.mean;
    out << ',';
  };
  for (const Row& r : rows) {
    out << r.method << ',' << r.sequence << ',' << r.config << ',' << r.reference << ','
        << r.kg_table2.count << ',';
    value(r.kg_table2);
    value(r.sted_table2);
    value(r.kg_bd);
    value(r.sted_bd);
    out << CurveText(r.kg_front) << '\n';
  }
  return static_cast<bool>(out);
}

void TableRows(std::ostringstream& md, const std::vector<Row>& rows, const std::string& method) {
  md << "| sequence | configuration | vs | KG Table 2 % | STED Table 2 % | KG BD-rate % | "
        "STED BD-rate % | sweep s |\n|---|---|---|---:|---:|---:|---:|---:|\n";
  for (const Row& r : rows)
    if (r.method == method)
      md << "| " << r.sequence << " | " << r.config << " | " << r.reference << " | "
         << SpreadText(r.kg_table2) << " | " << SpreadText(r.sted_table2) << " | "
         << SpreadText(r.kg_bd) << " | " << SpreadText(r.sted_bd) << " | " << std::lround(r.seconds)
         << " |\n";
}

// The improved fair front's KG at the paper's Table 1 rates, against the adjusted FAMC.
void Table1Rows(std::ostringstream& md, const std::vector<Run>& runs,
                const std::vector<std::string>& sequences) {
  md << "| sequence | rate (bpfv) | paper adjusted KG | this codec's KG | ratio |\n"
        "|---|---:|---:|---:|---:|\n";
  for (const std::string& sequence : sequences) {
    const auto paper = PaperData(sequence);
    const Run* run = FindRun(runs, sequence, "improved", 1);
    if (!paper || !run) continue;
    const auto front = Front(run->points, false);
    for (const RdCurvePoint& p : paper->adjusted_kg) {
      const double kg = DistortionAt(front, p.rate);
      char line[160];
      std::snprintf(line, sizeof line, "| %s | %.2f | %.2f | %s | %s |\n", sequence.c_str(), p.rate,
                    p.distortion, std::isfinite(kg) ? std::to_string(kg).c_str() : "n/a",
                    std::isfinite(kg) ? std::to_string(kg / p.distortion).c_str() : "n/a");
      md << line;
    }
  }
}

std::string Markdown(const std::vector<Row>& rows, const std::vector<Run>& runs,
                     const std::vector<std::string>& sequences, const std::string& fair_grid,
                     const std::string& fixed_grid, int seeds, double total_seconds) {
  std::ostringstream md;
  char date[64];
  const std::time_t now = std::time(nullptr);
  std::strftime(date, sizeof date, "%Y-%m-%d %H:%M UTC", std::gmtime(&now));
  md << kBegin << "\n\n";
  md << "Generated by `bench_improvements` on " << date << " in " << std::lround(total_seconds)
     << " s.\n\nMachine: `nproc` = " << Shell("nproc | tr -d '\\n'") << "; `lscpu | head`:\n\n```\n"
     << Shell("lscpu | head") << "```\n\n"
     << "Rate = bpfv without the key frame. Table 2 = mean relative distortion improvement over "
        "the rate interval, in percent (positive: better than the reference). BD-rate = "
        "Bjontegaard delta rate in percent (negative: fewer bits for the same distortion). "
        "Several seeds: mean (min..max). n/a: the fronts do not overlap or have too few points."
        "\n\n";
  if (!fair_grid.empty()) {
    md << "### Fair comparison (each configuration on its own search)\n\n"
       << fair_grid << " Original and improved: seeds 1.." << seeds
       << " (each seed against the same seed); the single improvements: seed 1. Interval: the "
          "paper's Table 1 rates of the sequence (KG: dance 0.25-2.42, chicken 0.99-7.38, cow "
          "0.54-5.01 bpfv; STED: dance 0.23-4.13, chicken 1.64-7.40, cow 0.68-6.85).\n\n";
    TableRows(md, rows, "fair");
    md << "\nKG of the improved front (seed 1) at the paper's Table 1 rates, against the "
          "paper's adjusted FAMC (interpolated piecewise linearly; n/a outside the front):\n\n";
    Table1Rows(md, runs, sequences);
  }
  if (!fixed_grid.empty()) {
    md << "\n### Earlier method: one fixed grid (qw = 6) for every configuration\n\n"
       << fixed_grid << " Seed 1; the fronts' whole shared interval.\n\n";
    TableRows(md, rows, "fixed");
  }
  md << "\nPareto fronts (bpfv_no_key:KG, first seed) per method, sequence and configuration:\n\n";
  for (const Row& r : rows)
    md << "- " << r.method << ", " << r.sequence << ", " << r.config << ": "
       << CurveText(r.kg_front) << "\n";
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

// Sweeps every config (every seed of the seeded ones) of one sequence with `grid`.
bool Sweep(const std::string& sequence, const std::shared_ptr<const famc::Animation>& animation,
           const std::vector<Config>& configs, const famc::RdSweepOptions& grid, int seeds,
           std::vector<Run>& runs) {
  for (const Config& config : configs)
    for (int seed = 1; seed <= (config.seeded ? seeds : 1); ++seed) {
      famc::RdSweepOptions options = grid;
      config.set(options.base);
      options.base.seed = static_cast<uint64_t>(seed);
      famc::Encoder encoder(animation);
      const auto t0 = std::chrono::steady_clock::now();
      auto result = famc::RunRdSweep(encoder, options);
      if (!result.ok()) {
        std::fprintf(stderr, "%s, %s: %s\n", sequence.c_str(), config.name.c_str(),
                     result.status().ToString().c_str());
        return false;
      }
      const double seconds =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      runs.push_back(
          {sequence, config.name, static_cast<uint64_t>(seed), std::move(result->points), seconds});
      std::fprintf(stderr, "%s, %s, seed %d: %zu points, %.1f s\n", sequence.c_str(),
                   config.name.c_str(), seed, runs.back().points.size(), seconds);
    }
  return true;
}

std::vector<std::pair<std::string, std::string>> Pairs(const std::vector<Config>& configs) {
  std::vector<std::pair<std::string, std::string>> pairs;
  for (const Config& c : configs)
    if (!c.reference.empty()) pairs.push_back({c.name, c.reference});
  return pairs;
}

std::string ListText(const std::vector<int32_t>& values) {
  std::ostringstream s;
  for (size_t i = 0; i < values.size(); ++i) s << (i ? ", " : "") << values[i];
  return s.str();
}

}  // namespace

int main(int argc, char** argv) {
  fs::path md_path = "docs/improvements.md", csv_path = "docs/improvements.csv";
  bool smoke = false, variants = true, fixed = true, fair = true;
  int seeds = 3;
  std::vector<std::string> names = {"dance", "chicken-crossing", "cow"};
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--md" && i + 1 < argc) {
      md_path = argv[++i];
    } else if (arg == "--csv" && i + 1 < argc) {
      csv_path = argv[++i];
    } else if (arg == "--smoke") {
      smoke = true;
    } else if (arg == "--no-variants") {
      variants = false;
    } else if (arg == "--no-fixed") {
      fixed = false;
    } else if (arg == "--no-fair") {
      fair = false;
    } else if (arg == "--seeds" && i + 1 < argc) {
      seeds = std::max(1, std::atoi(argv[++i]));
    } else if (arg == "--sequences" && i + 1 < argc) {
      names.clear();
      std::stringstream list(argv[++i]);
      for (std::string n; std::getline(list, n, ',');) names.push_back(n);
    } else {
      std::fprintf(stderr,
                   "usage: bench_improvements [--md PATH] [--csv PATH] [--smoke] [--no-variants] "
                   "[--no-fixed] [--no-fair] [--seeds N] [--sequences a,b,...]\n");
      return 2;
    }
  }

  famc::RdSweepOptions fixed_grid, fair_grid;
  fixed_grid.measure_sted = fair_grid.measure_sted = true;
  fixed_grid.search = famc::RdSearch::kGrid;
  fixed_grid.qt_offsets = {2};
  fixed_grid.qw_values = {6};
  std::vector<std::pair<std::string, fs::path>> sequences;
  if (smoke) {
    fixed_grid.cluster_counts = fair_grid.cluster_counts = {6, 12};
    fixed_grid.qr_values = fair_grid.qr_values = {7, 10};
    sequences.push_back({"sample", famc::testing::SampleInput()});
    variants = false;
    seeds = 2;
  } else {
    fixed_grid.cluster_counts = {24, 64};
    fixed_grid.qr_values = {7, 8, 9, 10, 11, 12};
    for (const std::string& name : names) {
      if (auto path = famc::testing::SharedSequence(name))
        sequences.push_back({name, *path});
      else
        std::fprintf(stderr, "%s: not available, skipped\n", name.c_str());
    }
  }
  const std::string fixed_text =
      "Grid per configuration: clusters {" + ListText(fixed_grid.cluster_counts) + "} x qr {0, " +
      ListText(std::vector<int32_t>(fixed_grid.qr_values.begin(), fixed_grid.qr_values.end())) +
      "}, qt = qr + 2 (10 for qr = 0), qw = 6.";
  const std::string fair_text =
      "Search per configuration: `famc rd`'s joint search (clusters " +
      (fair_grid.cluster_counts.empty() ? std::string("by vertex count: 8, 24, 64")
                                        : "{" + ListText(fair_grid.cluster_counts) + "}") +
      ", qr 0 and " +
      (fair_grid.qr_values.empty() ? std::string("5..13")
                                   : ListText(std::vector<int32_t>(fair_grid.qr_values.begin(),
                                                                   fair_grid.qr_values.end()))) +
      ", qt and qw by coordinate descent, qw in " + std::to_string(fair_grid.qw_min) + ".." +
      std::to_string(fair_grid.qw_max) + "), the codec's default residual coding.";

  const auto start = std::chrono::steady_clock::now();
  std::vector<Run> fair_runs, fixed_runs;
  std::vector<Row> rows;
  std::vector<std::string> done;
  for (const auto& [name, path] : sequences) {
    auto read = famc::ReadAnimation(path);
    if (!read.ok()) {
      std::fprintf(stderr, "%s: %s\n", name.c_str(), read.status().ToString().c_str());
      return 1;
    }
    const auto animation = std::make_shared<const famc::Animation>(std::move(read).value());
    const auto paper = PaperData(name);
    if (fair) {
      const std::vector<Config> configs = MainConfigs(true);
      if (!Sweep(name, animation, configs, fair_grid, seeds, fair_runs)) return 1;
      auto pairs = Pairs(configs);
      for (const auto& [with, without] : kBarycentreRows) pairs.push_back({with, without});
      for (Row& r : Compare("fair", name, fair_runs, pairs, paper)) rows.push_back(std::move(r));
    }
    if (fixed) {
      std::vector<Config> configs = MainConfigs(false);
      if (variants && (name == "dance" || name == "cow"))
        for (Config& c : VariantConfigs()) configs.push_back(std::move(c));
      if (!Sweep(name, animation, configs, fixed_grid, 1, fixed_runs)) return 1;
      for (Row& r : Compare("fixed", name, fixed_runs, Pairs(configs), std::nullopt))
        rows.push_back(std::move(r));
    }
    done.push_back(name);
  }
  const double total =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!WriteCsv(csv_path, rows)) {
    std::fprintf(stderr, "cannot write %s\n", csv_path.c_str());
    return 1;
  }
  const std::string block =
      Markdown(rows, fair_runs, done, fair ? fair_text : "", fixed ? fixed_text : "", seeds, total);
  if (!WriteMarkdown(md_path, block)) {
    std::fprintf(stderr, "cannot write %s\n", md_path.c_str());
    return 1;
  }
  std::printf("%s", block.c_str());
  // The smoke run must have produced measures, not only n/a.
  for (const Row& r : rows)
    if (r.kg_table2.count == 0) return smoke ? 1 : 0;
  return 0;
}

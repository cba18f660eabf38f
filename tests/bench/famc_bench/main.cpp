// famc-bench: FAMC against Draco, meshoptimizer and zstd on real sequences (see README).
//
//   famc-bench [--sequences dance,cow,...|PATH] [--codecs famc-improved,...] [--out DIR]
//              [--quick] [--max-frames N] [--famc-clusters 8,24] [--famc-qr 0,6,8]
//              [--bits 8,10,12] [--threads N] [--machine TEXT]
// Writes DIR/results.csv, DIR/results.md and DIR/rd-SEQUENCE.png.
#include <CLI/CLI.hpp>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "adapters.h"
#include "cli_conventions.h"
#include "decode_race.h"
#include "famc/io.h"
#include "report.h"
#include "test_data.h"

namespace {

using famc::bench::BenchPoint;

struct Args {
  std::vector<std::string> sequences = {"dance", "chicken-crossing", "cow", "horse-gallop",
                                        "crane"};
  std::vector<std::string> codecs = {"famc-improved",     "famc-original", "draco-sequential",
                                     "draco-edgebreaker", "meshopt-frame", "meshopt-delta",
                                     "zstd-delta"};
  std::filesystem::path out = "famc-bench-out";
  int max_frames = 0;
  int race_rounds = 5;  // FAMC / Draco decode races: alternating rounds of each
  std::string machine;
  famc::bench::SweepConfig sweep;
};

constexpr const char* kDescription =
    "famc-bench: FAMC against Draco, meshoptimizer and zstd on real sequences.\n"
    "codecs: famc-improved famc-original draco-sequential draco-edgebreaker meshopt-frame\n"
    "        meshopt-delta zstd-delta (default: all). Sequences: names of ../shared/data\n"
    "        (FAMC_UNPACKED_DATA), 'sample', or paths. Writes DIR/results.{csv,md}, rd-*.png.";

// The values given on the command line, applied over the defaults (and over --quick's) by Apply.
struct Given {
  bool quick = false;
  std::vector<int> bits, famc_qr, famc_qt_offsets, famc_qw, famc_clusters;
  int zstd_level = 0, threads = 0;
  std::string out;
};

void Register(CLI::App& app, Args& args, Given& given) {
  app.add_option("--sequences", args.sequences, "sequences: names, 'sample' or paths")
      ->delimiter(',');
  app.add_option("--codecs", args.codecs, "codecs to run")->delimiter(',');
  app.add_option("--out", given.out, "output folder");
  app.add_flag("--quick", given.quick, "a small sweep (smoke runs)");
  app.add_option("--max-frames", args.max_frames, "use at most N frames of each sequence");
  app.add_option("--bits", given.bits, "quantisation bits of Draco, meshoptimizer and zstd")
      ->delimiter(',');
  app.add_option("--zstd-level", given.zstd_level, "zstd compression level");
  app.add_option("--threads", given.threads, "sweeps at once and encode threads (0: all)");
  app.add_option("--machine", args.machine, "machine description for the report");
  app.add_option("--race-rounds", args.race_rounds, "rounds of each FAMC / Draco decode race");
  app.add_option("--famc-clusters", given.famc_clusters, "FAMC cluster counts")->delimiter(',');
  app.add_option("--famc-qr", given.famc_qr, "FAMC residual bits")->delimiter(',');
  app.add_option("--famc-qt-offsets", given.famc_qt_offsets, "FAMC qt offsets")->delimiter(',');
  app.add_option("--famc-qw", given.famc_qw, "FAMC weight bits")->delimiter(',');
}

void Apply(const CLI::App& app, const Given& given, Args& args) {
  famc::bench::SweepConfig& sweep = args.sweep;
  if (given.quick) {
    sweep.draco_bits = sweep.meshopt_bits = sweep.zstd_bits = {8, 12};
    sweep.famc_clusters = {8};
    sweep.famc_qr = {0, 8};
    sweep.zstd_level = 3;
    sweep.min_timing_seconds = 0;
    sweep.max_timing_repeats = 1;
    if (!app.count("--race-rounds")) args.race_rounds = 1;
  }
  if (app.count("--out")) args.out = given.out;
  if (app.count("--bits")) sweep.draco_bits = sweep.meshopt_bits = sweep.zstd_bits = given.bits;
  if (app.count("--zstd-level")) sweep.zstd_level = given.zstd_level;
  if (app.count("--threads")) sweep.famc_threads = given.threads;
  if (app.count("--famc-clusters"))
    sweep.famc_clusters.assign(given.famc_clusters.begin(), given.famc_clusters.end());
  if (app.count("--famc-qr")) sweep.famc_qr = given.famc_qr;
  if (app.count("--famc-qt-offsets")) sweep.famc_qt_offsets = given.famc_qt_offsets;
  if (app.count("--famc-qw")) sweep.famc_qw = given.famc_qw;
}

// A name of ../shared/data (unpacked copy preferred), "sample", or a path.
std::optional<std::filesystem::path> Locate(const std::string& name) {
  if (name == "sample") return famc::testing::SampleInput();
  if (std::filesystem::exists(name)) return std::filesystem::path(name);
  return famc::testing::SharedSequence(name);
}

std::string Environment(const Args& args, const std::string& command) {
  const std::time_t now = std::time(nullptr);
  char date[64];
  std::strftime(date, sizeof date, "%Y-%m-%d %H:%M UTC", std::gmtime(&now));
  std::string cpu = "unknown CPU";
  std::ifstream info("/proc/cpuinfo");
  for (std::string line; std::getline(info, line);)
    if (line.rfind("model name", 0) == 0) {
      cpu = line.substr(line.find(':') + 2);
      break;
    }
  std::ostringstream out;
  out << "Date: " << date << ". Machine: " << cpu << ", " << std::thread::hardware_concurrency()
      << " hardware threads" << (args.machine.empty() ? "" : ", " + args.machine)
      << ". Build: RelWithDebInfo.\n\nCommand: `" << command << "`\n";
  return out.str();
}

std::string Failures(const std::vector<std::string>& failures) {
  std::string out;
  for (const auto& f : failures) out += "\nFAILED: " + f + "\n";
  return out;
}

famc::StatusOr<std::vector<BenchPoint>> RunCodec(const std::string& codec,
                                                 const famc::Animation& animation,
                                                 const famc::bench::SweepConfig& sweep) {
  using namespace famc::bench;
  if (codec == "famc-improved") return RunFamc(animation, true, sweep);
  if (codec == "famc-original") return RunFamc(animation, false, sweep);
  if (codec == "draco-sequential") return RunDraco(animation, DracoMethod::kSequential, sweep);
  if (codec == "draco-edgebreaker") return RunDraco(animation, DracoMethod::kEdgebreaker, sweep);
  if (codec == "meshopt-frame") return RunMeshopt(animation, MeshoptMode::kPerFrame, sweep);
  if (codec == "meshopt-delta") return RunMeshopt(animation, MeshoptMode::kDelta, sweep);
  if (codec == "zstd-delta") return RunZstdDelta(animation, sweep);
  return famc::InvalidArgumentError("unknown codec '" + codec + "'");
}

// Races famc-improved's decoder against each Draco method that ran, at the points that first
// reach KG 0.5.
void RaceFamcAgainstDraco(const famc::Animation& animation, const std::vector<BenchPoint>& points,
                          int rounds, std::vector<famc::bench::DecodeRace>& races,
                          std::vector<std::string>& failures) {
  using namespace famc::bench;
  const auto famc = KgFront(points, animation.name, "famc-improved");
  const BenchPoint* famc_point = FirstPointReachingKg(famc, 0.5);
  if (!famc_point) return;
  for (const auto& [codec, method] : {std::pair{"draco-edgebreaker", DracoMethod::kEdgebreaker},
                                      std::pair{"draco-sequential", DracoMethod::kSequential}}) {
    const auto draco = KgFront(points, animation.name, codec);
    const BenchPoint* draco_point = FirstPointReachingKg(draco, 0.5);
    if (!draco_point) continue;
    auto race = RaceDecoders(animation, *famc_point, *draco_point, method, rounds);
    if (!race.ok()) {
      failures.push_back(animation.name + " decode race " + codec + ": " +
                         race.status().ToString());
      std::cerr << "famc-bench: " << failures.back() << "\n";
      continue;
    }
    std::cerr << "  race against " << codec << ": FAMC / Draco decode throughput "
              << race->FamcOverDraco() << "\n";
    races.push_back(*race);
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{kDescription};
  famc::app::UseFamcConventions(app, "famc-bench");
  Args args;
  Given given;
  Register(app, args, given);
  FAMC_CLI_PARSE(app, argc, argv);
  Apply(app, given, args);
  std::string command = "famc-bench";
  for (int i = 1; i < argc; ++i) {
    if (std::string(argv[i]) == "--machine")
      ++i;  // printed as the machine description
    else
      command += std::string(" ") + argv[i];
  }
  std::vector<BenchPoint> points;
  std::vector<std::string> failures;
  std::vector<famc::bench::DecodeRace> races;
  for (const std::string& name : args.sequences) {
    const auto path = Locate(name);
    if (!path) {
      std::cerr << "famc-bench: sequence '" << name << "' not found (set FAMC_UNPACKED_DATA)\n";
      return 1;
    }
    auto read = famc::ReadAnimation(*path);
    if (!read.ok()) {
      std::cerr << "famc-bench: " << path->string() << ": " << read.status().ToString() << "\n";
      return 1;
    }
    famc::Animation animation = std::move(read).value();
    if (args.max_frames > 0 && animation.frame_count > args.max_frames)
      animation = famc::SubAnimation(animation, 0, args.max_frames);
    animation.name = std::filesystem::path(name).stem().string();
    std::cerr << animation.name << ": " << animation.frame_count << " frames, "
              << animation.vertex_count << " vertices\n";
    for (const std::string& codec : args.codecs) {
      famc::bench::Stopwatch watch;
      auto run = RunCodec(codec, animation, args.sweep);
      if (!run.ok()) {
        // One codec failing on one sequence is reported, and the others still run.
        const std::string message = animation.name + " " + codec + ": " + run.status().ToString();
        std::cerr << "famc-bench: " << message << "\n";
        failures.push_back(message);
        continue;
      }
      std::cerr << "  " << codec << ": " << run->size() << " points, " << watch.Seconds() << " s\n";
      points.insert(points.end(), run->begin(), run->end());
    }
    RaceFamcAgainstDraco(animation, points, args.race_rounds, races, failures);
  }
  std::error_code error;
  std::filesystem::create_directories(args.out, error);
  famc::Status status = famc::bench::WriteCsv(args.out / "results.csv", points);
  if (status.ok())
    status = famc::bench::WriteMarkdown(args.out / "results.md", points, races,
                                        Environment(args, command) + Failures(failures));
  if (status.ok()) status = famc::bench::WritePlots(args.out, points);
  if (!status.ok()) {
    std::cerr << "famc-bench: " << status.ToString() << "\n";
    return 1;
  }
  std::cerr << "wrote " << (args.out / "results.md").string() << "\n";
  return failures.empty() ? 0 : 1;
}

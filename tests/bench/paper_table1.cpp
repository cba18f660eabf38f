// paper_table1: a Pareto front's KG at the paper's Table 1 rates, against the adjusted FAMC.
//
//   paper_table1 SEQUENCE FRONT.json [--side a|b]
//
// SEQUENCE: dance, chicken-crossing or cow (improvements_support.h). FRONT.json: the output of
// `famc rd --json` (its "front") or of `famc compare --json` (the front of --side, default b).
// For each of the six Table 1 rates of the adjusted FAMC, prints the rate (bpfv without the key
// frame), the paper's KG, the front's KG there (piecewise linear between front points; n/a
// outside the front) and their ratio, then the largest ratio. Exit code 0, or 1 with a message
// on bad arguments or input.
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "improvements_support.h"

namespace {

int Fail(const std::string& message) {
  std::fprintf(stderr, "paper_table1: %s\n", message.c_str());
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3 && !(argc == 5 && std::string(argv[3]) == "--side"))
    return Fail("usage: paper_table1 SEQUENCE FRONT.json [--side a|b]");
  const std::string sequence = argv[1], side = argc == 5 ? argv[4] : "b";
  if (side != "a" && side != "b") return Fail("--side must be a or b, not '" + side + "'");
  const auto paper = famc::bench::PaperData(sequence);
  if (!paper) return Fail("no Table 1 data for '" + sequence + "' (dance, chicken-crossing, cow)");
  std::ifstream in(argv[2]);
  if (!in) return Fail(std::string("cannot open ") + argv[2]);
  const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  if (j.is_discarded()) return Fail(std::string(argv[2]) + " is not JSON");
  const nlohmann::json* front = nullptr;
  if (j.contains("front"))
    front = &j["front"];
  else if (j.contains(side) && j[side].contains("front"))
    front = &j[side]["front"];
  if (!front || !front->is_array()) return Fail("no \"front\" array in " + std::string(argv[2]));
  std::vector<famc::RdCurvePoint> curve;
  for (const auto& p : *front) {
    if (!p.contains("bpfv_no_key") || !p.contains("kg") || !p["bpfv_no_key"].is_number() ||
        !p["kg"].is_number())
      return Fail("a front point lacks a numeric bpfv_no_key or kg");
    curve.push_back({p["bpfv_no_key"].get<double>(), p["kg"].get<double>()});
  }
  std::printf("%-10s %-12s %-12s %-8s\n", "bpfv", "paper_adj_KG", "this_KG", "ratio");
  double worst = 0;
  bool all = true;
  for (const famc::RdCurvePoint& ref : paper->adjusted_kg) {
    const double kg = famc::bench::DistortionAt(curve, ref.rate);
    if (std::isnan(kg)) {
      all = false;
      std::printf("%-10.2f %-12.2f %-12s %-8s\n", ref.rate, ref.distortion, "n/a", "n/a");
      continue;
    }
    const double ratio = kg / ref.distortion;
    worst = std::max(worst, ratio);
    std::printf("%-10.2f %-12.2f %-12.4f %-8.3f\n", ref.rate, ref.distortion, kg, ratio);
  }
  std::printf("largest ratio: %.3f%s\n", worst, all ? "" : " (some rates outside the front)");
  return 0;
}

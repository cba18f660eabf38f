// `famc rd INPUT [--json] [--points N] [encoder options]`: rate-distortion sweep, Pareto front.
#include <cstdio>
#include <sstream>

#include "cli_util.h"
#include "command.h"

namespace famc::cli {
namespace {

struct RdArgs {
  std::string input;
  ReadFlags read;
  bool json = false, quiet = false, all = false, no_sted = false;
  std::string search = "joint";
  int points = 0;
  std::vector<int32_t> clusters;
  EncoderFlags flags;
};

int RunRd(RdArgs& a) {
  if (Status s = a.flags.Resolve(); !s.ok()) return Fail(s);
  auto anim = ReadInput(a.input, a.read, !a.quiet);
  if (!anim.ok()) return Fail(anim.status());
  if (Status s = anim->Validate(); !s.ok()) return Fail(s);
  Encoder encoder(std::make_shared<const Animation>(std::move(*anim)));
  RdSweepOptions so;
  so.base = a.flags.options;
  so.cluster_counts = a.clusters;
  so.measure_sted = !a.no_sted;
  if (a.search == "grid")
    so.search = RdSearch::kGrid;
  else if (a.search != "joint")
    return Fail(InvalidArgumentError("--search must be joint or grid, not '" + a.search + "'"));
  if (a.points > 0) {
    // N residual levels spread over 4..14 bits.
    for (int i = 0; i < a.points; ++i)
      so.qr_values.push_back(a.points == 1 ? 9
                                           : 4 + (10 * i + (a.points - 1) / 2) / (a.points - 1));
  }
  if (Status s = PinSweptOptions(KeysSetExplicitly(a.flags), so); !s.ok()) return Fail(s);
  ProgressBar bar(!a.quiet);
  auto result = RunRdSweep(encoder, so, bar.context());
  bar.Finish();
  if (!result.ok()) return Fail(result.status());
  const auto& pts = a.all ? result->points : result->front;
  if (a.json) {
    nlohmann::json j = nlohmann::json::array();
    for (const RdPoint& p : pts) j.push_back(RdPointJson(p));
    nlohmann::json out = {{"input", a.input},
                          {"improvements", ImprovementsToString(so.base.improvements)},
                          {"params", OptionsJson(so.base)},
                          {a.all ? "points" : "front", j}};
    std::printf("%s\n", out.dump(2).c_str());
    return 0;
  }
  std::printf("%-9s %-11s %-9s %-11s %-4s %-4s %-4s %-8s\n", "bpfv", "bpfv_nokey", "KG", "STED",
              "qt", "qw", "qr", "clusters");
  for (const RdPoint& p : pts)
    std::printf("%-9.4f %-11.4f %-9.4f %-11.6f %-4d %-4d %-4g %-8d\n", p.bpfv, p.bpfv_no_key, p.kg,
                p.sted, p.options.qt, p.options.qw, p.options.qr + p.options.qr_quarters / 4.0,
                p.clusters);
  return 0;
}

Registrar kRegistrar(
    "rd", "rate-distortion sweep: Pareto front of (bpfv without key frame, KG)", [](CLI::App* sub) {
      auto a = std::make_shared<RdArgs>();
      sub->add_option("input", a->input, "animation input")->required();
      a->read.Add(sub);
      sub->add_flag("--json", a->json, "print JSON");
      sub->add_option("--points", a->points,
                      "number of residual levels swept (default 9 + no residuals)");
      sub->add_option("--cluster-counts", a->clusters, "cluster counts swept (default 8, 24, 64)");
      sub->add_flag("--all", a->all, "print every point, not only the Pareto front");
      sub->add_option("--search", a->search,
                      "joint: qt and qw searched per cluster count and qr (coordinate descent on "
                      "the rate-distortion cost); grid: qt = qr + 2, 4 and qw = 5, 7")
          ->capture_default_str();
      sub->add_flag("--no-sted", a->no_sted, "skip STED (faster)");
      sub->add_flag("-q,--quiet", a->quiet, "no progress bar");
      a->flags.Add(sub);
      return [a] { return RunRd(*a); };
    });

}  // namespace
}  // namespace famc::cli

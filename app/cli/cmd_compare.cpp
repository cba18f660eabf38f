// `famc compare INPUT --a SPEC --b SPEC [--json] [--metric kg|sted] [--cluster-counts ...]
// [--points N] [encoder options]`: the rate-distortion sweep for two option sets on the same
// grid, their Pareto fronts, the paper's Table 2 measure and the Bjontegaard delta rate of b over
// a. A SPEC is an improvement list ("original", "improved", "renormalise,cross-product") and/or
// KEY=VALUE items of the option table ("residual-mode=dct,qw=10"), applied over the shared
// encoder options (famc::ApplyOptionSpec). qw, qr or the cluster count set in a SPEC or by a flag
// fix that dimension of the side's sweep; qt (swept as qr + an offset) is refused.
#include <algorithm>
#include <cstdio>
#include <memory>
#include <sstream>
#include <vector>

#include "cli_util.h"
#include "command.h"
#include "famc/rd_curve.h"

namespace famc::cli {
namespace {

struct CompareArgs {
  std::string input, a = "original", b = "improved", metric = "kg";
  bool json = false, quiet = false;
  int points = 0;
  std::vector<int32_t> clusters;
  EncoderFlags flags;
  ReadFlags read;
};

// The distortion of the fronts and measures.
double RdPoint::*Distortion(bool sted) { return sted ? &RdPoint::sted : &RdPoint::kg; }

std::vector<RdCurvePoint> Curve(const std::vector<RdPoint>& front, bool sted) {
  std::vector<RdCurvePoint> curve;
  for (const RdPoint& p : front) curve.push_back({p.bpfv_no_key, p.*Distortion(sted)});
  return curve;
}

// The improvement flags would be overridden by the specs' improvement lists: refused.
Status CheckNoImprovementFlags(const EncoderFlags& flags) {
  std::vector<std::string> given;
  for (const OptionShorthand& s : OptionShorthands())
    if (flags.Given(s.flag)) given.push_back(s.flag);
  for (const OptionSpec& spec : OptionTable())
    if (IsImprovement(spec) && flags.Given(spec.flag)) given.push_back(spec.flag);
  if (given.empty()) return Status::Ok();
  return InvalidArgumentError("compare takes the improvements from --a and --b, not --" +
                              given.front());
}

void PrintFront(const char* name, const std::string& spec, const std::string& improvements,
                const std::vector<RdPoint>& f) {
  if (spec == improvements)
    std::printf("%s: %s\n", name, spec.c_str());
  else
    std::printf("%s: %s (improvements: %s)\n", name, spec.c_str(), improvements.c_str());
  std::printf("  %-11s %-9s %-11s %-4s %-4s %-4s %-8s\n", "bpfv_nokey", "KG", "STED", "qt", "qw",
              "qr", "clusters");
  for (const RdPoint& p : f)
    std::printf("  %-11.4f %-9.4f %-11.6f %-4d %-4d %-4d %-8d\n", p.bpfv_no_key, p.kg, p.sted,
                p.options.qt, p.options.qw, p.options.qr, p.clusters);
}

int RunCompare(CompareArgs& args) {
  if (Status s = CheckNoImprovementFlags(args.flags); !s.ok()) return Fail(s);
  if (args.metric != "kg" && args.metric != "sted")
    return Fail(InvalidArgumentError("--metric must be kg or sted, not '" + args.metric + "'"));
  const bool sted = args.metric == "sted";
  if (Status s = args.flags.Resolve(); !s.ok()) return Fail(s);
  RdSweepOptions sweep[2];
  const std::string* sides[2] = {&args.a, &args.b};
  for (int i = 0; i < 2; ++i) {
    sweep[i].base = args.flags.options;
    if (Status s = ApplyOptionSpec(sweep[i].base, *sides[i]); !s.ok())
      return Fail(s.WithContext(i ? "--b" : "--a"));
    sweep[i].cluster_counts = args.clusters;
    sweep[i].measure_sted = sted;
    // The same residual levels as `famc rd --points N`: spread over 4..14 bits.
    for (int k = 0; k < args.points; ++k)
      sweep[i].qr_values.push_back(
          args.points == 1 ? 9 : 4 + (10 * k + (args.points - 1) / 2) / (args.points - 1));
    if (Status s = PinSweptOptions(KeysSetExplicitly(args.flags, *sides[i]), sweep[i]); !s.ok())
      return Fail(s.WithContext(i ? "--b" : "--a"));
  }
  auto anim = ReadInput(args.input, args.read, !args.quiet);
  if (!anim.ok()) return Fail(anim.status());
  if (Status s = anim->Validate(); !s.ok()) return Fail(s);
  const auto shared = std::make_shared<const Animation>(std::move(*anim));

  std::vector<RdPoint> fronts[2];
  for (int i = 0; i < 2; ++i) {
    Encoder encoder(shared);  // each side caches its own stages
    ProgressBar bar(!args.quiet);
    auto result = RunRdSweep(encoder, sweep[i], bar.context());
    bar.Finish();
    if (!result.ok()) return Fail(result.status());
    fronts[i] = ParetoFront(result->points, &RdPoint::bpfv_no_key, Distortion(sted));
  }
  const auto curve_a = Curve(fronts[0], sted), curve_b = Curve(fronts[1], sted);
  auto table2 = MeanRelativeDistortionGap(curve_a, curve_b);
  if (!table2.ok()) return Fail(table2.status());
  auto bd_rate = BjontegaardDeltaRate(curve_a, curve_b);
  if (!bd_rate.ok()) return Fail(bd_rate.status());

  const std::string names[2] = {ImprovementsToString(sweep[0].base.improvements),
                                ImprovementsToString(sweep[1].base.improvements)};
  if (args.json) {
    nlohmann::json out = {{"input", args.input}, {"metric", args.metric}};
    for (int i = 0; i < 2; ++i) {
      nlohmann::json front = nlohmann::json::array();
      for (const RdPoint& p : fronts[i]) front.push_back(RdPointJson(p));
      out[i ? "b" : "a"] = {{"spec", *sides[i]},
                            {"improvements", names[i]},
                            {"params", OptionsJson(sweep[i].base)},
                            {"front", front}};
    }
    out["table2_improvement_percent"] = *table2;
    out["bd_rate_percent"] = *bd_rate;
    std::printf("%s\n", out.dump(2).c_str());
    return 0;
  }
  std::printf("Pareto fronts of (bpfv without key frame, %s)\n", sted ? "STED" : "KG");
  PrintFront("a", args.a, names[0], fronts[0]);
  PrintFront("b", args.b, names[1], fronts[1]);
  std::printf("Table 2 measure (mean relative %s improvement of b over a): %.3f %%\n",
              sted ? "STED" : "KG", *table2);
  std::printf("Bjontegaard delta rate of b against a: %.3f %%\n", *bd_rate);
  return 0;
}

Registrar kRegistrar(
    "compare", "rate-distortion sweeps of two option sets: fronts, Table 2 measure, BD-rate",
    [](CLI::App* sub) {
      auto a = std::make_shared<CompareArgs>();
      sub->add_option("input", a->input, "animation input")->required();
      a->read.Add(sub);
      sub->add_option("--a", a->a,
                      "reference: original | improved | a list of improvements, and/or "
                      "KEY=VALUE options, comma-separated (e.g. residual-mode=dct,qw=10)")
          ->capture_default_str();
      sub->add_option("--b", a->b, "candidate: as --a (e.g. residual-mode=auto)")
          ->capture_default_str();
      sub->add_option("--metric", a->metric, "kg | sted: the distortion of the fronts and measures")
          ->capture_default_str();
      sub->add_option("--points", a->points,
                      "number of residual levels swept (default 9 + no residuals)");
      sub->add_option("--cluster-counts", a->clusters, "cluster counts swept (default 8, 24, 64)");
      sub->add_flag("--json", a->json, "print JSON");
      sub->add_flag("-q,--quiet", a->quiet, "no progress bar");
      a->flags.Add(sub);
      return [a] { return RunCompare(*a); };
    });

}  // namespace
}  // namespace famc::cli

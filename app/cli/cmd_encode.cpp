// `famc encode INPUT -o OUT.famc [encoder options] [--json]`
#include <chrono>
#include <cstdio>

#include "cli_util.h"
#include "command.h"
#include "famc/file_util.h"
#include "famc/rate_control.h"

namespace famc::cli {
namespace {

struct EncodeArgs {
  std::string input, output;
  ReadFlags read;
  bool json = false, quiet = false;
  double target_bpfv = 0;
  EncoderFlags flags;
};

int RunEncode(EncodeArgs& a) {
  if (Status s = a.flags.Resolve(); !s.ok()) return Fail(s);
  auto anim = ReadInput(a.input, a.read, !a.quiet);
  if (!anim.ok()) return Fail(anim.status());
  ProgressBar bar(!a.quiet);
  StatusOr<EncodeResult> enc = InternalError("not encoded");
  EncoderOptions used = a.flags.options;
  const auto start = std::chrono::steady_clock::now();
  if (a.target_bpfv > 0) {
    if (Status s = anim->Validate(); !s.ok()) return Fail(s);
    Encoder encoder(std::make_shared<const Animation>(std::move(*anim)));
    RateControlOptions rc;
    rc.target_bpfv = a.target_bpfv;
    rc.sweep.base = a.flags.options;
    auto chosen = EncodeAtTargetRate(encoder, rc, bar.context());
    if (!chosen.ok()) return Fail(chosen.status());
    used = chosen->best.options;
    enc = std::move(chosen->encoded);
    enc->stats.seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  } else {
    enc = EncodeAnimation(*anim, a.flags.options, bar.context());
  }
  bar.Finish();
  if (!enc.ok()) return Fail(enc.status());
  if (Status s = WriteFileAtomically(a.output, enc->bytes); !s.ok()) return Fail(s);
  const EncodeStats& st = enc->stats;
  if (a.json) {
    nlohmann::json j = StatsJson(st);
    j["output"] = a.output;
    j["params"] = OptionsJson(used);
    if (a.target_bpfv > 0) j["target_bpfv"] = a.target_bpfv;
    std::printf("%s\n", j.dump(2).c_str());
  } else {
    std::printf("%s: %llu bytes, %.4f bpfv (%.4f without key frame), %d clusters, %.2f s\n",
                a.output.c_str(), static_cast<unsigned long long>(st.bytes), st.bpfv,
                st.bpfv_no_key, st.clusters, st.seconds);
    if (a.target_bpfv > 0)
      std::printf("chosen for <= %.4f bpfv: qt %d, qw %d, qr %d, %d clusters, %s residuals\n",
                  a.target_bpfv, used.qt, used.qw, used.qr, used.target_clusters,
                  ResidualModeName(used.residual_mode));
  }
  return 0;
}

Registrar kRegistrar("encode", "encode an animation to a .famc stream", [](CLI::App* sub) {
  auto a = std::make_shared<EncodeArgs>();
  sub->add_option("input", a->input,
                  "animation: folder of OBJ/OFF/PLY frames, .wrl, .pc2/.mdd, .gltf/.glb")
      ->required();
  sub->add_option("-o,--output", a->output, "output .famc file")->required();
  a->read.Add(sub);
  sub->add_flag("--json", a->json, "print the result as JSON");
  sub->add_option("--target-bpfv", a->target_bpfv,
                  "pick qt, qw, qr, clusters and residual mode for the lowest KG at or under this "
                  "whole-file rate (overrides those options)");
  sub->add_flag("-q,--quiet", a->quiet, "no progress bar");
  a->flags.Add(sub);
  return [a] { return RunEncode(*a); };
});

}  // namespace
}  // namespace famc::cli

// `famc encode INPUT -o OUT.famc [encoder options] [--json]`
#include <cstdio>

#include "cli_util.h"
#include "command.h"
#include "famc/file_util.h"

namespace famc::cli {
namespace {

struct EncodeArgs {
  std::string input, mesh, output;
  bool json = false, quiet = false;
  EncoderFlags flags;
};

int RunEncode(EncodeArgs& a) {
  if (Status s = a.flags.Resolve(); !s.ok()) return Fail(s);
  auto anim = ReadInput(a.input, a.mesh, !a.quiet);
  if (!anim.ok()) return Fail(anim.status());
  ProgressBar bar(!a.quiet);
  auto enc = EncodeAnimation(*anim, a.flags.options, bar.context());
  bar.Finish();
  if (!enc.ok()) return Fail(enc.status());
  if (Status s = WriteFileAtomically(a.output, enc->bytes); !s.ok()) return Fail(s);
  const EncodeStats& st = enc->stats;
  if (a.json) {
    nlohmann::json j = StatsJson(st);
    j["output"] = a.output;
    j["params"] = OptionsJson(a.flags.options);
    std::printf("%s\n", j.dump(2).c_str());
  } else {
    std::printf("%s: %llu bytes, %.4f bpfv (%.4f without key frame), %d clusters, %.2f s\n",
                a.output.c_str(), static_cast<unsigned long long>(st.bytes), st.bpfv, st.bpfv_no_key,
                st.clusters, st.seconds);
  }
  return 0;
}

Registrar kRegistrar("encode", "encode an animation to a .famc stream", [](CLI::App* sub) {
  auto a = std::make_shared<EncodeArgs>();
  sub->add_option("input", a->input, "animation: folder of OBJ/OFF/PLY frames, .wrl, .pc2/.mdd")
      ->required();
  sub->add_option("-o,--output", a->output, "output .famc file")->required();
  sub->add_option("--mesh", a->mesh, "connectivity for .pc2/.mdd input");
  sub->add_flag("--json", a->json, "print the result as JSON");
  sub->add_flag("-q,--quiet", a->quiet, "no progress bar");
  a->flags.Add(sub);
  return [a] { return RunEncode(*a); };
});

}  // namespace
}  // namespace famc::cli

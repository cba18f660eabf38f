// famc: the command line of FAMC Inspector (encode, decode, info, eval, rd, compare, ...).
#include <algorithm>
#include <iostream>
#include <map>

#include "cli_conventions.h"
#include "command.h"

namespace famc::cli {
std::vector<CommandInfo>& Registry() {
  static std::vector<CommandInfo> registry;
  return registry;
}
}  // namespace famc::cli

int main(int argc, char** argv) {
  CLI::App app{
      "famc: compress and evaluate 3D animations (MPEG-4 FAMC with Petrik-Vasa improvements)"};
  app.require_subcommand(1);
  famc::app::UseFamcConventions(app, "famc");
  auto& registry = famc::cli::Registry();
  std::sort(registry.begin(), registry.end(),
            [](const auto& a, const auto& b) { return a.name < b.name; });
  std::map<CLI::App*, std::function<int()>> runners;
  for (const auto& cmd : registry) {
    CLI::App* sub = app.add_subcommand(cmd.name, cmd.description);
    runners[sub] = cmd.setup(sub);
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return famc::app::ExitForParseError(app, e);
  }
  for (auto& [sub, run] : runners)
    if (sub->parsed()) return run();
  return 2;
}

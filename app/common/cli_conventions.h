// The command-line conventions of the CLI11-based executables (famc, famc-play, famc-make-sample,
// famc-bench): --help and --version exit 0 on stdout; an unknown option, a missing value or a bad
// value exits 2 with "NAME: ERROR", the usage line of the (sub)command and a pointer to --help on
// stderr. Callers parse completely before doing anything that writes.
#pragma once

#include <CLI/CLI.hpp>
#include <sstream>
#include <string>

#include "version.h"

namespace famc::app {

// The "Usage: ..." line of `app`'s help (CLI11 puts it after the description), with the
// program's name before a subcommand's ("Usage: famc encode ...").
inline std::string UsageLine(const CLI::App* app) {
  const std::string prefix = "Usage: ";
  const std::string parent = app->get_parent() ? app->get_parent()->get_name() + " " : "";
  std::istringstream help(app->help());
  for (std::string line; std::getline(help, line);)
    if (line.rfind(prefix, 0) == 0) return prefix + parent + line.substr(prefix.size());
  return prefix + parent + app->get_name() + " [OPTIONS]";
}

// The deepest subcommand the user named (or `app` itself): the one whose usage fits the error.
inline const CLI::App* ParsedCommand(const CLI::App* app) {
  for (const CLI::App* sub : app->get_subcommands())
    if (sub->parsed()) return ParsedCommand(sub);
  return app;
}

// Sets --version ("NAME 0.1.0") and the failure message described above on `app`.
inline void UseFamcConventions(CLI::App& app, const std::string& name) {
  app.name(name);
  app.set_version_flag("--version", name + " " + kVersion);
  app.failure_message([name](const CLI::App* failed, const CLI::Error& e) {
    return name + ": " + e.what() + "\n" + UsageLine(ParsedCommand(failed)) +
           "\nRun with --help for more information.\n";
  });
}

// What main returns for a parse error (after printing it as set above): 0 for --help and
// --version, 2 for a usage error.
inline int ExitForParseError(const CLI::App& app, const CLI::ParseError& error) {
  return app.exit(error) == 0 ? 0 : 2;
}

}  // namespace famc::app

// CLI11_PARSE with the exit status above.
#define FAMC_CLI_PARSE(app, argc, argv)                        \
  try {                                                        \
    (app).parse((argc), (argv));                               \
  } catch (const CLI::ParseError& parse_error) {               \
    return ::famc::app::ExitForParseError((app), parse_error); \
  }

// The encoder options of the `famc` subcommands, generated from the option table
// (famc/option_table.h): one flag per row plus --mode, --improvements and --params; the options
// as JSON (the "params" object of every JSON the CLI writes) and back.
#pragma once

#include <CLI/CLI.hpp>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "famc/option_table.h"
#include "famc/options.h"
#include "famc/rd_sweep.h"
#include "famc/status.h"

namespace famc::cli {

// Precedence, lowest first: the defaults, --params FILE, --mode, --improvements, the flags of
// the rows (e.g. --qt, --virtual-edges off). Call Resolve() after parsing.
class EncoderFlags {
 public:
  EncoderOptions options;  // the result of Resolve()

  // Adds every flag to `app` (in the group "Encoder options").
  void Add(CLI::App* app);
  // Builds `options` from the parsed flags and validates it; errors name the flag or the file.
  Status Resolve();
  // True when `--flag` was given on the command line (flag without "--").
  bool Given(std::string_view flag) const;

 private:
  std::string params_file_;
  std::map<std::string, std::string, std::less<>> texts_;  // by flag; nodes never move
  std::map<std::string, CLI::Option*, std::less<>> parsed_;
};

// A value as JSON: a boolean, an integer, a number or a string (a choice name).
nlohmann::json OptionValueJson(const OptionValue& value);
// Every row of the table under its JSON key.
nlohmann::json OptionsJson(const EncoderOptions& options);
// Sets the options named by the keys of `object` (any subset of the table's keys; the others
// keep their values). InvalidArgument naming an unknown key, a value of the wrong type or out of
// range.
Status ApplyOptionsJson(const nlohmann::json& object, EncoderOptions& options);
// Reads the options of a parameters file: the "params" object of a `famc encode --json` output
// or of an inspector sidecar (x.json beside an exported x.png), or, without "params", the file's
// top-level object itself. Starts from the defaults. Errors name the file.
StatusOr<EncoderOptions> ReadParamsFile(const std::string& path);

// The JSON keys of the rows the user set explicitly: the row flags given on the command line
// (not --params, --mode or --improvements) and the KEY=VALUE items of an option spec (`famc
// compare --a/--b`; KEY a key or a flag).
std::vector<std::string> KeysSetExplicitly(const EncoderFlags& flags, std::string_view spec = {});
// An RD sweep varies qt, qw, qr and the cluster count. Each of `keys` among them fixes its
// dimension at `sweep.base`'s value: qw -> qw_values (RdSearch::kGrid) and qw_min = qw_max
// (kJoint), qr -> qr_values (the sweep adds qr = 0, no residuals, as always), target_clusters ->
// cluster_counts. qt cannot be fixed (the grid derives it from qr, the joint search descends
// over it): InvalidArgument naming it.
Status PinSweptOptions(const std::vector<std::string>& keys, RdSweepOptions& sweep);

}  // namespace famc::cli

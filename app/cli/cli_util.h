// Shared pieces of the `famc` subcommands: reading inputs, a terminal progress bar and JSON
// helpers. The encoder options on the command line and in JSON: cli_options.h.
#pragma once

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <string>

#include "cli_options.h"
#include "famc/animation.h"
#include "famc/decoder.h"
#include "famc/encoder.h"
#include "famc/io.h"
#include "famc/options.h"
#include "famc/progress.h"
#include "famc/rd_sweep.h"
#include "famc/status.h"

namespace famc::cli {

// Prints "famc: <message>" on stderr and returns exit code 1.
int Fail(const Status& status);

// A progress bar on stderr when stderr is a terminal (and not --quiet); silent otherwise.
class ProgressBar {
 public:
  explicit ProgressBar(bool enabled);
  ~ProgressBar();
  ProgressContext context();
  void Finish();

 private:
  bool enabled_;
  int last_permille_ = -1;
  bool drawn_ = false;
};

// Reading options on the command line: --mesh (connectivity of .pc2/.mdd), --fps (glTF: the
// sampling rate; other inputs: the frame rate recorded) and --animation (glTF: name or index).
struct ReadFlags {
  std::string mesh;
  double fps = 0;
  std::string animation;

  void Add(CLI::App* app);
  ReadOptions Options() const;
};

// Reads an animation input (folder, mesh, .wrl, .pc2/.mdd, .gltf/.glb).
StatusOr<Animation> ReadInput(const std::string& path, const ReadFlags& flags, bool show_progress);

// True when `path` is a file starting with the .famc magic (or named *.famc).
bool IsFamcStream(const std::string& path);
// `famc info` on a .famc file: header and bytes per chunk. Returns the exit code.
int RunInfoOnStream(const std::string& path, bool json);

// {mode name: blocks} of the modes used.
nlohmann::json BlockCountsJson(const ResidualBlockCounts& counts);
nlohmann::json StatsJson(const EncodeStats& stats);
nlohmann::json ChunkBytesJson(const ChunkBytes& bytes);
nlohmann::json RdPointJson(const RdPoint& point);
std::string StreamInfoText(const StreamInfo& info);
// The stream's description; "stream_options" holds the options its header records, under the
// option table's keys.
nlohmann::json StreamInfoJson(const StreamInfo& info);

}  // namespace famc::cli

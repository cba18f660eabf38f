// `famc info FILE.famc`: the stream's header and bytes per chunk.
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "cli_util.h"
#include "famc/file_util.h"

namespace famc::cli {

bool IsFamcStream(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return false;
  if (std::filesystem::path(path).extension() == ".famc") return true;
  std::ifstream in(path, std::ios::binary);
  char magic[4] = {};
  in.read(magic, 4);
  return in.gcount() == 4 && std::string(magic, 4) == "FAMC";
}

int RunInfoOnStream(const std::string& path, bool json) {
  auto bytes = ReadFileBytes(path);
  if (!bytes.ok()) return Fail(bytes.status());
  auto info = ProbeStream(*bytes);
  if (!info.ok()) return Fail(info.status().WithContext(path));
  if (json) {
    nlohmann::json j = StreamInfoJson(*info);
    j["input"] = path;
    std::printf("%s\n", j.dump(2).c_str());
  } else {
    std::printf("input        %s\n%s", path.c_str(), StreamInfoText(*info).c_str());
  }
  return 0;
}

}  // namespace famc::cli

// famc/file_util.h: whole-file reads and atomic writes.
//
// WriteFileAtomically writes to a temporary file in the target's folder, flushes it, and renames
// it over the target: readers see either the old file or the new one, never a partial one. On any
// failure the temporary is removed and the old file is untouched. Thread-safe for distinct paths.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "famc/status.h"

namespace famc {

StatusOr<std::vector<uint8_t>> ReadFileBytes(const std::filesystem::path& file,
                                             int64_t max_bytes = int64_t{16} << 30);
Status WriteFileAtomically(const std::filesystem::path& file, std::span<const uint8_t> bytes);
// Streams content through `write` (which returns false on failure) into a temporary file, then
// renames it over `file`.
Status WriteFileAtomically(const std::filesystem::path& file,
                           const std::function<bool(std::ostream&)>& write);

}  // namespace famc

#include "stream_loading.h"

#include <chrono>

#include "famc/file_util.h"

namespace famc::player {

StatusOr<LoadedStream> LoadStream(const std::filesystem::path& file) {
  auto bytes = ReadFileBytes(file);  // its errors name the file
  if (!bytes.ok()) return bytes.status();
  LoadedStream loaded;
  const auto start = std::chrono::steady_clock::now();
  auto parts = DecodeParts(*bytes);
  if (!parts.ok()) return parts.status().WithContext(file.string());
  loaded.decode_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  loaded.parts = std::move(*parts);
  if (loaded.parts.frame_count <= 0 || loaded.parts.vertex_count <= 0)
    return InvalidArgumentError(file.string() + ": the stream has no frames or no vertices");
  return loaded;
}

}  // namespace famc::player

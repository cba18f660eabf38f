// Fuzzes the OFF parser on arbitrary text: a clean error or a consistent mesh.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "fuzz_support.h"
#include "io/io_mesh.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const auto mesh = famc::io::ParseOff("fuzz.off", text, famc::Limits{});
  if (!mesh.ok()) {
    FAMC_FUZZ_CHECK(!mesh.status().message().empty());
    return 0;
  }
  FAMC_FUZZ_CHECK(mesh->vertex_count >= 0);
  FAMC_FUZZ_CHECK(mesh->positions.size() == static_cast<size_t>(mesh->vertex_count) * 3);
  for (const famc::Triangle& t : mesh->triangles)
    for (int32_t v : t) FAMC_FUZZ_CHECK(v >= 0 && v < mesh->vertex_count);
  return 0;
}

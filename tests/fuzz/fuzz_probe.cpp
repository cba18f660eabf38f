// Fuzzes ProbeStream (header and chunk table) on arbitrary bytes.
#include <cstddef>
#include <cstdint>
#include <span>

#include "famc/decoder.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto info = famc::ProbeStream(std::span<const uint8_t>(data, size));
  if (!info.ok()) {
    FAMC_FUZZ_CHECK(!info.status().message().empty());
    return 0;
  }
  FAMC_FUZZ_CHECK(info->vertex_count >= 0 && info->frame_count >= 0);
  FAMC_FUZZ_CHECK(info->total_bytes == size);
  return 0;
}

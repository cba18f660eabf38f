// Fuzzes Decode on arbitrary bytes: it must return a clean error or a self-consistent animation.
#include <cstddef>
#include <cstdint>
#include <span>

#include "famc/decoder.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto decoded = famc::Decode(std::span<const uint8_t>(data, size));
  if (!decoded.ok()) {
    FAMC_FUZZ_CHECK(!decoded.status().message().empty());
    return 0;
  }
  const famc::DecodedAnimation& d = *decoded;
  famc::fuzz::CheckAnimationShape(d.animation);
  FAMC_FUZZ_CHECK(d.partition.size() == static_cast<size_t>(d.animation.vertex_count));
  FAMC_FUZZ_CHECK(d.info.vertex_count == d.animation.vertex_count);
  FAMC_FUZZ_CHECK(d.info.frame_count == d.animation.frame_count);
  return 0;
}

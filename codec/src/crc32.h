// crc32.h: CRC-32 of the zlib/PNG polynomial (reflected 0xEDB88320, initial and final XOR
// 0xFFFFFFFF), slice-by-8 (internal header). Crc32("123456789") == 0xCBF43926.
// Pure functions over constant tables: safe from any thread.
#pragma once

#include <cstdint>
#include <span>

namespace famc {

uint32_t Crc32(std::span<const uint8_t> bytes);
// Continues a CRC: Crc32Update(Crc32(a), b) == Crc32(a followed by b); Crc32Update(0, a) ==
// Crc32(a).
uint32_t Crc32Update(uint32_t crc, std::span<const uint8_t> bytes);

}  // namespace famc

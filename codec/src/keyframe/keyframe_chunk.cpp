#include "keyframe/keyframe_chunk.h"

#include <string>

#include "bitstream/crc32.h"

namespace famc {

void PutKeyFrameChunkHeader(ByteWriter& writer, KeyFrameVariant variant, int32_t vertex_count,
                            size_t triangle_count) {
  writer.PutU8(static_cast<uint8_t>(variant));
  writer.PutVarint(static_cast<uint64_t>(vertex_count));
  writer.PutVarint(triangle_count);
}

void PutCheckedBlock(ByteWriter& writer, std::span<const uint8_t> block) {
  writer.PutVarint(block.size());
  writer.PutU32(Crc32(block));
  writer.PutBytes(block);
}

StatusOr<std::span<const uint8_t>> GetCheckedBlock(ByteReader& reader, const char* block) {
  FAMC_ASSIGN_OR_RETURN(const uint64_t size, reader.GetVarint());
  FAMC_ASSIGN_OR_RETURN(const uint32_t crc, reader.GetU32());
  if (size > reader.remaining()) {
    return reader.Error(std::string("block '") + block + "' claims " + std::to_string(size) +
                        " bytes but only " + std::to_string(reader.remaining()) + " are left");
  }
  FAMC_ASSIGN_OR_RETURN(const std::span<const uint8_t> bytes, reader.GetBytes(size));
  if (!CrcMatches(crc, Crc32(bytes)))
    return reader.Error(std::string("CRC32 mismatch in block '") + block + "'");
  return bytes;
}

}  // namespace famc

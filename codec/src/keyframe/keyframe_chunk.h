// keyframe_chunk.h: the framing of the key-frame chunk (internal header): its header and its
// CRC-checked blocks, laid out as keyframe_codec.h describes. Reentrant.
#pragma once

#include <cstdint>
#include <span>

#include "bitstream/byte_io.h"
#include "famc/status.h"
#include "keyframe/keyframe_codec.h"

namespace famc {

// u8 variant, varint vertex_count, varint triangle_count.
void PutKeyFrameChunkHeader(ByteWriter& writer, KeyFrameVariant variant, int32_t vertex_count,
                            size_t triangle_count);

// varint size, u32 CRC-32 of the block, the block.
void PutCheckedBlock(ByteWriter& writer, std::span<const uint8_t> block);

// Reads a block of PutCheckedBlock (a view into the reader's bytes). kCorruptData names `block`
// when the size exceeds the bytes left or the CRC does not match.
StatusOr<std::span<const uint8_t>> GetCheckedBlock(ByteReader& reader, const char* block);

}  // namespace famc

// Minimal PNG reading and writing (8-bit RGB only), with zlib for the deflate streams.
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

#include "famc/status.h"

namespace famc::player {

struct RgbImage {
  int width = 0;
  int height = 0;
  std::vector<uint8_t> rgb;  // rows top to bottom, width * height * 3 bytes
};

// Writes `image` atomically. kInvalidArgument when the size does not match the pixels.
Status WritePng(const std::filesystem::path& file, const RgbImage& image);
// Reads an 8-bit RGB, non-interlaced PNG (any filter types). kUnsupported for other formats,
// kCorruptData naming the chunk for damaged files, kResourceExhausted above 16384 x 16384.
StatusOr<RgbImage> ReadPng(const std::filesystem::path& file);

}  // namespace famc::player

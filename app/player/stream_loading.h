// Reading and decoding a .famc file into the parts the GPU player uploads.
#pragma once

#include <filesystem>

#include "famc/status.h"
#include "famc/stream_parts.h"

namespace famc::player {

struct LoadedStream {
  DecodedParts parts;
  double decode_seconds = 0;  // wall time of DecodeParts (entropy decoding + CPU residuals)
};

// Errors name the file: kNotFound/kIoError for reading, the decoder's errors otherwise.
StatusOr<LoadedStream> LoadStream(const std::filesystem::path& file);

}  // namespace famc::player

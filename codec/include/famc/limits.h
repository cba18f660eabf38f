// famc/limits.h: one set of refusal thresholds for untrusted sizes, shared by the readers
// (ReadOptions::limits), the decoder (DecoderOptions::limits, ProbeStream) and the key-frame
// codec inside it.
//
// Every reader and decoder checks a declared or counted size against these before allocating for
// it and refuses with kResourceExhausted: "WHERE: WHAT, above the limit of N (Limits::FIELD)",
// naming the field to raise. The defaults accept every sequence of the
// project's test data with a margin of ten in every dimension (tests/codec/limits_test.cpp).
// A plain value type: copy it freely; no thread-safety concerns.
#pragma once

#include <cstdint>
#include <string_view>

#include "famc/status.h"

namespace famc {

struct Limits {
  int64_t max_vertices = 20'000'000;
  int64_t max_triangles = 40'000'000;
  int64_t max_frames = 1'000'000;
  // Coordinates of the whole animation, frames * vertices * 3 (bounds the position array).
  int64_t max_position_floats = int64_t{1} << 31;
  // Readers: the size of one input file, in bytes.
  int64_t max_file_bytes = int64_t{16} << 30;
  // Decoder: clusters of a stream.
  int64_t max_clusters = 1'000'000;
  // Decoder: decoded coordinates (frames * vertices * 3) per byte of the stream. Bounds the
  // output, and so the allocation, to a fixed multiple of the input. 4096 is 0.006 bits per frame
  // and vertex, far below any real stream (the paper's are 1-10); raise it for extreme ones.
  int64_t max_positions_per_byte = 4096;
};

// The kResourceExhausted error of a size above a limit: "WHERE: WHAT, above the limit of LIMIT
// (Limits::FIELD)", e.g. where "a.off:2", what "5000 vertices", field "max_vertices".
Status LimitExceededError(std::string_view where, std::string_view what, int64_t limit,
                          std::string_view field);

}  // namespace famc

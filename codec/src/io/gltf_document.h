// Internal: loading a glTF 2.0 document (.gltf JSON or .glb binary) into a tinygltf::Model with
// the checks tinygltf does not make: the GLB container (magic, version, total and chunk
// lengths), JSON nesting depth, buffer sizes against Limits before anything is allocated,
// external buffers read only as regular files within the byte budget, and required extensions
// the reader cannot honour.
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>

#include "famc/io.h"
#include "famc/status.h"
#include "io/gltf_tinygltf.h"

namespace famc::io::gltf {

// True for .gltf and .glb (case-insensitive).
bool IsGltfExtension(const std::filesystem::path& file);

// Parses `bytes` (a .glb when they start with "glTF", else .gltf JSON). External buffers are
// resolved against `base_dir`; an empty `base_dir` refuses external buffers. `file` is only used
// in messages. kParseError for malformed input, kResourceExhausted beyond `limits`,
// kUnsupported for required extensions the reader does not implement.
StatusOr<tinygltf::Model> ParseDocument(const std::filesystem::path& file,
                                        std::span<const uint8_t> bytes,
                                        const std::filesystem::path& base_dir,
                                        const Limits& limits);

// Reads `file` (at most limits.max_file_bytes) and parses it, external buffers beside it.
StatusOr<tinygltf::Model> LoadDocument(const std::filesystem::path& file, const Limits& limits);

}  // namespace famc::io::gltf

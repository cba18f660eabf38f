// Loading glTF documents through tinygltf, guarded: the GLB container and the JSON are checked
// here first, so that tinygltf only sees input whose sizes are known to be within Limits.
#include "io/gltf_document.h"

#include <algorithm>
#include <array>
#include <cstring>
#include <nlohmann/json.hpp>
#include <string_view>
#include <system_error>

#include "famc/file_util.h"
#include "io/io_mesh.h"

namespace famc::io::gltf {
namespace fs = std::filesystem;
namespace {

constexpr uint32_t kGlbMagic = 0x46546C67;   // "glTF"
constexpr uint32_t kChunkJson = 0x4E4F534A;  // "JSON"
constexpr uint32_t kChunkBin = 0x004E4942;   // "BIN\0"
// tinygltf converts "extras" and "extensions" recursively; deeper JSON is refused up front.
constexpr int kMaxJsonDepth = 64;
// Generous for real files (a buffer per mesh or per image at most) and keeps the checks cheap.
constexpr size_t kMaxBuffers = 100'000;

uint32_t LoadU32(std::span<const uint8_t> bytes, size_t offset) {
  return uint32_t{bytes[offset]} | uint32_t{bytes[offset + 1]} << 8 |
         uint32_t{bytes[offset + 2]} << 16 | uint32_t{bytes[offset + 3]} << 24;
}

// The JSON chunk of a GLB after checking the 12-byte header and the chunk headers (glTF 2.0
// spec, section 4.4 "Binary glTF Layout"). tinygltf checks the BIN chunk's end without its
// 8-byte header, so the complete layout is checked here.
StatusOr<std::string_view> CheckGlbContainer(const fs::path& file, std::span<const uint8_t> b) {
  const std::string where = file.string() + ": GLB ";
  if (b.size() < 20)
    return ParseError(where + "is truncated: " + std::to_string(b.size()) +
                      " bytes, less than the 12-byte header and one chunk header");
  if (const uint32_t version = LoadU32(b, 4); version != 2)
    return UnsupportedError(where + "version " + std::to_string(version) + " (only 2 is read)");
  const uint64_t length = LoadU32(b, 8);
  if (length != b.size())
    return ParseError(where + "header declares " + std::to_string(length) +
                      " bytes, but the file has " + std::to_string(b.size()) +
                      (length > b.size() ? " (truncated)" : ""));
  const uint64_t json_length = LoadU32(b, 12);
  if (LoadU32(b, 16) != kChunkJson) return ParseError(where + "first chunk is not JSON");
  if (json_length == 0 || json_length % 4 != 0 || 20 + json_length > length)
    return ParseError(where + "JSON chunk length " + std::to_string(json_length) +
                      " is zero, not a multiple of 4, or runs past the end (" +
                      std::to_string(length) + " bytes)");
  const uint64_t bin_at = 20 + json_length;
  if (bin_at < length) {
    if (bin_at + 8 > length) return ParseError(where + "chunk header after the JSON is truncated");
    const uint64_t bin_length = LoadU32(b, bin_at);
    if (LoadU32(b, bin_at + 4) != kChunkBin) return ParseError(where + "second chunk is not BIN");
    if (bin_length == 0 || bin_length % 4 != 0 || bin_at + 8 + bin_length > length)
      return ParseError(where + "BIN chunk length " + std::to_string(bin_length) +
                        " is zero, not a multiple of 4, or runs past the end (" +
                        std::to_string(length) + " bytes)");
  }
  return std::string_view(reinterpret_cast<const char*>(b.data()) + 20, json_length);
}

// The JSON as a whole: well formed, not nested too deeply, and buffers whose declared sizes fit
// the limits (tinygltf allocates every buffer; in a GLB each buffer without a uri would copy the
// BIN chunk, so only the first may omit it, as the spec requires).
Status CheckJson(const fs::path& file, std::string_view text, bool binary, const Limits& limits) {
  bool too_deep = false;
  const nlohmann::json::parser_callback_t depth_check =
      [&too_deep](int depth, nlohmann::json::parse_event_t, nlohmann::json&) {
        if (depth > kMaxJsonDepth) too_deep = true;
        return !too_deep;
      };
  nlohmann::json root;
  try {
    root = nlohmann::json::parse(text.begin(), text.end(), depth_check, false);
  } catch (const std::exception& e) {
    return ParseError(file.string() + ": JSON cannot be parsed: " + e.what());
  }
  if (too_deep)
    return ParseError(file.string() + ": JSON is nested deeper than " +
                      std::to_string(kMaxJsonDepth) + " levels");
  if (root.is_discarded() || !root.is_object())
    return ParseError(file.string() + ": not a glTF JSON document (malformed JSON or no object)");
  const auto buffers = root.find("buffers");
  if (buffers == root.end()) return Status::Ok();
  if (!buffers->is_array()) return ParseError(file.string() + ": \"buffers\" is not an array");
  if (buffers->size() > kMaxBuffers)
    return ResourceExhaustedError(file.string() + ": " + std::to_string(buffers->size()) +
                                  " buffers exceed the limit of " + std::to_string(kMaxBuffers));
  int64_t total = 0;
  for (size_t i = 0; i < buffers->size(); ++i) {
    const nlohmann::json& buffer = (*buffers)[i];
    const std::string name = file.string() + ": buffer " + std::to_string(i);
    if (!buffer.is_object()) return ParseError(name + " is not an object");
    const auto byte_length = buffer.find("byteLength");
    if (byte_length == buffer.end() || !byte_length->is_number_unsigned())
      return ParseError(name + " has no byteLength (a non-negative integer)");
    const uint64_t bytes = byte_length->get<uint64_t>();
    if (bytes > static_cast<uint64_t>(limits.max_file_bytes - total))
      return ResourceExhaustedError(name + ": " + std::to_string(bytes) +
                                    " bytes bring the buffers beyond the limit of " +
                                    std::to_string(limits.max_file_bytes) + " bytes");
    total += static_cast<int64_t>(bytes);
    const auto uri = buffer.find("uri");
    if (uri == buffer.end() && (!binary || i != 0))
      return ParseError(name + " has no uri" +
                        (binary ? std::string(" (only buffer 0 may use the GLB BIN chunk)") : ""));
    if (uri != buffer.end() && !uri->is_string()) return ParseError(name + ": uri is not a string");
  }
  return Status::Ok();
}

// External buffer files: only regular files under the document's folder, within the budget
// that the buffers' declared sizes left (tinygltf then checks each size against byteLength).
struct ExternalFiles {
  std::string base_dir;  // empty: no external files
  int64_t remaining_bytes = 0;
};

bool ExternalFileExists(const std::string& path, void* user) {
  const auto* files = static_cast<const ExternalFiles*>(user);
  if (files->base_dir.empty() || path.compare(0, files->base_dir.size(), files->base_dir) != 0)
    return false;
  std::error_code ec;
  return fs::is_regular_file(path, ec);
}

std::string KeepPath(const std::string& path, void*) { return path; }

bool ReadExternalFile(std::vector<unsigned char>* out, std::string* err, const std::string& path,
                      void* user) {
  auto* files = static_cast<ExternalFiles*>(user);
  std::error_code ec;
  const auto size = fs::file_size(path, ec);
  if (ec || static_cast<uint64_t>(size) > static_cast<uint64_t>(files->remaining_bytes)) {
    if (err) *err = ec ? ec.message() : "larger than the remaining byte limit";
    return false;
  }
  auto bytes = ReadFileBytes(path, files->remaining_bytes);
  if (!bytes.ok()) {
    if (err) *err = bytes.status().message();
    return false;
  }
  files->remaining_bytes -= static_cast<int64_t>(bytes->size());
  out->assign(bytes->begin(), bytes->end());
  return true;
}

bool RefuseWrite(std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
  if (err) *err = "the reader does not write files";
  return false;
}

// Images are never needed: they are skipped instead of decoded.
bool SkipImage(tinygltf::Image*, const int, std::string*, std::string*, int, int,
               const unsigned char*, int, void*) {
  return true;
}

bool HandledExtension(const std::string& name) {
  // Geometry stays readable under these; anything else required (Draco, meshopt, ...) would
  // change what the accessors mean.
  static constexpr std::array<std::string_view, 5> kPrefixes = {
      "KHR_mesh_quantization", "KHR_materials_", "KHR_texture_", "KHR_lights_punctual",
      "EXT_texture_"};
  return std::any_of(kPrefixes.begin(), kPrefixes.end(), [&](std::string_view prefix) {
    return name.compare(0, prefix.size(), prefix) == 0;
  });
}

std::string OneLine(std::string text) {
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
  std::replace(text.begin(), text.end(), '\n', ';');
  return text.empty() ? "tinygltf refused the document" : text;
}

}  // namespace

bool IsGltfExtension(const fs::path& file) {
  const std::string ext = LowerExtension(file);
  return ext == ".gltf" || ext == ".glb";
}

StatusOr<tinygltf::Model> ParseDocument(const fs::path& file, std::span<const uint8_t> bytes,
                                        const fs::path& base_dir, const Limits& limits) {
  if (static_cast<int64_t>(bytes.size()) > limits.max_file_bytes ||
      bytes.size() > std::numeric_limits<uint32_t>::max())
    return ResourceExhaustedError(file.string() + ": " + std::to_string(bytes.size()) +
                                  " bytes exceed the glTF reader's limit");
  const bool binary = bytes.size() >= 4 && LoadU32(bytes, 0) == kGlbMagic;
  std::string_view json(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  if (binary) {
    FAMC_ASSIGN_OR_RETURN(json, CheckGlbContainer(file, bytes));
  }
  FAMC_RETURN_IF_ERROR(CheckJson(file, json, binary, limits));

  ExternalFiles files;
  if (!base_dir.empty()) {
    files.base_dir = base_dir.string();
    if (files.base_dir.back() != '/') files.base_dir += '/';
  }
  files.remaining_bytes = limits.max_file_bytes;
  tinygltf::TinyGLTF loader;
  loader.SetFsCallbacks({&ExternalFileExists, &KeepPath, &ReadExternalFile, &RefuseWrite, &files});
  loader.SetImageLoader(&SkipImage, nullptr);
  tinygltf::Model model;
  std::string err, warn;
  bool loaded = false;
  try {
    const std::string dir = files.base_dir.empty() ? std::string() : files.base_dir;
    loaded = binary ? loader.LoadBinaryFromMemory(&model, &err, &warn, bytes.data(),
                                                  static_cast<unsigned>(bytes.size()), dir)
                    : loader.LoadASCIIFromString(&model, &err, &warn, json.data(),
                                                 static_cast<unsigned>(json.size()), dir);
  } catch (const std::bad_alloc&) {
    return ResourceExhaustedError(file.string() + ": out of memory while parsing");
  } catch (const std::exception& e) {
    return ParseError(file.string() + ": " + e.what());
  }
  if (!loaded) return ParseError(file.string() + ": " + OneLine(err));
  for (const std::string& name : model.extensionsRequired) {
    if (!HandledExtension(name))
      return UnsupportedError(file.string() + ": requires the extension " + name +
                              ", which the glTF reader does not implement");
  }
  return model;
}

StatusOr<tinygltf::Model> LoadDocument(const fs::path& file, const Limits& limits) {
  FAMC_ASSIGN_OR_RETURN(const std::vector<uint8_t> bytes,
                        ReadFileBytes(file, limits.max_file_bytes));
  fs::path dir = file.parent_path();
  if (dir.empty()) dir = ".";
  return ParseDocument(file, bytes, dir, limits);
}

}  // namespace famc::io::gltf

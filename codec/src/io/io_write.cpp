// Writers: OBJ/OFF/PLY text (floats in the shortest form that reads back bit-exactly) and PC2.
#include <algorithm>
#include <bit>
#include <cctype>
#include <charconv>
#include <cstring>
#include <ostream>

#include "famc/file_util.h"
#include "famc/io.h"
#include "io/io_mesh.h"

namespace famc {
namespace fs = std::filesystem;
namespace {

void AppendFloat(std::string& out, float value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  out.append(buffer, result.ptr);
}

void AppendInt(std::string& out, int64_t value) {
  char buffer[24];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  out.append(buffer, result.ptr);
}

void AppendVertexLines(std::string& out, const Animation& a, int32_t frame, const char* prefix) {
  for (int32_t v = 0; v < a.vertex_count; ++v) {
    const float* p = a.position(frame, v);
    out += prefix;
    AppendFloat(out, p[0]);
    out += ' ';
    AppendFloat(out, p[1]);
    out += ' ';
    AppendFloat(out, p[2]);
    out += '\n';
  }
}

// One line per triangle: `lead` then the three indices plus `index_base` (OBJ: 'f', 1-based;
// OFF and PLY: '3', 0-based).
void AppendFaceLines(std::string& out, const Animation& a, char lead, int32_t index_base) {
  for (const Triangle& t : a.triangles) {
    out += lead;
    for (int32_t i : t) {
      out += ' ';
      AppendInt(out, i + index_base);
    }
    out += '\n';
  }
}

std::string MeshText(const Animation& a, int32_t frame, FrameFormat format) {
  std::string out;
  out.reserve(static_cast<size_t>(a.vertex_count) * 40 + a.triangles.size() * 24 + 256);
  switch (format) {
    case FrameFormat::kObj:
      out += "# written by famc\n";
      AppendVertexLines(out, a, frame, "v ");
      AppendFaceLines(out, a, 'f', 1);
      break;
    case FrameFormat::kOff:
      out += "OFF\n";
      AppendInt(out, a.vertex_count);
      out += ' ';
      AppendInt(out, static_cast<int64_t>(a.triangles.size()));
      out += " 0\n";
      AppendVertexLines(out, a, frame, "");
      AppendFaceLines(out, a, '3', 0);
      break;
    case FrameFormat::kPly:
      out += "ply\nformat ascii 1.0\ncomment written by famc\nelement vertex ";
      AppendInt(out, a.vertex_count);
      out += "\nproperty float x\nproperty float y\nproperty float z\nelement face ";
      AppendInt(out, static_cast<int64_t>(a.triangles.size()));
      out += "\nproperty list uchar int vertex_indices\nend_header\n";
      AppendVertexLines(out, a, frame, "");
      AppendFaceLines(out, a, '3', 0);
      break;
  }
  return out;
}

const char* ExtensionOf(FrameFormat format) {
  switch (format) {
    case FrameFormat::kObj:
      return ".obj";
    case FrameFormat::kOff:
      return ".off";
    case FrameFormat::kPly:
      return ".ply";
  }
  return ".obj";
}

Status WriteText(const fs::path& file, const std::string& text) {
  return WriteFileAtomically(
      file, std::span<const uint8_t>(reinterpret_cast<const uint8_t*>(text.data()), text.size()));
}

Status CheckWritable(const Animation& a) {
  Status st = a.Validate();
  if (!st.ok()) return st.WithContext("cannot write the animation");
  return Status::Ok();
}

void PutWord(std::string& out, uint32_t word) {
  // PC2 is little-endian.
  for (int b = 0; b < 4; ++b) out += static_cast<char>((word >> (8 * b)) & 0xff);
}

}  // namespace

StatusOr<FrameFormat> ParseFrameFormat(const std::string& name) {
  std::string lower = name;
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (!lower.empty() && lower[0] == '.') lower.erase(0, 1);
  if (lower == "obj") return FrameFormat::kObj;
  if (lower == "off") return FrameFormat::kOff;
  if (lower == "ply") return FrameFormat::kPly;
  return InvalidArgumentError("unknown frame format '" + name + "' (expected obj, off or ply)");
}

Status WriteMeshFrame(const Animation& animation, int32_t frame, const fs::path& file) {
  FAMC_ASSIGN_OR_RETURN(const FrameFormat format, ParseFrameFormat(file.extension().string()));
  FAMC_RETURN_IF_ERROR(CheckWritable(animation));
  if (frame < 0 || frame >= animation.frame_count)
    return InvalidArgumentError("frame " + std::to_string(frame) + " is outside [0, " +
                                std::to_string(animation.frame_count) + ")");
  return WriteText(file, MeshText(animation, frame, format));
}

Status WriteFrames(const Animation& animation, const fs::path& folder, FrameFormat format,
                   const WriteOptions& options) {
  FAMC_RETURN_IF_ERROR(CheckWritable(animation));
  std::error_code ec;
  fs::create_directories(folder, ec);
  if (ec) return IoError("cannot create folder " + folder.string() + ": " + ec.message());
  const int width =
      std::max<int>(4, static_cast<int>(std::to_string(animation.frame_count).size()));
  for (int32_t f = 0; f < animation.frame_count; ++f) {
    if (options.progress.cancelled())
      return CancelledError("writing " + folder.string() + " was cancelled");
    std::string number = std::to_string(f + 1);
    number.insert(0, static_cast<size_t>(width) - number.size(), '0');
    const fs::path file = folder / (options.base_name + "_" + number + ExtensionOf(format));
    FAMC_RETURN_IF_ERROR(WriteText(file, MeshText(animation, f, format)));
    options.progress.Report(static_cast<double>(f + 1) / animation.frame_count, "writing frames");
  }
  return Status::Ok();
}

Status WritePc2(const Animation& animation, const fs::path& file) {
  FAMC_RETURN_IF_ERROR(CheckWritable(animation));
  return WriteFileAtomically(file, [&](std::ostream& out) {
    std::string header("POINTCACHE2\0", 12);
    PutWord(header, 1);  // version
    PutWord(header, static_cast<uint32_t>(animation.vertex_count));
    PutWord(header, std::bit_cast<uint32_t>(0.0f));  // start frame
    PutWord(header, std::bit_cast<uint32_t>(1.0f));  // sample step: every frame
    PutWord(header, static_cast<uint32_t>(animation.frame_count));
    out.write(header.data(), static_cast<std::streamsize>(header.size()));
    std::string frame;
    for (int32_t f = 0; f < animation.frame_count && out; ++f) {
      frame.clear();
      for (float x : animation.frame(f)) PutWord(frame, std::bit_cast<uint32_t>(x));
      out.write(frame.data(), static_cast<std::streamsize>(frame.size()));
    }
    return static_cast<bool>(out);
  });
}

Status WriteAnimation(const Animation& animation, const fs::path& output) {
  const std::string ext = io::LowerExtension(output);
  if (ext == ".pc2") {
    FAMC_RETURN_IF_ERROR(WritePc2(animation, output));
    fs::path mesh = output;
    mesh.replace_extension(".obj");
    return WriteMeshFrame(animation, 0, mesh);
  }
  if (ext == ".glb" || ext == ".gltf") {
    GltfWriteOptions options;
    options.binary = ext == ".glb";
    return WriteGltf(animation, output, options);
  }
  if (io::IsMeshExtension(output)) {
    if (animation.frame_count != 1)
      return InvalidArgumentError(output.string() +
                                  ": a single mesh file holds one frame, but the "
                                  "animation has " +
                                  std::to_string(animation.frame_count) +
                                  "; write a .pc2 or a folder instead");
    return WriteMeshFrame(animation, 0, output);
  }
  return WriteFrames(animation, output, FrameFormat::kObj);
}

}  // namespace famc

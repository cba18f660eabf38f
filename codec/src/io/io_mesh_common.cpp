#include <algorithm>
#include <cctype>
#include <filesystem>
#include <string>

#include "famc/file_util.h"
#include "io/io_mesh.h"

namespace famc::io {

std::string Where(const std::filesystem::path& file, int64_t line) {
  return line > 0 ? file.string() + ":" + std::to_string(line) : file.string();
}

std::string LowerExtension(const std::filesystem::path& file) {
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

bool IsMeshExtension(const std::filesystem::path& file) {
  const std::string ext = LowerExtension(file);
  return ext == ".obj" || ext == ".off" || ext == ".ply";
}

void AppendFan(MeshData& mesh, std::span<const int32_t> polygon, int32_t line) {
  const auto face = static_cast<int32_t>(mesh.face_line.size());
  mesh.face_line.push_back(line);
  for (size_t k = 1; k + 1 < polygon.size(); ++k) {
    mesh.triangles.push_back({polygon[0], polygon[k], polygon[k + 1]});
    mesh.triangle_face.push_back(face);
  }
}

Status CheckIndices(const std::filesystem::path& file, const MeshData& mesh, int index_base) {
  for (size_t t = 0; t < mesh.triangles.size(); ++t) {
    for (int32_t i : mesh.triangles[t]) {
      if (i < 0 || i >= mesh.vertex_count) {
        const int32_t face = mesh.triangle_face[t];
        return ParseError(Where(file, mesh.face_line[face]) + ": face " + std::to_string(face + 1) +
                          " uses vertex index " + std::to_string(i + index_base) +
                          ", but the file has " + std::to_string(mesh.vertex_count) + " vertices");
      }
    }
  }
  return Status::Ok();
}

Status CheckAnimationSize(const std::filesystem::path& file, int64_t frames, int64_t vertices,
                          const Limits& limits) {
  if (frames > limits.max_frames)
    return LimitExceededError(file.string(), std::to_string(frames) + " frames", limits.max_frames,
                              "max_frames");
  if (vertices > limits.max_vertices)
    return LimitExceededError(file.string(), std::to_string(vertices) + " vertices",
                              limits.max_vertices, "max_vertices");
  // Both factors are bounded above, so the product cannot overflow int64.
  if (frames * vertices * 3 > limits.max_position_floats)
    return LimitExceededError(file.string(),
                              std::to_string(frames) + " frames x " + std::to_string(vertices) +
                                  " vertices x 3 coordinates",
                              limits.max_position_floats, "max_position_floats");
  return Status::Ok();
}

StatusOr<std::vector<uint8_t>> ReadInputFile(const std::filesystem::path& file,
                                             const Limits& limits) {
  std::error_code ec;
  const uintmax_t size = std::filesystem::file_size(file, ec);
  if (!ec && size > static_cast<uintmax_t>(limits.max_file_bytes))
    return LimitExceededError(file.string(), std::to_string(size) + " bytes", limits.max_file_bytes,
                              "max_file_bytes");
  // ReadFileBytes checks again (the file may grow) and reports a missing or unreadable file.
  return ReadFileBytes(file, limits.max_file_bytes);
}

StatusOr<MeshData> ReadMeshFile(const std::filesystem::path& file, const Limits& limits) {
  FAMC_ASSIGN_OR_RETURN(std::vector<uint8_t> bytes, ReadInputFile(file, limits));
  const std::string_view text(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  const std::string ext = LowerExtension(file);
  if (ext == ".obj") return ParseObj(file, text, limits);
  if (ext == ".off") return ParseOff(file, text, limits);
  if (ext == ".ply") return ParsePly(file, text, limits);
  return UnsupportedError(file.string() + ": not a mesh file (expected .obj, .off or .ply)");
}

}  // namespace famc::io

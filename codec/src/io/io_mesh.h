// Internal: one parsed mesh file (positions in file order, fan-triangulated faces) and the
// per-format parsers behind ReadAnimation.
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "famc/animation.h"
#include "famc/io.h"
#include "famc/limits.h"
#include "famc/status.h"

namespace famc::io {

struct MeshData {
  int32_t vertex_count = 0;
  std::vector<float> positions;        // vertex_count * 3
  std::vector<Triangle> triangles;     // fan triangulation, in face order
  std::vector<int32_t> triangle_face;  // source face number (0-based) of each triangle
  std::vector<int32_t> face_line;      // line (1-based) of each face; 0 for binary files
};

// Each parser takes the whole file content; `file` is only used in messages.
StatusOr<MeshData> ParseObj(const std::filesystem::path& file, std::string_view text,
                            const Limits& limits);
StatusOr<MeshData> ParseOff(const std::filesystem::path& file, std::string_view text,
                            const Limits& limits);
StatusOr<MeshData> ParsePly(const std::filesystem::path& file, std::string_view bytes,
                            const Limits& limits);

// True for .obj/.off/.ply (case-insensitive).
bool IsMeshExtension(const std::filesystem::path& file);
// Reads and parses one .obj/.off/.ply file.
StatusOr<MeshData> ReadMeshFile(const std::filesystem::path& file, const Limits& limits);

// Appends a polygon's fan triangles (v0 v1 v2, v0 v2 v3, ...) and its bookkeeping.
void AppendFan(MeshData& mesh, std::span<const int32_t> polygon, int32_t line);
// kResourceExhausted when the fan of a `corners`-gon (corners >= 3) would take the mesh above
// limits.max_triangles; `where()` (called only then) names the place, e.g. "a.obj:7".
template <class WhereFn>
Status CheckFanFits(const MeshData& mesh, size_t corners, const Limits& limits, WhereFn where) {
  const int64_t triangles = static_cast<int64_t>(mesh.triangles.size() + corners - 2);
  if (triangles <= limits.max_triangles) return Status::Ok();
  return LimitExceededError(where(), std::to_string(triangles) + " triangles", limits.max_triangles,
                            "max_triangles");
}
// Checks every triangle index against vertex_count; the message names the face (numbered from 1)
// and its line, and shows the index as written in the file (`index_base` 1 for OBJ, 0 for PLY).
Status CheckIndices(const std::filesystem::path& file, const MeshData& mesh, int index_base);

// "file:line: message" (line 0 omitted).
std::string Where(const std::filesystem::path& file, int64_t line);

// Lower-case extension with the dot, e.g. ".obj".
std::string LowerExtension(const std::filesystem::path& file);

// VRML97 IndexedFaceSet + CoordinateInterpolator.
StatusOr<Animation> ReadWrl(const std::filesystem::path& file, const ReadOptions& options);
// Point caches; `mesh` supplies the connectivity.
StatusOr<Animation> ReadPc2(const std::filesystem::path& file, MeshData mesh,
                            const std::filesystem::path& mesh_file, const ReadOptions& options);
StatusOr<Animation> ReadMdd(const std::filesystem::path& file, MeshData mesh,
                            const std::filesystem::path& mesh_file, const ReadOptions& options);
// A folder of per-frame meshes.
StatusOr<Animation> ReadFrameFolder(const std::filesystem::path& folder,
                                    const ReadOptions& options);

// The bytes of one input file; refuses a file above limits.max_file_bytes.
StatusOr<std::vector<uint8_t>> ReadInputFile(const std::filesystem::path& file,
                                             const Limits& limits);

// Refuses frames * vertices * 3 beyond the limits (before allocating).
Status CheckAnimationSize(const std::filesystem::path& file, int64_t frames, int64_t vertices,
                          const Limits& limits);

}  // namespace famc::io

// Wavefront OBJ: `v x y z [w]` and `f a[/t][/n] ...` lines; everything else is ignored.
#include <charconv>

#include "io/io_mesh.h"
#include "io/io_text_scanner.h"

namespace famc::io {

StatusOr<MeshData> ParseObj(const std::filesystem::path& file, std::string_view text,
                            const Limits& limits) {
  MeshData mesh;
  TextScanner scanner(text);
  std::vector<int32_t> polygon;
  static constexpr const char* kAxis[3] = {"x coordinate", "y coordinate", "z coordinate"};
  while (!scanner.AtEnd()) {
    const std::string_view line = scanner.NextLine();
    size_t i = 0;
    while (i < line.size() && Tokens::IsBlank(line[i])) ++i;
    if (i + 1 >= line.size() || !Tokens::IsBlank(line[i + 1])) continue;  // not "v " / "f "
    const char kind = line[i];
    if (kind != 'v' && kind != 'f') continue;
    Tokens tokens(line.substr(i + 2));
    if (kind == 'v') {
      if (mesh.vertex_count >= limits.max_vertices)
        return LimitExceededError(Where(file, scanner.line()),
                                  std::to_string(mesh.vertex_count + 1) + " vertices",
                                  limits.max_vertices, "max_vertices");
      for (int a = 0; a < 3; ++a) {
        const std::string_view token = tokens.Next();
        float value;
        if (NumberError e = ParseFloatToken(token, &value); e != NumberError::kNone)
          return ParseError(Where(file, scanner.line()) + ": " +
                            DescribeNumberError(e, kAxis[a], token) + " of vertex " +
                            std::to_string(mesh.vertex_count + 1));
        mesh.positions.push_back(value);
      }
      ++mesh.vertex_count;
      continue;
    }
    polygon.clear();
    for (std::string_view token = tokens.Next(); !token.empty(); token = tokens.Next()) {
      const std::string_view index_text = token.substr(0, token.find('/'));
      int64_t index;
      if (ParseIntToken(index_text, &index) != NumberError::kNone)
        return ParseError(Where(file, scanner.line()) + ": malformed face index '" +
                          std::string(token.substr(0, 40)) + "'");
      if (index == 0)
        return ParseError(Where(file, scanner.line()) + ": face index 0 (OBJ indices start at 1)");
      // Negative indices count back from the last vertex defined so far.
      const int64_t zero_based = index > 0 ? index - 1 : mesh.vertex_count + index;
      if (zero_based < 0 || zero_based >= limits.max_vertices)
        return ParseError(Where(file, scanner.line()) + ": face index " + std::to_string(index) +
                          " is out of range (" + std::to_string(mesh.vertex_count) +
                          " vertices so far)");
      polygon.push_back(static_cast<int32_t>(zero_based));
    }
    if (polygon.size() < 3)
      return ParseError(Where(file, scanner.line()) + ": face with " +
                        std::to_string(polygon.size()) + " vertices (at least 3 needed)");
    FAMC_RETURN_IF_ERROR(
        CheckFanFits(mesh, polygon.size(), limits, [&] { return Where(file, scanner.line()); }));
    AppendFan(mesh, polygon, static_cast<int32_t>(scanner.line()));
  }
  FAMC_RETURN_IF_ERROR(CheckIndices(file, mesh, 1));
  return mesh;
}

}  // namespace famc::io

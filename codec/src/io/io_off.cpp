// OFF: an optional "OFF" header (also COFF/NOFF/CNOFF/STOFF), "NV NF NE", NV vertex lines (x y z,
// extra columns such as colours ignored), NF face lines "n i0 ... i(n-1)" with 0-based indices.
#include <string>

#include "io/io_mesh.h"
#include "io/io_text_scanner.h"

namespace famc::io {
namespace {

bool IsOffKeyword(std::string_view token) {
  return token.size() >= 3 && token.substr(token.size() - 3) == "OFF";
}

}  // namespace

StatusOr<MeshData> ParseOff(const std::filesystem::path& file, std::string_view text,
                            const Limits& limits) {
  TextScanner scanner(text);
  std::string_view line = scanner.NextContentLine();
  Tokens header(line);
  std::string_view token = header.Next();
  if (IsOffKeyword(token)) {
    token = header.Next();
    if (token.empty()) {
      line = scanner.NextContentLine();
      header = Tokens(line);
      token = header.Next();
    }
  }
  int64_t counts[3] = {0, 0, 0};
  static constexpr const char* kCountNames[3] = {"vertex count", "face count", "edge count"};
  for (int c = 0; c < 2; ++c) {  // the edge count is optional and unused
    if (c > 0) token = header.Next();
    if (ParseIntToken(token, &counts[c]) != NumberError::kNone || counts[c] < 0)
      return ParseError(Where(file, scanner.line()) + ": " +
                        (token.empty() ? "missing " + std::string(kCountNames[c])
                                       : "malformed " + std::string(kCountNames[c]) + " '" +
                                             std::string(token.substr(0, 40)) + "'") +
                        " in the OFF header");
  }
  const int64_t nv = counts[0], nf = counts[1];
  if (nv > limits.max_vertices)
    return LimitExceededError(Where(file, scanner.line()), std::to_string(nv) + " vertices",
                              limits.max_vertices, "max_vertices");
  if (nf > limits.max_triangles)
    return LimitExceededError(Where(file, scanner.line()), std::to_string(nf) + " faces",
                              limits.max_triangles, "max_triangles");
  // Every vertex and face takes at least two bytes of text, so larger counts are lies.
  if ((nv + nf) * 2 > static_cast<int64_t>(text.size()) + 2)
    return ParseError(Where(file, scanner.line()) + ": header declares " + std::to_string(nv) +
                      " vertices and " + std::to_string(nf) + " faces, more than the file (" +
                      std::to_string(text.size()) + " bytes) can hold");
  MeshData mesh;
  mesh.vertex_count = static_cast<int32_t>(nv);
  mesh.positions.resize(static_cast<size_t>(nv) * 3);
  static constexpr const char* kAxis[3] = {"x coordinate", "y coordinate", "z coordinate"};
  for (int64_t v = 0; v < nv; ++v) {
    line = scanner.NextContentLine();
    if (line.empty())
      return ParseError(file.string() + ": file ends after " + std::to_string(v) + " of " +
                        std::to_string(nv) + " vertices");
    Tokens tokens(line);
    for (int a = 0; a < 3; ++a) {
      token = tokens.Next();
      if (NumberError e = ParseFloatToken(token, &mesh.positions[v * 3 + a]);
          e != NumberError::kNone)
        return ParseError(Where(file, scanner.line()) + ": " +
                          DescribeNumberError(e, kAxis[a], token) + " of vertex " +
                          std::to_string(v));
    }
  }
  std::vector<int32_t> polygon;
  for (int64_t f = 0; f < nf; ++f) {
    line = scanner.NextContentLine();
    if (line.empty())
      return ParseError(file.string() + ": file ends after " + std::to_string(f) + " of " +
                        std::to_string(nf) + " faces");
    Tokens tokens(line);
    token = tokens.Next();
    int64_t n;
    if (ParseIntToken(token, &n) != NumberError::kNone || n < 3 || n > 1'000'000)
      return ParseError(Where(file, scanner.line()) + ": face " + std::to_string(f + 1) +
                        " has a bad vertex count '" + std::string(token.substr(0, 40)) +
                        "' (at least 3 needed)");
    polygon.clear();
    for (int64_t k = 0; k < n; ++k) {
      token = tokens.Next();
      int64_t index;
      if (ParseIntToken(token, &index) != NumberError::kNone)
        return ParseError(
            Where(file, scanner.line()) + ": face " + std::to_string(f + 1) + ": " +
            (token.empty() ? "missing vertex index"
                           : "malformed vertex index '" + std::string(token.substr(0, 40)) + "'"));
      if (index < 0 || index >= nv)
        return ParseError(Where(file, scanner.line()) + ": face " + std::to_string(f + 1) +
                          " uses vertex " + std::to_string(index) + ", outside [0, " +
                          std::to_string(nv) + ")");
      polygon.push_back(static_cast<int32_t>(index));
    }
    FAMC_RETURN_IF_ERROR(
        CheckFanFits(mesh, polygon.size(), limits, [&] { return Where(file, scanner.line()); }));
    AppendFan(mesh, polygon, static_cast<int32_t>(scanner.line()));
  }
  return mesh;
}

}  // namespace famc::io

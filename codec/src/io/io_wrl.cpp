// VRML97: the Coordinate `point` and `coordIndex` of one IndexedFaceSet, animated by a
// CoordinateInterpolator (`key` K fractions, `keyValue` K x V points). Without an interpolator
// the file is one frame. The frame rate is (K - 1) / TimeSensor.cycleInterval when a TimeSensor
// is present, otherwise 0 (unknown).
#include <string>
#include <vector>

#include "io/io_mesh.h"
#include "io/io_text_scanner.h"

namespace famc::io {
namespace {

// Tokens: words, '[', ']', '{', '}', and quoted strings (returned whole); commas are blanks.
class VrmlLexer {
 public:
  explicit VrmlLexer(std::string_view text) : text_(text) {}

  // Empty at the end.
  std::string_view Next() {
    Skip();
    token_line_ = line_;
    if (pos_ >= text_.size()) return {};
    const size_t start = pos_;
    const char c = text_[pos_];
    if (c == '[' || c == ']' || c == '{' || c == '}') {
      ++pos_;
    } else if (c == '"') {
      ++pos_;
      while (pos_ < text_.size() && text_[pos_] != '"') {
        if (text_[pos_] == '\\')
          ++pos_;
        else if (text_[pos_] == '\n')
          ++line_;
        ++pos_;
      }
      ++pos_;
      pos_ = std::min(pos_, text_.size());
    } else {
      while (pos_ < text_.size() && !IsSeparator(text_[pos_])) ++pos_;
    }
    return text_.substr(start, pos_ - start);
  }
  std::string_view Peek() {
    const size_t pos = pos_;
    const int64_t line = line_, token_line = token_line_;
    const std::string_view t = Next();
    pos_ = pos;
    line_ = line;
    token_line_ = token_line;
    return t;
  }
  int64_t line() const { return token_line_; }

 private:
  static bool IsSeparator(char c) {
    return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == ',' || c == '[' || c == ']' ||
           c == '{' || c == '}' || c == '#' || c == '"';
  }
  void Skip() {
    while (pos_ < text_.size()) {
      const char c = text_[pos_];
      if (c == '\n') {
        ++line_;
        ++pos_;
      } else if (c == ' ' || c == '\t' || c == '\r' || c == ',') {
        ++pos_;
      } else if (c == '#') {
        while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
      } else {
        break;
      }
    }
  }
  std::string_view text_;
  size_t pos_ = 0;
  int64_t line_ = 1;
  int64_t token_line_ = 1;
};

struct WrlContent {
  std::vector<float> point;
  int64_t point_line = 0;
  std::vector<int64_t> coord_index;
  std::vector<int64_t> coord_index_line;  // line of each entry, for messages
  std::vector<float> key;
  std::vector<float> key_value;
  int64_t key_value_line = 0;
  double cycle_interval = 0;
  int face_sets = 0;
  bool have_interpolator = false;
};

// At most `max_values` entries in an array, derived from `limit`, the Limits member `field`.
struct ArrayLimit {
  int64_t max_values = 0;
  int64_t limit = 0;
  const char* field = "";
};

Status ArrayTooLong(const std::filesystem::path& file, const VrmlLexer& lex, const char* array,
                    const ArrayLimit& limit) {
  return LimitExceededError(
      Where(file, lex.line()),
      std::string(array) + " with more than " + std::to_string(limit.max_values) + " entries",
      limit.limit, limit.field);
}

// Reads "[ n n n ... ]" (the '[' already consumed) as floats.
Status ReadFloatArray(const std::filesystem::path& file, VrmlLexer& lex, const char* field,
                      const ArrayLimit& limit, std::vector<float>& out) {
  for (;;) {
    const std::string_view t = lex.Next();
    if (t.empty()) return ParseError(file.string() + ": file ends inside " + field);
    if (t == "]") return Status::Ok();
    float value;
    if (NumberError e = ParseFloatToken(t, &value); e != NumberError::kNone)
      return ParseError(Where(file, lex.line()) + ": " +
                        DescribeNumberError(e, std::string("number in ") + field, t));
    if (static_cast<int64_t>(out.size()) >= limit.max_values)
      return ArrayTooLong(file, lex, field, limit);
    out.push_back(value);
  }
}

Status ReadIndexArray(const std::filesystem::path& file, VrmlLexer& lex, const ArrayLimit& limit,
                      WrlContent& c) {
  for (;;) {
    const std::string_view t = lex.Next();
    if (t.empty()) return ParseError(file.string() + ": file ends inside coordIndex");
    if (t == "]") return Status::Ok();
    int64_t value;
    if (ParseIntToken(t, &value) != NumberError::kNone)
      return ParseError(Where(file, lex.line()) + ": malformed coordIndex entry '" +
                        std::string(t.substr(0, 40)) + "'");
    if (static_cast<int64_t>(c.coord_index.size()) >= limit.max_values)
      return ArrayTooLong(file, lex, "coordIndex", limit);
    c.coord_index.push_back(value);
    c.coord_index_line.push_back(lex.line());
  }
}

Status Scan(const std::filesystem::path& file, std::string_view text, const Limits& limits,
            WrlContent& c) {
  VrmlLexer lex(text);
  std::vector<std::string> nodes;  // node types of the open '{'s
  std::string_view previous;
  for (std::string_view t = lex.Next(); !t.empty(); previous = t, t = lex.Next()) {
    if (t == "{") {
      nodes.emplace_back(previous);
      if (previous == "IndexedFaceSet") ++c.face_sets;
      if (previous == "CoordinateInterpolator") c.have_interpolator = true;
      continue;
    }
    if (t == "}") {
      if (nodes.empty()) return ParseError(Where(file, lex.line()) + ": unbalanced '}'");
      nodes.pop_back();
      continue;
    }
    if (nodes.empty()) continue;
    const std::string& node = nodes.back();
    const bool array = lex.Peek() == "[";
    if (node == "Coordinate" && t == "point" && array && c.point.empty() && c.face_sets == 1) {
      lex.Next();
      c.point_line = lex.line();
      FAMC_RETURN_IF_ERROR(
          ReadFloatArray(file, lex, "point",
                         {limits.max_vertices * 3, limits.max_vertices, "max_vertices"}, c.point));
    } else if (node == "IndexedFaceSet" && t == "coordIndex" && array) {
      if (c.face_sets > 1)
        return UnsupportedError(
            Where(file, lex.line()) +
            ": more than one IndexedFaceSet (only one animated mesh is supported)");
      lex.Next();
      FAMC_RETURN_IF_ERROR(ReadIndexArray(
          file, lex, {limits.max_triangles * 3 + 1'000'000, limits.max_triangles, "max_triangles"},
          c));
    } else if (node == "CoordinateInterpolator" && t == "key" && array) {
      lex.Next();
      FAMC_RETURN_IF_ERROR(ReadFloatArray(
          file, lex, "key", {limits.max_frames, limits.max_frames, "max_frames"}, c.key));
    } else if (node == "CoordinateInterpolator" && t == "keyValue" && array) {
      lex.Next();
      c.key_value_line = lex.line();
      const int64_t max_floats = limits.max_position_floats;
      FAMC_RETURN_IF_ERROR(ReadFloatArray(
          file, lex, "keyValue", {max_floats, max_floats, "max_position_floats"}, c.key_value));
    } else if (node == "TimeSensor" && t == "cycleInterval") {
      const std::string_view v = lex.Next();
      float seconds;
      if (ParseFloatToken(v, &seconds) != NumberError::kNone || seconds < 0)
        return ParseError(Where(file, lex.line()) + ": malformed cycleInterval '" +
                          std::string(v.substr(0, 40)) + "'");
      c.cycle_interval = seconds;
    }
  }
  return Status::Ok();
}

// The coordIndex faces as fans of triangles (each face ends at -1 or at the end of the array).
StatusOr<MeshData> TriangulateFaces(const std::filesystem::path& file, const WrlContent& c,
                                    const Limits& limits) {
  MeshData mesh;
  mesh.vertex_count = static_cast<int32_t>(c.point.size() / 3);
  std::vector<int32_t> polygon;
  for (size_t i = 0; i <= c.coord_index.size(); ++i) {
    if (i == c.coord_index.size() || c.coord_index[i] == -1) {
      if (polygon.empty()) continue;
      const int64_t line = c.coord_index_line[i == c.coord_index.size() ? i - 1 : i];
      if (polygon.size() < 3)
        return ParseError(Where(file, line) + ": face " +
                          std::to_string(mesh.face_line.size() + 1) + " has " +
                          std::to_string(polygon.size()) + " vertices (at least 3 needed)");
      FAMC_RETURN_IF_ERROR(
          CheckFanFits(mesh, polygon.size(), limits, [&] { return Where(file, line); }));
      AppendFan(mesh, polygon, static_cast<int32_t>(line));
      polygon.clear();
      continue;
    }
    const int64_t index = c.coord_index[i];
    if (index < 0 || index >= mesh.vertex_count)
      return ParseError(Where(file, c.coord_index_line[i]) + ": coordIndex " +
                        std::to_string(index) + " is outside [0, " +
                        std::to_string(mesh.vertex_count) + ")");
    polygon.push_back(static_cast<int32_t>(index));
  }
  return mesh;
}

}  // namespace

StatusOr<Animation> ReadWrl(const std::filesystem::path& file, const ReadOptions& options) {
  const Limits& limits = options.limits;
  FAMC_ASSIGN_OR_RETURN(std::vector<uint8_t> bytes, ReadInputFile(file, limits));
  const std::string_view text(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  if (!text.starts_with("#VRML V2.0"))
    return UnsupportedError(Where(file, 1) + ": not a VRML97 file (expected '#VRML V2.0 utf8')");
  WrlContent c;
  FAMC_RETURN_IF_ERROR(Scan(file, text, limits, c));
  if (c.face_sets == 0) return ParseError(file.string() + ": no IndexedFaceSet");
  if (c.point.empty())
    return ParseError(file.string() + ": the IndexedFaceSet has no Coordinate point");
  if (c.point.size() % 3 != 0)
    return ParseError(Where(file, c.point_line) + ": point holds " +
                      std::to_string(c.point.size()) + " numbers, not a multiple of 3");
  FAMC_ASSIGN_OR_RETURN(MeshData mesh, TriangulateFaces(file, c, limits));
  Animation anim;
  anim.vertex_count = mesh.vertex_count;
  anim.triangles = std::move(mesh.triangles);
  if (!c.have_interpolator || c.key.empty()) {
    anim.frame_count = 1;
    anim.positions = std::move(c.point);
    anim.frame_rate = 0;
    return anim;
  }
  const int64_t keys = static_cast<int64_t>(c.key.size());
  FAMC_RETURN_IF_ERROR(CheckAnimationSize(file, keys, mesh.vertex_count, limits));
  if (static_cast<int64_t>(c.key_value.size()) != keys * mesh.vertex_count * 3)
    return ParseError(Where(file, c.key_value_line) + ": keyValue holds " +
                      std::to_string(c.key_value.size() / 3) + " points, expected " +
                      std::to_string(keys) + " keys x " + std::to_string(mesh.vertex_count) +
                      " coordinates = " + std::to_string(keys * mesh.vertex_count));
  anim.frame_count = static_cast<int32_t>(keys);
  anim.positions = std::move(c.key_value);
  anim.frame_rate = c.cycle_interval > 0 && keys > 1 ? (keys - 1) / c.cycle_interval : 0;
  return anim;
}

}  // namespace famc::io

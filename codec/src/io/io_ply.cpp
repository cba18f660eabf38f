// PLY (ascii, binary_little_endian, binary_big_endian 1.0): element "vertex" with x, y, z of any
// scalar type; element "face" with a list property vertex_indices (or vertex_index). Other
// elements and properties are skipped. Ascii errors name the line; binary errors the byte offset.
#include <bit>
#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "io/io_mesh.h"
#include "io/io_text_scanner.h"

namespace famc::io {
namespace {

enum class Type { kInt8, kUint8, kInt16, kUint16, kInt32, kUint32, kFloat32, kFloat64, kBad };

Type ParseType(std::string_view name) {
  if (name == "char" || name == "int8") return Type::kInt8;
  if (name == "uchar" || name == "uint8") return Type::kUint8;
  if (name == "short" || name == "int16") return Type::kInt16;
  if (name == "ushort" || name == "uint16") return Type::kUint16;
  if (name == "int" || name == "int32") return Type::kInt32;
  if (name == "uint" || name == "uint32") return Type::kUint32;
  if (name == "float" || name == "float32") return Type::kFloat32;
  if (name == "double" || name == "float64") return Type::kFloat64;
  return Type::kBad;
}

size_t SizeOf(Type t) {
  switch (t) {
    case Type::kInt8:
    case Type::kUint8:
      return 1;
    case Type::kInt16:
    case Type::kUint16:
      return 2;
    case Type::kInt32:
    case Type::kUint32:
    case Type::kFloat32:
      return 4;
    case Type::kFloat64:
      return 8;
    case Type::kBad:
      break;
  }
  return 0;
}

struct Property {
  std::string name;
  bool is_list = false;
  Type count_type = Type::kBad;  // lists only
  Type type = Type::kBad;
};

struct Element {
  std::string name;
  int64_t count = 0;
  std::vector<Property> properties;
};

enum class Format { kAscii, kLittle, kBig };

// Reads scalars from the binary body, bounds-checked.
class BinaryReader {
 public:
  BinaryReader(std::string_view bytes, size_t pos, bool swap)
      : bytes_(bytes), pos_(pos), swap_(swap) {}
  size_t position() const { return pos_; }
  // False at the end of the data.
  bool Read(Type t, double* out) {
    const size_t n = SizeOf(t);
    if (pos_ + n > bytes_.size()) return false;
    unsigned char raw[8];
    std::memcpy(raw, bytes_.data() + pos_, n);
    pos_ += n;
    if (swap_)
      for (size_t i = 0; i < n / 2; ++i) std::swap(raw[i], raw[n - 1 - i]);
    switch (t) {
      case Type::kInt8:
        *out = static_cast<int8_t>(raw[0]);
        break;
      case Type::kUint8:
        *out = raw[0];
        break;
      case Type::kInt16:
        *out = Load<int16_t>(raw);
        break;
      case Type::kUint16:
        *out = Load<uint16_t>(raw);
        break;
      case Type::kInt32:
        *out = Load<int32_t>(raw);
        break;
      case Type::kUint32:
        *out = Load<uint32_t>(raw);
        break;
      case Type::kFloat32:
        *out = Load<float>(raw);
        break;
      case Type::kFloat64:
        *out = Load<double>(raw);
        break;
      case Type::kBad:
        return false;
    }
    return true;
  }

 private:
  template <typename T>
  static T Load(const unsigned char* raw) {
    T value;
    std::memcpy(&value, raw, sizeof(T));
    return value;
  }
  std::string_view bytes_;
  size_t pos_;
  bool swap_;
};

// Reads one value (scalar or list item/count) from either body form.
class ValueSource {
 public:
  ValueSource(const std::filesystem::path& file, Format format, std::string_view bytes,
              TextScanner* scanner, size_t body)
      : file_(file),
        format_(format),
        scanner_(scanner),
        binary_(bytes, body,
                (format == Format::kBig) == (std::endian::native == std::endian::little)) {}

  // Starts a new element instance (a new line in ascii).
  Status BeginInstance(const std::string& element, int64_t index) {
    if (format_ != Format::kAscii) return Status::Ok();
    line_ = scanner_->NextContentLine();
    if (line_.empty())
      return ParseError(file_.string() + ": file ends before " + element + " " +
                        std::to_string(index));
    tokens_ = Tokens(line_);
    return Status::Ok();
  }

  Status Read(Type t, const std::string& what, double* out) {
    if (format_ == Format::kAscii) {
      const std::string_view token = tokens_.Next();
      NumberError e;
      if (t == Type::kFloat32 || t == Type::kFloat64) {
        float f = 0;
        e = ParseFloatToken(token, &f);
        *out = f;
      } else {
        int64_t i = 0;
        e = ParseIntToken(token, &i);
        *out = static_cast<double>(i);
      }
      if (e != NumberError::kNone)
        return ParseError(Where(file_, scanner_->line()) + ": " +
                          DescribeNumberError(e, what, token));
      return Status::Ok();
    }
    if (!binary_.Read(t, out))
      return ParseError(file_.string() + ": binary data ends at byte " +
                        std::to_string(binary_.position()) + " while reading " + what);
    return Status::Ok();
  }

  int64_t line() const { return format_ == Format::kAscii ? scanner_->line() : 0; }
  std::string Here() const {
    return format_ == Format::kAscii
               ? Where(file_, scanner_->line())
               : file_.string() + " (byte " + std::to_string(binary_.position()) + ")";
  }

 private:
  const std::filesystem::path& file_;
  Format format_;
  TextScanner* scanner_;
  BinaryReader binary_;
  std::string_view line_;
  Tokens tokens_{std::string_view()};
};

struct PlyHeader {
  Format format = Format::kAscii;
  std::vector<Element> elements;
};

// The rest of a "property" line: [list COUNT_TYPE] TYPE NAME.
StatusOr<Property> ParseProperty(const std::string& here, Tokens& tokens) {
  Property p;
  std::string_view type = tokens.Next();
  if (type == "list") {
    p.is_list = true;
    p.count_type = ParseType(tokens.Next());
    type = tokens.Next();
    if (p.count_type == Type::kBad || p.count_type == Type::kFloat32 ||
        p.count_type == Type::kFloat64)
      return ParseError(here + ": bad list count type");
  }
  p.type = ParseType(type);
  if (p.type == Type::kBad)
    return ParseError(here + ": unknown property type '" + std::string(type) + "'");
  p.name = std::string(tokens.Next());
  return p;
}

// The header through end_header; leaves `scanner` at the body.
StatusOr<PlyHeader> ParseHeader(const std::filesystem::path& file, TextScanner& scanner) {
  if (scanner.AtEnd() || scanner.NextLine() != "ply")
    return ParseError(Where(file, 1) + ": not a PLY file (the first line must be 'ply')");
  PlyHeader header;
  bool have_format = false;
  for (;;) {
    if (scanner.AtEnd()) return ParseError(file.string() + ": PLY header has no end_header");
    const std::string_view line = scanner.NextLine();
    Tokens tokens(line);
    const std::string_view key = tokens.Next();
    const std::string here = Where(file, scanner.line());
    if (key.empty() || key == "comment" || key == "obj_info") continue;
    if (key == "end_header") break;
    if (key == "format") {
      const std::string_view name = tokens.Next();
      if (name == "ascii")
        header.format = Format::kAscii;
      else if (name == "binary_little_endian")
        header.format = Format::kLittle;
      else if (name == "binary_big_endian")
        header.format = Format::kBig;
      else
        return ParseError(here + ": unknown PLY format '" + std::string(name) + "'");
      have_format = true;
    } else if (key == "element") {
      Element e;
      e.name = std::string(tokens.Next());
      const std::string_view count = tokens.Next();
      if (ParseIntToken(count, &e.count) != NumberError::kNone || e.count < 0)
        return ParseError(here + ": malformed element count '" + std::string(count) + "'");
      header.elements.push_back(std::move(e));
    } else if (key == "property") {
      if (header.elements.empty()) return ParseError(here + ": property before any element");
      FAMC_ASSIGN_OR_RETURN(Property p, ParseProperty(here, tokens));
      header.elements.back().properties.push_back(std::move(p));
    } else {
      return ParseError(here + ": unknown PLY header line '" + std::string(line.substr(0, 40)) +
                        "'");
    }
  }
  if (!have_format) return ParseError(file.string() + ": PLY header has no format line");
  return header;
}

// What the properties of an element are to the mesh.
struct ElementLayout {
  bool is_vertex = false, is_face = false;
  int axis_of[64] = {};      // vertex coordinate 0..2 of each property, -1 for the others
  int list_of_indices = -1;  // the face's vertex_indices list, -1 if none
};

StatusOr<ElementLayout> LayoutOf(const std::filesystem::path& file, const Element& e) {
  if (e.properties.size() > 64)
    return UnsupportedError(file.string() + ": element " + e.name + " has more than 64 properties");
  ElementLayout layout;
  layout.is_vertex = e.name == "vertex";
  layout.is_face = e.name == "face";
  int found = 0;
  for (size_t p = 0; p < e.properties.size(); ++p) {
    const Property& prop = e.properties[p];
    const int axis = !layout.is_vertex || prop.is_list ? -1
                     : prop.name == "x"                ? 0
                     : prop.name == "y"                ? 1
                     : prop.name == "z"                ? 2
                                                       : -1;
    layout.axis_of[p] = axis;
    found |= axis >= 0 ? 1 << axis : 0;
    if (layout.is_face && prop.is_list &&
        (prop.name == "vertex_indices" || prop.name == "vertex_index"))
      layout.list_of_indices = static_cast<int>(p);
  }
  if (layout.is_vertex && found != 7)
    return ParseError(file.string() + ": vertex element lacks x, y or z");
  if (layout.is_face && layout.list_of_indices < 0)
    return ParseError(file.string() + ": face element has no vertex_indices list");
  return layout;
}

// One list property of instance n; a face's index list becomes fan triangles of `mesh`.
Status ReadList(const Property& prop, int64_t n, bool indices, ValueSource& source,
                const Limits& limits, std::vector<int32_t>& polygon, MeshData& mesh) {
  double count;
  FAMC_RETURN_IF_ERROR(source.Read(prop.count_type, "list length of " + prop.name, &count));
  if (count < 0 || count > 1'000'000)
    return ParseError(source.Here() + ": bad list length " + std::to_string(count));
  polygon.clear();
  for (int64_t k = 0; k < static_cast<int64_t>(count); ++k) {
    double value;
    FAMC_RETURN_IF_ERROR(
        source.Read(prop.type, "vertex index of face " + std::to_string(n + 1), &value));
    if (!indices) continue;
    if (value < 0 || value >= limits.max_vertices || value != static_cast<int64_t>(value))
      return ParseError(source.Here() + ": face " + std::to_string(n + 1) +
                        " has bad vertex index " + std::to_string(value));
    polygon.push_back(static_cast<int32_t>(value));
  }
  if (!indices) return Status::Ok();
  if (polygon.size() < 3)
    return ParseError(source.Here() + ": face " + std::to_string(n + 1) + " has " +
                      std::to_string(polygon.size()) + " vertices (at least 3 needed)");
  FAMC_RETURN_IF_ERROR(CheckFanFits(mesh, polygon.size(), limits, [&] { return source.Here(); }));
  AppendFan(mesh, polygon, static_cast<int32_t>(source.line()));
  return Status::Ok();
}

// Every instance of element `e`: vertex coordinates and face fans go into `mesh`, the rest is
// skipped.
Status ReadElement(const Element& e, const ElementLayout& layout, ValueSource& source,
                   const Limits& limits, MeshData& mesh) {
  std::vector<int32_t> polygon;
  for (int64_t n = 0; n < e.count; ++n) {
    FAMC_RETURN_IF_ERROR(source.BeginInstance(e.name, n));
    for (size_t p = 0; p < e.properties.size(); ++p) {
      const Property& prop = e.properties[p];
      if (prop.is_list) {
        const bool indices = static_cast<int>(p) == layout.list_of_indices;
        FAMC_RETURN_IF_ERROR(ReadList(prop, n, indices, source, limits, polygon, mesh));
        continue;
      }
      double value;
      FAMC_RETURN_IF_ERROR(source.Read(prop.type, "property " + prop.name, &value));
      if (layout.is_vertex && layout.axis_of[p] >= 0) {
        const auto f = static_cast<float>(value);
        if (!std::isfinite(f))
          return ParseError(source.Here() + ": non-finite coordinate of vertex " +
                            std::to_string(n));
        mesh.positions[n * 3 + layout.axis_of[p]] = f;
      }
    }
  }
  return Status::Ok();
}

}  // namespace

StatusOr<MeshData> ParsePly(const std::filesystem::path& file, std::string_view bytes,
                            const Limits& limits) {
  TextScanner scanner(bytes);
  FAMC_ASSIGN_OR_RETURN(const PlyHeader header, ParseHeader(file, scanner));
  MeshData mesh;
  const size_t body = scanner.position();
  const int64_t body_bytes = static_cast<int64_t>(bytes.size() - body);
  ValueSource source(file, header.format, bytes, &scanner, body);
  bool seen_vertices = false;
  for (const Element& e : header.elements) {
    // Each instance takes at least one byte (binary) or two (ascii line), so refuse lies early.
    if (e.count > body_bytes)
      return ParseError(file.string() + ": element " + e.name + " declares " +
                        std::to_string(e.count) + " entries, more than the file can hold");
    if (e.name == "vertex" && e.count > limits.max_vertices)
      return LimitExceededError(file.string(), std::to_string(e.count) + " vertices",
                                limits.max_vertices, "max_vertices");
    FAMC_ASSIGN_OR_RETURN(const ElementLayout layout, LayoutOf(file, e));
    if (layout.is_vertex) {
      mesh.vertex_count = static_cast<int32_t>(e.count);
      mesh.positions.assign(static_cast<size_t>(e.count) * 3, 0.0f);
      seen_vertices = true;
    }
    FAMC_RETURN_IF_ERROR(ReadElement(e, layout, source, limits, mesh));
  }
  if (!seen_vertices) return ParseError(file.string() + ": PLY file has no vertex element");
  FAMC_RETURN_IF_ERROR(CheckIndices(file, mesh, 0));
  return mesh;
}

}  // namespace famc::io

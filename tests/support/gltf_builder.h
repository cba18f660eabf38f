// Writing small glTF 2.0 documents for tests, independently of the codec's reader and writer:
// the JSON through nlohmann, the binary buffer assembled by hand, saved as .gltf (buffer as a
// base64 data URI) or .glb (JSON and BIN chunks).
#pragma once

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace famc::testing {

constexpr int kGlByte = 5120, kGlUnsignedByte = 5121, kGlShort = 5122, kGlUnsignedShort = 5123,
              kGlUnsignedInt = 5125, kGlFloat = 5126;

inline std::string Base64(const std::vector<uint8_t>& bytes) {
  static const char* kDigits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (size_t i = 0; i < bytes.size(); i += 3) {
    const uint32_t n = uint32_t{bytes[i]} << 16 |
                       (i + 1 < bytes.size() ? uint32_t{bytes[i + 1]} << 8 : 0) |
                       (i + 2 < bytes.size() ? uint32_t{bytes[i + 2]} : 0);
    out += kDigits[n >> 18 & 63];
    out += kDigits[n >> 12 & 63];
    out += i + 1 < bytes.size() ? kDigits[n >> 6 & 63] : '=';
    out += i + 2 < bytes.size() ? kDigits[n & 63] : '=';
  }
  return out;
}

class GltfBuilder {
 public:
  GltfBuilder() { doc_ = {{"asset", {{"version", "2.0"}}}}; }

  nlohmann::json& doc() { return doc_; }
  std::vector<uint8_t>& bin() { return bin_; }

  // Appends raw bytes as a buffer view (4-byte aligned); returns its index.
  int View(const void* data, size_t bytes, int stride = 0) {
    while (bin_.size() % 4) bin_.push_back(0);
    nlohmann::json view = {{"buffer", 0}, {"byteOffset", bin_.size()}, {"byteLength", bytes}};
    if (stride) view["byteStride"] = stride;
    const auto* p = static_cast<const uint8_t*>(data);
    bin_.insert(bin_.end(), p, p + bytes);
    return Push("bufferViews", view);
  }
  template <typename T>
  int View(const std::vector<T>& values, int stride = 0) {
    return View(values.data(), values.size() * sizeof(T), stride);
  }

  int Accessor(int view, int component_type, const std::string& type, size_t count,
               nlohmann::json extra = nlohmann::json::object()) {
    nlohmann::json a = {{"componentType", component_type}, {"type", type}, {"count", count}};
    if (view >= 0) a["bufferView"] = view;
    a.update(extra);
    return Push("accessors", a);
  }

  // A tightly packed accessor over `values` of `components` per element.
  template <typename T>
  int Values(const std::vector<T>& values, int component_type, const std::string& type,
             int components, nlohmann::json extra = nlohmann::json::object()) {
    return Accessor(View(values), component_type, type, values.size() / components, extra);
  }
  int Floats(const std::vector<float>& values, const std::string& type) {
    const int n = type == "SCALAR" ? 1 : type == "VEC3" ? 3 : type == "VEC4" ? 4 : 16;
    return Values(values, kGlFloat, type, n);
  }

  int Push(const std::string& array, const nlohmann::json& item) {
    doc_[array].push_back(item);
    return static_cast<int>(doc_[array].size() - 1);
  }

  // A mesh of one primitive; `indices` -1 for none. Returns the mesh index.
  int Mesh(int position, int indices, int mode = 4,
           nlohmann::json primitive_extra = nlohmann::json::object()) {
    nlohmann::json p = {{"attributes", {{"POSITION", position}}}, {"mode", mode}};
    if (indices >= 0) p["indices"] = indices;
    p.update(primitive_extra);
    return Push("meshes", {{"primitives", {p}}});
  }
  int Node(nlohmann::json node) { return Push("nodes", node); }
  void Scene(const std::vector<int>& roots) {
    doc_["scenes"] = {{{"nodes", roots}}};
    doc_["scene"] = 0;
  }
  // One channel on `node`'s `path` with its own sampler.
  void Channel(int node, const std::string& path, const std::vector<float>& times,
               const std::vector<float>& values, const std::string& type,
               const std::string& interpolation = "LINEAR", int animation = 0) {
    const int input = Floats(times, "SCALAR");
    const int output = Floats(values, type);
    if (!doc_.contains("animations")) doc_["animations"] = nlohmann::json::array();
    while (doc_["animations"].size() <= static_cast<size_t>(animation))
      doc_["animations"].push_back(
          {{"channels", nlohmann::json::array()}, {"samplers", nlohmann::json::array()}});
    nlohmann::json& anim = doc_["animations"][animation];
    anim["samplers"].push_back(
        {{"input", input}, {"output", output}, {"interpolation", interpolation}});
    anim["channels"].push_back(
        {{"sampler", anim["samplers"].size() - 1}, {"target", {{"node", node}, {"path", path}}}});
  }

  // The document with the buffer as a base64 data URI.
  std::string GltfText() const {
    nlohmann::json d = doc_;
    if (!bin_.empty())
      d["buffers"] = {{{"byteLength", bin_.size()},
                       {"uri", "data:application/octet-stream;base64," + Base64(bin_)}}};
    return d.dump();
  }
  // The document as GLB: the JSON chunk (space-padded) and the BIN chunk (zero-padded).
  std::vector<uint8_t> Glb() const {
    nlohmann::json d = doc_;
    std::vector<uint8_t> bin = bin_;
    if (!bin.empty()) d["buffers"] = {{{"byteLength", bin.size()}}};
    std::string json = d.dump();
    while (json.size() % 4) json += ' ';
    while (bin.size() % 4) bin.push_back(0);
    std::vector<uint8_t> out;
    auto u32 = [&out](uint32_t v) {
      for (int b = 0; b < 4; ++b) out.push_back(static_cast<uint8_t>(v >> (8 * b)));
    };
    const size_t total = 12 + 8 + json.size() + (bin.empty() ? 0 : 8 + bin.size());
    u32(0x46546C67);
    u32(2);
    u32(static_cast<uint32_t>(total));
    u32(static_cast<uint32_t>(json.size()));
    u32(0x4E4F534A);
    out.insert(out.end(), json.begin(), json.end());
    if (!bin.empty()) {
      u32(static_cast<uint32_t>(bin.size()));
      u32(0x004E4942);
      out.insert(out.end(), bin.begin(), bin.end());
    }
    return out;
  }

  void WriteGltf(const std::filesystem::path& file) const {
    std::ofstream(file, std::ios::binary) << GltfText();
  }
  void WriteGlb(const std::filesystem::path& file) const { WriteBytes(file, Glb()); }
  static void WriteBytes(const std::filesystem::path& file, const std::vector<uint8_t>& bytes) {
    std::ofstream out(file, std::ios::binary);
    out.write(reinterpret_cast<const char*>(bytes.data()),
              static_cast<std::streamsize>(bytes.size()));
  }

 private:
  nlohmann::json doc_;
  std::vector<uint8_t> bin_;
};

// A unit quad in the z = 0 plane as two triangles: positions and indices accessors of `b`.
struct QuadAccessors {
  int position = -1;
  int indices = -1;
};
inline QuadAccessors AddQuad(GltfBuilder& b, float offset_x = 0) {
  const std::vector<float> p = {offset_x,     0, 0, offset_x + 1, 0, 0,
                                offset_x + 1, 1, 0, offset_x,     1, 0};
  const std::vector<uint16_t> i = {0, 1, 2, 0, 2, 3};
  QuadAccessors q;
  q.position =
      b.Values(p, kGlFloat, "VEC3", 3, {{"min", {offset_x, 0, 0}}, {"max", {offset_x + 1, 1, 0}}});
  q.indices = b.Values(i, kGlUnsignedShort, "SCALAR", 1);
  return q;
}

}  // namespace famc::testing

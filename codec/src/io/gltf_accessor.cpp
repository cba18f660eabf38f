// Accessor reading (glTF 2.0 sections 3.6.2 "Accessors" and 3.6.2.3 "Sparse Accessors").
#include "io/gltf_accessor.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>

namespace famc::io::gltf {
namespace {

static_assert(std::endian::native == std::endian::little, "glTF buffers are little-endian");

constexpr uint64_t kMaxByteStride = 252;  // glTF 2.0: bufferView.byteStride maximum

int ComponentBytes(int component_type) {
  switch (component_type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
      return 2;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT:
      return 4;
    default:
      return 0;
  }
}

template <typename T>
T Load(const uint8_t* p) {
  T value;
  std::memcpy(&value, p, sizeof(T));
  return value;
}

double LoadComponent(const uint8_t* p, int component_type) {
  switch (component_type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
      return Load<int8_t>(p);
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      return Load<uint8_t>(p);
    case TINYGLTF_COMPONENT_TYPE_SHORT:
      return Load<int16_t>(p);
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
      return Load<uint16_t>(p);
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
      return Load<uint32_t>(p);
    default:
      return Load<float>(p);
  }
}

// glTF 2.0 section 3.11: signed values map to max(c / (2^(b-1) - 1), -1), unsigned to c / (2^b-1).
double Normalized(double raw, int component_type) {
  switch (component_type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
      return std::max(raw / 127.0, -1.0);
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      return raw / 255.0;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
      return std::max(raw / 32767.0, -1.0);
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
      return raw / 65535.0;
    default:
      return raw;
  }
}

// Where `count` elements of `element_bytes` start in buffer view `view`, `offset` bytes in, and
// their stride; every byte they cover is inside the view, and the view inside its buffer.
struct Elements {
  const uint8_t* first = nullptr;
  uint64_t stride = 0;
};

StatusOr<Elements> LocateElements(const tinygltf::Model& model, int view, uint64_t offset,
                                  uint64_t count, uint64_t element_bytes, const std::string& what) {
  if (view < 0 || static_cast<size_t>(view) >= model.bufferViews.size())
    return ParseError(what + ": bufferView " + std::to_string(view) + " does not exist");
  const tinygltf::BufferView& bv = model.bufferViews[static_cast<size_t>(view)];
  const std::string where = what + " (bufferView " + std::to_string(view) + ")";
  if (bv.buffer < 0 || static_cast<size_t>(bv.buffer) >= model.buffers.size())
    return ParseError(where + ": buffer " + std::to_string(bv.buffer) + " does not exist");
  const uint64_t buffer_bytes = model.buffers[static_cast<size_t>(bv.buffer)].data.size();
  if (bv.byteOffset > buffer_bytes || bv.byteLength > buffer_bytes - bv.byteOffset)
    return ParseError(where + ": bytes [" + std::to_string(bv.byteOffset) + ", +" +
                      std::to_string(bv.byteLength) + ") run past the buffer's " +
                      std::to_string(buffer_bytes) + " bytes");
  uint64_t stride = bv.byteStride == 0 ? element_bytes : bv.byteStride;
  if (stride < element_bytes || stride > kMaxByteStride)
    return ParseError(where + ": byteStride " + std::to_string(stride) +
                      " is below the element's " + std::to_string(element_bytes) +
                      " bytes or above " + std::to_string(kMaxByteStride));
  // count is bounded by the caller's limit (< 2^40) and stride by 252, so nothing overflows.
  const uint64_t span = count == 0 ? 0 : (count - 1) * stride + element_bytes;
  if (offset > bv.byteLength || span > bv.byteLength - offset)
    return ParseError(where + ": " + std::to_string(count) + " elements from byte " +
                      std::to_string(offset) + " need " + std::to_string(span) +
                      " bytes, but the view has " + std::to_string(bv.byteLength));
  const uint8_t* data = model.buffers[static_cast<size_t>(bv.buffer)].data.data();
  return Elements{data + bv.byteOffset + offset, stride};
}

// Reads accessor `index` into T values with `convert(pointer, component_type)`, which returns
// false for a value it refuses (then the message names element and component).
template <typename T, typename Convert>
StatusOr<AccessorValues<T>> ReadAccessor(const tinygltf::Model& model, int index,
                                         const AccessorSpec& spec, Convert convert) {
  if (index < 0 || static_cast<size_t>(index) >= model.accessors.size())
    return ParseError(spec.what + ": accessor " + std::to_string(index) + " does not exist");
  const tinygltf::Accessor& a = model.accessors[static_cast<size_t>(index)];
  const std::string what = spec.what + " (accessor " + std::to_string(index) + ")";
  if (std::find(spec.types.begin(), spec.types.end(), a.type) == spec.types.end())
    return ParseError(what + ": element type " + std::to_string(a.type) + " is not accepted here");
  if (std::find(spec.component_types.begin(), spec.component_types.end(), a.componentType) ==
      spec.component_types.end())
    return ParseError(what + ": component type " + std::to_string(a.componentType) +
                      " is not accepted here");
  if (a.count > static_cast<uint64_t>(spec.max_count))
    return ResourceExhaustedError(what + ": " + std::to_string(a.count) +
                                  " elements exceed the limit of " +
                                  std::to_string(spec.max_count));
  const int components = tinygltf::GetNumComponentsInType(static_cast<uint32_t>(a.type));
  const int component_bytes = ComponentBytes(a.componentType);
  const uint64_t element_bytes = static_cast<uint64_t>(components) * component_bytes;
  AccessorValues<T> out;
  out.count = static_cast<int64_t>(a.count);
  out.components = components;
  out.values.assign(a.count * static_cast<size_t>(components), T{});
  auto store = [&](const uint8_t* element, uint64_t i) -> Status {
    for (int c = 0; c < components; ++c) {
      if (!convert(element + c * component_bytes, a.componentType, a.normalized,
                   out.values[i * components + c]))
        return ParseError(what + ": element " + std::to_string(i) + " component " +
                          std::to_string(c) + " is not a finite, valid value");
    }
    return Status::Ok();
  };
  if (a.bufferView >= 0) {
    FAMC_ASSIGN_OR_RETURN(const Elements e, LocateElements(model, a.bufferView, a.byteOffset,
                                                           a.count, element_bytes, what));
    for (uint64_t i = 0; i < a.count; ++i) FAMC_RETURN_IF_ERROR(store(e.first + i * e.stride, i));
  }
  if (!a.sparse.isSparse) return out;
  const auto& sparse = a.sparse;
  const std::string sparse_what = what + " sparse";
  if (sparse.count < 1 || static_cast<uint64_t>(sparse.count) > a.count)
    return ParseError(sparse_what + ": count " + std::to_string(sparse.count) + " is outside [1, " +
                      std::to_string(a.count) + "]");
  const int index_type = sparse.indices.componentType;
  if (index_type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
      index_type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
      index_type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
    return ParseError(sparse_what + ": index component type " + std::to_string(index_type) +
                      " is not an unsigned integer type");
  if (sparse.indices.byteOffset < 0 || sparse.values.byteOffset < 0)
    return ParseError(sparse_what + ": negative byteOffset");
  const auto n = static_cast<uint64_t>(sparse.count);
  FAMC_ASSIGN_OR_RETURN(const Elements indices,
                        LocateElements(model, sparse.indices.bufferView,
                                       static_cast<uint64_t>(sparse.indices.byteOffset), n,
                                       ComponentBytes(index_type), sparse_what + " indices"));
  FAMC_ASSIGN_OR_RETURN(const Elements values,
                        LocateElements(model, sparse.values.bufferView,
                                       static_cast<uint64_t>(sparse.values.byteOffset), n,
                                       element_bytes, sparse_what + " values"));
  int64_t previous = -1;
  for (uint64_t k = 0; k < n; ++k) {
    const auto target =
        static_cast<int64_t>(LoadComponent(indices.first + k * indices.stride, index_type));
    if (target <= previous || static_cast<uint64_t>(target) >= a.count)
      return ParseError(sparse_what + ": index " + std::to_string(target) + " (entry " +
                        std::to_string(k) + ") is not increasing or not below the count " +
                        std::to_string(a.count));
    previous = target;
    FAMC_RETURN_IF_ERROR(store(values.first + k * values.stride, static_cast<uint64_t>(target)));
  }
  return out;
}

}  // namespace

StatusOr<FloatAccessor> ReadFloatAccessor(const tinygltf::Model& model, int accessor,
                                          const AccessorSpec& spec) {
  auto convert = [](const uint8_t* p, int type, bool normalized, float& out) {
    if (normalized &&
        (type == TINYGLTF_COMPONENT_TYPE_FLOAT || type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT))
      return false;  // glTF forbids normalized FLOAT and UNSIGNED_INT
    const double raw = LoadComponent(p, type);
    out = static_cast<float>(normalized ? Normalized(raw, type) : raw);
    return std::isfinite(out);
  };
  return ReadAccessor<float>(model, accessor, spec, convert);
}

StatusOr<IndexAccessor> ReadIndexAccessor(const tinygltf::Model& model, int accessor,
                                          const AccessorSpec& spec) {
  auto convert = [](const uint8_t* p, int type, bool normalized, uint32_t& out) {
    if (normalized || type == TINYGLTF_COMPONENT_TYPE_FLOAT) return false;
    out = static_cast<uint32_t>(LoadComponent(p, type));
    return true;
  };
  return ReadAccessor<uint32_t>(model, accessor, spec, convert);
}

}  // namespace famc::io::gltf

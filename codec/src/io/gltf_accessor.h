// Internal: reading glTF accessors with every offset, stride, count and index checked against
// the buffers (tinygltf stores the JSON's numbers as they are and checks none of this).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "famc/status.h"
#include "io/gltf_tinygltf.h"

namespace famc::io::gltf {

// What a caller accepts from an accessor.
struct AccessorSpec {
  std::string what;                  // for messages, e.g. "mesh 0 primitive 1 POSITION"
  std::vector<int> types;            // TINYGLTF_TYPE_*; one of them
  std::vector<int> component_types;  // TINYGLTF_COMPONENT_TYPE_*; one of them
  int64_t max_count = 0;             // larger counts are kResourceExhausted, before allocating
};

// An accessor's elements, element-major: values[element * components + component].
template <typename T>
struct AccessorValues {
  int64_t count = 0;
  int components = 0;
  std::vector<T> values;
};
using FloatAccessor = AccessorValues<float>;
using IndexAccessor = AccessorValues<uint32_t>;

// The accessor's elements as floats: normalized integers become [0, 1] or [-1, 1] as glTF 2.0
// section 3.11 defines, other integers their value; sparse substitutions applied; an accessor
// without a bufferView starts as zeros. Non-finite values and every out-of-range reference are
// kParseError naming `spec.what`.
StatusOr<FloatAccessor> ReadFloatAccessor(const tinygltf::Model& model, int accessor,
                                          const AccessorSpec& spec);

// The accessor's elements as unsigned integers (index, joint): component types
// UNSIGNED_BYTE/SHORT/INT only, never normalized; sparse substitutions applied.
StatusOr<IndexAccessor> ReadIndexAccessor(const tinygltf::Model& model, int accessor,
                                          const AccessorSpec& spec);

}  // namespace famc::io::gltf

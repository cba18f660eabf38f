// The one TU that compiles tinygltf's implementation (configuration: io/gltf_tinygltf.h).
// tinygltf 2.7.0 uses std::ofstream in its writers without including <fstream> when
// TINYGLTF_NO_FS is set, so it is included here first.
#include <fstream>

#define TINYGLTF_IMPLEMENTATION
#include "io/gltf_tinygltf.h"

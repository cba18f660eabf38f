// Internal: the one way the codec includes Debian's tinygltf (libtinygltf-dev, /usr/include).
// Every TU must see the same configuration, because the macros change the TinyGLTF class's
// default members: no stb_image (images are never decoded), no external image files, and no
// built-in file system (gltf_document.cpp supplies callbacks that honour Limits). The
// implementation is compiled once, in tiny_gltf_impl.cpp; libtinygltf.so is not linked.
#pragma once

#define TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#define TINYGLTF_NO_EXTERNAL_IMAGE
#define TINYGLTF_NO_FS
#include <tiny_gltf.h>

// tinygltf_impl.cpp — the one translation unit of the tools that compiles the
// implementations of tinygltf and of the stb_image pieces it uses.
//
// Third-party code: built as its own library without our warning flags
// (tools/CMakeLists.txt). Debian's libtinygltf.so is not linked, so these are
// the only definitions in make-sword.
#define TINYGLTF_IMPLEMENTATION
#define STB_IMAGE_IMPLEMENTATION
#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <tiny_gltf.h>

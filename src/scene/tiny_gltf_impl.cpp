// Scene input: tinygltf's implementation, compiled here rather than linked from Debian's shared
// library, so that the fuzzers instrument it and its image and file hooks are ours: images are
// decoded by tessera's hardened PNG/JPEG readers (texture_load.cpp), not stb_image, and external
// files are read through gltf_document.cpp's size and folder checks.
#define TINYGLTF_IMPLEMENTATION
#include "scene/gltf_document.h"

// Scene input: a glTF 2.0 file (.gltf or .glb) -> tinygltf's parsed document, read within the
// memory budget; the checks of what tinygltf returns live in gltf_accessor and gltf_loader.
#pragma once

#define TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#define TINYGLTF_NO_EXTERNAL_IMAGE
#include <tiny_gltf.h>

#include <filesystem>
#include <string>

#include "scene/memory_budget.h"
#include "scene/one_line.h"

namespace tessera::gltf {

struct Document {
    tinygltf::Model model;
    std::string path;           // the file, for messages
    std::filesystem::path dir;  // its folder: external buffers and images resolve against it
};

// Reads and parses `path`. The file's size is checked before it is read, a .glb's header and
// chunk lengths against the bytes present before tinygltf sees them, and external buffers are
// read only from regular files inside the glTF's folder. Images are left encoded: a data URI's
// bytes in Image::image (as_is), a buffer view's not copied at all (gltf_loader reads them
// through the checked buffer views). Throws tessera::Error "path: what is wrong" on one line.
Document read_document(const std::string& path, memory::Budget& budget);

}  // namespace tessera::gltf

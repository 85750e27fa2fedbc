// Scene input: a glTF file's JSON checked against the types the glTF 2.0 schema gives the keys
// tessera reads, before tinygltf parses it (tinygltf skips a key of the wrong type silently).
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace tessera::gltf {

// Throws tessera::Error "path: json.path: what is wrong" for the first key of the wrong type, a
// missing required key, or an extension in extensionsRequired that tessera does not support.
void check_schema(const nlohmann::json& root, const std::string& path);

}  // namespace tessera::gltf

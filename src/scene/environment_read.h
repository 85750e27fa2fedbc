// Scene input, environment maps (docs/scene-format.md, materials; docs/environment-maps.md): a
// material's JSON "environment" object -> the EnvironmentMap it reflects. Called by
// scene_loader.cpp, which resolves the names of its texture entries.
#pragma once

#include <functional>
#include <memory>
#include <string>

#include "scene/json_read.h"
#include "tessera/environment.h"

namespace tessera {

// A texture entry of the scene's "textures", by the name at `name` (failing there if unknown):
// the texture and the sampler its entry gives.
struct EnvironmentTexture {
    std::shared_ptr<const Texture> texture;
    Sampler sampler;
    std::array<std::shared_ptr<const Texture>, 6> cube;  // a cube map file's faces, else none
};
using EnvironmentTextureLookup = std::function<EnvironmentTexture(const scene_json::Value& name)>;

// {"sphere": name} | {"cube": [six names] | name of a cube map file or of a horizontal cross},
// "reflectivity" in
// [0, 1]. Throws tessera::Error naming the file and JSON path for an unknown key, a missing or
// doubled kind, a reflectivity out of range, cube faces that are not square or not all one size,
// or a cross whose size is not 4n x 3n.
std::shared_ptr<const EnvironmentMap> read_environment(
    const scene_json::Value& v, const EnvironmentTextureLookup& texture_entry);

// What is wrong with an environment map built in code (empty: nothing): a missing texture, cube
// faces not square or not all one size, a reflectivity outside [0, 1].
std::string environment_problem(const EnvironmentMap& map);

// The six faces (+x, -x, +y, -y, +z, -z) of a horizontal-cross image 4n x 3n: -x, +z, +x, -z
// along the middle row, +y above +z and -y below it, each face as it appears in the image (its
// top row at t = 0). Each face is stored as `cross` is (rgba8 or encoded again into its blocks).
std::array<std::shared_ptr<const Texture>, 6> split_cross(const Texture& cross);

}  // namespace tessera

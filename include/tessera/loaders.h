// Building scenes from files and generators: scene files (JSON, docs/scene-format.md), bare OBJ
// models, built-in generator meshes, and the built-in gallery.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "tessera/scene.h"

namespace tessera {

// Overrides applied while loading a scene file (from the command line, say). The viewport size
// replaces the file's before a look-at camera is built, so the aspect ratio follows it.
struct LoadOptions {
    std::optional<int> width, height;  // pixels, 1..8192
    // Bytes the scene may need to load and render, estimated before anything is allocated
    // (docs/scene-format.md, "Limits"); 0: default_max_memory().
    std::uint64_t max_memory = 0;
};

// Half the machine's physical memory.
std::uint64_t default_max_memory();

// Loads a scene file. Relative model paths resolve against the scene file's folder.
// Throws tessera::Error naming the file and the key or line that is wrong.
Scene load_scene(const std::string& path, const LoadOptions& = {});
// Parses scene JSON text; `name` stands for the file in messages, `base_dir` resolves model paths.
Scene parse_scene(const std::string& json_text, const std::string& name,
                  const std::string& base_dir, const LoadOptions& = {});

// An OBJ model: one Mesh per material it uses (an OBJ face list may switch materials), each with
// the index of its material in `materials`.
struct LoadedModel {
    std::vector<Material> materials;  // from the MTL file, or one default
    std::vector<std::shared_ptr<const Mesh>> parts;
    std::vector<std::uint32_t> part_material;  // index into materials, one per part
};

// Loads an OBJ (and its MTL), checked strictly (docs/scene-format.md). Meshes without normals
// get smooth vertex normals, angle-weighted. `max_memory` as in LoadOptions.
LoadedModel load_obj(const std::string& path, std::uint64_t max_memory = 0);

// A scene around a bare model: the bounding sphere framed by a look-at camera on +Z looking down
// -Z, a point light above the camera's left shoulder and a little ambient light.
Scene load_model_scene(const std::string& path, int width, int height,
                       std::uint64_t max_memory = 0);

// Built-in meshes (unit sized, centred on the origin, normals and texture coordinates included).
Mesh make_plane(int nx, int ny);                         // 2x2 in x/y, facing +Z, nx*ny quads
Mesh make_cube(int subdivisions);                        // edge 2, each face subdivisions^2 quads
Mesh make_sphere(float radius, int stacks, int slices);  // UV sphere, poles as single triangles
Mesh make_cone(float radius, float height, int slices, bool cap);  // apex at +Y height/2
Mesh make_cylinder(float radius, float height, int slices, bool caps);
Mesh make_torus(float major_radius, float minor_radius, int major_segments, int minor_segments);

// Procedural vertex colouring from texture coordinates: "rings" (a red ring on white), "stone"
// (grey mottled blocks), "checker" (8x8).
void apply_pattern(Mesh& mesh, const std::string& pattern);

struct GalleryScene {
    std::string name;  // file stem of its PNG
    std::string title;
    Scene scene;
};
// The built-in gallery: reproductions of the thesis's figures 5.1-5.4 as far as the implemented
// features reach.
std::vector<GalleryScene> gallery(int width, int height);

}  // namespace tessera

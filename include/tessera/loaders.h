// Building scenes from files and generators: scene files (JSON, docs/scene-format.md), bare OBJ
// and glTF models, built-in generator meshes, and the built-in gallery.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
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
    // Called with the frame's size once the viewport is read and the frame's and the meshes'
    // memory are checked against max_memory (textures are checked as they load, later), before
    // any mesh or texture is loaded: a caller may prepare the frame meanwhile
    // (Renderer::prepare).
    std::function<void(int width, int height)> on_viewport;
};

// Half the machine's physical memory.
std::uint64_t default_max_memory();

// Loads a scene file. Relative model paths resolve against the scene file's folder.
// Throws tessera::Error naming the file and the key or line that is wrong.
Scene load_scene(const std::string& path, const LoadOptions& = {});
// Parses scene JSON text; `name` stands for the file in messages, `base_dir` resolves model paths.
Scene parse_scene(const std::string& json_text, const std::string& name,
                  const std::string& base_dir, const LoadOptions& = {});

// A camera a model file defines (glTF's "cameras", placed by the nodes that use them).
struct ModelCamera {
    std::string name;
    int index = 0;          // in the file's "cameras"
    glm::mat4 world{1.0f};  // camera space -> the model's world; the camera looks down its -Z
    bool orthographic = false;
    float yfov = 0.8f;    // perspective: vertical field of view, radians
    float aspect = 0.0f;  // perspective: width / height; 0 when the file leaves it to the viewport
    float znear = 0.1f;   // distance to the near plane, > 0
    float zfar = 0.0f;    // distance to the far plane; 0: infinite (perspective only)
    float xmag = 1.0f;    // orthographic: half the view's width and height in world units
    float ymag = 1.0f;
};

// A model file: one Mesh per material it uses (an OBJ face list may switch materials; a glTF
// primitive has one), each with the index of its material in `materials`. glTF files also place
// their meshes by a node hierarchy (a mesh two nodes use is one Mesh placed twice), and may bring
// cameras and lights.
struct LoadedModel {
    std::vector<Material> materials;  // from the MTL file or the glTF materials, or one default
    std::vector<std::shared_ptr<const Mesh>> parts;
    std::vector<std::uint32_t> part_material;  // index into materials, one per part
    std::vector<glm::mat4> part_transform;     // mesh -> model space, one per part (or empty: all
                                               // identity, as for OBJ)
    std::vector<ModelCamera> cameras;          // in the order of the nodes that place them
    std::vector<Light> lights;                 // in the model's space (KHR_lights_punctual)
    bool back_faces_hidden = false;  // every part's material is single-sided (glTF doubleSided
                                     // false), so the back faces may be culled
};

// Loads an OBJ (and its MTL), checked strictly (docs/scene-format.md). Meshes without normals
// get smooth vertex normals, angle-weighted. `max_memory` as in LoadOptions.
LoadedModel load_obj(const std::string& path, std::uint64_t max_memory = 0);

// Loads a glTF 2.0 file (.gltf with its buffers and images, or .glb), checked strictly
// (docs/gltf.md): every count against the bytes present before anything is allocated, every
// index in range. Throws tessera::Error naming the file and the JSON path or accessor.
LoadedModel load_gltf(const std::string& path, std::uint64_t max_memory = 0);

// load_obj or load_gltf by the file's extension (.obj, .gltf, .glb).
LoadedModel load_model(const std::string& path, std::uint64_t max_memory = 0);
// True when `path` names a model file load_model reads (by extension, any case).
bool is_model_file(const std::string& path);

// How a bare model is framed: a 3/4 view from above-front-right, or one of the six axis views or
// the isometric one. Front is the side facing +Z for +Y up (glTF's convention), -Y for +Z up.
enum class ModelView { ThreeQuarter, Front, Back, Left, Right, Top, Bottom, Iso };
enum class UpAxis { Y, Z };
std::string_view to_string(ModelView);
std::optional<ModelView> parse_model_view(std::string_view);

struct ModelSceneOptions {
    int width = 800, height = 600;  // pixels
    std::uint64_t max_memory = 0;   // as in LoadOptions
    ModelView view = ModelView::ThreeQuarter;
    UpAxis up = UpAxis::Y;
    // A camera of the file, by index or name, instead of the framing.
    std::optional<std::string> camera;
};

// A scene around a bare model: the bounding sphere framed from `view` (or the file's camera when
// asked for), the file's lights or else a three-point rig (key, fill, rim) and a little ambient
// light, back faces culled only when the file says every surface is single-sided.
Scene load_model_scene(const std::string& path, const ModelSceneOptions& options);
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

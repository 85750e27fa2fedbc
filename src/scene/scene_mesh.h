// Scene files, the "mesh" and "transforms" values of an object (docs/scene-format.md) -> shared
// meshes (chapter 2's object data) and a composite modeling matrix (section 3.1).
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <glm/glm.hpp>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "scene/json_read.h"
#include "scene/memory_budget.h"
#include "tessera/loaders.h"
#include "tessera/scene.h"

namespace tessera {

// The meshes one "mesh" value stands for: one, or one per material of an OBJ model.
struct MeshParts {
    std::vector<std::shared_ptr<const Mesh>> parts;
    // OBJ models only: the model (for its materials) and each part's index into its materials.
    const LoadedModel* model = nullptr;
    std::string model_key;
    // Identifies the meshes for caching recoloured copies; empty: never cached (inline meshes).
    std::string key;
};

// Reads "mesh" values, loading each OBJ file once and generating each distinct generator mesh
// once, and keeps the scene's triangle count within scene_keys::kMaxSceneTriangles and its
// memory within the budget: a mesh is counted (once per object using it) before it is generated.
class MeshReader {
  public:
    MeshReader(std::filesystem::path base_dir, memory::Budget& budget)
        : base_(std::move(base_dir)), budget_(budget) {}

    // What a "mesh" value will cost, known without building it: the triangles drawn, and the
    // bytes of the mesh when `fresh` (a generator mesh not planned before). OBJ files count 0
    // here (they are charged as they load); a value with errors counts 0, read() reports them.
    struct Plan {
        std::uint64_t triangles = 0;
        std::uint64_t mesh_bytes = 0;
    };
    Plan plan(const scene_json::Value& mesh);

    MeshParts read(const scene_json::Value& mesh);
    // Part k with every vertex colour set to `colour`, or coloured by `pattern` (apply_pattern),
    // shared between objects that ask for the same.
    std::shared_ptr<const Mesh> recoloured(const scene_json::Value& object, const MeshParts& mesh,
                                           std::size_t k, const std::string& pattern,
                                           const std::optional<glm::vec4>& colour);

  private:
    struct Generator {
        std::uint64_t triangles = 0;
        std::function<Mesh()> make;
    };
    static Generator generator(const scene_json::Value& v);
    MeshParts read_generator(const scene_json::Value& v);
    MeshParts read_file(const scene_json::Value& v);
    MeshParts read_inline(const scene_json::Value& v);
    void charge(const scene_json::Value& where, std::uint64_t triangles);

    std::filesystem::path base_;
    memory::Budget& budget_;
    std::set<std::string> planned_;              // generator meshes plan() has counted
    std::map<std::string, LoadedModel> models_;  // by resolved path
    std::map<std::string, std::shared_ptr<const Mesh>> meshes_;  // generated and recoloured
    std::uint64_t triangles_ = 0;
};

// The "transforms" list: the first listed is applied to the mesh first.
glm::mat4 read_transforms(const scene_json::Value& list);

// The determinant of a transform's linear part relative to its largest entry cubed (in double),
// so that a uniform scale by 1e-20 or 1e20 is as invertible as the identity; below
// kMinRelativeDeterminant the transform flattens space and normals have no inverse transpose.
double relative_determinant(const glm::mat4& m);
inline constexpr double kMinRelativeDeterminant = 1e-30;

}  // namespace tessera

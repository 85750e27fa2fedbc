// Scene input: glTF materials, textures, images and samplers (glTF 2.0 sections 3.9-3.9.7) ->
// tessera materials (docs/gltf.md says which key becomes what).
#pragma once

#include <glm/glm.hpp>
#include <map>
#include <memory>
#include <vector>

#include "scene/gltf_document.h"
#include "scene/memory_budget.h"
#include "tessera/scene.h"

namespace tessera::gltf {

// A glTF material as tessera draws it, and what the mesh builder must do to its primitives.
struct MaterialInfo {
    Material material;
    glm::vec3 base_colour{1.0f};  // baseColorFactor's colour, linear: COLOR_0 is multiplied by it
    bool double_sided = false;
    bool hidden = false;  // alphaMode MASK with a base alpha below alphaCutoff: nothing to draw
    int texcoord = 0;     // the TEXCOORD_n set the base colour texture reads
    // KHR_texture_transform: glTF texture coordinates (v down) -> transformed ones.
    glm::mat3 uv_transform{1.0f};
};

// glTF's colour factors and vertex colours are linear; tessera lights encoded values, as the
// fixed-function pipeline did and as its textures are stored: sRGB's encoding of each channel.
glm::vec3 encode_srgb(glm::vec3 linear);

// Reads materials as primitives ask for them, each image decoded once.
class MaterialReader {
  public:
    MaterialReader(const Document& doc, memory::Budget& budget) : doc_(doc), budget_(budget) {}
    // Material `index`, or the spec's default material for -1.
    const MaterialInfo& get(int index, const std::string& where);

  private:
    MaterialInfo read(int index);
    std::shared_ptr<const Texture> image(int index, const std::string& where);
    const Document& doc_;
    memory::Budget& budget_;
    std::map<int, MaterialInfo> materials_;
    std::map<int, std::shared_ptr<const Texture>> images_;
};

}  // namespace tessera::gltf

// Procedural colour patterns by texture coordinate (display traversal's object data): the
// thesis's figure 5.1 stone, figure 5.4 ring and a checkerboard. Shared by the vertex colouring
// of generators.cpp (apply_pattern) and the procedural textures of texture_load.cpp.
#pragma once

#include <glm/glm.hpp>
#include <string_view>

namespace tessera::patterns {

// A pattern's colour at (u, v), RGBA in [0, 1]; defined for any finite or infinite u, v.
using PatternFn = glm::vec4 (*)(glm::vec2 uv);

// White with a red ring of radius 0.3-0.4 around (0.5, 0.5), edges softened over 0.02.
glm::vec4 rings(glm::vec2 uv);
// Grey blocks 1/4 wide and 1/6 high in offset rows, darker mortar, mottled by lattice noise.
glm::vec4 stone(glm::vec2 uv);
// 8x8 squares of two colours; u or v exactly 1 belongs to the last square.
glm::vec4 checker(glm::vec2 uv);

// The pattern called `name` ("rings", "stone", "checker"), or nullptr.
PatternFn find(std::string_view name);

}  // namespace tessera::patterns

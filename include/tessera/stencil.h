// The stencil buffer (OpenGL 1.x section 4.1.5) and multi-pass drawing: 8 bits a sample, cleared
// to 0 per chunk like depth; the stencil test of a material or a pass, and the operations on the
// stored value when the stencil test fails, when it passes but the depth test fails, and when
// both pass. A scene's passes draw its retained objects again with their own write masks, depth
// function and stencil state, all in one chunk before the next (docs/stencil.md).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

#include "tessera/options.h"

namespace tessera {

// glStencilFunc's comparisons of (ref & read_mask) with (stored & read_mask).
enum class StencilFunc { Never, Less, LessEqual, Greater, GreaterEqual, Equal, NotEqual, Always };

// glStencilOp's operations: incr and decr clamp at 255 and 0, incr_wrap and decr_wrap wrap.
enum class StencilOp { Keep, Zero, Replace, Incr, IncrWrap, Decr, DecrWrap, Invert };

struct Stencil {
    StencilFunc func = StencilFunc::Always;
    std::uint8_t ref = 0;
    std::uint8_t read_mask = 0xff;           // glStencilFunc's mask
    std::uint8_t write_mask = 0xff;          // glStencilMask: the bits an operation may change
    StencilOp fail = StencilOp::Keep;        // the stencil test failed
    StencilOp depth_fail = StencilOp::Keep;  // stencil passed, depth failed
    StencilOp pass = StencilOp::Keep;        // both passed

    bool operator==(const Stencil&) const = default;
};

// One pass over the retained scene: which objects it draws (by name; all when empty), the
// transformation applied after each object's own (a mirror's reflection, say), its write masks,
// depth function and stencil state, and whether it clears depth first.
struct Pass {
    std::vector<std::string> objects;
    glm::mat4 transform{1.0f};
    bool colour_write = true;
    bool depth_write = true;
    std::optional<DepthFunc> depth_func;  // none: Options::depth_func
    std::optional<Stencil> stencil;       // none: each material's own (or none)
    bool clear_depth = false;             // depth to 1 in the chunk before the pass
};

std::string_view to_string(StencilFunc);
std::string_view to_string(StencilOp);
std::optional<StencilFunc> parse_stencil_func(std::string_view);
std::optional<StencilOp> parse_stencil_op(std::string_view);

}  // namespace tessera

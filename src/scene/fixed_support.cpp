// The golden model's feature set, checked on a scene.
#include "scene/fixed_support.h"

#include <fmt/format.h>

#include "golden/fixed_types.h"
#include "tessera/error.h"

namespace tessera {

void validate_fixed_support(const Scene& s, const std::string& where) {
    if (s.options.arithmetic != Arithmetic::Fixed) return;
    const auto refuse = [&](const std::string& what) {
        throw Error(fmt::format("{}: options.arithmetic: fixed does not support {}", where, what));
    };
    if (s.width > golden::kMaxFixedViewport || s.height > golden::kMaxFixedViewport)
        refuse(fmt::format("a {}x{} viewport (at most {} pixels a side: its planes' int64 budget)",
                           s.width, s.height, golden::kMaxFixedViewport));
    if (s.options.counters) refuse("counters (the instrumented model counts the float stages)");
    if (s.fog) refuse("fog (the golden model's stages end at texture mapping)");
    if (!s.passes.empty()) refuse("passes (the golden model has no stencil stage)");
    if (!s.rects.empty()) refuse("rects (drawn in passes of their own)");
    for (std::size_t i = 0; i < s.materials.size(); ++i)
        if (s.materials[i].environment)
            refuse(fmt::format("environment maps (materials[{}]; Phong shading only)", i));
    for (std::size_t i = 0; i < s.materials.size(); ++i)
        if (s.materials[i].stencil || s.materials[i].line_stipple)
            refuse(fmt::format("the stencil test or line stipple (materials[{}]; no stencil stage)",
                               i));
    if (s.options.organisation != Organisation::Tessera)
        refuse(fmt::format("organisation {} (the golden model is of tessera's own chunks)",
                           to_string(s.options.organisation)));
    for (std::size_t i = 0; i < s.materials.size(); ++i) {
        const Material& m = s.materials[i];
        const Shading sh = m.shading.value_or(s.options.shading);
        if (sh == Shading::Phong || sh == Shading::FastPhong)
            refuse(
                fmt::format("{} shading (materials[{}]; flat and gouraud only)", to_string(sh), i));
    }
}

}  // namespace tessera

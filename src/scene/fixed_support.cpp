// The golden model's feature set, checked on a scene.
#include "scene/fixed_support.h"

#include <fmt/format.h>

#include "golden/fixed_types.h"
#include "raster/pixel_lighting.h"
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
    for (std::size_t i = 0; i < s.lights.size(); ++i)
        if (s.lights[i].shadow)
            refuse(fmt::format("shadows (lights[{}]; shadows are lit per pixel)", i));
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
    // Fast Phong is section 4.5's stage; a primitive it cannot expand is Phong shaded, which the
    // golden model does not have (its square roots per pixel are no stage of the thesis's).
    int lights = 0;
    bool spot = false;
    for (const Light& l : s.lights) {
        lights += l.type == LightType::Ambient ? 0 : 1;
        spot |= l.type == LightType::Spot;
    }
    for (std::size_t i = 0; i < s.materials.size(); ++i) {
        const Material& m = s.materials[i];
        const Shading sh = m.shading.value_or(s.options.shading);
        const auto why = [&](const std::string& what) {
            refuse(fmt::format("{} shading of materials[{}] ({})", to_string(sh), i, what));
        };
        if (sh == Shading::Phong)
            why("flat, gouraud and fast_phong only: Phong's per-pixel square roots are no stage "
                "of section 4's");
        if (sh != Shading::FastPhong) continue;
        if (m.model != LightingModel::Phong && m.model != LightingModel::Blinn)
            why(fmt::format("with the {} model: Fast Phong expands phong and blinn only",
                            to_string(m.model)));
        if (m.emission != glm::vec3(0.0f)) why("with emission: no term of the expansion");
        if (lights > kFastPhongMaxLights)
            why(fmt::format("under {} lights: Fast Phong expands at most {}", lights,
                            kFastPhongMaxLights));
        if (spot) why("under a spot light: its cone is no low-order polynomial");
    }
}

}  // namespace tessera

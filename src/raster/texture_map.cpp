// Texture mapping (section 4.7): fetch, filter and combine, for visible pixels only.
#include "raster/texture_map.h"

namespace tessera {

glm::vec4 combine(TextureMode mode, const glm::vec4& cf, const glm::vec4& ct) {
    switch (mode) {
        case TextureMode::Off: return cf;
        case TextureMode::Replace: return ct;
        case TextureMode::Blend: return {glm::vec3(cf) * glm::vec3(ct), cf.a};
        case TextureMode::Decal: return {glm::mix(glm::vec3(cf), glm::vec3(ct), ct.a), cf.a};
    }
    return cf;
}

glm::vec4 map_texel(const Material& m, const TexelFootprint& f, const glm::vec4& cf,
                    SampleCounters& counters) {
    const glm::vec4 texel =
        f.taps > 1 ? sample_anisotropic(*m.texture, m.sampler, f.u, f.v, f.lambda, {f.axis_u, f.axis_v},
                                        f.taps, counters)
                   : sample(*m.texture, m.sampler, f.u, f.v, f.lambda, counters);
    return combine(m.sampler.mode, cf, texel);
}

void texture_map(const DepthChunk& dc, const FootprintChunk& footprints,
                 std::span<const Primitive> primitives, std::span<const Material> materials,
                 ColourChunk& colour, SampleCounters& counters) {
    const int n = dc.rect.w * dc.rect.h;
    for (int i = 0; i < n; ++i) {
        const std::uint32_t id = dc.id[i];
        if (id == kNoPrimitive || !primitives[id].textured) continue;
        const Material& m = materials[primitives[id].material];
        if (m.sampler.mode == TextureMode::Off) continue;
        colour.colour[i] = map_texel(m, footprints.footprint[i], colour.colour[i], counters);
    }
}

}  // namespace tessera

// Texture mapping (section 4.7): fetch, filter and combine, for visible pixels only.
#include "raster/texture_map.h"

namespace tessera {

glm::vec4 map_texel(const RasterMaterial& m, const TexelFootprint& f, const glm::vec4& cf,
                    SampleCounters& counters) {
    const glm::vec4 texel = f.taps > 1
                                ? sample_anisotropic(*m.texture, m.sampler, f.u, f.v, f.lambda,
                                                     {f.axis_u, f.axis_v}, f.taps, counters)
                                : sample(*m.texture, m.sampler, f.u, f.v, f.lambda, counters);
    return combine(m.sampler.mode, cf, texel);
}

void texture_map(const DepthChunk& dc, const FootprintChunk& footprints,
                 std::span<const Primitive> primitives, std::span<const RasterMaterial> materials,
                 ColourChunk& colour, SampleCounters& counters) {
    const int n = dc.rect.w * dc.rect.h;
    for (int i = 0; i < n;) {
        const std::uint32_t id = dc.id[i];
        if (id == kNoPrimitive || !primitives[id].textured) {
            ++i;
            continue;
        }
        // The run of this material (in the chunk's pixel order), whichever primitives show it:
        // one texture, one sampler, and the footprints already found per pixel.
        const std::uint32_t material = primitives[id].material;
        const auto same = [&](std::uint32_t other) {
            return other == id || (other != kNoPrimitive && primitives[other].textured &&
                                   primitives[other].material == material);
        };
        int end = i + 1;
        while (end < n && same(dc.id[end])) ++end;
        const RasterMaterial& m = materials[material];
        sample_run(*m.texture, m.sampler, footprints.footprint.from(i), end - i, m.sampler.mode,
                   colour.colour + i, counters);
        i = end;
    }
}

}  // namespace tessera

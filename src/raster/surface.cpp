// One primitive's colour at one pixel: shade, then texture.
#include "raster/surface.h"

#include "raster/shade.h"
#include "raster/texture_level.h"
#include "raster/texture_map.h"

namespace tessera {

glm::vec4 surface_colour(const Primitive& p, std::uint32_t id, int px, int py,
                         const ShadingContext& ctx, SampleCounters& counters) {
    const glm::vec4 shaded = p.lit != PixelLit::None ? lit_pixel(p, id, px, py, ctx) : shade_pixel(p, px, py);
    if (!p.textured) return shaded;
    const Material& m = ctx.materials[p.material];
    const glm::vec2 size(static_cast<float>(m.texture->width()), static_cast<float>(m.texture->height()));
    const TexelFootprint f = texel_footprint(p, px, py, m.sampler, size);
    return map_texel(m, f, shaded, counters);
}

void surface_run(const Primitive& p, std::uint32_t id, int px0, int py, int n,
                 const ShadingContext& ctx, SampleCounters& counters, glm::vec4* out) {
    if (p.lit != PixelLit::None) {
        for (int j = 0; j < n; ++j) out[j] = surface_colour(p, id, px0 + j, py, ctx, counters);
        return;
    }
    shade_run(p, px0, py, n, out);
    if (!p.textured) return;
    const Material& m = ctx.materials[p.material];
    const glm::vec2 size(static_cast<float>(m.texture->width()), static_cast<float>(m.texture->height()));
    TexelFootprint footprints[64];
    glm::vec4 texels[64];
    footprint_run(p, px0, py, n, m.sampler, size, footprints);
    sample_run(*m.texture, m.sampler, footprints, n, texels, counters);
    for (int j = 0; j < n; ++j) out[j] = combine(m.sampler.mode, out[j], texels[j]);
}

}  // namespace tessera

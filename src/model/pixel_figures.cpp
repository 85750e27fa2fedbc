// Per-pixel figures of a chunk, for the instrumented model's per-pixel maps.
#include "model/pixel_figures.h"

#include <algorithm>
#include <cmath>

#include "raster/texture_level.h"

namespace tessera {
namespace {

// The level of detail the filters read at: lambda within the mip chain's levels (below 0 is
// magnification, read at level 0; past the last level, the last).
float level_read(const RasterMaterial& m, float lambda) {
    const float last = static_cast<float>(m.texture->levels() - 1);
    return std::clamp(lambda, 0.0f, last);
}

}  // namespace

void record_opaque_pixels(const DepthChunk& dc, const FootprintChunk& footprints,
                          std::span<const Primitive> primitives,
                          std::span<const RasterMaterial> materials, PixelFigures& out) {
    const ChunkRect& r = dc.rect;
    for (int y = 0; y < r.h; ++y)
        for (int x = 0; x < r.w; ++x) {
            const int i = y * r.w + x;
            const std::uint32_t id = dc.id[i];
            if (id == kNoPrimitive) continue;
            const std::size_t o = out.index(r.x0 + x, r.y0 + y);
            ++out.shaded[o];
            const Primitive& p = primitives[id];
            if (p.textured)
                out.lambda[o] = level_read(materials[p.material], footprints.footprint.lambda[i]);
        }
}

void record_fragment_pixels(const DepthChunk& dc, const ChunkRect& region, const FragmentPool& pool,
                            const std::uint32_t* surface, std::span<const Primitive> primitives,
                            std::span<const RasterMaterial> materials, PixelFigures& out) {
    const auto lambda_at = [&](const Primitive& p, int x, int y) {
        const RasterMaterial& m = materials[p.material];
        return level_read(m, texel_footprint(p, x, y, m.sampler, m.texture_size).lambda);
    };
    for_each_shaded(dc, region, pool, surface,
                    [&](std::uint32_t id, int x, int y, const Fragment* f) {
                        const std::size_t o = out.index(x, y);
                        ++out.shaded[o];
                        const Primitive& p = primitives[id];
                        if (!f && p.textured && std::isnan(out.lambda[o]))
                            out.lambda[o] = lambda_at(p, x, y);
                    });
    const ChunkRect& r = dc.rect;
    for (int y = region.y0; y < region.y0 + region.h; ++y)
        for (int x = region.x0; x < region.x0 + region.w; ++x) {
            const int pixel = (y - r.y0) * r.w + (x - r.x0);
            const std::size_t o = out.index(x, y);
            const Fragment* nearest = nullptr;
            for (std::uint32_t f = pool.head(pixel); f != kNoFragment; f = pool.at(f).next) {
                ++out.fragments[o];
                const Fragment& g = pool.at(f);
                if (g.prim != kNoPrimitive && primitives[g.prim].textured &&
                    (!nearest || g.depth < nearest->depth))
                    nearest = &g;
            }
            if (nearest && std::isnan(out.lambda[o]))
                out.lambda[o] = lambda_at(primitives[nearest->prim], x, y);
        }
}

}  // namespace tessera

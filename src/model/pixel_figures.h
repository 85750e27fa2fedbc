// The instrumented model's per-pixel figures (docs/architecture-model.md): for each pixel, the
// boxes and primitives the depth check tested it against (work_counts.h), the colours shading
// computed at it, its fragments and the level of detail its texture was read at, taken after the
// chunk's stages from the buffers they left (depth chunk, footprints, fragment pool, surfaces).
#pragma once

#include <cstdint>
#include <span>

#include "raster/fragment.h"
#include "raster/surface.h"
#include "raster/types.h"
#include "tessera/operation_counts.h"

namespace tessera {

// The (primitive, pixel) pairs the fragment path's shading colours in `region`, in its order:
// the pool's fragments (shade_fragments, fn(id, x, y, &fragment)), then each pixel's opaque
// surface (shade_surfaces, fn(id, x, y, nullptr)): its one primitive or, at a mixed pixel, each
// distinct primitive among its samples. Fragments a merge shaded during the depth check are no
// longer in the pool and are not visited.
template <typename Fn>
void for_each_shaded(const DepthChunk& dc, const ChunkRect& region, const FragmentPool& pool,
                     const std::uint32_t* surface, Fn&& fn) {
    const ChunkRect& r = dc.rect;
    for (int i = 0; i < pool.used(); ++i) {
        const Fragment& f = pool.at(static_cast<std::uint32_t>(i));
        if (f.prim != kNoPrimitive) fn(f.prim, r.x0 + f.pixel % r.w, r.y0 + f.pixel / r.w, &f);
    }
    const int n = dc.samples;
    for (int y = region.y0; y < region.y0 + region.h; ++y)
        for (int x = region.x0; x < region.x0 + region.w; ++x) {
            const int pixel = (y - r.y0) * r.w + (x - r.x0);
            const std::uint32_t id = surface[pixel];
            if (id == kNoPrimitive) continue;
            if (id != kMixedSurface) {
                fn(id, x, y, nullptr);
                continue;
            }
            const std::uint32_t* sid = dc.id + pixel * n;
            for (int s = 0; s < n; ++s) {
                int first = 0;
                while (sid[first] != sid[s]) ++first;
                if (first == s && sid[s] != kNoPrimitive) fn(sid[s], x, y, nullptr);
            }
        }
}

// The opaque path's chunk: one colour shaded at each pixel a primitive won, and the level of
// detail of the textured ones (from texture level determination's footprints).
void record_opaque_pixels(const DepthChunk& dc, const FootprintChunk& footprints,
                          std::span<const Primitive> primitives,
                          std::span<const RasterMaterial> materials, PixelFigures& out);

// The fragment path's `region`, after the resolve: the colours for_each_shaded visits, the
// fragments in each pixel's list, and the level of detail of the first textured surface shaded
// at the pixel, else of its nearest textured fragment.
void record_fragment_pixels(const DepthChunk& dc, const ChunkRect& region, const FragmentPool& pool,
                            const std::uint32_t* surface, std::span<const Primitive> primitives,
                            std::span<const RasterMaterial> materials, PixelFigures& out);

}  // namespace tessera

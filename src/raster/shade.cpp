// Lazy Gouraud, flat and per-pixel shading of a chunk (sections 4.4, 4.5 and 1.12.1): the
// per-pixel reference, and the dispatch to the vector kernels of shade-inl.h.
#include "raster/shade.h"

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "raster/shade.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
#include <hwy/highway.h>

#include "raster/shade-inl.h"

#if HWY_ONCE
namespace tessera {

HWY_EXPORT(ShadeRunGouraud);
HWY_EXPORT(ShadeFragmentsGouraud);
HWY_EXPORT(ShadeChunk);
HWY_EXPORT(ShadeChunkToFrame);

glm::vec4 shade_pixel(const Primitive& p, int px, int py) {
    return glm::clamp(p.flat ? p.flat_colour : p.colour_at(px, py), 0.0f, 1.0f);
}

void shade_run(const Primitive& p, int px0, int py, int n, glm::vec4* out) {
    if (p.flat) {
        for (int j = 0; j < n; ++j) out[j] = shade_pixel(p, px0 + j, py);
        return;
    }
    HWY_DYNAMIC_DISPATCH(ShadeRunGouraud)(p, px0, py, n, out);
}

void shade_fragment_run(const Primitive& p, const Fragment* fragments, int n, const ChunkRect& rect,
                        glm::vec4* out) {
    HWY_DYNAMIC_DISPATCH(ShadeFragmentsGouraud)(p, fragments, n, rect, out);
}

ShadeCounters shade_chunk(const DepthChunk& dc, std::span<const Primitive> primitives,
                          const ShadingContext& ctx, const glm::vec4& background,
                          ColourChunk& out) {
    return HWY_DYNAMIC_DISPATCH(ShadeChunk)(dc, primitives.data(), ctx, background, out);
}

ShadeCounters shade_chunk_to_frame(const DepthChunk& dc, std::span<const Primitive> primitives,
                                   const ShadingContext& ctx, const glm::vec4& background,
                                   const FrameTarget& fb) {
    return HWY_DYNAMIC_DISPATCH(ShadeChunkToFrame)(dc, primitives.data(), ctx, background, fb);
}

}  // namespace tessera
#endif  // HWY_ONCE

// Frame buffer (section 4.9): the vector kernel that quantizes a chunk's rows, compiled once per
// SIMD target (tessera/simd.h): quantize()'s clamp, scale and rounding on every channel, the
// same bits on every target.
#if defined(TESSERA_RASTER_FRAMEBUFFER_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef TESSERA_RASTER_FRAMEBUFFER_INL_H_
#undef TESSERA_RASTER_FRAMEBUFFER_INL_H_
#else
#define TESSERA_RASTER_FRAMEBUFFER_INL_H_
#endif

#include <algorithm>
#include <cstdint>

#include <hwy/highway.h>

#include "raster/framebuffer.h"
#include "raster/quantize-inl.h"

HWY_BEFORE_NAMESPACE();
namespace tessera {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// `n` channels to bytes, as quantize() gives them.
void QuantizeRun(const float* HWY_RESTRICT c, int n, std::uint8_t* HWY_RESTRICT out) {
    const hn::ScalableTag<float> df;
    const hn::Rebind<std::uint8_t, decltype(df)> du8;
    const int lanes = static_cast<int>(hn::Lanes(df));
    int i = 0;
    for (; i + lanes <= n; i += lanes)
        hn::StoreU(hn::DemoteTo(du8, Quantize(df, hn::LoadU(df, c + i))), du8, out + i);
    for (; i < n; ++i) out[i] = static_cast<std::uint8_t>(quantize(c[i]));
}

void WriteChunkDepth(const ChunkRect& r, const float* depth, const FrameTarget& fb) {
    for (int y = 0; y < r.h; ++y) {
        // A primitive clipped at the front plane has a depth plane that can round a little below
        // 0 (about 1e-16) where its clipped edge crosses a pixel: the window depth is clamped to
        // [0, 1], as OpenGL clamps it to the depth range. NaN stays NaN, for the tests to see.
        const float* d = depth + y * r.w;
        float* out = fb.depth + static_cast<std::size_t>(r.y0 + y) * fb.width + r.x0;
        for (int x = 0; x < r.w; ++x) out[x] = std::min(std::max(d[x], 0.0f), 1.0f);
    }
}

void WriteChunk(const ColourChunk& colour, const float* depth, const FrameTarget& fb) {
    const ChunkRect& r = colour.rect;
    for (int y = 0; y < r.h; ++y) {
        const std::size_t row = static_cast<std::size_t>(r.y0 + y) * fb.width + r.x0;
        // R, G, B, A of each pixel in memory order, as pack_rgba8 lays them out.
        QuantizeRun(&colour.colour[y * r.w].x, 4 * r.w, fb.rgba + row * 4);
    }
    WriteChunkDepth(r, depth, fb);
}

}  // namespace HWY_NAMESPACE
}  // namespace tessera
HWY_AFTER_NAMESPACE();

#endif  // TESSERA_RASTER_FRAMEBUFFER_INL_H_

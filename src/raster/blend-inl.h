// Alpha blending (section 4.8): the vector kernel of the resolve's first step, classify, compiled
// once per SIMD target (tessera/simd.h). A pixel's samples are lanes: their IDs compared with the
// first's, their depths' minimum. A minimum of lanes can differ from classify_pixel's running
// minimum only in which of +0 and -0 it keeps, or around NaN; a pixel with either among its
// depths is left to classify_pixel, so every target gives its bits.
#if defined(TESSERA_RASTER_BLEND_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef TESSERA_RASTER_BLEND_INL_H_
#undef TESSERA_RASTER_BLEND_INL_H_
#else
#define TESSERA_RASTER_BLEND_INL_H_
#endif

#include <cstdint>

#include <hwy/highway.h>

#include "raster/blend.h"
#include "raster/surface.h"

HWY_BEFORE_NAMESPACE();
namespace tessera {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

template <int N>
void ClassifyRows(const DepthChunk& dc, const ChunkRect& region, std::uint32_t* surface,
                  float* depth_out) {
    const hn::CappedTag<float, N> df;
    const hn::RebindToUnsigned<decltype(df)> du;
    const int lanes = static_cast<int>(hn::Lanes(df));
    const ChunkRect& r = dc.rect;
    const int xa = region.x0 - r.x0, xb = xa + region.w;
    for (int y = region.y0 - r.y0; y < region.y0 - r.y0 + region.h; ++y) {
        for (int x = xa; x < xb; ++x) {
            const int pixel = y * r.w + x;
            const std::uint32_t* sid = dc.id + pixel * N;
            const float* sdepth = dc.depth + pixel * N;
            const auto first = hn::Set(du, sid[0]);
            auto same = hn::Eq(hn::LoadU(du, sid), first);
            auto nearest = hn::LoadU(df, sdepth);
            // +0 and -0 both equal 0.
            auto special = hn::Or(hn::IsNaN(nearest), hn::Eq(nearest, hn::Zero(df)));
            for (int s = lanes; s < N; s += lanes) {
                same = hn::And(same, hn::Eq(hn::LoadU(du, sid + s), first));
                const auto d = hn::LoadU(df, sdepth + s);
                special = hn::Or(special, hn::Or(hn::IsNaN(d), hn::Eq(d, hn::Zero(df))));
                nearest = hn::Min(nearest, d);
            }
            if (!hn::AllFalse(df, special)) {
                classify_pixel(sid, sdepth, N, surface[pixel], depth_out[pixel]);
                continue;
            }
            surface[pixel] = hn::AllTrue(du, same) ? sid[0] : kMixedSurface;
            depth_out[pixel] = hn::GetLane(hn::MinOfLanes(df, nearest));
        }
    }
}

// False for a sample count the kernel has no lanes for; classify_pixels then runs the reference.
bool ClassifyPixels(const DepthChunk& dc, const ChunkRect& region, std::uint32_t* surface,
                    float* depth_out) {
    switch (dc.samples) {
        case 8: ClassifyRows<8>(dc, region, surface, depth_out); return true;
        case 16: ClassifyRows<16>(dc, region, surface, depth_out); return true;
        default: return false;
    }
}

}  // namespace HWY_NAMESPACE
}  // namespace tessera
HWY_AFTER_NAMESPACE();

#endif  // TESSERA_RASTER_BLEND_INL_H_

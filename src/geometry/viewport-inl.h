// Division by w and viewport mapping (section 3.6): the vector kernel, compiled once per SIMD
// target (tessera/simd.h), a vertex a lane, with to_screen's operations in its order, so every
// target maps the vertices bit for bit as to_screen does.
#if defined(TESSERA_GEOMETRY_VIEWPORT_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef TESSERA_GEOMETRY_VIEWPORT_INL_H_
#undef TESSERA_GEOMETRY_VIEWPORT_INL_H_
#else
#define TESSERA_GEOMETRY_VIEWPORT_INL_H_
#endif

#include <algorithm>
#include <cstddef>
#include <cstdint>

#include <hwy/highway.h>

#include "core/limits.h"
#include "geometry/viewport.h"

HWY_BEFORE_NAMESPACE();
namespace tessera {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// The vertices whose `used` byte is set; the others' screen vertices are left as they were.
void ViewportVertices(const glm::vec4* clip, const std::uint8_t* used, std::size_t n, int width,
                      int height, ScreenVertex* out) {
    static_assert(sizeof(ScreenVertex) == 4 * sizeof(float), "x, y, z, inv_w");
    const hn::ScalableTag<float> df;
    const hn::RebindToSigned<decltype(df)> di;
    const hn::Rebind<std::uint8_t, decltype(di)> d8;
    const std::size_t lanes = hn::Lanes(df);
    const auto one = hn::Set(df, 1.0f);
    const auto sx = hn::Set(df, 0.5f * static_cast<float>(width));  // equation 3.7
    const auto sy = hn::Set(df, 0.5f * static_cast<float>(height));
    HWY_ALIGN float in[4 * kMaxSimdLanes], was[4 * kMaxSimdLanes];
    HWY_ALIGN std::uint8_t marks[kMaxSimdLanes];
    for (std::size_t i = 0; i < n; i += lanes) {
        const std::size_t count = std::min(lanes, n - i);
        const float* from = &clip[i].x;
        float* to = &out[i].x;
        const std::uint8_t* mark = used + i;
        if (count < lanes) {  // the last part vector through the stack
            std::fill(in, in + 4 * lanes, 1.0f);
            std::copy_n(from, 4 * count, in);
            std::copy_n(to, 4 * count, was);
            std::fill(marks, marks + lanes, std::uint8_t{0});
            std::copy_n(mark, count, marks);
            from = in, to = was, mark = marks;
        }
        hn::Vec<decltype(df)> x, y, z, w, ox, oy, oz, ow;
        hn::LoadInterleaved4(df, from, x, y, z, w);
        hn::LoadInterleaved4(df, to, ox, oy, oz, ow);
        const auto keep =
            hn::RebindMask(df, hn::Ne(hn::PromoteTo(di, hn::LoadU(d8, mark)), hn::Zero(di)));
        const auto inv_w = hn::Div(one, w);
        const auto sx_x = hn::Mul(hn::Add(hn::Mul(x, inv_w), one), sx);
        const auto sy_y = hn::Mul(hn::Sub(one, hn::Mul(y, inv_w)), sy);
        const auto depth = hn::Mul(hn::Neg(z), inv_w);
        hn::StoreInterleaved4(hn::IfThenElse(keep, sx_x, ox), hn::IfThenElse(keep, sy_y, oy),
                              hn::IfThenElse(keep, depth, oz), hn::IfThenElse(keep, inv_w, ow), df,
                              to);
        if (count < lanes) std::copy_n(was, 4 * count, &out[i].x);
    }
}

}  // namespace HWY_NAMESPACE
}  // namespace tessera
HWY_AFTER_NAMESPACE();

#endif  // TESSERA_GEOMETRY_VIEWPORT_INL_H_

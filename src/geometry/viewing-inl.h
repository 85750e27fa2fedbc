// Viewing transformation (section 3.4): the vector kernel, compiled once per SIMD target
// (tessera/simd.h), a vertex a lane, glm's product in glm's order (vec3_lanes-inl.h), so every
// target gives viewing_transform's scalar values bit for bit.
#if defined(TESSERA_GEOMETRY_VIEWING_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef TESSERA_GEOMETRY_VIEWING_INL_H_
#undef TESSERA_GEOMETRY_VIEWING_INL_H_
#else
#define TESSERA_GEOMETRY_VIEWING_INL_H_
#endif

#include <algorithm>
#include <cstddef>
#include <cstdint>

#include <hwy/highway.h>

#include "core/limits.h"
#include "geometry/vec3_lanes-inl.h"
#include "geometry/viewing.h"

HWY_BEFORE_NAMESPACE();
namespace tessera {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// The vertices whose `used` byte is set to clip coordinates; the others' left as they were.
void ViewVertices(const glm::vec3* world, const std::uint8_t* used, std::size_t n,
                  const glm::mat4& world_to_clip, glm::vec4* clip) {
    using DF = hn::ScalableTag<float>;
    const DF df;
    const hn::RebindToSigned<DF> di;
    const hn::Rebind<std::uint8_t, decltype(di)> d8;
    const std::size_t lanes = hn::Lanes(df);
    const MatrixLanes<DF> matrix(df, world_to_clip);
    HWY_ALIGN float tail[3 * kMaxSimdLanes], was[4 * kMaxSimdLanes];
    HWY_ALIGN std::uint8_t marks[kMaxSimdLanes];
    for (std::size_t i = 0; i < n; i += lanes) {
        hn::Vec<DF> x, y, z;
        const std::size_t count = LoadVec3Lanes(df, world, i, n, tail, x, y, z);
        float* to = &clip[i].x;
        const std::uint8_t* mark = used + i;
        if (count < lanes) {  // the last part vector through the stack
            std::copy_n(to, 4 * count, was);
            std::fill(marks, marks + lanes, std::uint8_t{0});
            std::copy_n(mark, count, marks);
            to = was, mark = marks;
        }
        const auto keep =
            hn::RebindMask(df, hn::Ne(hn::PromoteTo(di, hn::LoadU(d8, mark)), hn::Zero(di)));
        hn::Vec<DF> old[4];
        hn::LoadInterleaved4(df, to, old[0], old[1], old[2], old[3]);
        hn::Vec<DF> p[4];
        for (int row = 0; row < 4; ++row)
            p[row] = hn::IfThenElse(keep, matrix.Row(row, x, y, z), old[row]);
        hn::StoreInterleaved4(p[0], p[1], p[2], p[3], df, to);
        if (count < lanes) std::copy_n(was, 4 * count, &clip[i].x);
    }
}

}  // namespace HWY_NAMESPACE
}  // namespace tessera
HWY_AFTER_NAMESPACE();

#endif  // TESSERA_GEOMETRY_VIEWING_INL_H_

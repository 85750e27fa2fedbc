// Trivial accept/reject (section 3.2): the vertices' outcodes in vector lanes, compiled once per
// SIMD target (tessera/simd.h), a vertex a lane. The transform to clip coordinates takes glm's
// operations in glm's order, (m0 x + m1 y) + (m2 z + m3), each lane's own, so that every target
// gives the outcodes the scalar `outcode(world_to_clip * vec4(p, 1))` gives.
#if defined(TESSERA_GEOMETRY_TRIVIAL_REJECT_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef TESSERA_GEOMETRY_TRIVIAL_REJECT_INL_H_
#undef TESSERA_GEOMETRY_TRIVIAL_REJECT_INL_H_
#else
#define TESSERA_GEOMETRY_TRIVIAL_REJECT_INL_H_
#endif

#include <algorithm>
#include <cstdint>

#include <hwy/highway.h>

#include "core/limits.h"
#include "geometry/trivial_reject.h"
#include "geometry/vec3_lanes-inl.h"

HWY_BEFORE_NAMESPACE();
namespace tessera {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// The bits of outcode(clip, e) for a vector of clip-space vertices, in 32-bit lanes.
template <class DF>
HWY_INLINE hn::Vec<hn::RebindToSigned<DF>> OutcodeLanes(DF df, hn::Vec<DF> x, hn::Vec<DF> y,
                                                        hn::Vec<DF> z, hn::Vec<DF> w, float e) {
    const hn::RebindToSigned<DF> di;
    const auto ew = hn::Mul(hn::Set(df, e), w), minus_ew = hn::Mul(hn::Set(df, -e), w);
    const auto bit = [&](auto mask, int value) {
        return hn::IfThenElseZero(hn::RebindMask(di, mask), hn::Set(di, value));
    };
    return hn::Or(hn::Or(hn::Or(bit(hn::Lt(x, minus_ew), kLeft), bit(hn::Gt(x, ew), kRight)),
                         hn::Or(bit(hn::Lt(y, minus_ew), kBottom), bit(hn::Gt(y, ew), kTop))),
                  hn::Or(bit(hn::Lt(z, hn::Neg(w)), kBack), bit(hn::Gt(z, hn::Zero(df)), kFront)));
}

void OutcodeVertices(const glm::vec3* world, std::size_t n, const glm::mat4& m, bool scissor,
                     float xy_extent, std::uint8_t* codes) {
    const hn::ScalableTag<float> df;
    const hn::RebindToSigned<decltype(df)> di;
    const hn::Rebind<std::uint8_t, decltype(di)> d8;
    const std::size_t lanes = hn::Lanes(df);
    const MatrixLanes<hn::ScalableTag<float>> matrix(df, m);
    // The last vertices pass through here, a vector being longer than what is left.
    HWY_ALIGN float tail[3 * kMaxSimdLanes];
    HWY_ALIGN std::uint8_t tail_codes[kMaxSimdLanes];
    for (std::size_t i = 0; i < n; i += lanes) {
        hn::Vec<decltype(df)> x, y, z;
        const std::size_t count = LoadVec3Lanes(df, world, i, n, tail, x, y, z);
        hn::Vec<decltype(df)> p[4];
        for (int row = 0; row < 4; ++row) p[row] = matrix.Row(row, x, y, z);
        auto code = OutcodeLanes(df, p[0], p[1], p[2], p[3], 1.0f);
        if (scissor) {
            const auto outside = hn::And(OutcodeLanes(df, p[0], p[1], p[2], p[3], xy_extent),
                                         hn::Set(di, kLeft | kRight | kBottom | kTop));
            code = hn::Or(code,
                          hn::IfThenElseZero(hn::Ne(outside, hn::Zero(di)), hn::Set(di, kGuard)));
        }
        const auto bytes = hn::DemoteTo(d8, code);
        if (count == lanes) {
            hn::StoreU(bytes, d8, codes + i);
        } else {
            hn::StoreU(bytes, d8, tail_codes);
            std::copy_n(tail_codes, count, codes + i);
        }
    }
}

}  // namespace HWY_NAMESPACE
}  // namespace tessera
HWY_AFTER_NAMESPACE();

#endif  // TESSERA_GEOMETRY_TRIVIAL_REJECT_INL_H_

// Modeling transformation (section 3.1): the vector kernels, compiled once per SIMD target
// (tessera/simd.h), a vertex a lane. Each takes glm's operations in glm's order (the position's
// (m0 x + m1 y) + (m2 z + m3), the normal's (n0 x + n1 y) + n2 z, its length's square root of
// (x x + y y) + z z, a division a component), so every target gives modeling_transform's
// scalar values bit for bit.
#if defined(TESSERA_GEOMETRY_MODELING_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef TESSERA_GEOMETRY_MODELING_INL_H_
#undef TESSERA_GEOMETRY_MODELING_INL_H_
#else
#define TESSERA_GEOMETRY_MODELING_INL_H_
#endif

#include <algorithm>
#include <cstddef>

#include <hwy/highway.h>

#include "core/limits.h"
#include "geometry/modeling.h"
#include "geometry/vec3_lanes-inl.h"

HWY_BEFORE_NAMESPACE();
namespace tessera {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// n vec3s from `in` through `fn(x, y, z)` (three vectors in, three out) into `out`; the last part
// vector through the stack.
template <class DF, class Fn>
HWY_INLINE void Vec3Lanes(DF df, const glm::vec3* in, std::size_t n, glm::vec3* out, Fn&& fn) {
    const std::size_t lanes = hn::Lanes(df);
    HWY_ALIGN float tail[3 * kMaxSimdLanes];
    for (std::size_t i = 0; i < n; i += lanes) {
        hn::Vec<DF> x, y, z;
        const std::size_t count = LoadVec3Lanes(df, in, i, n, tail, x, y, z);
        fn(x, y, z);
        if (count == lanes) {
            hn::StoreInterleaved3(x, y, z, df, &out[i].x);
        } else {
            hn::StoreInterleaved3(x, y, z, df, tail);
            std::copy_n(tail, 3 * count, &out[i].x);
        }
    }
}

void ModelPositions(const glm::vec3* in, std::size_t n, const glm::mat4& m, glm::vec3* out) {
    const hn::ScalableTag<float> df;
    const MatrixLanes<hn::ScalableTag<float>> matrix(df, m);
    Vec3Lanes(df, in, n, out, [&](auto& x, auto& y, auto& z) {
        const auto px = matrix.Row(0, x, y, z), py = matrix.Row(1, x, y, z),
                   pz = matrix.Row(2, x, y, z);
        x = px, y = py, z = pz;
    });
}

void ModelNormals(const glm::vec3* in, std::size_t n, const glm::mat3& m, glm::vec3* out) {
    const hn::ScalableTag<float> df;
    hn::Vec<decltype(df)> c[3][3];
    for (int col = 0; col < 3; ++col)
        for (int row = 0; row < 3; ++row) c[col][row] = hn::Set(df, m[col][row]);
    Vec3Lanes(df, in, n, out, [&](auto& x, auto& y, auto& z) {
        hn::Vec<decltype(df)> w[3];
        for (int row = 0; row < 3; ++row)
            w[row] = hn::Add(hn::Add(hn::Mul(c[0][row], x), hn::Mul(c[1][row], y)),
                             hn::Mul(c[2][row], z));
        const auto len = hn::Sqrt(
            hn::Add(hn::Add(hn::Mul(w[0], w[0]), hn::Mul(w[1], w[1])), hn::Mul(w[2], w[2])));
        // len > 0 ? w / len : 0, NaN (which is not > 0) giving 0 as there.
        const auto unit = hn::Gt(len, hn::Zero(df));
        x = hn::IfThenElseZero(unit, hn::Div(w[0], len));
        y = hn::IfThenElseZero(unit, hn::Div(w[1], len));
        z = hn::IfThenElseZero(unit, hn::Div(w[2], len));
    });
}

}  // namespace HWY_NAMESPACE
}  // namespace tessera
HWY_AFTER_NAMESPACE();

#endif  // TESSERA_GEOMETRY_MODELING_INL_H_

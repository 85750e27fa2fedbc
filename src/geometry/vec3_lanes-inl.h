// The geometry kernels' vertices in vector lanes, a vertex a lane, per SIMD target
// (tessera/simd.h): their loads from glm::vec3 arrays and glm's matrix product.
#if defined(TESSERA_GEOMETRY_VEC3_LANES_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef TESSERA_GEOMETRY_VEC3_LANES_INL_H_
#undef TESSERA_GEOMETRY_VEC3_LANES_INL_H_
#else
#define TESSERA_GEOMETRY_VEC3_LANES_INL_H_
#endif

#include <algorithm>
#include <cstddef>

#include <hwy/highway.h>
#include <glm/glm.hpp>

HWY_BEFORE_NAMESPACE();
namespace tessera {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// Vertices in[i ..) of n as x, y and z lanes; returns how many are real (a vector's worth, or
// what is left). A last part vector is read through `tail` (3 lanes' floats), zeros after it.
template <class DF>
HWY_INLINE std::size_t LoadVec3Lanes(DF df, const glm::vec3* in, std::size_t i, std::size_t n,
                                     float* tail, hn::Vec<DF>& x, hn::Vec<DF>& y, hn::Vec<DF>& z) {
    const std::size_t lanes = hn::Lanes(df);
    const std::size_t count = std::min(lanes, n - i);
    const float* from = &in[i].x;
    if (count < lanes) {
        std::fill(tail, tail + 3 * lanes, 0.0f);
        std::copy_n(from, 3 * count, tail);
        from = tail;
    }
    hn::LoadInterleaved3(df, from, x, y, z);
    return count;
}

// A 4x4 matrix's elements as vectors, m[col][row] each in every lane.
template <class DF>
struct MatrixLanes {
    hn::Vec<DF> m[4][4];
    MatrixLanes(DF df, const glm::mat4& matrix) {
        for (int col = 0; col < 4; ++col)
            for (int row = 0; row < 4; ++row) m[col][row] = hn::Set(df, matrix[col][row]);
    }
    // Row `row` of matrix * vec4(x, y, z, 1) as glm computes it: (m0 x + m1 y) + (m2 z + m3),
    // the last term m3 * 1, which is m3.
    HWY_INLINE hn::Vec<DF> Row(int row, hn::Vec<DF> x, hn::Vec<DF> y, hn::Vec<DF> z) const {
        return hn::Add(hn::Add(hn::Mul(m[0][row], x), hn::Mul(m[1][row], y)),
                       hn::Add(hn::Mul(m[2][row], z), m[3][row]));
    }
};

}  // namespace HWY_NAMESPACE
}  // namespace tessera
HWY_AFTER_NAMESPACE();

#endif  // TESSERA_GEOMETRY_VEC3_LANES_INL_H_

// The geometry kernels' loads of vertices (glm::vec3 arrays) into vector lanes, a vertex a lane,
// per SIMD target (tessera/simd.h).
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

}  // namespace HWY_NAMESPACE
}  // namespace tessera
HWY_AFTER_NAMESPACE();

#endif  // TESSERA_GEOMETRY_VEC3_LANES_INL_H_

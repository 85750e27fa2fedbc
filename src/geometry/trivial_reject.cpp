// Trivial accept/reject (section 3.2): outcodes, AND = reject, OR = needs clipping; the
// vertices' outcodes by the vector kernel of trivial_reject-inl.h.
#include "geometry/trivial_reject.h"

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "geometry/trivial_reject.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
#include <hwy/highway.h>

#include "geometry/trivial_reject-inl.h"

#if HWY_ONCE
#include <algorithm>

namespace tessera {

HWY_EXPORT(OutcodeVertices);

void outcode_vertices(std::span<const glm::vec3> world, const glm::mat4& world_to_clip,
                      const ClipPlanes& planes, std::span<std::uint8_t> codes) {
    HWY_DYNAMIC_DISPATCH(OutcodeVertices)
    (world.data(), world.size(), world_to_clip, planes.mode == ClipMode::Scissor, planes.xy_extent,
     codes.data());
}

TrivialRejectResult trivial_reject(std::span<const glm::vec3> world,
                                   std::span<const Triangle> triangles,
                                   const glm::mat4& world_to_clip, const ClipPlanes& planes,
                                   std::span<std::uint8_t> codes, std::span<TriangleClass> classes,
                                   std::span<std::uint8_t> used) {
    const bool scissor = planes.mode == ClipMode::Scissor;
    outcode_vertices(world, world_to_clip, planes, codes);
    std::fill(used.begin(), used.end(), std::uint8_t{0});
    const std::uint8_t clip_bits = scissor ? (kFront | kGuard) : 0x3f;
    TrivialRejectResult r;
    for (std::size_t t = 0; t < triangles.size(); ++t) {
        const Triangle& tri = triangles[t];
        const std::uint8_t c0 = codes[tri.v[0]], c1 = codes[tri.v[1]], c2 = codes[tri.v[2]];
        if ((c0 & c1 & c2 & 0x3f) != 0) {
            classes[t] = TriangleClass::Reject;
            ++r.rejected;
            continue;
        }
        const bool needs_clip = ((c0 | c1 | c2) & clip_bits) != 0;
        classes[t] = needs_clip ? TriangleClass::Clip : TriangleClass::Accept;
        ++(needs_clip ? r.clipped : r.accepted);
        used[tri.v[0]] = used[tri.v[1]] = used[tri.v[2]] = 1;
    }
    return r;
}

}  // namespace tessera
#endif  // HWY_ONCE

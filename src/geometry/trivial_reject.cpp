// Trivial accept/reject (section 3.2): outcodes, AND = reject, OR = needs clipping.
#include "geometry/trivial_reject.h"

#include <algorithm>

namespace tessera {

std::uint8_t outcode(const glm::vec4& p, float e) {
    std::uint8_t code = 0;
    if (p.x < -e * p.w) code |= kLeft;
    if (p.x > e * p.w) code |= kRight;
    if (p.y < -e * p.w) code |= kBottom;
    if (p.y > e * p.w) code |= kTop;
    if (p.z < -p.w) code |= kBack;
    if (p.z > 0.0f) code |= kFront;
    return code;
}

TrivialRejectResult trivial_reject(std::span<const glm::vec3> world,
                                   std::span<const Triangle> triangles,
                                   const glm::mat4& world_to_clip, const ClipPlanes& planes,
                                   std::span<std::uint8_t> codes, std::span<TriangleClass> classes,
                                   std::span<std::uint8_t> used) {
    // Bits 0-5: the view volume (for rejection). When scissoring, bit 6 says the vertex lies
    // outside the guard band, the only x/y planes that mode clips against.
    const bool scissor = planes.mode == ClipMode::Scissor;
    for (std::size_t i = 0; i < world.size(); ++i) {
        const glm::vec4 p = world_to_clip * glm::vec4(world[i], 1.0f);
        std::uint8_t c = outcode(p, 1.0f);
        if (scissor && (outcode(p, planes.xy_extent) & (kLeft | kRight | kBottom | kTop)) != 0)
            c |= kGuard;
        codes[i] = c;
    }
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

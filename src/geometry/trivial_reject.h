// Trivial accept/reject (section 3.2): before lighting, so that lighting runs only for vertices
// of triangles that may be seen. Each vertex gets an outcode against the six planes of the
// canonical view volume; a triangle whose three outcodes share a bit lies wholly outside that
// plane and is rejected; one whose outcodes are all zero lies inside and skips clipping.
#pragma once

#include <cstdint>
#include <span>

#include <glm/glm.hpp>

#include "geometry/types.h"

namespace tessera {

// Outcode bits, one per plane of -w <= x <= w, -w <= y <= w, -w <= z <= 0.
enum OutcodeBit : std::uint8_t {
    kLeft = 1,
    kRight = 2,
    kBottom = 4,
    kTop = 8,
    kBack = 16,
    kFront = 32,
    kGuard = 64,  // outside the guard band (scissor mode only)
};

// The planes a vertex is tested against. `extent` scales the x and y planes: 1 for the view
// volume, the guard band's size for the scissor mode's clipping planes.
inline std::uint8_t outcode(const glm::vec4& clip, float xy_extent = 1.0f) {
    // Branch-free: a vertex's six comparisons as bits.
    const float e = xy_extent;
    return static_cast<std::uint8_t>(
        (clip.x < -e * clip.w ? kLeft : 0) | (clip.x > e * clip.w ? kRight : 0) |
        (clip.y < -e * clip.w ? kBottom : 0) | (clip.y > e * clip.w ? kTop : 0) |
        (clip.z < -clip.w ? kBack : 0) | (clip.z > 0.0f ? kFront : 0));
}

// Each vertex's outcode, world space to clip coordinates by `world_to_clip`: bits 0-5 the view
// volume (for rejection); when scissoring, bit 6 (kGuard) where the vertex lies outside the guard
// band, the only x/y planes that mode clips against. The same codes as outcode() of glm's
// product for every vertex, in vector lanes.
void outcode_vertices(std::span<const glm::vec3> world, const glm::mat4& world_to_clip,
                      const ClipPlanes& planes, std::span<std::uint8_t> codes);

struct TrivialRejectResult {
    std::uint64_t rejected = 0, accepted = 0, clipped = 0;
};

// Classifies every triangle. A triangle is rejected against the view volume. It is accepted
// whole when it needs no clipping against the planes clipping will use: the view volume, or,
// when scissoring, only the front plane and the guard band (planes.xy_extent).
// Writes each vertex's outcode to `codes` (clipping reads them) and marks in `used` the
// vertices of triangles that are not rejected.
TrivialRejectResult trivial_reject(std::span<const glm::vec3> world,
                                   std::span<const Triangle> triangles,
                                   const glm::mat4& world_to_clip, const ClipPlanes& planes,
                                   std::span<std::uint8_t> codes, std::span<TriangleClass> classes,
                                   std::span<std::uint8_t> used);

}  // namespace tessera

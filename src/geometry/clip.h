// Clipping (section 3.5.2): homogeneous Sutherland-Hodgman against the planes of the canonical
// view volume, -w <= x <= w, -w <= y <= w, -w <= z <= 0. In scissor mode only the front plane (so
// that w > 0 after it) and the guard-band planes x, y = +-e w are clipped; the viewport's own
// edges are left to the rasterizer, which never produces a pixel outside them.
#pragma once

#include <cstdint>

#include "core/limits.h"
#include "geometry/types.h"

namespace tessera {

// Where each plane comes from; a clipped polygon's vertex is an original one or a new one.
inline constexpr std::uint32_t kNewVertex = 0xffffffffu;

struct ClippedPolygon {
    ClipVertex v[kMaxClippedVertices];
    std::uint32_t source[kMaxClippedVertices];  // original vertex index, or kNewVertex
    int count = 0;
};

// The clipping planes of one mode: which outcode bits select a plane and how far the x/y planes
// lie (1 = the view volume).
struct ClipPlanes {
    std::uint8_t mask;   // OutcodeBit set of planes that are clipped against
    float xy_extent;
};
ClipPlanes clip_planes(ClipMode mode, int viewport_width, int viewport_height);

// Clips triangle (a, b, c) with original indices ia, ib, ic against the planes in
// `planes.mask & crossing` (the OR of the vertices' outcodes: planes no vertex is outside of
// need no pass). Polygons with fewer than three vertices left are empty.
void clip_triangle(const ClipVertex& a, const ClipVertex& b, const ClipVertex& c,
                   const std::uint32_t idx[3], std::uint8_t crossing, const ClipPlanes& planes,
                   ClippedPolygon& out);

// The signed distance of a point from a clip plane, >= 0 inside.
float plane_distance(const glm::vec4& p, int plane_bit_index, float xy_extent);

}  // namespace tessera

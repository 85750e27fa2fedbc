// Clipping (section 3.5.2): homogeneous Sutherland-Hodgman against the planes of the canonical
// view volume, -w <= x <= w, -w <= y <= w, -w <= z <= 0. In scissor mode only the front plane (so
// that w > 0 after it) and the guard-band planes x, y = +-e w are clipped; the viewport's own
// edges are left to the rasterizer, which never produces a pixel outside them. The clipper works
// on the triangle's world-space corners, with the planes taken back to world space, in double:
// there a triangle of any finite size has exact corners, and each new point is met exactly
// enough to land within a small fraction of a pixel (clip.cpp says how), however far the corners.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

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

// The planes of `mode`, for corners given in the space `to_clip` maps to clip coordinates (the
// world-to-clip matrix; the identity for corners in clip coordinates).
ClipPlanes clip_planes(ClipMode mode, int viewport_width, int viewport_height,
                       const glm::mat4& to_clip = glm::mat4(1.0f));

// Clips triangle (a, b, c) with original indices ia, ib, ic against the planes in
// `planes.mask & crossing` (the OR of the vertices' outcodes: planes no vertex is outside of
// need no pass). The corners' positions are in the planes' space (world, w = 1); the polygon's
// are clip coordinates. Polygons with fewer than three vertices left are empty.
void clip_triangle(const ClipVertex& a, const ClipVertex& b, const ClipVertex& c,
                   const std::uint32_t idx[3], std::uint8_t crossing, const ClipPlanes& planes,
                   ClippedPolygon& out);

struct ClipCounters {
    std::uint64_t clipped_away = 0;   // triangles clipped to nothing
    std::uint64_t from_clipping = 0;  // fan triangles made of clipped polygons
};

// Section 3.5 for one object: the triangles trivial reject accepted pass through; those it marked
// Clip are clipped (their vertices' outcodes in `codes`, world positions in `world`, clip
// coordinates in `clip` and attributes in `out.attributes`) and the convex polygons fanned into
// triangles. New
// vertices are appended to `clip`, `used` and `out.attributes`; `face_lit` (flat shading, else
// empty) gives every triangle a fan makes its face's colour.
ClipCounters clip_object(std::span<const Triangle> triangles,
                         std::span<const TriangleClass> classes,
                         std::span<const std::uint8_t> codes, std::span<const glm::vec4> face_lit,
                         std::span<const glm::vec3> world, const ClipPlanes& planes,
                         FrameVector<glm::vec4>& clip, FrameVector<std::uint8_t>& used,
                         GeometryOutput& out);

// The attributes a fraction t of the way from a to b: a new vertex's where an edge (or a line)
// crosses a plane.
inline VertexAttributes interpolate(const VertexAttributes& a, const VertexAttributes& b, float t) {
    VertexAttributes r;
    r.colour = a.colour + t * (b.colour - a.colour);
    r.uv = a.uv + t * (b.uv - a.uv);
    r.normal = a.normal + t * (b.normal - a.normal);
    r.position = a.position + t * (b.position - a.position);
    return r;
}

// The signed distance of a point from a clip plane, >= 0 inside.
float plane_distance(const glm::vec4& p, int plane_bit_index, float xy_extent);

}  // namespace tessera

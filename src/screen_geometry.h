// What the geometry half (chapter 3) hands the rasterization half (chapter 4): per object, its
// vertices in screen space with their attributes and the triangles indexing them, the arrow
// between the two halves of figure 2.1. Both halves include this header and nothing of each
// other's.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "core/frame_heap.h"
#include "tessera/options.h"

namespace tessera {

// What every vertex carries besides its position, and what clipping interpolates.
struct VertexAttributes {
    glm::vec4 colour;    // lit colour, linear RGBA in [0,1]; per-pixel shading: the unlit Od
    glm::vec2 uv;        // texture coordinates (0 when the mesh has none)
    glm::vec3 normal;    // world space, per-pixel shading only (else 0): not unit after clipping
    glm::vec3 position;  // world space, per-pixel shading only (else 0)
};

// Output of division by w and the viewport mapping (section 3.6).
struct ScreenVertex {
    float x, y;   // pixels, origin at the top-left corner of the image, y down
    float z;      // window depth in [0,1], 0 at the front plane
    float inv_w;  // 1/w, for perspective-correct interpolation
};

// Where a stippled segment's fragment count starts (raster/stencil.h): the major axis (0 x, 1 y;
// -1 for a primitive that is no stippled segment), its first vertex's coordinates on it and on
// the minor axis (pixels, the image's frame), the direction it runs (+1, -1), the minor axis'
// change per pixel along the major one, whether it is drawn as a rectangle (anti-aliased), and
// the count its strip reached before it (0 for a segment that starts a strip or stands alone).
// Beside the primitives, indexed like them.
struct LineStippleStart {
    float start;
    std::int8_t axis;
    std::int8_t dir;
    bool rectangle;
    float minor;
    float slope;
    std::uint32_t counter;
};
inline constexpr LineStippleStart kNoStipple{0.0f, -1, 1, false, 0.0f, 0.0f, 0};

// Three indices into an object's screen vertices, as the mesh wound them.
struct IndexTriangle {
    std::uint32_t v[3];
};

// One object after the geometry half: what setup assembles into primitives.
struct GeometryOutput {
    explicit GeometryOutput(FrameHeap* heap = nullptr)
        : vertices(FrameAllocator<ScreenVertex>(heap)),
          attributes(FrameAllocator<VertexAttributes>(heap)),
          triangles(FrameAllocator<IndexTriangle>(heap)),
          face_colours(FrameAllocator<glm::vec4>(heap)),
          sources(FrameAllocator<std::uint32_t>(heap)),
          stipple_starts(FrameAllocator<LineStippleStart>(heap)) {}

    FrameVector<ScreenVertex> vertices;
    FrameVector<VertexAttributes> attributes;  // one per vertex
    FrameVector<IndexTriangle> triangles;      // accepted and clipped-fan triangles
    FrameVector<glm::vec4> face_colours;       // one per triangle when flat shaded, else empty
    // One per triangle when `record_sources`: the index of the mesh triangle it is (or is a
    // clipped piece of), for the outputs that name triangles; else empty.
    FrameVector<std::uint32_t> sources;
    bool record_sources = false;
    // With a stippled material: one per triangle from quads_from on, for its segment (points'
    // quads after the segments' have none); else empty.
    FrameVector<LineStippleStart> stipple_starts;
    // The triangles from here on are lines' and points' quads (raster/line_setup.h): never culled,
    // since a line has no facing.
    std::size_t quads_from = kNoQuads;
    static constexpr std::size_t kNoQuads = ~std::size_t{0};
    std::uint32_t material = 0;
    Shading shading = Shading::Gouraud;  // the material's, or the scene's

    void clear() {
        vertices.clear();
        attributes.clear();
        triangles.clear();
        face_colours.clear();
        sources.clear();
        stipple_starts.clear();
        quads_from = kNoQuads;
    }
};

}  // namespace tessera

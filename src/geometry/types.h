// Value types passed between the geometry stages (thesis chapter 3). Each object keeps the
// shared-vertex layout of chapter 2 through every stage: per-vertex lists plus a triangle list
// indexing them. Clipping appends the vertices it makes to the lists.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "screen_geometry.h"
#include "tessera/scene.h"

namespace tessera {

// Output of the modeling transformation (section 3.1).
struct WorldMesh {
    explicit WorldMesh(FrameHeap* heap = nullptr)
        : positions(FrameAllocator<glm::vec3>(heap)), normals(FrameAllocator<glm::vec3>(heap)) {}
    FrameVector<glm::vec3> positions;  // world space
    FrameVector<glm::vec3> normals;    // world space, unit length (empty if the mesh has none)
};

// Section 3.2: what trivial accept/reject decides for each triangle.
enum class TriangleClass : std::uint8_t { Reject, Accept, Clip };

// A vertex entering clipping (its position in the clip planes' space: world, w = 1) or leaving it
// (in homogeneous clip coordinates, the canonical view volume of section 3.5,
// -w <= x,y <= w, -w <= z <= 0), with its attributes.
struct ClipVertex {
    glm::vec4 position;
    VertexAttributes attr;
};

// The clipping planes of one mode (clip.h's clip_planes): which outcode bits select a plane, how
// far the x/y planes lie (1 = the view volume; scissoring: the guard band), and the planes in
// the space the clipper receives its corners in (world space: each clip-space plane through the
// world-to-clip matrix), where a triangle's corners are exact.
struct ClipPlanes {
    ClipMode mode = ClipMode::Clip;
    std::uint8_t mask = 0x3f;  // OutcodeBit set of planes that are clipped against
    float xy_extent = 1.0f;
    glm::dmat4 to_clip{1.0};   // the corners' space -> clip coordinates
    glm::dvec4 plane[6] = {};  // in the corners' space, in outcode bit order; >= 0 inside
};

}  // namespace tessera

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

// A vertex in homogeneous clip coordinates (the canonical view volume of section 3.5,
// -w <= x,y <= w, -w <= z <= 0) with its attributes.
struct ClipVertex {
    glm::vec4 position;
    VertexAttributes attr;
};

// The clipping planes of one mode (clip.h's clip_planes): which outcode bits select a plane and
// how far the x/y planes lie (1 = the view volume; scissoring: the guard band).
struct ClipPlanes {
    ClipMode mode;
    std::uint8_t mask;  // OutcodeBit set of planes that are clipped against
    float xy_extent;
};

}  // namespace tessera

// Value types passed between the geometry stages (thesis chapter 3). Each object keeps the
// shared-vertex layout of chapter 2 through every stage: per-vertex lists plus a triangle list
// indexing them. Clipping appends the vertices it makes to the lists.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "tessera/scene.h"

namespace tessera {

// What every vertex carries besides its position, and what clipping interpolates. Later stages
// (textures, per-pixel lighting) add their attributes here.
struct VertexAttributes {
    glm::vec4 colour;    // lit colour, linear RGBA in [0,1]; per-pixel shading: the unlit Od
    glm::vec2 uv;        // texture coordinates (0 when the mesh has none)
    glm::vec3 normal;    // world space, per-pixel shading only (else 0): not unit after clipping
    glm::vec3 position;  // world space, per-pixel shading only (else 0)
};

// Output of the modeling transformation (section 3.1).
struct WorldMesh {
    std::vector<glm::vec3> positions;  // world space
    std::vector<glm::vec3> normals;    // world space, unit length (empty if the mesh has none)
};

// Section 3.2: what trivial accept/reject decides for each triangle.
enum class TriangleClass : std::uint8_t { Reject, Accept, Clip };

// A vertex in homogeneous clip coordinates (the canonical view volume of section 3.5,
// -w <= x,y <= w, -w <= z <= 0) with its attributes.
struct ClipVertex {
    glm::vec4 position;
    VertexAttributes attr;
};

// Output of division by w and the viewport mapping (section 3.6).
struct ScreenVertex {
    float x, y;   // pixels, origin at the top-left corner of the image, y down
    float z;      // window depth in [0,1], 0 at the front plane
    float inv_w;  // 1/w, for perspective-correct interpolation
};

// One object after the geometry half: what the binning stage assembles into primitives.
struct GeometryOutput {
    std::vector<ScreenVertex> vertices;
    std::vector<VertexAttributes> attributes;  // one per vertex
    std::vector<Triangle> triangles;           // accepted and clipped-fan triangles
    std::vector<glm::vec4> face_colours;       // one per triangle when flat shaded, else empty
    std::uint32_t material = 0;
    Shading shading = Shading::Gouraud;        // the material's, or the scene's

    void clear() {
        vertices.clear();
        attributes.clear();
        triangles.clear();
        face_colours.clear();
    }
};

}  // namespace tessera

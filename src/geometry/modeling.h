// Modeling transformation (section 3.1): object-space vertices and normals -> world space through
// one composite matrix per object; normals through its inverse transpose.
#pragma once

#include <cstddef>

#include <glm/glm.hpp>

#include "geometry/types.h"

namespace tessera {

// Composite matrices for the object: `transform` itself, and the normal matrix.
struct ModelingMatrices {
    glm::mat4 position;
    glm::mat3 normal;  // inverse transpose of the upper 3x3
};
ModelingMatrices modeling_matrices(const glm::mat4& transform);

// Transforms every vertex (and normal, if the mesh has them) into `out`, reusing its memory.
void modeling_transform(const Mesh& mesh, const ModelingMatrices& m, WorldMesh& out);

// The world-space unit normal of triangle `t` of `mesh` under `transform`, on its front side
// (counter-clockwise corners), from the transformed corners in double; zero for a triangle that
// has no area in float, and for `t` past the triangles (a line's or a point's quad).
glm::vec3 world_face_normal(const Mesh& mesh, std::size_t t, const glm::mat4& transform);

}  // namespace tessera

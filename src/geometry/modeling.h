// Modeling transformation (section 3.1): object-space vertices and normals -> world space through
// one composite matrix per object; normals through its inverse transpose.
#pragma once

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

}  // namespace tessera

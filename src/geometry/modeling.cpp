// Modeling transformation (section 3.1): object space -> world space; the vertices and normals
// by the vector kernels of modeling-inl.h.
#include "geometry/modeling.h"

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "geometry/modeling.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
#include <hwy/highway.h>

#include "geometry/modeling-inl.h"

#if HWY_ONCE
#include <glm/gtc/matrix_inverse.hpp>

namespace tessera {

HWY_EXPORT(ModelPositions);
HWY_EXPORT(ModelNormals);

ModelingMatrices modeling_matrices(const glm::mat4& transform) {
    return {transform, glm::inverseTranspose(glm::mat3(transform))};
}

void modeling_transform(const Mesh& mesh, const ModelingMatrices& m, WorldMesh& out) {
    const std::size_t n = mesh.positions.size();
    out.positions.resize(n);
    HWY_DYNAMIC_DISPATCH(ModelPositions)
    (mesh.positions.data(), n, m.position, out.positions.data());
    // Normals re-normalized: a scale in the transform changes their length, and lighting needs
    // unit normals.
    out.normals.resize(mesh.normals.size());
    HWY_DYNAMIC_DISPATCH(ModelNormals)
    (mesh.normals.data(), mesh.normals.size(), m.normal, out.normals.data());
}

glm::vec3 world_face_normal(const Mesh& mesh, std::size_t t, const glm::mat4& transform) {
    if (t >= mesh.triangles.size()) return glm::vec3(0.0f);  // a line or a point: no face
    const glm::dmat4 m(transform);
    glm::dvec3 w[3];
    for (int k = 0; k < 3; ++k)
        w[k] = glm::dvec3(m * glm::dvec4(glm::dvec3(mesh.positions[mesh.triangles[t].v[k]]), 1.0));
    const glm::dvec3 n = glm::cross(w[1] - w[0], w[2] - w[0]);
    const double len = glm::length(n);
    return len > 0.0 ? glm::vec3(n / len) : glm::vec3(0.0f);
}

}  // namespace tessera
#endif  // HWY_ONCE

// Modeling transformation (section 3.1): object space -> world space.
#include "geometry/modeling.h"

#include <glm/gtc/matrix_inverse.hpp>

namespace tessera {

ModelingMatrices modeling_matrices(const glm::mat4& transform) {
    return {transform, glm::inverseTranspose(glm::mat3(transform))};
}

void modeling_transform(const Mesh& mesh, const ModelingMatrices& m, WorldMesh& out) {
    const std::size_t n = mesh.positions.size();
    out.positions.resize(n);
    for (std::size_t i = 0; i < n; ++i)
        out.positions[i] = glm::vec3(m.position * glm::vec4(mesh.positions[i], 1.0f));
    out.normals.resize(mesh.normals.size());
    for (std::size_t i = 0; i < mesh.normals.size(); ++i) {
        // Re-normalize: a scale in the transform changes the normal's length, and lighting
        // needs unit normals.
        const glm::vec3 w = m.normal * mesh.normals[i];
        const float len = glm::length(w);
        out.normals[i] = len > 0.0f ? w / len : glm::vec3(0.0f);
    }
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

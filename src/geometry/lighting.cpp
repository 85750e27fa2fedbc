// Lighting at vertices and faces (section 3.3, equations 3.1 and 3.2), with the material's
// reflection model of section 1.8 (lighting/reflectance.cpp).
#include "geometry/lighting.h"

#include <algorithm>

namespace tessera {

std::uint64_t light_vertices(std::span<const glm::vec3> positions,
                             std::span<const glm::vec3> normals, std::span<const glm::vec4> colours,
                             std::span<const std::uint8_t> used, const LightingMaterial& m,
                             const LightingEnvironment& env, std::span<glm::vec4> out) {
    const glm::vec4 material_od(m.od, 1.0f);
    std::uint64_t lit = 0;
    for (std::size_t i = 0; i < positions.size(); ++i) {
        if (!used[i]) continue;
        ++lit;
        const glm::vec4 od = colours.empty() ? material_od : colours[i];
        if (normals.empty()) {
            out[i] =
                glm::vec4(glm::clamp(m.emission + env.ambient * m.ka * glm::vec3(od), 0.0f, 1.0f),
                          od.a * m.alpha);
        } else {
            out[i] = light_point(positions[i], normals[i], od, m, env);
        }
    }
    return lit;
}

std::uint64_t unlit_vertices(std::span<const glm::vec4> colours, std::span<const std::uint8_t> used,
                             const LightingMaterial& m, std::span<glm::vec4> out) {
    const glm::vec4 material_od(m.od, 1.0f);
    std::uint64_t n = 0;
    for (std::size_t i = 0; i < used.size(); ++i) {
        if (!used[i]) continue;
        ++n;
        const glm::vec4 od = colours.empty() ? material_od : colours[i];
        out[i] = glm::vec4(glm::clamp(glm::vec3(od) + m.emission, 0.0f, 1.0f), od.a * m.alpha);
    }
    return n;
}

void light_faces(std::span<const glm::vec3> positions, std::span<const Triangle> triangles,
                 std::span<const TriangleClass> classes, std::span<const glm::vec4> colours,
                 const LightingMaterial& m, const LightingEnvironment& env,
                 std::span<glm::vec4> out) {
    const glm::vec4 material_od(m.od, 1.0f);
    for (std::size_t t = 0; t < triangles.size(); ++t) {
        if (classes[t] == TriangleClass::Reject) continue;
        const Triangle& tri = triangles[t];
        const glm::vec3 p0 = positions[tri.v[0]], p1 = positions[tri.v[1]],
                        p2 = positions[tri.v[2]];
        const glm::vec3 c = glm::cross(p1 - p0, p2 - p0);
        const float len = glm::length(c);
        const glm::vec3 n = len > 0.0f ? c / len : glm::vec3(0.0f, 0.0f, 1.0f);
        const glm::vec4 od =
            colours.empty() ? material_od
                            : (colours[tri.v[0]] + colours[tri.v[1]] + colours[tri.v[2]]) / 3.0f;
        out[t] = light_point((p0 + p1 + p2) / 3.0f, n, od, m, env);
    }
}

void vertex_attributes(const Mesh& mesh, const WorldMesh& world, std::span<const glm::vec4> lit,
                       std::span<const std::uint8_t> used, const LightingMaterial& m,
                       bool per_pixel, std::span<VertexAttributes> out) {
    const bool has_uv = !mesh.texcoords.empty();
    const glm::vec4 material_od(m.od, 1.0f);
    for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
        if (!used[i]) continue;
        const glm::vec2 uv = has_uv ? mesh.texcoords[i] : glm::vec2(0.0f);
        if (per_pixel) {
            glm::vec4 od = mesh.colours.empty() ? material_od : mesh.colours[i];
            od.a = std::clamp(od.a * m.alpha, 0.0f, 1.0f);
            out[i] = {od, uv, world.normals[i], world.positions[i]};
        } else {
            out[i] = {lit[i], uv, glm::vec3(0.0f), glm::vec3(0.0f)};
        }
    }
}

}  // namespace tessera

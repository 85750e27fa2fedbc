// Lighting at vertices and faces (section 3.3, equations 3.1 and 3.2), with the material's
// reflection model of section 1.8 (lighting/reflectance.cpp); the vertices of the common case in
// the vector kernel of lighting-inl.h.
#include "geometry/lighting.h"

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "geometry/lighting.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
#include <hwy/highway.h>

#include "geometry/lighting-inl.h"

#if HWY_ONCE
#include <algorithm>

namespace tessera {

HWY_EXPORT(LightBlock);
HWY_EXPORT(LightBlockLanes);

bool lit_in_lanes(const LightingMaterial& m, const LightingEnvironment& env) {
    if (m.model != LightingModel::Phong && m.model != LightingModel::Blinn) return false;
    return std::none_of(env.lights.begin(), env.lights.end(), [&](const LightSource& light) {
        return light.spot || (light.shadow >= 0 && env.shadows != nullptr);
    });
}

void light_points(const glm::vec3* positions, const glm::vec3* normals, const glm::vec4* od,
                  std::size_t n, const LightingMaterial& m, const LightingEnvironment& env,
                  glm::vec4* out) {
    const std::size_t lanes = HWY_DYNAMIC_DISPATCH(LightBlockLanes)();
    std::size_t i = 0;
    for (; i + lanes <= n; i += lanes) HWY_DYNAMIC_DISPATCH(LightBlock)
    (positions + i, normals + i, od + i, m, env, lanes, &out[i].x);
    if (i == n) return;
    // The last part block (a run along a row is mostly shorter than a vector): its points in a
    // whole block, the last one repeated in the lanes past them, whose results are dropped.
    glm::vec3 p[16], nrm[16];
    glm::vec4 o[16], lit[16];
    for (std::size_t k = 0; k < lanes; ++k) {
        const std::size_t from = std::min(i + k, n - 1);
        p[k] = positions[from];
        nrm[k] = normals[from];
        o[k] = od[from];
    }
    HWY_DYNAMIC_DISPATCH(LightBlock)(p, nrm, o, m, env, n - i, &lit[0].x);
    std::copy(lit, lit + (n - i), out + i);
}

std::uint64_t light_vertices(std::span<const glm::vec3> positions,
                             std::span<const glm::vec3> normals, std::span<const glm::vec4> colours,
                             std::span<const std::uint8_t> used, const LightingMaterial& m,
                             const LightingEnvironment& env, std::span<glm::vec4> out) {
    if (normals.empty() || !lit_in_lanes(m, env))
        return light_vertices_reference(positions, normals, colours, used, m, env, out);
    const std::size_t lanes = HWY_DYNAMIC_DISPATCH(LightBlockLanes)();
    const std::size_t whole = positions.size() / lanes * lanes;
    std::uint64_t lit = 0;
    alignas(64) float block[4 * 16];
    for (std::size_t i = 0; i < whole; i += lanes) {
        const auto first = used.begin() + static_cast<std::ptrdiff_t>(i);
        if (std::none_of(first, first + static_cast<std::ptrdiff_t>(lanes),
                         [](std::uint8_t u) { return u != 0; }))
            continue;
        HWY_DYNAMIC_DISPATCH(LightBlock)
        (positions.data() + i, normals.data() + i, colours.empty() ? nullptr : colours.data() + i,
         m, env, lanes, block);
        for (std::size_t k = 0; k < lanes; ++k) {
            if (!used[i + k]) continue;
            ++lit;
            out[i + k] =
                glm::vec4(block[4 * k], block[4 * k + 1], block[4 * k + 2], block[4 * k + 3]);
        }
    }
    // The last part block, a vertex at a time.
    const auto tail = [&](auto s) { return s.empty() ? s : s.subspan(whole); };
    return lit + light_vertices_reference(tail(positions), tail(normals), tail(colours), tail(used),
                                          m, env, tail(out));
}

std::uint64_t light_vertices_reference(std::span<const glm::vec3> positions,
                                       std::span<const glm::vec3> normals,
                                       std::span<const glm::vec4> colours,
                                       std::span<const std::uint8_t> used,
                                       const LightingMaterial& m, const LightingEnvironment& env,
                                       std::span<glm::vec4> out) {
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
#endif  // HWY_ONCE

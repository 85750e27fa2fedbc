// Environment mapping (section 1.2.4): reflection vectors, sphere- and cube-map coordinates and
// their mip-mapped lookup, for the visible pixels of reflective primitives.
#include "raster/environment_map.h"

#include <cmath>

#include "raster/texture_level.h"

namespace tessera {

glm::vec2 sphere_map_coordinates(const glm::vec3& r) {
    const float m = 2.0f * std::sqrt(r.x * r.x + r.y * r.y + (r.z + 1.0f) * (r.z + 1.0f));
    // r = (0, 0, -1), straight back at the viewer, is the whole rim of the map: any point of it.
    if (!(m > 0.0f)) return {1.0f, 0.5f};
    return {r.x / m + 0.5f, r.y / m + 0.5f};
}

namespace {

// Table 3.21: sc, tc and ma of each face.
inline glm::vec3 face_axes(int face, const glm::vec3& r) {
    switch (face) {
        case 0: return {-r.z, -r.y, r.x};
        case 1: return {r.z, -r.y, -r.x};
        case 2: return {r.x, r.z, r.y};
        case 3: return {r.x, -r.z, -r.y};
        case 4: return {r.x, -r.y, r.z};
        default: return {-r.x, -r.y, -r.z};
    }
}

}  // namespace

glm::vec2 cube_face_coordinates(int face, const glm::vec3& r) {
    const glm::vec3 a = face_axes(face, r);
    const float ma = std::abs(a.z);
    if (!(ma > 0.0f)) return {0.5f, 0.5f};
    return {(a.x / ma + 1.0f) * 0.5f, (a.y / ma + 1.0f) * 0.5f};
}

glm::vec3 cube_face_direction(int face, float sc, float tc) {
    static const glm::vec3 kMajor[6] = {{1, 0, 0},  {-1, 0, 0}, {0, 1, 0},
                                        {0, -1, 0}, {0, 0, 1},  {0, 0, -1}};
    static const glm::vec3 kS[6] = {{0, 0, -1}, {0, 0, 1}, {1, 0, 0},
                                    {1, 0, 0},  {1, 0, 0}, {-1, 0, 0}};
    static const glm::vec3 kT[6] = {{0, -1, 0}, {0, -1, 0}, {0, 0, 1},
                                    {0, 0, -1}, {0, -1, 0}, {0, -1, 0}};
    return kMajor[face] + sc * kS[face] + tc * kT[face];
}

CubeLookup cube_map_coordinates(const glm::vec3& r) {
    const float ax = std::abs(r.x), ay = std::abs(r.y), az = std::abs(r.z);
    int face;
    if (ax >= ay && ax >= az)
        face = r.x >= 0.0f ? 0 : 1;
    else if (ay >= az)
        face = r.y >= 0.0f ? 2 : 3;
    else
        face = r.z >= 0.0f ? 4 : 5;
    return {face, cube_face_coordinates(face, r)};
}

glm::vec3 reflection_at(const Primitive& p, const LitPlanes& planes, int px, int py,
                        const LightingEnvironment& env) {
    const float w = 1.0f / p.eval(p.inv_w, px, py);
    glm::vec3 normal, position;
    for (int k = 0; k < 3; ++k) {
        normal[k] = p.eval(planes.normal_w[k], px, py);
        position[k] = p.eval(planes.position_w[k], px, py) * w;
    }
    const float len = glm::length(normal);
    const glm::vec3 n = len > 0.0f ? normal / len : glm::vec3(0.0f);
    // Under a parallel projection every eye ray runs along the view direction (what a mirror
    // shows under that camera); OpenGL's texgen takes the position's direction whatever the
    // projection.
    glm::vec3 e = -env.eye;
    if (!env.eye_at_infinity) {
        const glm::vec3 d = position - env.eye;
        const float dl = glm::length(d);
        e = dl > 0.0f ? d / dl : glm::vec3(0.0f, 0.0f, -1.0f);
    }
    return reflect_eye(e, n);
}

EnvironmentLookup environment_lookup(const EnvironmentMap& map, const Primitive& p,
                                     const LitPlanes& planes, int px, int py,
                                     const LightingEnvironment& env, const EnvironmentView& view) {
    const glm::vec3 r = reflection_at(p, planes, px, py, env);
    const glm::vec3 rx = reflection_at(p, planes, px + 1, py, env);
    const glm::vec3 ry = reflection_at(p, planes, px, py + 1, env);
    int face = 0;
    glm::vec2 st, st_x, st_y;
    if (map.kind == EnvironmentKind::Sphere) {
        const auto eye = [&](const glm::vec3& w) {
            return glm::vec3(glm::dot(view.u, w), glm::dot(view.v, w), glm::dot(view.n, w));
        };
        st = sphere_map_coordinates(eye(r));
        st_x = sphere_map_coordinates(eye(rx));
        st_y = sphere_map_coordinates(eye(ry));
    } else {
        // The neighbours' coordinates on this pixel's face: continuous across the face's edge,
        // so a pixel beside a seam gets the level its footprint has, not a jump across the face.
        const CubeLookup c = cube_map_coordinates(r);
        face = c.face;
        st = c.st;
        st_x = cube_face_coordinates(c.face, rx);
        st_y = cube_face_coordinates(c.face, ry);
        // A face's top row is at t = 0; tessera's v = 0 is a texture's bottom row.
        st.y = 1.0f - st.y;
        st_x.y = 1.0f - st_x.y;
        st_y.y = 1.0f - st_y.y;
    }
    const Texture& texture = *map.faces[static_cast<std::size_t>(face)];
    const glm::vec2 size(static_cast<float>(texture.width()), static_cast<float>(texture.height()));
    const glm::vec2 dx = st_x - st, dy = st_y - st;
    const float lambda = isotropic_lambda(dx.x, dx.y, dy.x, dy.y, size, map.sampler);
    return {face, {st.x, st.y, lambda, 0.0f, 0.0f, 1}};
}

glm::vec4 environment_texel(const EnvironmentMap& map, const Primitive& p, const LitPlanes& planes,
                            int px, int py, const LightingEnvironment& env,
                            const EnvironmentView& view, SampleCounters& counters) {
    const EnvironmentLookup l = environment_lookup(map, p, planes, px, py, env, view);
    return sample(*map.faces[static_cast<std::size_t>(l.face)], map.sampler, l.at.u, l.at.v,
                  l.at.lambda, counters);
}

int environment_run(const Primitive& p, std::uint32_t id, int px0, int py, int n,
                    const ShadingContext& ctx, SampleCounters& counters, glm::vec4* colour) {
    if (!reflects(p, ctx)) return 0;
    const EnvironmentMap* map = ctx.materials[p.material].environment;
    const LitPlanes& planes = ctx.planes[id];
    const float k = map->reflectivity;
    for (int j = 0; j < n; ++j) {
        const glm::vec4 e = environment_texel(*map, p, planes, px0 + j, py, *ctx.lighting,
                                              *ctx.environment, counters);
        colour[j] = {glm::mix(glm::vec3(colour[j]), glm::vec3(e), k), colour[j].a};
    }
    return n;
}

std::uint64_t environment_chunk(const DepthChunk& dc, std::span<const Primitive> primitives,
                                const ShadingContext& ctx, ColourChunk& colour,
                                SampleCounters& counters) {
    const ChunkRect& r = dc.rect;
    std::uint64_t done = 0;
    for (int y = 0; y < r.h; ++y) {
        for (int x = 0; x < r.w;) {
            const std::uint32_t id = dc.id[y * r.w + x];
            int end = x + 1;
            while (end < r.w && dc.id[y * r.w + end] == id) ++end;
            if (id != kNoPrimitive)
                done += static_cast<std::uint64_t>(environment_run(primitives[id], id, r.x0 + x,
                                                                   r.y0 + y, end - x, ctx, counters,
                                                                   colour.colour + y * r.w + x));
            x = end;
        }
    }
    return done;
}

}  // namespace tessera

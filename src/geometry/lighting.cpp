// Lighting at vertices (section 3.3, equations 3.1 and 3.2).
#include "geometry/lighting.h"

#include <algorithm>
#include <cmath>

namespace tessera {

LightingEnvironment lighting_environment(const Scene& scene) {
    LightingEnvironment env;
    for (const Light& l : scene.lights) {
        if (l.type == LightType::Ambient) {
            env.ambient += l.colour;
        } else {
            Light copy = l;
            if (l.type == LightType::Directional) copy.direction = glm::normalize(l.direction);
            env.lights.push_back(copy);
        }
    }
    env.eye_at_infinity = scene.camera.projection == Projection::Parallel;
    env.eye = eye_position(scene.camera);
    env.profile = scene.options.profile;
    return env;
}

float attenuation(const glm::vec3& c, float d) {
    return std::min(1.0f / (c.x + c.y * d + c.z * d * d), 1.0f);
}

float attenuation_gl(const glm::vec3& c, float d) { return 1.0f / (c.x + c.y * d + c.z * d * d); }

glm::vec4 light_point(const glm::vec3& p, const glm::vec3& n, const glm::vec4& od,
                      const Material& m, const LightingEnvironment& env) {
    const glm::vec3 base(od);
    glm::vec3 sum = env.ambient * m.ka * base;
    const glm::vec3 v = env.eye_at_infinity ? env.eye : glm::normalize(env.eye - p);
    const bool gl = env.profile == Profile::GL;
    for (const Light& light : env.lights) {
        glm::vec3 l;
        float f_att = 1.0f;
        if (light.type == LightType::Point) {
            const glm::vec3 to_light = light.position - p;
            const float d = glm::length(to_light);
            l = d > 0.0f ? to_light / d : n;
            f_att = gl ? attenuation_gl(light.attenuation, d) : attenuation(light.attenuation, d);
        } else {
            l = -light.direction;
        }
        glm::vec3 term = light.ambient * m.ka * base;
        const float cos_theta = glm::dot(n, l);
        if (cos_theta > 0.0f) {
            term += light.colour * m.kd * base * cos_theta;
            // Thesis: R = 2 (N.L) N - L, the mirror direction of L about N (figure 1.5).
            // GL: Blinn's half vector H = unit(L + V) in place of R, and N in place of V.
            float cos_alpha;
            if (gl) {
                const glm::vec3 h = l + v;
                const float len = glm::length(h);
                cos_alpha = len > 0.0f ? glm::dot(n, h) / len : 0.0f;
            } else {
                cos_alpha = glm::dot(2.0f * cos_theta * n - l, v);
            }
            if (cos_alpha > 0.0f && m.ks > 0.0f)
                term += light.specular * m.ks * m.os * std::pow(cos_alpha, m.n);
        }
        sum += f_att * term;
    }
    return glm::vec4(glm::clamp(sum, 0.0f, 1.0f), std::clamp(od.a * m.alpha, 0.0f, 1.0f));
}

void light_vertices(std::span<const glm::vec3> positions, std::span<const glm::vec3> normals,
                    std::span<const glm::vec4> colours, std::span<const std::uint8_t> used,
                    const Material& m, const LightingEnvironment& env, std::span<glm::vec4> out) {
    const glm::vec4 material_od(m.od, 1.0f);
    for (std::size_t i = 0; i < positions.size(); ++i) {
        if (!used[i]) continue;
        const glm::vec4 od = colours.empty() ? material_od : colours[i];
        if (normals.empty()) {
            out[i] = glm::vec4(glm::clamp(env.ambient * m.ka * glm::vec3(od), 0.0f, 1.0f),
                               od.a * m.alpha);
        } else {
            out[i] = light_point(positions[i], normals[i], od, m, env);
        }
    }
}

}  // namespace tessera

namespace tessera {

void light_faces(std::span<const glm::vec3> positions, std::span<const Triangle> triangles,
                 std::span<const std::uint8_t> visible, std::span<const glm::vec4> colours,
                 const Material& m, const LightingEnvironment& env, std::span<glm::vec4> out) {
    const glm::vec4 material_od(m.od, 1.0f);
    for (std::size_t t = 0; t < triangles.size(); ++t) {
        if (!visible[t]) continue;
        const Triangle& tri = triangles[t];
        const glm::vec3 p0 = positions[tri.v[0]], p1 = positions[tri.v[1]], p2 = positions[tri.v[2]];
        const glm::vec3 c = glm::cross(p1 - p0, p2 - p0);
        const float len = glm::length(c);
        const glm::vec3 n = len > 0.0f ? c / len : glm::vec3(0.0f, 0.0f, 1.0f);
        const glm::vec4 od = colours.empty() ? material_od
                                             : (colours[tri.v[0]] + colours[tri.v[1]] + colours[tri.v[2]]) / 3.0f;
        out[t] = light_point((p0 + p1 + p2) / 3.0f, n, od, m, env);
    }
}

}  // namespace tessera

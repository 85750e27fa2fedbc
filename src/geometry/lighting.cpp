// Lighting at vertices (section 3.3, equations 3.1 and 3.2), with the material's reflection
// model of section 1.8 (reflectance.cpp).
#include "geometry/lighting.h"

#include <algorithm>
#include <cmath>

#include "geometry/reflectance.h"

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
    glm::vec3 sum = ambient_light(env.ambient, m, base);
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
        // The material's model (reflectance.h); its two parts are added in equation 3.2's order.
        glm::vec3 term = ambient_light(light.ambient, m, base);
        const Reflected r = reflect_light(m, base, n, l, v, light.colour, light.specular, env.profile);
        term += r.diffuse;
        term += r.specular;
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

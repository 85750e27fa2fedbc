// The lighting equation of both profiles in double precision, from the thesis and the OpenGL 2.1
// specification (not from the lighting stage).
#include "lighting_reference.h"

#include <algorithm>
#include <cmath>

#include "frame_params.h"

namespace tessera {

glm::dvec3 reference_light(glm::dvec3 p, glm::dvec3 n, glm::dvec3 od, const Material& m,
                           glm::dvec3 ambient, const std::vector<Light>& lights, glm::dvec3 eye,
                           bool eye_at_infinity, Profile profile) {
    const bool gl = profile == Profile::GL;
    const glm::dvec3 a_cm = double(m.ka) * od, d_cm = double(m.kd) * od;
    const glm::dvec3 s_cm = double(m.ks) * glm::dvec3(m.os);
    glm::dvec3 c = a_cm * ambient;
    const glm::dvec3 v = eye_at_infinity ? eye : glm::normalize(eye - p);
    for (const Light& l : lights) {
        glm::dvec3 vp;
        double att = 1.0;
        if (l.type == LightType::Point || l.type == LightType::Spot) {
            const double d = glm::length(glm::dvec3(l.position) - p);
            vp = (glm::dvec3(l.position) - p) / d;
            const glm::dvec3 k(l.attenuation);
            att = 1.0 / (k.x + k.y * d + k.z * d * d);
            if (!gl) att = std::min(att, 1.0);
            if (l.type == LightType::Spot) {
                // GL 2.1's spotlight effect: (max(-VP . s_dl, 0))^s_rl where -VP . s_dl >=
                // cos(c_rl), else 0.
                const double c = glm::dot(-vp, glm::normalize(glm::dvec3(l.direction)));
                att *= c >= std::cos(glm::radians(double(l.spot_cutoff)))
                           ? std::pow(std::max(c, 0.0), double(l.spot_exponent))
                           : 0.0;
            }
        } else {
            vp = -glm::normalize(glm::dvec3(l.direction));
        }
        glm::dvec3 term = a_cm * glm::dvec3(l.ambient);
        const double cos_theta = glm::dot(n, vp);
        if (cos_theta > 0) {
            term += cos_theta * d_cm * glm::dvec3(l.colour);
            // The thesis's highlight is Phong's (R.V)^n with R the mirror direction of L; GL's
            // Blinn's (N.H)^n.
            const double cos_alpha =
                gl ? glm::dot(n, glm::normalize(vp + v)) : glm::dot(2.0 * cos_theta * n - vp, v);
            if (cos_alpha > 0)
                term += std::pow(cos_alpha, double(m.n)) * s_cm * glm::dvec3(l.specular);
        }
        c += att * term;
    }
    return glm::clamp(c, 0.0, 1.0);
}

Material test_material() {
    Material m;
    m.ka = 0.3f;
    m.kd = 0.7f;
    m.ks = 0.6f;
    m.n = 12.0f;
    m.od = {0.8f, 0.5f, 0.2f};
    m.os = {1.0f, 0.9f, 0.8f};
    return m;
}

std::vector<Light> test_lights() {
    Light point;
    point.position = {2, 3, 4};
    point.colour = {0.9f, 0.8f, 0.7f};
    point.specular = {1, 1, 1};
    point.ambient = {0.05f, 0.1f, 0.05f};
    point.attenuation = {0.5f, 0.05f, 0.01f};
    Light near;
    near.position = {-0.5f, 0.5f, 1.5f};
    near.colour = {0.6f, 0.6f, 0.9f};
    near.specular = {0.7f, 0.7f, 0.7f};
    near.attenuation = {0.2f, 0.1f, 0.0f};
    Light dir;
    dir.type = LightType::Directional;
    dir.direction = glm::normalize(glm::vec3(-1, -2, -1));
    dir.colour = {0.3f, 0.3f, 0.3f};
    dir.specular = {0.5f, 0.4f, 0.3f};
    dir.ambient = {0.02f, 0.02f, 0.02f};
    return {point, near, dir};
}

LightingEnvironment test_environment(glm::vec3 ambient, const std::vector<Light>& lights,
                                     glm::vec3 eye, bool eye_at_infinity, Profile profile) {
    LightingEnvironment env;
    env.ambient = ambient;
    for (const Light& l : lights) env.lights.push_back(light_source(l));
    env.eye = eye;
    env.eye_at_infinity = eye_at_infinity;
    env.profile = profile;
    return env;
}

}  // namespace tessera

// The lighting equation at one point (equations 3.1 and 3.2) with each material's model.
#include "lighting/light_model.h"

#include <algorithm>
#include <cmath>

#include "raster/shadow_map.h"

namespace tessera {

float attenuation(const glm::vec3& c, float d) {
    return std::min(1.0f / (c.x + c.y * d + c.z * d * d), 1.0f);
}

float attenuation_gl(const glm::vec3& c, float d) { return 1.0f / (c.x + c.y * d + c.z * d * d); }

float spot_effect(const LightSource& light, const glm::vec3& to_point) {
    const float c = glm::dot(to_point, light.direction);
    if (!(c >= light.spot_cos_cutoff)) return 0.0f;
    return light.spot_exponent == 0.0f ? 1.0f : std::pow(std::max(c, 0.0f), light.spot_exponent);
}

glm::vec4 light_point(const glm::vec3& p, const glm::vec3& n, const glm::vec4& od,
                      const LightingMaterial& m, const LightingEnvironment& env) {
    const glm::vec3 base(od);
    glm::vec3 sum = m.emission + ambient_light(env.ambient, m, base);
    const glm::vec3 v = env.eye_at_infinity ? env.eye : glm::normalize(env.eye - p);
    const bool gl = env.profile == Profile::GL;
    for (const LightSource& light : env.lights) {
        glm::vec3 l;
        float f_att = 1.0f;
        if (!light.directional) {
            const glm::vec3 to_light = light.position - p;
            const float d = glm::length(to_light);
            l = d > 0.0f ? to_light / d : n;
            f_att = gl ? attenuation_gl(light.attenuation, d) : attenuation(light.attenuation, d);
            if (light.spot) f_att *= spot_effect(light, -l);
        } else {
            l = -light.direction;
        }
        // The material's model (reflectance.h); its two parts are added in equation 3.2's order.
        glm::vec3 term = ambient_light(light.ambient, m, base);
        const Reflected r =
            reflect_light(m, base, n, l, v, light.colour, light.specular, env.profile);
        // A lit fraction of exactly 1 leaves the sum's bits as they are without shadows; where
        // the light adds nothing (facing away, outside a cone) its map is not read.
        const bool shadowed =
            light.shadow >= 0 && env.shadows && f_att > 0.0f && glm::dot(n, l) > 0.0f;
        const float lit =
            shadowed ? shadow_lit_fraction(*env.shadows, light.shadow, p, n, l) : 1.0f;
        term += lit * r.diffuse;
        term += lit * r.specular;
        sum += f_att * term;
    }
    return glm::vec4(glm::clamp(sum, 0.0f, 1.0f), std::clamp(od.a * m.alpha, 0.0f, 1.0f));
}

}  // namespace tessera

// The lighting equation at one point (sections 1.8 and 3.3, equations 3.1 and 3.2): the frame's
// lights, ready for lighting, and the sum over them with each material's reflection model. Used
// by the geometry half at vertices and faces and by the rasterization half at pixels (Phong and
// Fast Phong shading), so both light by one definition.
#pragma once

#include <vector>

#include <glm/glm.hpp>

#include "lighting/reflectance.h"
#include "tessera/options.h"

namespace tessera {

// A point or directional light as lighting uses it (ambient lights are summed into the
// environment's Ia instead).
struct LightSource {
    bool directional = false;
    glm::vec3 colour{1.0f};    // Ip, the diffuse intensity
    glm::vec3 specular{1.0f};  // Ip of the specular term (OpenGL keeps it apart)
    glm::vec3 ambient{0.0f};   // per-light ambient, attenuated like the rest (GL_AMBIENT)
    glm::vec3 position{0.0f};  // world space, point lights
    glm::vec3 direction{0.0f, 0.0f, -1.0f};   // world space, unit, the direction light travels
    glm::vec3 attenuation{1.0f, 0.0f, 0.0f};  // c1, c2, c3 of equation 3.1
    // A spot light's cone (a point light's `direction` is then the cone's axis, unit): cosine of
    // the cutoff angle, and the exponent of GL's spotlight effect. No cone: spot = false.
    bool spot = false;
    float spot_cos_cutoff = -1.0f;
    float spot_exponent = 0.0f;
    // The light's shadow map in the environment's ShadowMaps (raster/shadow_map.h); -1: none.
    int shadow = -1;
};

struct ShadowMaps;

// The lights of a frame, built once per frame (frame_params.cpp).
struct LightingEnvironment {
    glm::vec3 ambient{0.0f};          // Ia: the sum of the ambient lights
    std::vector<LightSource> lights;  // point and directional lights
    glm::vec3 eye{0.0f};              // world-space centre of projection (local viewer)
    bool eye_at_infinity = false;  // parallel projection: `eye` is the unit direction to the viewer
    Profile profile = Profile::Thesis;  // whose lighting equation (options.h)
    // The frame's shadow maps, once the shadow pass made them; none: nothing is shadowed.
    const ShadowMaps* shadows = nullptr;
};

// Equation 3.1: min(1 / (c1 + c2 d + c3 d^2), 1).
float attenuation(const glm::vec3& c, float distance);
// OpenGL's attenuation (GL 2.1 section 2.14.1): 1 / (kc + kl d + kq d^2), not clamped, so a light
// closer than where the denominator reaches 1 brightens beyond its intensity.
float attenuation_gl(const glm::vec3& c, float distance);
// OpenGL's spotlight effect (GL 2.1 section 2.14.1), the same in both profiles (the thesis has
// no spot lights): for `to_point`, the unit vector from the light to the lit point,
// (to_point . axis)^exponent inside the cone (to_point . axis >= cos cutoff), 0 outside.
float spot_effect(const LightSource& light, const glm::vec3& to_point);

// Equation 3.2 at one point, with the material's reflection model (reflectance.h) in place of
// its diffuse and specular terms: position p, unit normal n, object colour od (alpha in .a). Under
// Profile::GL the same sum with OpenGL's terms: attenuation_gl, and the specular term
// ks Os (N.H)^n with H = unit(L + V), gated by N.L > 0 as the thesis's is. A light with a shadow
// map has its diffuse and specular terms scaled by the fraction of it reaching p.
glm::vec4 light_point(const glm::vec3& p, const glm::vec3& n, const glm::vec4& od,
                      const LightingMaterial& m, const LightingEnvironment& env);

}  // namespace tessera

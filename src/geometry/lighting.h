// Lighting at vertices (section 3.3): world-space positions and normals, the lights and the
// material -> a colour per vertex by equations 3.1 and 3.2, summed over the lights and clamped at
// the end. Runs after trivial reject, so only vertices of triangles that may be seen are lit.
#pragma once

#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "tessera/scene.h"

namespace tessera {

// The lights of a frame, ready for lighting: the ambient lights summed into Ia, directional
// lights' directions normalized.
struct LightingEnvironment {
    glm::vec3 ambient{0.0f};      // Ia: sum of the ambient lights
    std::vector<Light> lights;    // point and directional lights only
    glm::vec3 eye{0.0f};          // world-space centre of projection (local viewer)
    bool eye_at_infinity = false; // parallel projection: `eye` is the unit direction to the viewer
    Profile profile = Profile::Thesis;  // whose lighting equation (options.h)
};
LightingEnvironment lighting_environment(const Scene& scene);

// Equation 3.1: min(1 / (c1 + c2 d + c3 d^2), 1).
float attenuation(const glm::vec3& c, float distance);
// OpenGL's attenuation (GL 2.1 section 2.14.1): 1 / (kc + kl d + kq d^2), not clamped, so a light
// closer than where the denominator reaches 1 brightens beyond its intensity.
float attenuation_gl(const glm::vec3& c, float distance);

// Equation 3.2 at one point, with the material's reflection model (reflectance.h) in place of
// its diffuse and specular terms: position p, unit normal n, object colour od (alpha in .a). Under
// Profile::GL the same sum with OpenGL's terms: attenuation_gl, and the specular term
// ks Os (N.H)^n with H = unit(L + V), gated by N.L > 0 as the thesis's is.
glm::vec4 light_point(const glm::vec3& p, const glm::vec3& n, const glm::vec4& od,
                      const Material& m, const LightingEnvironment& env);

// Lights the vertices marked in `used`. `colours` (per-vertex Od, may be empty: then the
// material's Od is used) and `normals` are the mesh's; a mesh without normals is lit by its
// ambient term alone.
void light_vertices(std::span<const glm::vec3> positions, std::span<const glm::vec3> normals,
                    std::span<const glm::vec4> colours, std::span<const std::uint8_t> used,
                    const Material& m, const LightingEnvironment& env, std::span<glm::vec4> out);

}  // namespace tessera

namespace tessera {

// Constant (flat) shading, section 1.15: each triangle lit once, at its centroid, with its face
// normal; Od is the mean of its vertices' colours (or the material's). Writes one colour per
// triangle whose class is not Reject.
void light_faces(std::span<const glm::vec3> positions, std::span<const Triangle> triangles,
                 std::span<const std::uint8_t> visible, std::span<const glm::vec4> colours,
                 const Material& m, const LightingEnvironment& env, std::span<glm::vec4> out);

}  // namespace tessera

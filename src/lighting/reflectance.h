// The reflection models of section 1.8 at one point, for one light: Phong (equation 3.2), Blinn,
// Cook-Torrance (1.8.2) and Strauss's BAGS model (1.8.3). Shared by both halves: lighting at
// vertices and faces (geometry/lighting.cpp) and at pixels (raster/pixel_lighting.cpp), so the
// two evaluate the same arithmetic; docs/shading.md has the formulas and the parameters' ranges.
#pragma once

#include <glm/glm.hpp>

#include "tessera/options.h"

namespace tessera {

// A material as the lighting equations see it: the reflection model and its parameters, built
// once per frame from the scene's Material (field for field, so the arithmetic is the same).
struct LightingMaterial {
    LightingModel model = LightingModel::Phong;
    float ka = 1.0f, kd = 1.0f, ks = 0.0f;  // ambient, diffuse, specular coefficients
    float n = 1.0f;                         // specular exponent
    glm::vec3 od{0.8f};                     // Od where a mesh has no vertex colours
    glm::vec3 os{1.0f};                     // specular colour Os
    float alpha = 1.0f;                     // opacity, carried into the lit colour's alpha
    float roughness = 0.3f;                 // Cook-Torrance m
    float ior = 1.5f;                       // Cook-Torrance's Fresnel term, Strauss n
    float smoothness = 0.5f, metalness = 0.0f, transparency = 0.0f;  // Strauss s, m, t
    glm::vec3 emission{0.0f};  // light the surface gives off itself, added whatever the model
};

// Strauss's constants (1990): the Fresnel and shadowing approximations' poles and the
// off-specular peak.
inline constexpr float kStraussKf = 1.12f;
inline constexpr float kStraussKg = 1.01f;
inline constexpr float kStraussKj = 0.1f;

// One light's reflected intensity, before attenuation, in two parts so that callers add them in
// the order equation 3.2 is written.
struct Reflected {
    glm::vec3 diffuse{0.0f};
    glm::vec3 specular{0.0f};
};

// n, l, v unit: the normal, the direction to the light, the direction to the viewer. od is the
// object colour (Strauss's C); ip and is the light's diffuse and specular intensities. Zero where
// the light is behind the surface (n.l <= 0). Under Profile::GL the Phong model takes Blinn's
// half vector, as fixed-function OpenGL does.
Reflected reflect_light(const LightingMaterial& m, const glm::vec3& od, const glm::vec3& n,
                        const glm::vec3& l, const glm::vec3& v, const glm::vec3& ip,
                        const glm::vec3& is, Profile profile);

// The light an ambient intensity ia reflects: ia ka Od, or for Strauss ia d rd C (equations
// 1.16-1.18 without the cosine).
glm::vec3 ambient_light(const glm::vec3& ia, const LightingMaterial& m, const glm::vec3& od);

// Cook-Torrance's Fresnel term for unpolarized light (equation 1.14 in the c, g form of Cook and
// Torrance 1982): c = cos of the angle of incidence to H, eta the relative index of refraction.
float fresnel(float c, float eta);
// The index of refraction whose Fresnel reflectance at normal incidence is f0 (in [0, 1)).
float ior_from_f0(float f0);

// Strauss's one-parameter approximations (equations 1.24 and 1.25), x = angle / (pi/2) in [0, 1].
float strauss_fresnel(float x);
float strauss_shadow(float x);

}  // namespace tessera

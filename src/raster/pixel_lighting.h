// Lighting at pixels (sections 1.15.2, 1.15.3 and 4.5): Phong shading lights each visible pixel
// with its interpolated, renormalized normal; Fast Phong (Bishop and Weimer 1986) replaces the
// lighting by second-order Taylor polynomials about the triangle's centre, stepped by forward
// differences. Called from shade.cpp and surface.cpp, so only pixels that survived the depth
// check (or fragments the resolve reaches) are lit: Heresy's lazy shading applied to lighting.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "lighting/light_model.h"
#include "raster/types.h"
#include "screen_geometry.h"

namespace tessera {

// Fast Phong keeps one pair of polynomials per light; a primitive under more lights (or with a
// Cook-Torrance or Strauss material, which Bishop and Weimer's expansion does not cover) is
// Phong shaded instead.
inline constexpr int kFastPhongMaxLights = 4;
// Entries of the specular lookup table (equation 1.30) over cos in [0, 1], plus one.
inline constexpr int kSpecularTableSize = 1024;

// f(u, v) = c0 + cu u + cv v + cuu u^2 + cuv u v + cvv v^2, with (u, v) the pixel centre less the
// expansion centre, in pixels.
struct Quadratic {
    float c0, cu, cv, cuu, cuv, cvv;
};

// What setup computes once per Fast Phong primitive (stored beside it like LitPlanes). 332 bytes
// for four lights: the cost the thesis counted against the method (section 4.5.2).
struct FastPhongTerms {
    float cx, cy;      // expansion centre, pixels (the screen centroid)
    int lights;        // polynomials in use
    bool constant_od;  // Od the same at the three vertices: `od`, no interpolation
    glm::vec4 od;
    glm::vec3 ambient;                        // (Ia + sum fatt Ia_i) ka: times Od per pixel
    glm::vec3 diffuse[kFastPhongMaxLights];   // fatt Ip kd at the centre: times Od and N.L
    glm::vec3 specular[kFastPhongMaxLights];  // fatt Is ks Os at the centre: times cos^n
    Quadratic n_dot_l[kFastPhongMaxLights];   // the diffuse cosine
    Quadratic spec_cos[kFastPhongMaxLights];  // R.V (Phong) or N.H (Blinn)
};
static_assert(sizeof(FastPhongTerms) == 332,
              "docs/shading.md counts Fast Phong's setup memory at 332 bytes");

// cos^n at kSpecularTableSize + 1 evenly spaced cosines in [0, 1], interpolated linearly.
struct SpecularTable {
    std::vector<float> value;
    float n = -1.0f;  // the exponent it was made for
    float lookup(float c) const;
};
SpecularTable make_specular_table(float n);

// What the shading stages need of the frame: the materials, and for per-pixel lighting the
// lights and what setup made per primitive. Part of the frame's RasterParams (raster_params.h).
struct FogParams;
struct EnvironmentView;

struct ShadingContext {
    std::span<const RasterMaterial> materials;
    const LightingEnvironment* lighting = nullptr;
    std::span<const LitPlanes> planes;      // by primitive ID (empty: nothing lit per pixel)
    std::span<const FastPhongTerms> fast;   // by primitive ID (empty: no Fast Phong)
    std::span<const SpecularTable> tables;  // by material index (empty table: not needed)
    const FogParams* fog = nullptr;         // none: no fog (raster/fog.h)
    // The camera's axes, when some material reflects an environment (raster/environment_map.h).
    const EnvironmentView* environment = nullptr;
};

// The Taylor polynomials of a primitive that setup made with LitPlanes; false when Fast Phong
// does not apply (see kFastPhongMaxLights). `v` are the screen vertices (for the centre), `a`
// their attributes (for Od).
bool fast_phong_setup(const ScreenVertex v[3], const VertexAttributes a[3], const Primitive& p,
                      const LitPlanes& planes, const LightingMaterial& m,
                      const LightingEnvironment& env, FastPhongTerms& out);

// Phong shading: the material's model at the pixel's interpolated position and unit normal.
glm::vec4 phong_pixel(const Primitive& p, const LitPlanes& planes, int px, int py,
                      const LightingMaterial& m, const LightingEnvironment& env);
// phong_pixel along a row's pixels px0 .. px0 + n - 1, their lighting in vector lanes where the
// material and lights allow (geometry/lighting.h's light_points): the same bits.
void phong_run(const Primitive& p, const LitPlanes& planes, int px0, int py, int n,
               const LightingMaterial& m, const LightingEnvironment& env, glm::vec4* out);

// Forward differences along a row. The differences restart from a direct evaluation at every
// pixel whose x is a multiple of 8 (every chunk size is one), so a pixel's value depends only on
// its coordinates: the same bits for every chunk size, visibility pattern and thread count, and
// at most 7 steps of accumulated rounding.
struct FastPhongState {
    int x = -1, y = -1;  // the pixel the values are for
    float nl[kFastPhongMaxLights], d_nl[kFastPhongMaxLights], dd_nl[kFastPhongMaxLights];
    float sc[kFastPhongMaxLights], d_sc[kFastPhongMaxLights], dd_sc[kFastPhongMaxLights];
};
// Moves `s` to pixel (px, py): two additions per polynomial when px follows s.x on the row.
void fast_phong_advance(const FastPhongTerms& t, int px, int py, FastPhongState& s);
// The colour at s's pixel.
glm::vec4 fast_phong_colour(const Primitive& p, const FastPhongTerms& t, const SpecularTable& table,
                            const FastPhongState& s);
// One pixel on its own (the fragment path): the same bits as stepping along the row.
glm::vec4 fast_phong_pixel(const Primitive& p, const FastPhongTerms& t, const SpecularTable& table,
                           int px, int py);

// The colour of primitive `id` at a pixel, lit per pixel (p.lit != None).
glm::vec4 lit_pixel(const Primitive& p, std::uint32_t id, int px, int py,
                    const ShadingContext& ctx);

}  // namespace tessera

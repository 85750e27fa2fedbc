// Environment mapping (thesis section 1.2.4, multi-pass effects): after texture mapping and
// before fog, for the visible pixels of reflective primitives (lazy, like shading): the
// reflection of the eye vector about the interpolated normal -> sphere-map or cube-map
// coordinates and their level of detail -> a filtered texel, mixed into the pixel's colour.
#pragma once

#include <cstdint>
#include <span>

#include <glm/glm.hpp>

#include "raster/pixel_lighting.h"
#include "raster/texture_sample.h"
#include "raster/types.h"
#include "tessera/environment.h"

namespace tessera {

// The camera's axes in world space (viewing.h's u, v, n): eye space's x, y and z, into which a
// sphere map's reflection vector is turned.
struct EnvironmentView {
    glm::vec3 u{1, 0, 0}, v{0, 1, 0}, n{0, 0, 1};
};

// r = e - 2 (n.e) n: the unit eye vector e (from the eye to the point) mirrored about the unit
// normal n.
inline glm::vec3 reflect_eye(const glm::vec3& e, const glm::vec3& n) {
    return e - 2.0f * glm::dot(n, e) * n;
}

// GL_SPHERE_MAP (OpenGL 2.1 section 2.11.4) of the eye-space reflection r:
// m = 2 sqrt(rx^2 + ry^2 + (rz + 1)^2), (s, t) = (rx / m + 1/2, ry / m + 1/2).
glm::vec2 sphere_map_coordinates(const glm::vec3& r);

// OpenGL 2.1 section 3.8.6, table 3.21: the face of the major axis of r (0..5 for +x, -x, +y,
// -y, +z, -z; ties go to x, then y, as Mesa's) and (s, t) = ((sc / |ma| + 1) / 2,
// (tc / |ma| + 1) / 2) on it.
struct CubeLookup {
    int face;
    glm::vec2 st;
};
CubeLookup cube_map_coordinates(const glm::vec3& r);
// (s, t) of r on `face` whatever r's major axis (the projection onto the face's plane), for the
// derivatives of a pixel whose neighbour's reflection points into another face.
glm::vec2 cube_face_coordinates(int face, const glm::vec3& r);
// Table 3.21 read backwards: the direction (not normalized) that reaches `face` at
// sc / |ma| = sc, tc / |ma| = tc (each in [-1, 1]), ma = 1: for building a cube map's faces
// texel by texel.
glm::vec3 cube_face_direction(int face, float sc, float tc);

// Primitive p's pixels mirror its material's environment: it has one and p is lit per pixel
// (the reflection needs the interpolated normal and position).
inline bool reflects(const Primitive& p, const ShadingContext& ctx) {
    return ctx.environment && p.lit != PixelLit::None && ctx.materials[p.material].environment;
}

// The world-space reflection vector of primitive p (lit per pixel: `planes` are its) at the
// centre of pixel (px, py), from the interpolated, renormalized normal and the eye of `env`.
glm::vec3 reflection_at(const Primitive& p, const LitPlanes& planes, int px, int py,
                        const LightingEnvironment& env);

// Where pixel (px, py) of p reads the map: the face (0 for a sphere map) and its footprint, the
// texture coordinates and the level of detail of their differences to the next pixel right and
// up.
struct EnvironmentLookup {
    int face;
    TexelFootprint at;
};
EnvironmentLookup environment_lookup(const EnvironmentMap& map, const Primitive& p,
                                     const LitPlanes& planes, int px, int py,
                                     const LightingEnvironment& env, const EnvironmentView& view);

// The environment's filtered colour at pixel (px, py) of p: environment_lookup's footprint
// sampled.
glm::vec4 environment_texel(const EnvironmentMap& map, const Primitive& p, const LitPlanes& planes,
                            int px, int py, const LightingEnvironment& env,
                            const EnvironmentView& view, SampleCounters& counters);

// The colours of pixels px0 .. px0 + n - 1 of row py of primitive `id` (all p's) with the
// environment of its material mixed in, if it has one and is lit per pixel; returns the pixels
// reflected (0 or n).
int environment_run(const Primitive& p, std::uint32_t id, int px0, int py, int n,
                    const ShadingContext& ctx, SampleCounters& counters, glm::vec4* colour);

// The opaque path: every pixel of the chunk whose primitive reflects; returns their number.
std::uint64_t environment_chunk(const DepthChunk& dc, std::span<const Primitive> primitives,
                                const ShadingContext& ctx, ColourChunk& colour,
                                SampleCounters& counters);

}  // namespace tessera

// Fog (OpenGL 1.x section 3.10), after shading and texture mapping and before blending: each
// visible pixel's (or fragment's) colour blended towards the fog colour by the fog factor of its
// eye distance, or by ground fog's transmittance along its eye ray, found per pixel from its
// window position and depth (docs/fog.md).
#pragma once

#include <cstdint>

#include <glm/glm.hpp>

#include "raster/types.h"
#include "tessera/fog.h"

namespace tessera {

// The fog as the raster half reads it: the scene's fog and the map from window coordinates back
// to the view reference coordinates, where the eye is.
struct FogParams {
    Fog fog;
    // Window (x, y in pixels, depth in [0,1]) -> homogeneous VRC (frame_params.cpp's
    // output_view), and the centre of projection (the PRP) in VRC: the eye of OpenGL's eye
    // coordinates.
    glm::dmat4 window_to_vrc{1.0};
    glm::dvec3 eye{0.0};
    // Ground fog's rays, in world coordinates: window -> homogeneous world (window_to_vrc, then
    // the view's orientation undone); the PRP; the unit up. A perspective ray starts at the PRP;
    // a parallel view's projector starts where it crosses the PRP's plane (normal VPN): at
    // p + back (vpn . (prp - p)), `back` along the projector towards the viewer, vpn . back = 1.
    glm::dmat4 window_to_world{1.0};
    glm::dvec3 prp_world{0.0};
    glm::dvec3 up{0.0, 1.0, 0.0};
    bool parallel = false;
    glm::dvec3 vpn{0.0, 0.0, 1.0};
    glm::dvec3 back{0.0, 0.0, 1.0};
};

// The fog coordinate at the centre of pixel (px, py) of window depth `depth`: |z| in eye
// coordinates or the distance from the eye (Fog::coordinate), in eye units; for ground fog, the
// optical depth of its eye ray (below).
float fog_coordinate(const FogParams& fp, int px, int py, float depth);

// Ground fog's optical depth (dimensionless): the integral of the fog's density along the segment
// from a to b (world coordinates), heights measured along the unit vector `up`; in closed form,
// stable for level segments (docs/fog.md, the error model).
double ground_fog_depth(const Fog& fog, const glm::dvec3& up, const glm::dvec3& a,
                        const glm::dvec3& b);

// The fog factor f of coordinate c, clamped to [0, 1]: 1 leaves the colour, 0 is all fog.
// OpenGL's equations, or ground fog's transmittance e^-c.
float fog_factor(const Fog& fog, float c);

// C' = f C + (1 - f) Cfog on RGB; alpha kept.
inline glm::vec4 apply_fog(const Fog& fog, const glm::vec4& c, float f) {
    return {f * glm::vec3(c) + (1.0f - f) * fog.colour, c.a};
}

// The opaque path: every pixel of the chunk a primitive won, at that primitive's depth at the
// pixel centre. Returns the pixels fogged.
std::uint64_t fog_chunk(const DepthChunk& dc, const Primitive* primitives, const FogParams& fp,
                        ColourChunk& out);

// The fragment path: primitive p's colours at pixels px0 .. px0 + n - 1 of row py, at p's depth
// at each pixel centre.
void fog_run(const Primitive& p, int px0, int py, int n, const FogParams& fp, glm::vec4* colours);

}  // namespace tessera

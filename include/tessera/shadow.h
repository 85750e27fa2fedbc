// Shadow maps (thesis section 1.2.4, Talisman's multi-pass effects): what a light that casts
// shadows asks of its depth map, part of the retained scene's Light (docs/shadows.md).
#pragma once

#include <optional>

#include <glm/glm.hpp>

namespace tessera {

// The box a directional light's orthographic map covers, in world space.
struct ShadowBounds {
    glm::vec3 min{0.0f}, max{0.0f};
};

struct LightShadow {
    int size = 1024;  // texels a side of the map (of each of a cube map's six faces), 16..8192
    // The lit point is moved towards the light before it meets the map by
    // bias + slope_bias * footprint * tan(angle of incidence), in world units, where footprint is
    // a texel's world size there times the filter's reach in texels (docs/shadows.md, acne).
    std::optional<float> bias;  // none: 0.2% of the map's depth range
    float slope_bias = 1.0f;
    // Percentage-closer filtering over a pcf x pcf block of texels: 1 (the nearest texel,
    // unfiltered), 2 (bilinear, GL's GL_LINEAR with GL_COMPARE_R_TO_TEXTURE), 3 or 5.
    int pcf = 2;
    // Directional lights: the box the map covers; none: the scene's objects' bounds.
    std::optional<ShadowBounds> bounds;
    // Point and spot lights: the near plane's distance; none: fitted to the objects' bounds.
    std::optional<float> near;
};

// The widest spot cone (half-angle, degrees) one perspective map covers; a wider one gets a cube
// map like a point light.
inline constexpr float kShadowMaxSpotMap = 60.0f;
inline constexpr int kShadowMinSize = 16, kShadowMaxSize = 8192;
inline constexpr int kShadowMaxPcf = 5;  // the widest filter block, texels a side

}  // namespace tessera

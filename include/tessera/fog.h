// Fog (OpenGL 1.x section 3.10): the fragment's colour blended towards a fog colour by a factor
// of its distance from the eye, after shading and texture mapping and before blending. A scene
// has no fog unless it asks for it (Scene::fog).
#pragma once

#include <optional>
#include <string_view>

#include <glm/glm.hpp>

namespace tessera {

// OpenGL's three fog equations of the fog coordinate c, each clamped to [0, 1]:
// linear f = (end - c) / (end - start); exp f = e^-(density c); exp2 f = e^-(density c)^2.
// And ground fog, a medium whose density depends on the height h = up . p of the world point p:
// f is the transmittance e^-(integral of the density along the segment from the eye to the
// surface); height's density is density e^-((h - height) / scale_height), layer's is density
// below `height` and none above (docs/fog.md, ground fog).
enum class FogMode { Linear, Exp, Exp2, Height, Layer };

// What the fog coordinate c is: depth = |z| in eye coordinates, the distance from the plane of
// the centre of projection along the view direction (OpenGL's default, GL_FRAGMENT_DEPTH with
// NV_fog_distance's GL_EYE_PLANE_ABSOLUTE_NV); distance = the Euclidean distance from the centre
// of projection (GL_EYE_RADIAL_NV).
enum class FogCoordinate { Depth, Distance };

struct Fog {
    FogMode mode = FogMode::Exp;  // OpenGL's default
    FogCoordinate coordinate = FogCoordinate::Depth;
    float start = 0.0f, end = 1.0f;  // linear: eye units; end != start
    float density = 1.0f;            // exp, exp2: per eye unit, >= 0; height, layer: at `height`
    glm::vec3 colour{0.0f};          // linear RGB in [0,1]; the fragment's alpha is kept
    // Ground fog (height, layer), in world units: the base of the exponential, or the layer's top;
    // the height over which the exponential falls by e (> 0); the world's up (not zero; its
    // length does not matter).
    float height = 0.0f;
    float scale_height = 1.0f;
    glm::vec3 up{0.0f, 1.0f, 0.0f};
};

// Whether f is a ground fog's transmittance (height, layer) rather than a function of c.
constexpr bool is_ground_fog(FogMode m) { return m == FogMode::Height || m == FogMode::Layer; }

std::string_view to_string(FogMode);
std::string_view to_string(FogCoordinate);
std::optional<FogMode> parse_fog_mode(std::string_view);
std::optional<FogCoordinate> parse_fog_coordinate(std::string_view);

}  // namespace tessera

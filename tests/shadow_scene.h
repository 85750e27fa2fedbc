// The shadow tests' scene (tests/shadow_test.cpp, shadow_map_test.cpp): a ground plane seen
// straight down through a parallel camera, quadrilaterals above it, one material lit by an
// ambient light and one that casts shadows.
#pragma once

#include <array>
#include <vector>

#include "flat_quad.h"
#include "tessera/tessera.h"

namespace tessera::shadow_scenes {

inline constexpr int kSide = 128;         // pixels a side of the image
inline constexpr float kHalfView = 4.0f;  // the camera sees x, z in [-4, 4]
inline constexpr float kIa = 0.2f, kIp = 0.8f;
inline const glm::vec3 kOd{0.9f, 0.7f, 0.5f};
inline const glm::vec3 kGround[4] = {{-6, 0, -6}, {-6, 0, 6}, {6, 0, 6}, {6, 0, -6}};

// Looking straight down at the ground from above, parallel projection: pixel (px, py) shows the
// ground at (x, z) = ground_point(px, py).
inline Camera top_camera() {
    Camera c;
    c.vrp = {0, 5, 0};
    c.vpn = {0, 1, 0};
    c.vup = {0, 0, -1};
    c.prp = {0, 0, 1};
    c.umin = c.vmin = -kHalfView;
    c.umax = c.vmax = kHalfView;
    c.front = 1.0f;
    c.back = -10.0f;
    c.projection = Projection::Parallel;
    return c;
}

inline glm::dvec2 ground_point(int px, int py) {
    const double s = 2.0 * kHalfView / kSide;
    return {-kHalfView + (px + 0.5) * s, -kHalfView + (py + 0.5) * s};
}

// The ground and, when `occluders` is not empty, each quadrilateral above it; one material
// (ka = kd = 1, no specular), an ambient light and `light`.
inline Scene shadow_scene(const Light& light,
                          const std::vector<std::array<glm::vec3, 4>>& occluders) {
    Scene s;
    s.width = s.height = kSide;
    s.camera = top_camera();
    Light ambient;
    ambient.type = LightType::Ambient;
    ambient.colour = glm::vec3(kIa);
    s.lights = {ambient, light};
    Material m;
    m.ka = 1.0f;
    m.kd = 1.0f;
    m.ks = 0.0f;
    m.od = kOd;
    s.materials = {m};
    s.options.shading = Shading::Phong;
    s.options.cull = CullMode::None;
    Object ground;
    ground.name = "ground";
    ground.mesh = flat_quad(kGround);
    s.objects.push_back(ground);
    for (const auto& q : occluders) {
        Object o;
        o.name = "occluder";
        const glm::vec3 corners[4] = {q[0], q[1], q[2], q[3]};
        o.mesh = flat_quad(corners);
        s.objects.push_back(o);
    }
    return s;
}

// A tilted parallelogram, corners counter-clockwise seen from above.
inline const std::array<glm::vec3, 4> kTilted = {
    glm::vec3(-1.0f, 1.0f, -1.0f), glm::vec3(-0.6f, 1.0f, 1.0f), glm::vec3(1.4f, 1.6f, 1.0f),
    glm::vec3(1.0f, 1.6f, -1.0f)};

// A level square at height 1 over the ground, corners counter-clockwise seen from above.
inline const std::array<glm::vec3, 4> kLevel = {
    glm::vec3(-1.0f, 1.0f, -1.0f), glm::vec3(-1.0f, 1.0f, 1.0f), glm::vec3(1.0f, 1.0f, 1.0f),
    glm::vec3(1.0f, 1.0f, -1.0f)};

inline Light directional_light(int pcf, int size) {
    Light l;
    l.type = LightType::Directional;
    l.direction = {2, -1, 0};
    l.colour = l.specular = glm::vec3(kIp);
    LightShadow s;
    s.size = size;
    s.pcf = pcf;
    s.bounds = ShadowBounds{{-6, -0.5f, -6}, {6, 2, 6}};
    l.shadow = s;
    return l;
}

}  // namespace tessera::shadow_scenes

// A lit sphere scene shared by the shading tests and the shading benchmark: unit spheres seen by
// a 45-degree camera on +z, lit by an ambient, a point and a directional light, with one Phong
// material (index 1) that has a highlight.
#pragma once

#include <cmath>
#include <memory>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "tessera/loaders.h"
#include "tessera/scene.h"

namespace tessera {

struct LitSpheres {
    int width = 160, height = 120;
    float distance = 6.0f;  // of the eye from the origin, along +z
    int stacks = 16;        // of each sphere, with twice as many slices
    std::vector<glm::vec3> centres{{0.0f, 0.0f, 0.0f}};
    Shading shading = Shading::Gouraud;  // the material's
};

inline Scene lit_sphere_scene(const LitSpheres& spec) {
    Scene s;
    s.width = spec.width;
    s.height = spec.height;
    s.camera =
        look_at({0, 0, spec.distance}, {0, 0, 0}, {0, 1, 0}, 45.0f,
                static_cast<float>(spec.width) / static_cast<float>(spec.height), 0.1f, 100.0f);
    Light ambient;
    ambient.type = LightType::Ambient;
    ambient.colour = glm::vec3(0.1f);
    Light key;
    key.type = LightType::Point;
    key.position = {-4, 4, 6};
    key.colour = {0.9f, 0.8f, 0.7f};
    Light fill;
    fill.type = LightType::Directional;
    fill.direction = glm::normalize(glm::vec3(1, 0.2f, -1));
    fill.colour = {0.2f, 0.3f, 0.5f};
    s.lights = {ambient, key, fill};
    Material m;
    m.od = {0.7f, 0.7f, 0.75f};
    m.kd = 0.8f;
    m.ks = 0.5f;
    m.n = 30.0f;
    m.shading = spec.shading;
    s.materials.push_back(m);
    const auto mesh = std::make_shared<const Mesh>(make_sphere(1.0f, spec.stacks, 2 * spec.stacks));
    for (const glm::vec3& c : spec.centres)
        s.objects.push_back({"sphere", mesh, glm::translate(glm::mat4(1.0f), c), 1});
    return s;
}

}  // namespace tessera

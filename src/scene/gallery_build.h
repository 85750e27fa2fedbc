// The parts the gallery's scenes are built from (scene/gallery*.cpp), so that each builder
// states only what is its own: the frame and camera, Phong materials, the ambient light, point
// and directional lights.
#pragma once

#include <string>
#include <utility>

#include <glm/glm.hpp>

#include "tessera/scene.h"

namespace tessera {

// A material by its name, Od and Phong's specular term (ks, n); the rest Material's defaults.
inline Material phong_material(std::string name, glm::vec3 od, float ks, float n) {
    Material m;
    m.name = std::move(name);
    m.od = od;
    m.ks = ks;
    m.n = n;
    return m;
}

inline Light ambient_light(glm::vec3 colour) {
    Light l;
    l.type = LightType::Ambient;
    l.colour = colour;
    return l;
}

inline Light point_light(glm::vec3 position, glm::vec3 colour, glm::vec3 specular,
                         glm::vec3 attenuation = {1.0f, 0.0f, 0.0f}) {
    Light l;
    l.type = LightType::Point;
    l.position = position;
    l.colour = colour;
    l.specular = specular;
    l.attenuation = attenuation;
    return l;
}

// `direction`: the way the light travels, normalized by the caller.
inline Light directional_light(glm::vec3 direction, glm::vec3 colour,
                               glm::vec3 specular = glm::vec3(1.0f)) {
    Light l;
    l.type = LightType::Directional;
    l.direction = direction;
    l.colour = colour;
    l.specular = specular;
    return l;
}

// A w x h scene on `background`, seen from `eye` towards `target` with y up, the vertical field
// of view `fovy` (degrees) and the near and far distances; lit by `ambient` alone so far, drawn
// with the thesis's modified A-buffer (8 samples).
inline Scene gallery_frame(int w, int h, glm::vec3 background, glm::vec3 eye, glm::vec3 target,
                           float fovy, float near_d, float far_d, glm::vec3 ambient) {
    Scene s;
    s.width = w;
    s.height = h;
    s.background = background;
    s.camera = look_at(eye, target, {0, 1, 0}, fovy, float(w) / float(h), near_d, far_d);
    s.lights = {ambient_light(ambient)};
    s.options.antialias = Antialias::ABuffer8;
    return s;
}

}  // namespace tessera

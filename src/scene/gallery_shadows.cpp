// Multi-pass effects in the gallery: a courtyard of columns, a ball and a ring on a floor under
// three shadowing lights at once, a low sun (directional, orthographic map, 3x3 filter), a warm
// spot light (perspective map) and a blue lamp among the columns (point light, cube map).
#include "scene/gallery_shadows.h"

#include <glm/gtc/matrix_transform.hpp>
#include <memory>

#include "scene/gallery_build.h"

namespace tessera {

GalleryScene shadow_courtyard(int w, int h) {
    Scene s = gallery_frame(w, h, {0.05f, 0.06f, 0.09f}, {0.0f, 4.4f, 7.5f}, {0.0f, 0.3f, 0.0f},
                            45.0f, 0.5f, 60.0f, {0.12f, 0.12f, 0.14f});
    const glm::vec3 sunlight(0.55f, 0.52f, 0.45f), lamplight(0.25f, 0.45f, 1.0f);
    Light sun =
        directional_light(glm::normalize(glm::vec3(-0.8f, -1.0f, -0.5f)), sunlight, sunlight);
    LightShadow sun_map;
    sun_map.size = 1024;
    sun_map.pcf = 3;
    sun.shadow = sun_map;
    Light spot;
    spot.type = LightType::Spot;
    spot.position = {2.6f, 4.0f, 2.4f};
    spot.direction = glm::normalize(glm::vec3(-0.6f, -1.0f, -0.55f));
    spot.spot_cutoff = 28.0f;
    spot.spot_exponent = 4.0f;
    spot.colour = spot.specular = {0.9f, 0.55f, 0.3f};
    spot.attenuation = {1.0f, 0.02f, 0.01f};
    LightShadow spot_map;
    spot_map.size = 512;
    spot.shadow = spot_map;
    Light lamp = point_light({-1.6f, 1.0f, -0.9f}, lamplight, lamplight, {1.0f, 0.2f, 0.25f});
    LightShadow lamp_map;
    lamp_map.size = 256;
    lamp.shadow = lamp_map;
    s.lights.insert(s.lights.end(), {sun, spot, lamp});
    s.options.shading = Shading::Phong;
    s.options.cull = CullMode::Back;

    Material floor = phong_material("floor", {0.75f, 0.74f, 0.7f}, 0.1f, 8.0f);
    Material stone = phong_material("stone", {0.85f, 0.8f, 0.7f}, 0.2f, 20.0f);
    Material shiny = phong_material("shiny", {0.8f, 0.8f, 0.85f}, 0.7f, 60.0f);
    s.materials = {floor, stone, shiny};

    const glm::mat4 ground = glm::rotate(glm::scale(glm::mat4(1.0f), {6, 1, 6}),
                                         glm::radians(-90.0f), glm::vec3(1, 0, 0));
    s.objects.push_back({"floor", std::make_shared<const Mesh>(make_plane(8, 8)), ground, 0});
    auto column = std::make_shared<const Mesh>(make_cylinder(0.25f, 2.4f, 32, true));
    for (const glm::vec2 at : {glm::vec2(-2.6f, -2.2f), glm::vec2(-0.6f, -2.6f),
                               glm::vec2(1.4f, -2.4f), glm::vec2(-3.0f, 0.2f)})
        s.objects.push_back(
            {"column", column, glm::translate(glm::mat4(1.0f), {at.x, 1.2f, at.y}), 1});
    s.objects.push_back({"ball", std::make_shared<const Mesh>(make_sphere(0.7f, 32, 48)),
                         glm::translate(glm::mat4(1.0f), {0.2f, 0.7f, 0.3f}), 2});
    const glm::mat4 ring = glm::rotate(glm::translate(glm::mat4(1.0f), {1.9f, 0.75f, 0.6f}),
                                       glm::radians(70.0f), glm::vec3(1, 0, 0));
    s.objects.push_back(
        {"ring", std::make_shared<const Mesh>(make_torus(0.5f, 0.16f, 48, 24)), ring, 2});
    s.objects.push_back(
        {"block", std::make_shared<const Mesh>(make_cube(1)),
         glm::scale(glm::translate(glm::mat4(1.0f), {-1.2f, 0.35f, 1.2f}), glm::vec3(0.35f)), 1});
    return {"shadow_courtyard",
            "shadow maps: a sun, a spot light and a point lamp, each casting shadows", s};
}

}  // namespace tessera

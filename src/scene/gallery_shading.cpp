// Gallery scenes for shading and lighting models (sections 1.8 and 1.15): a row of spheres, one
// per reflection model, under two coloured point lights; and a low-polygon sphere three times,
// Gouraud, Phong and Fast Phong shaded, under one light whose highlight falls inside a face.
#include "scene/gallery_shading.h"

#include <memory>

#include <glm/gtc/matrix_transform.hpp>

#include "scene/gallery_build.h"

namespace tessera {
namespace {

Scene two_light_scene(int width, int height, glm::vec3 eye) {
    Scene s = gallery_frame(width, height, {0.05f, 0.05f, 0.08f}, eye, {0, 0, 0}, 40.0f, 0.5f,
                            100.0f, glm::vec3(0.08f));
    const glm::vec3 warm(1.0f, 0.55f, 0.3f), cool(0.3f, 0.5f, 1.0f);
    s.lights.push_back(point_light({-6.0f, 4.0f, 6.0f}, warm, warm));
    s.lights.push_back(point_light({6.0f, 3.0f, 5.0f}, cool, cool));
    s.options.cull = CullMode::Back;
    return s;
}

}  // namespace

GalleryScene lighting_models(int width, int height) {
    Scene s = two_light_scene(width, height, {0, 0, 9.5f});
    auto sphere = std::make_shared<const Mesh>(make_sphere(0.9f, 32, 64));
    Material phong;
    phong.name = "phong";
    phong.od = {0.85f, 0.85f, 0.85f};
    phong.kd = 0.8f;
    phong.ks = 0.6f;
    phong.n = 30.0f;
    phong.shading = Shading::Phong;
    Material blinn = phong;
    blinn.name = "blinn";
    blinn.model = LightingModel::Blinn;
    blinn.n = 120.0f;  // N.H is nearer 1 than R.V: a larger exponent for a highlight of like size
    Material cook = phong;
    cook.name = "cook_torrance";
    cook.model = LightingModel::CookTorrance;
    cook.od = {0.95f, 0.64f, 0.54f};  // copper-like
    cook.kd = 0.3f;
    cook.ks = 3.0f;
    cook.roughness = 0.25f;
    cook.ior = 8.0f;
    cook.os = {0.95f, 0.64f, 0.54f};
    Material strauss = phong;
    strauss.name = "strauss";
    strauss.model = LightingModel::Strauss;
    strauss.od = {0.9f, 0.75f, 0.3f};  // gold-like metal
    strauss.smoothness = 0.8f;
    strauss.metalness = 0.8f;
    const Material materials[4] = {phong, blinn, cook, strauss};
    for (int i = 0; i < 4; ++i) {
        s.materials.push_back(materials[i]);
        const glm::mat4 t =
            glm::translate(glm::mat4(1.0f), {2.1f * (static_cast<float>(i) - 1.5f), 0.0f, 0.0f});
        s.objects.push_back(
            {materials[i].name, sphere, t, static_cast<std::uint32_t>(s.materials.size() - 1)});
    }
    return {"lighting_models",
            "section 1.8: Phong, Blinn, Cook-Torrance, Strauss (BAGS), Phong shaded, two lights",
            s};
}

GalleryScene highlight_gouraud_phong(int width, int height) {
    Scene s = two_light_scene(width, height, {0, 0, 10.0f});
    Light key;
    key.type = LightType::Directional;
    key.direction = glm::normalize(glm::vec3(-0.25f, -0.3f, -1.0f));
    key.colour = {0.8f, 0.8f, 0.8f};
    key.specular = {1.0f, 1.0f, 1.0f};
    s.lights = {s.lights[0], key};
    auto sphere = std::make_shared<const Mesh>(make_sphere(1.3f, 8, 12));
    const Shading shadings[3] = {Shading::Gouraud, Shading::Phong, Shading::FastPhong};
    for (int i = 0; i < 3; ++i) {
        Material m;
        m.name = std::string(to_string(shadings[i]));
        m.od = {0.2f, 0.45f, 0.85f};
        m.kd = 0.8f;
        m.ks = 0.9f;
        m.n = 60.0f;
        m.shading = shadings[i];
        s.materials.push_back(m);
        const glm::mat4 t =
            glm::translate(glm::mat4(1.0f), {3.0f * static_cast<float>(i - 1), 0.0f, 0.0f});
        s.objects.push_back(
            {m.name, sphere, t, static_cast<std::uint32_t>(s.materials.size() - 1)});
    }
    return {"highlight_gouraud_phong",
            "section 1.15.1: a 96-triangle sphere, Gouraud (left) misses the highlight that Phong "
            "(middle) and Fast Phong (right) catch",
            s};
}

}  // namespace tessera

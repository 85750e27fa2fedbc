// The built-in gallery: the thesis's comparison figures 5.1-5.4 rebuilt as far as the features
// implemented so far reach (vertex colours stand in for textures until the texture issue, and
// figure 5.3's transparency waits for the A-buffer issue), plus the benchmark's sphere grid.
#include <memory>

#include <glm/gtc/matrix_transform.hpp>

#include "tessera/loaders.h"

namespace tessera {
namespace {

Scene base_scene(int width, int height, glm::vec3 eye, glm::vec3 target) {
    Scene s;
    s.width = width;
    s.height = height;
    s.background = {0.05f, 0.05f, 0.08f};
    s.camera = look_at(eye, target, {0, 1, 0}, 45.0f, float(width) / float(height), 0.5f, 100.0f);
    Light ambient;
    ambient.type = LightType::Ambient;
    ambient.colour = {0.2f, 0.2f, 0.2f};
    Light key;
    key.type = LightType::Point;
    key.position = {-3.0f, 4.0f, 6.0f};
    key.colour = {0.9f, 0.9f, 0.85f};
    key.specular = {1.0f, 1.0f, 1.0f};
    key.attenuation = {1.0f, 0.01f, 0.001f};
    s.lights = {ambient, key};
    return s;
}

std::uint32_t add_material(Scene& s, Material m) {
    s.materials.push_back(std::move(m));
    return static_cast<std::uint32_t>(s.materials.size() - 1);
}

Object object(const std::string& name, Mesh mesh, glm::mat4 transform, std::uint32_t material) {
    return {name, std::make_shared<const Mesh>(std::move(mesh)), transform, material};
}

// Figure 5.1: a quad of two triangles. Its four corners differ in colour, so any error along the
// shared diagonal (the thesis's seam) would show as a line.
GalleryScene stone_quad(int w, int h) {
    Scene s = base_scene(w, h, {0, 0, 3.2f}, {0, 0, 0});
    Mesh quad = make_plane(1, 1);
    quad.colours = {{0.55f, 0.52f, 0.48f, 1}, {0.75f, 0.72f, 0.66f, 1},
                    {0.40f, 0.38f, 0.36f, 1}, {0.68f, 0.62f, 0.55f, 1}};
    Material stone;
    stone.name = "stone";
    stone.ka = 1.0f;
    stone.kd = 0.9f;
    s.objects.push_back(object("stone_quad", std::move(quad), glm::mat4(1.0f), add_material(s, stone)));
    return {"fig5_1_stone_quad", "figure 5.1: a quad of two triangles, no seam on the diagonal", s};
}

// Figure 5.2: a lit cone.
GalleryScene cone(int w, int h) {
    Scene s = base_scene(w, h, {0, 1.2f, 4.0f}, {0, 0, 0});
    Material m;
    m.name = "cone";
    m.od = {0.85f, 0.45f, 0.2f};
    m.ks = 0.5f;
    m.n = 30.0f;
    const glm::mat4 t = glm::rotate(glm::mat4(1.0f), glm::radians(-15.0f), glm::vec3(1, 0, 0));
    s.objects.push_back(object("cone", make_cone(1.0f, 2.0f, 48, true), t, add_material(s, m)));
    s.options.cull = CullMode::Back;
    return {"fig5_2_cone", "figure 5.2: a Gouraud-shaded cone", s};
}

// Figure 5.4: a cube with a red ring on each face (vertex colours on a finely tessellated cube).
GalleryScene ring_cube(int w, int h) {
    Scene s = base_scene(w, h, {2.6f, 2.2f, 3.4f}, {0, 0, 0});
    Mesh cube = make_cube(48);
    apply_pattern(cube, "rings");
    Material m;
    m.name = "ring";
    m.ks = 0.3f;
    m.n = 20.0f;
    s.objects.push_back(object("ring_cube", std::move(cube), glm::mat4(1.0f), add_material(s, m)));
    s.options.cull = CullMode::Back;
    return {"fig5_4_ring_cube", "figure 5.4: a cube with a red ring", s};
}

// The benchmark's grid of overlapping spheres (../bench/spheres_*.json), small.
GalleryScene spheres(int w, int h) {
    Scene s = base_scene(w, h, {0, 0, 11.11f}, {0, 0, 0});
    s.camera = look_at({0, 0, 11.11f}, {0, 0, 0}, {0, 1, 0}, 45.0f, float(w) / float(h), 0.5f, 500.0f);
    auto sphere = std::make_shared<const Mesh>(make_sphere(0.62f, 14, 28));
    for (int r = 0; r < 9; ++r) {
        for (int c = 0; c < 16; ++c) {
            Material m;
            m.name = "sphere";
            const float fc = static_cast<float>(c), fr = static_cast<float>(r);
            m.od = {0.3f + 0.7f * fc / 15.0f, 0.3f + 0.6f * fr / 8.0f, 0.9f - 0.6f * fc / 15.0f};
            m.ks = 0.8f;
            m.n = 40.0f;
            const float z = (r + c) % 2 ? 0.3f : -0.3f;
            const glm::mat4 t = glm::translate(glm::mat4(1.0f), glm::vec3(fc - 7.5f, fr - 4.0f, z));
            s.objects.push_back({"sphere", sphere, t, add_material(s, m)});
        }
    }
    s.options.cull = CullMode::Back;
    return {"spheres", "the benchmark's sphere grid, 144 overlapping spheres", s};
}

}  // namespace

std::vector<GalleryScene> gallery(int width, int height) {
    return {stone_quad(width, height), cone(width, height), ring_cube(width, height),
            spheres(width, height)};
}

}  // namespace tessera

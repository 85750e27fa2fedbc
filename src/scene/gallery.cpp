// The built-in gallery: the thesis's comparison figures 5.1-5.4 rebuilt (figure 5.3's transparent
// quad, figure 5.4's panes in three orders), a receding checkerboard for minification, and the
// benchmark's sphere grid; Tayra's lines (gallery_lines.cpp); fog and stencil
// (gallery_buffers.cpp); environment maps (gallery_environment.cpp); Talisman's image layers
// (gallery_layers.cpp) and TREC textures (gallery_trec.cpp). Textures are procedural, so the
// gallery needs no files.
#include <glm/gtc/matrix_transform.hpp>
#include <memory>

#include "scene/gallery_buffers.h"
#include "scene/gallery_build.h"
#include "scene/gallery_environment.h"
#include "scene/gallery_layers.h"
#include "scene/gallery_lines.h"
#include "scene/gallery_shading.h"
#include "scene/gallery_shadows.h"
#include "scene/gallery_trec.h"
#include "tessera/loaders.h"

namespace tessera {
namespace {

Scene base_scene(int width, int height, glm::vec3 eye, glm::vec3 target) {
    Scene s = gallery_frame(width, height, {0.05f, 0.05f, 0.08f}, eye, target, 45.0f, 0.5f, 100.0f,
                            glm::vec3(0.2f));
    s.lights.push_back(point_light({-3.0f, 4.0f, 6.0f}, {0.9f, 0.9f, 0.85f}, glm::vec3(1.0f),
                                   {1.0f, 0.01f, 0.001f}));
    return s;
}

std::uint32_t add_material(Scene& s, Material m) {
    s.materials.push_back(std::move(m));
    return static_cast<std::uint32_t>(s.materials.size() - 1);
}

Object object(const std::string& name, Mesh mesh, glm::mat4 transform, std::uint32_t material) {
    return {name, std::make_shared<const Mesh>(std::move(mesh)), transform, material};
}

// Figure 5.1: the stone-faced quad, two triangles with a stone texture. The thesis's own render
// showed a seam on the shared diagonal; exact edge functions leave none.
GalleryScene stone_quad(int w, int h) {
    Scene s = base_scene(w, h, {0, 0, 3.2f}, {0, 0, 0});
    Material stone;
    stone.name = "stone";
    stone.kd = 0.9f;
    stone.od = {1, 1, 1};
    stone.texture = make_procedural_texture("stone", 256);
    s.objects.push_back(
        object("stone_quad", make_plane(1, 1), glm::mat4(1.0f), add_material(s, stone)));
    return {"fig5_1_stone_quad", "figure 5.1: a stone-faced quad of two triangles, no seam", s};
}

// Figure 5.3: a transparent quad over the stone face.
GalleryScene transparent_quad(int w, int h) {
    GalleryScene g = stone_quad(w, h);
    Scene& s = g.scene;
    Material glass;
    glass.name = "glass";
    glass.od = {0.2f, 0.5f, 1.0f};
    glass.alpha = 0.5f;
    const glm::mat4 t = glm::rotate(glm::translate(glm::mat4(1.0f), {0.45f, -0.35f, 0.4f}),
                                    glm::radians(25.0f), glm::vec3(0, 0, 1)) *
                        glm::scale(glm::mat4(1.0f), {0.7f, 0.7f, 1.0f});
    s.objects.push_back(object("glass_quad", make_plane(1, 1), t, add_material(s, glass)));
    return {"fig5_3_transparent_quad", "figure 5.3: a transparent quad over the stone face", s};
}

// Figure 5.2: a lit cone.
GalleryScene cone(int w, int h) {
    Scene s = base_scene(w, h, {0, 1.2f, 4.0f}, {0, 0, 0});
    Material m = phong_material("cone", {0.85f, 0.45f, 0.2f}, 0.5f, 30.0f);
    const glm::mat4 t = glm::rotate(glm::mat4(1.0f), glm::radians(-15.0f), glm::vec3(1, 0, 0));
    s.objects.push_back(object("cone", make_cone(1.0f, 2.0f, 48, true), t, add_material(s, m)));
    s.options.cull = CullMode::Back;
    return {"fig5_2_cone", "figure 5.2: a Gouraud-shaded cone", s};
}

// Figure 5.4: a cube with a red ring on each face, textured.
GalleryScene ring_cube(int w, int h) {
    Scene s = base_scene(w, h, {2.6f, 2.2f, 3.4f}, {0, 0, 0});
    Material m = phong_material("ring", {1, 1, 1}, 0.3f, 20.0f);
    m.texture = make_procedural_texture("rings", 256);
    s.objects.push_back(object("ring_cube", make_cube(1), glm::mat4(1.0f), add_material(s, m)));
    s.options.cull = CullMode::Back;
    return {"fig5_4_ring_cube", "figure 5.4: a cube with a red ring", s};
}

// Figure 5.4 with its transparent polygons: three overlapping coloured panes in front of the
// ring cube, one of them cutting through another. `order` 0 gives them back to front, 1 front to
// back, 2 shuffled; the thesis's reference pipeline needed back to front, ours gives the same
// image for all three.
GalleryScene ring_cube_transparent(int w, int h, int order) {
    GalleryScene g = ring_cube(w, h);
    Scene& s = g.scene;
    s.options.cull = CullMode::None;  // the panes are seen from either side
    // Pane centres between the eye and the cube, placed in the camera's own axes.
    const glm::vec3 eye(2.6f, 2.2f, 3.4f);
    const glm::vec3 forward = glm::normalize(-eye);
    const glm::vec3 right = glm::normalize(glm::cross(forward, glm::vec3(0, 1, 0)));
    const glm::vec3 up = glm::cross(right, forward);
    struct Pane {
        glm::vec3 colour, position;
        float angle;
    };
    const Pane panes[3] = {
        {{1.0f, 0.25f, 0.2f}, eye * 0.62f - 0.35f * right + 0.25f * up, 25.0f},  // far
        {{0.2f, 1.0f, 0.3f}, eye * 0.66f + 0.05f * right - 0.2f * up, -40.0f},   // crosses it
        {{0.3f, 0.45f, 1.0f}, eye * 0.75f + 0.3f * right + 0.1f * up, 10.0f}};   // near
    const int orders[3][3] = {{0, 1, 2}, {2, 1, 0}, {1, 2, 0}};
    for (int k : orders[order]) {
        Material m;
        m.name = "pane";
        m.od = panes[k].colour;
        m.alpha = 0.45f;
        m.ka = 2.0f;  // the panes face the camera, away from the key light: lift them by ambient
        // Each pane faces the camera, turned about its own axis by `angle`.
        const glm::mat4 face =
            glm::inverse(glm::lookAt(panes[k].position, eye, glm::vec3(0, 1, 0)));
        const glm::mat4 t =
            face * glm::rotate(glm::mat4(1.0f), glm::radians(panes[k].angle), glm::vec3(0, 1, 0)) *
            glm::scale(glm::mat4(1.0f), {0.36f, 0.26f, 1.0f});
        s.objects.push_back(object("pane", make_plane(1, 1), t, add_material(s, m)));
    }
    static const char* names[3] = {"fig5_4_transparent_back_to_front",
                                   "fig5_4_transparent_front_to_back",
                                   "fig5_4_transparent_shuffled"};
    static const char* titles[3] = {"figure 5.4: transparent panes given back to front",
                                    "figure 5.4: transparent panes given front to back",
                                    "figure 5.4: transparent panes given shuffled"};
    return {names[order], titles[order], s};
}

// A checkerboard plane receding to the horizon: trilinear mip-mapping keeps the far squares from
// aliasing into moire.
GalleryScene checker_plane(int w, int h) {
    Scene s = base_scene(w, h, {0, 1.0f, 4.0f}, {0, 0.6f, -10.0f});
    s.background = {0.55f, 0.65f, 0.8f};
    Mesh plane = make_plane(8, 8);
    for (glm::vec2& t : plane.texcoords) t *= 24.0f;  // 24 repeats of the 8x8 checker
    Material m;
    m.name = "checker";
    m.od = {1, 1, 1};
    m.texture = make_procedural_texture("checker", 256);
    const glm::mat4 t = glm::rotate(glm::scale(glm::mat4(1.0f), {60, 1, 60}), glm::radians(-90.0f),
                                    glm::vec3(1, 0, 0));
    s.lights[1].position = {0, 6, 2};
    s.lights[1].attenuation = {1, 0, 0};
    s.objects.push_back(object("checker_plane", std::move(plane), t, add_material(s, m)));
    return {"checker_plane", "a receding checkerboard: minification without aliasing", s};
}

// The benchmark's grid of overlapping spheres (../bench/spheres_*.json), small.
GalleryScene spheres(int w, int h) {
    Scene s = base_scene(w, h, {0, 0, 11.11f}, {0, 0, 0});
    s.camera =
        look_at({0, 0, 11.11f}, {0, 0, 0}, {0, 1, 0}, 45.0f, float(w) / float(h), 0.5f, 500.0f);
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
    return {stone_quad(width, height),
            transparent_quad(width, height),
            cone(width, height),
            ring_cube(width, height),
            ring_cube_transparent(width, height, 0),
            ring_cube_transparent(width, height, 1),
            ring_cube_transparent(width, height, 2),
            checker_plane(width, height),
            spheres(width, height),
            lighting_models(width, height),
            highlight_gouraud_phong(width, height),
            wireframe_lines(width, height),
            fog_colonnade(width, height),
            ground_fog(width, height),
            stencil_mirror(width, height),
            shadow_courtyard(width, height),
            environment_maps(width, height),
            layers_composited(width, height),
            trec_textures(width, height)};
}

}  // namespace tessera

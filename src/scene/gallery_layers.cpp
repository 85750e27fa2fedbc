// Talisman's image layers in the gallery (section 1.2.1): a checkered ground, a ball threading a
// ring (two depth layers, sorted per pixel where they interpenetrate), a glass pane laid over
// them, and a ring cube rendered full size in its own layer and composited shrunk and turned
// into the top-right corner by its affine warp (minified: the compositor's footprint taps).
#include "scene/gallery_layers.h"

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <memory>

#include "scene/gallery_build.h"

namespace tessera {

GalleryScene layers_composited(int w, int h) {
    Scene s = gallery_frame(w, h, {0.42f, 0.52f, 0.68f}, {0.0f, 2.0f, 7.0f}, {0.0f, 0.1f, 0.0f},
                            42.0f, 0.5f, 60.0f, {0.18f, 0.18f, 0.2f});
    s.lights.push_back(point_light({-3.0f, 5.0f, 6.0f}, {0.95f, 0.92f, 0.85f}, glm::vec3(1.0f),
                                   {1.0f, 0.01f, 0.001f}));
    s.options.shading = Shading::Phong;
    s.options.cull = CullMode::Back;

    Material floor;
    floor.name = "floor";
    floor.od = {1, 1, 1};
    floor.texture = make_procedural_texture("checker", 256);
    Material gold = phong_material("gold", {0.9f, 0.68f, 0.2f}, 0.6f, 30.0f);
    Material ball = phong_material("ball", {0.25f, 0.45f, 0.9f}, 0.7f, 50.0f);
    Material glass;
    glass.name = "glass";
    glass.od = {0.3f, 0.9f, 0.5f};
    glass.alpha = 0.45f;
    glass.ka = 2.0f;  // it faces the camera, half away from the key light: lift it by ambient
    Material ring = phong_material("ring", {1, 1, 1}, 0.3f, 20.0f);
    ring.texture = make_procedural_texture("rings", 256);
    s.materials = {floor, gold, ball, glass, ring};

    // Back to front by priority; the ring and the ball interpenetrate, so they are sorted per
    // pixel by depth instead of by priority.
    const auto layer = [](const char* name, int priority, bool depth) {
        Layer l;
        l.name = name;
        l.priority = priority;
        l.depth = depth;
        return l;
    };
    s.layers = {layer("ground", 0, false), layer("ring", 1, true), layer("ball", 2, true),
                layer("glass", 3, false), layer("inset", 4, false)};
    // The inset: its layer's centre to (0.8 w, 0.24 h), shrunk to 0.42 and turned by 12 degrees
    // (layer pixels -> output pixels).
    const double scale = 0.42, turn = 12.0 * 3.14159265358979 / 180.0;
    const double a = scale * std::cos(turn), b = scale * std::sin(turn);
    const double cx = 0.5 * w, cy = 0.5 * h, tx = 0.8 * w, ty = 0.24 * h;
    s.layers[4].warp.m[0] = a, s.layers[4].warp.m[1] = -b;
    s.layers[4].warp.m[3] = b, s.layers[4].warp.m[4] = a;
    s.layers[4].warp.m[2] = tx - (a * cx - b * cy);
    s.layers[4].warp.m[5] = ty - (b * cx + a * cy);

    const glm::mat4 ground = glm::rotate(
        glm::translate(glm::mat4(1.0f), {0, -1, 0}) * glm::scale(glm::mat4(1.0f), {6, 1, 6}),
        glm::radians(-90.0f), glm::vec3(1, 0, 0));
    Mesh plane = make_plane(16, 16);
    for (glm::vec2& t : plane.texcoords) t *= 3.0f;
    s.objects.push_back({"ground", std::make_shared<const Mesh>(std::move(plane)), ground, 0, 0});
    const glm::mat4 torus = glm::rotate(glm::translate(glm::mat4(1.0f), {-0.9f, 0.0f, 0.0f}),
                                        glm::radians(35.0f), glm::vec3(1, 0, 0.5f));
    s.objects.push_back(
        {"ring", std::make_shared<const Mesh>(make_torus(0.85f, 0.2f, 72, 24)), torus, 1, 1});
    s.objects.push_back({"ball", std::make_shared<const Mesh>(make_sphere(0.72f, 32, 64)),
                         glm::translate(glm::mat4(1.0f), {-0.9f, 0.05f, 0.1f}), 2, 2});
    const glm::mat4 pane = glm::rotate(glm::translate(glm::mat4(1.0f), {1.35f, -0.05f, 1.6f}),
                                       glm::radians(-25.0f), glm::vec3(0, 1, 0)) *
                           glm::scale(glm::mat4(1.0f), {0.7f, 0.8f, 1.0f});
    s.objects.push_back({"glass", std::make_shared<const Mesh>(make_plane(1, 1)), pane, 3, 3});
    const glm::mat4 cube =
        glm::rotate(glm::rotate(glm::translate(glm::mat4(1.0f), {0.0f, 0.1f, 0.0f}),
                                glm::radians(30.0f), glm::vec3(0, 1, 0)),
                    glm::radians(20.0f), glm::vec3(1, 0, 0));
    s.objects.push_back({"ring_cube", std::make_shared<const Mesh>(make_cube(4)),
                         cube * glm::scale(glm::mat4(1.0f), glm::vec3(1.3f)), 4, 4});
    return {"layers_composited",
            "image layers: a ball through a ring composited by depth, a glass pane over them, an "
            "inset layer warped (shrunk and turned)",
            s};
}

}  // namespace tessera

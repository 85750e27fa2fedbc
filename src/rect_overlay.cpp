// Screen rectangles as objects of the drawn scene, by the inverse of the viewing, normalizing
// and viewport transformations.
#include "rect_overlay.h"

#include <memory>
#include <string>

#include "frame_params.h"
#include "geometry/viewing.h"

namespace tessera {
namespace {

// An on-top rectangle's window depth: any in [0,1] does (its depth test is always); the middle
// keeps it clear of the front and back planes' clipping.
constexpr float kOnTopDepth = 0.5f;

}  // namespace

void add_rect_overlays(const Scene& scene, Scene& drawn, std::vector<int>& material_pass) {
    if (scene.rects.empty()) return;
    const ViewTransform view = view_transform(scene.camera);
    // Window (x, y in pixels, depth) -> VRC (output_view's map) -> world.
    const glm::dmat4 window_to_world =
        glm::inverse(glm::dmat4(view.orientation)) * output_view(scene, view).window_to_vrc;
    const auto world = [&](double x, double y, double depth) {
        const glm::dvec4 p = window_to_world * glm::dvec4(x, y, depth, 1.0);
        return glm::vec3(glm::dvec3(p) / p.w);
    };
    for (std::size_t i = 0; i < scene.rects.size(); ++i) {
        const ScreenRect& r = scene.rects[i];
        const double d = r.depth.value_or(kOnTopDepth);
        const double x0 = r.position.x, y0 = r.position.y;
        const double x1 = x0 + r.size.x, y1 = y0 + r.size.y;
        auto mesh = std::make_shared<Mesh>();
        // Bottom-left, bottom-right, top-right, top-left: counter-clockwise in OpenGL's y-up
        // window, a front face; wound the other way when front faces are culled.
        mesh->positions = {world(x0, y1, d), world(x1, y1, d), world(x1, y0, d), world(x0, y0, d)};
        mesh->texcoords = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
        if (scene.options.cull == CullMode::Front)
            mesh->triangles = {{{0, 2, 1}}, {{0, 3, 2}}};
        else
            mesh->triangles = {{{0, 1, 2}}, {{0, 2, 3}}};
        // Unlit (no normals): emission + Ia ka Od, with ka 0, is the rectangle's colour.
        Material m;
        m.name = "rect" + std::to_string(i);
        m.ka = 0.0f;
        m.kd = 0.0f;
        m.emission = r.colour;
        m.texture = r.texture;
        m.sampler = r.sampler;
        m.shading = Shading::Gouraud;
        drawn.materials.push_back(m);
        material_pass.push_back(static_cast<int>(drawn.passes.size()));
        drawn.objects.push_back({m.name, mesh, glm::mat4(1.0f),
                                 static_cast<std::uint32_t>(drawn.materials.size() - 1)});
        Pass p;
        p.objects = {m.name};
        if (!r.depth) {
            p.depth_func = DepthFunc::Always;
            p.depth_write = false;
        }
        drawn.passes.push_back(p);
    }
}

}  // namespace tessera

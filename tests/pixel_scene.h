// Scenes in window units for the stencil and point tests (stencil_test.cpp, line_test.cpp,
// reference/stencil_reference_test.cpp): a parallel camera whose window is the viewport, unlit
// rectangles at chosen depths, and passes that show the stencil buffer's values as colours, one
// pass per value.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "tessera/tessera.h"

namespace tessera::window_scene {

// World (x, y) is window position (x, y) with y up, so image row h - 1 - floor(y); depth runs
// from z = 4 (front) to z = -4 (back). One ambient light of 1: unlit colours show as they are.
inline Scene pixel_scene(int w, int h) {
    Scene s;
    s.width = w;
    s.height = h;
    s.background = {0.0f, 0.0f, 0.0f};
    s.camera.projection = Projection::Parallel;
    s.camera.vrp = {0, 0, 0};
    s.camera.vpn = {0, 0, 1};
    s.camera.vup = {0, 1, 0};
    s.camera.prp = {float(w) / 2.0f, float(h) / 2.0f, 10.0f};
    s.camera.umin = 0;
    s.camera.umax = static_cast<float>(w);
    s.camera.vmin = 0;
    s.camera.vmax = static_cast<float>(h);
    s.camera.front = 4;
    s.camera.back = -4;
    Light ambient;
    ambient.type = LightType::Ambient;
    ambient.colour = glm::vec3(1.0f);
    s.lights = {ambient};
    return s;
}

// Window units, y up; z in (-4, 4).
struct Rect {
    float x0, y0, x1, y1, z;
    bool covers(float x, float y) const { return x > x0 && x < x1 && y > y0 && y < y1; }
};

// An opaque rectangle of one colour (two triangles, no normals), named `name`, with its own
// material (returned, for a stencil state of its own).
inline std::uint32_t add_rect(Scene& s, const std::string& name, const Rect& r, glm::vec3 c) {
    auto mesh = std::make_shared<Mesh>();
    mesh->positions = {{r.x0, r.y0, r.z}, {r.x1, r.y0, r.z}, {r.x1, r.y1, r.z}, {r.x0, r.y1, r.z}};
    mesh->colours.assign(4, glm::vec4(c, 1.0f));
    mesh->triangles = {{{0, 1, 2}}, {{0, 2, 3}}};
    s.materials.push_back(Material{});
    const auto m = static_cast<std::uint32_t>(s.materials.size() - 1);
    s.objects.push_back({name, mesh, glm::mat4(1.0f), m});
    return m;
}

// The colour that shows stencil value v.
inline glm::vec3 value_colour(int v) {
    return glm::vec3(float((v * 37 + 40) % 256), float((v * 91 + 20) % 256),
                     float((v * 53 + 80) % 256)) /
           255.0f;
}

// After the scene's passes: for each value in `values`, a pass drawing a screen-filling
// rectangle of value_colour(value) where the stencil holds it (depth test always, no depth
// write, no stencil change).
inline void add_stencil_view(Scene& s, const std::vector<int>& values) {
    for (const int v : values) {
        const std::string name = "show" + std::to_string(v);
        add_rect(s, name, {-1.0f, -1.0f, float(s.width) + 1.0f, float(s.height) + 1.0f, 3.5f},
                 value_colour(v));
        Pass p;
        p.objects = {name};
        p.depth_write = false;
        p.depth_func = DepthFunc::Always;
        Stencil st;
        st.func = StencilFunc::Equal;
        st.ref = static_cast<std::uint8_t>(v);
        p.stencil = st;
        s.passes.push_back(p);
    }
}

}  // namespace tessera::window_scene

// Tayra's buffers in the gallery. A colonnade receding into fog: two rows of columns and a
// tessellated floor, lit per vertex, fading by OpenGL's exp2 fog towards the sky colour, which the
// background shares, so that the far columns dissolve into it. A valley in ground fog: the fog
// fills the valley floor and thins with height, so hilltops and the tips of the pines stand
// clear of it under the open sky. A mirror masked by the stencil
// buffer: the scene reflected in the mirror's plane appears only where the mirror is.
#include "scene/gallery_buffers.h"

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <memory>

#include "scene/gallery_build.h"

namespace tessera {
namespace {

// An outdoor w x h scene, anti-aliased: the sky's colour behind, an ambient light and a sun
// shining along `sun_direction`, and `fog`.
Scene outdoor_scene(int w, int h, glm::vec3 sky, glm::vec3 ambient_colour, glm::vec3 sun_direction,
                    glm::vec3 sun_colour, const Fog& fog) {
    Scene s;
    s.width = w;
    s.height = h;
    s.background = sky;
    s.lights = {ambient_light(ambient_colour),
                directional_light(glm::normalize(sun_direction), sun_colour)};
    s.options.antialias = Antialias::ABuffer8;
    s.fog = fog;
    return s;
}

// A diffuse material of colour od; returns its index.
std::uint32_t add_diffuse(Scene& s, const char* name, glm::vec3 od) {
    Material m;
    m.name = name;
    m.od = od;
    s.materials.push_back(m);
    return static_cast<std::uint32_t>(s.materials.size() - 1);
}

}  // namespace

GalleryScene fog_colonnade(int w, int h) {
    const glm::vec3 sky{0.62f, 0.66f, 0.72f};
    Fog fog;
    fog.mode = FogMode::Exp2;
    fog.density = 0.08f;
    fog.colour = sky;
    Scene s =
        outdoor_scene(w, h, sky, glm::vec3(0.25f), {-0.6f, -1.0f, -0.4f}, {0.85f, 0.8f, 0.7f}, fog);
    s.camera = look_at({0, 1.6f, 6.0f}, {0, 1.2f, -10.0f}, {0, 1, 0}, 45.0f, float(w) / float(h),
                       0.5f, 100.0f);

    const std::uint32_t stone = add_diffuse(s, "column", {0.85f, 0.78f, 0.66f});
    const std::uint32_t floor = add_diffuse(s, "floor", {0.45f, 0.5f, 0.42f});

    auto column = std::make_shared<const Mesh>(make_cylinder(0.3f, 3.0f, 24, true));
    for (int k = 0; k < 10; ++k)
        for (const float x : {-1.8f, 1.8f}) {
            const glm::mat4 t =
                glm::translate(glm::mat4(1.0f), glm::vec3(x, 1.5f, 2.0f - 4.0f * float(k)));
            s.objects.push_back({"column", column, t, stone});
        }
    const glm::mat4 ground = glm::rotate(glm::scale(glm::mat4(1.0f), {8, 1, 40}),
                                         glm::radians(-90.0f), glm::vec3(1, 0, 0));
    s.objects.push_back({"floor", std::make_shared<const Mesh>(make_plane(16, 80)), ground, floor});
    return {"fog_colonnade", "fog: a colonnade fading into exp2 fog the colour of the sky", s};
}

namespace {

// The valley's ground height at (x, z): a trough along z between hills that rise to either side
// and at the far end, with low swells on the valley floor.
float valley_height(float x, float z) {
    const float sides = 5.0f * (1.0f - std::exp(-(x * x) / 60.0f));
    const float far_end = 2.0f / (1.0f + std::exp((z + 40.0f) / 4.0f));
    const float swells = 0.35f * std::sin(0.45f * x + 0.25f * z) * std::cos(0.3f * z - 0.2f * x);
    return sides + far_end + swells - 0.2f;
}

// The valley's ground: make_plane's grid laid flat (x, y) -> (x, height, -y) over
// [-half.x, half.x] x [front - 2 half.y, front], its normals from the height's gradient by central
// differences.
Mesh valley_ground(glm::vec2 half, float front, int nx, int ny) {
    Mesh m = make_plane(nx, ny);
    constexpr float e = 0.01f;
    for (std::size_t i = 0; i < m.positions.size(); ++i) {
        const float x = m.positions[i].x * half.x;
        const float z = front + (m.positions[i].y - 1.0f) * half.y;
        m.positions[i] = {x, valley_height(x, z), z};
        const float dx = (valley_height(x + e, z) - valley_height(x - e, z)) / (2 * e);
        const float dz = (valley_height(x, z + e) - valley_height(x, z - e)) / (2 * e);
        m.normals[i] = glm::normalize(glm::vec3(-dx, 1.0f, -dz));
    }
    return m;
}

}  // namespace

GalleryScene ground_fog(int w, int h) {
    Fog fog;
    fog.mode = FogMode::Height;
    fog.density = 0.35f;
    fog.height = 0.0f;
    fog.scale_height = 1.0f;
    fog.colour = {0.86f, 0.87f, 0.9f};
    Scene s = outdoor_scene(w, h, {0.5f, 0.64f, 0.82f}, {0.22f, 0.24f, 0.3f}, {0.5f, -0.6f, -0.6f},
                            {1.0f, 0.86f, 0.66f}, fog);
    s.camera = look_at({5.0f, 4.2f, 6.0f}, {-1.5f, 0.8f, -18.0f}, {0, 1, 0}, 50.0f,
                       float(w) / float(h), 0.3f, 150.0f);

    const std::uint32_t grass = add_diffuse(s, "ground", {0.36f, 0.46f, 0.25f});
    const std::uint32_t pine = add_diffuse(s, "pine", {0.12f, 0.3f, 0.16f});
    s.objects.push_back({"ground",
                         std::make_shared<const Mesh>(valley_ground({16.0f, 28.0f}, 8.0f, 96, 168)),
                         glm::mat4(1.0f), grass});

    // Pines on the valley floor and up its sides, placed by a fixed scatter so that the gallery
    // is the same image every run.
    auto tree = std::make_shared<const Mesh>(make_cone(0.5f, 2.2f, 16, true));
    for (int k = 0; k < 90; ++k) {
        const float x = -14.0f + 28.0f * std::fmod(0.618034f * float(k) + 0.13f, 1.0f);
        const float z = 2.0f - 46.0f * std::fmod(0.754878f * float(k) + 0.41f, 1.0f);
        if (z > -3.0f || (x > 1.0f && z > -6.0f)) continue;  // none just in front of the eye
        const float size = 0.7f + 0.6f * std::fmod(0.569840f * float(k), 1.0f);
        const glm::mat4 t = glm::scale(
            glm::translate(glm::mat4(1.0f), {x, valley_height(x, z) + 1.0f * size - 0.1f, z}),
            glm::vec3(size, size, size));
        s.objects.push_back({"pine", tree, t, pine});
    }
    return {"ground_fog", "ground fog: a valley filled with fog that thins with height", s};
}

GalleryScene stencil_mirror(int w, int h) {
    Scene s;
    s.width = w;
    s.height = h;
    s.background = {0.04f, 0.04f, 0.06f};
    s.camera = look_at({2.6f, 1.9f, 4.2f}, {0, 0.8f, -1.0f}, {0, 1, 0}, 45.0f, float(w) / float(h),
                       0.5f, 100.0f);
    Light ambient;
    ambient.type = LightType::Ambient;
    ambient.colour = {0.2f, 0.2f, 0.2f};
    Light key;
    key.type = LightType::Point;
    key.position = {-2.0f, 4.0f, 3.0f};
    key.colour = {0.9f, 0.9f, 0.85f};
    s.lights = {ambient, key};
    s.options.antialias = Antialias::ABuffer8;

    const auto material = [&](const char* name, glm::vec3 od, float ks) {
        Material m;
        m.name = name;
        m.od = od;
        m.ks = ks;
        m.n = 30.0f;
        s.materials.push_back(m);
        return static_cast<std::uint32_t>(s.materials.size() - 1);
    };
    const std::uint32_t gold = material("gold", {0.9f, 0.65f, 0.2f}, 0.6f);
    const std::uint32_t blue = material("blue", {0.2f, 0.35f, 0.9f}, 0.5f);
    const std::uint32_t tiles = material("floor", {0.55f, 0.55f, 0.5f}, 0.0f);
    const std::uint32_t wood = material("frame", {0.4f, 0.25f, 0.12f}, 0.1f);
    const std::uint32_t glass = material("mirror", {0.8f, 0.8f, 0.8f}, 0.0f);
    const auto add = [&](const char* name, Mesh mesh, glm::mat4 t, std::uint32_t m) {
        s.objects.push_back({name, std::make_shared<const Mesh>(std::move(mesh)), t, m});
    };
    add("torus", make_torus(0.6f, 0.22f, 48, 24),
        glm::rotate(glm::translate(glm::mat4(1.0f), {-0.3f, 0.9f, -0.4f}), glm::radians(60.0f),
                    glm::vec3(1, 0.3f, 0)),
        gold);
    add("ball", make_sphere(0.45f, 24, 48), glm::translate(glm::mat4(1.0f), {1.1f, 0.45f, 0.6f}),
        blue);
    // The floor ends at the mirror's plane, z = -2.
    add("floor", make_plane(12, 9),
        glm::rotate(
            glm::translate(glm::mat4(1.0f), {0, 0, 1.0f}) * glm::scale(glm::mat4(1.0f), {4, 1, 3}),
            glm::radians(-90.0f), glm::vec3(1, 0, 0)),
        tiles);
    const glm::vec3 centre{0, 1.3f, -2.0f}, half{1.6f, 1.1f, 0};
    add("mirror", make_plane(1, 1),
        glm::scale(glm::translate(glm::mat4(1.0f), centre), {half.x, half.y, 1}), glass);
    // The frame's bars meet without overlapping (no coplanar faces to tie in depth).
    for (const float sx : {-1.0f, 1.0f}) {
        add("frame", make_cube(1),
            glm::scale(
                glm::translate(glm::mat4(1.0f), centre + glm::vec3(sx * (half.x + 0.06f), 0, 0)),
                {0.06f, half.y + 0.12f, 0.06f}),
            wood);
        add("frame", make_cube(1),
            glm::scale(
                glm::translate(glm::mat4(1.0f), centre + glm::vec3(0, sx * (half.y + 0.06f), 0)),
                {half.x, 0.06f, 0.06f}),
            wood);
    }
    // 1: the mirror into the stencil buffer alone (no colour, no depth); 2: the scene reflected in
    // the plane z = -2, only where the stencil holds 1; 3: the scene itself, the mirror not drawn.
    Pass mask;
    mask.objects = {"mirror"};
    mask.colour_write = false;
    mask.depth_write = false;
    Stencil mark;
    mark.ref = 1;
    mark.pass = StencilOp::Replace;
    mask.stencil = mark;
    Pass reflection;
    reflection.objects = {"torus", "ball", "floor"};
    reflection.transform = glm::translate(glm::mat4(1.0f), {0, 0, -2.0f}) *
                           glm::scale(glm::mat4(1.0f), {1, 1, -1}) *
                           glm::translate(glm::mat4(1.0f), {0, 0, 2.0f});
    Stencil inside;
    inside.func = StencilFunc::Equal;
    inside.ref = 1;
    reflection.stencil = inside;
    Pass world;
    world.objects = {"torus", "ball", "floor", "frame"};
    s.passes = {mask, reflection, world};
    return {"stencil_mirror",
            "stencil: a mirror, its reflection drawn in a second pass only where a first pass "
            "marked the stencil buffer",
            s};
}

}  // namespace tessera

// A wireframe torus round a solid sphere, a helix drawn as a wide line strip and a ring of square
// points: lines and points binned,
// depth-checked against the sphere and each other, Gouraud-coloured along their length and,
// with the gallery's anti-aliasing, covered exactly by their rectangles.
#include "scene/gallery_lines.h"

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <memory>
#include <numbers>
#include <set>
#include <utility>

#include "scene/gallery_build.h"

namespace tessera {

namespace {

// The edges of a mesh's triangles, each once, as a mesh of lines alone (no normals: unlit), its
// vertices coloured by `colour` of their position.
template <class Colour>
Mesh wireframe(const Mesh& solid, Colour colour) {
    Mesh m;
    m.positions = solid.positions;
    for (const glm::vec3& p : m.positions) m.colours.push_back(colour(p));
    std::set<std::pair<std::uint32_t, std::uint32_t>> edges;
    for (const Triangle& t : solid.triangles)
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t a = t.v[k], b = t.v[(k + 1) % 3];
            if (edges.insert({std::min(a, b), std::max(a, b)}).second) m.lines.push_back({{a, b}});
        }
    return m;
}

}  // namespace

GalleryScene wireframe_lines(int w, int h) {
    Scene s = gallery_frame(w, h, {0.05f, 0.05f, 0.08f}, {0, 2.2f, 5.2f}, {0, 0, 0}, 45.0f, 0.5f,
                            100.0f, glm::vec3(0.2f));
    s.lights.push_back(
        directional_light(glm::normalize(glm::vec3(-1.0f, -1.5f, -1.0f)), {0.85f, 0.85f, 0.8f}));

    Material ball = phong_material("ball", {0.85f, 0.55f, 0.25f}, 0.5f, 30.0f);
    s.materials.push_back(ball);
    s.objects.push_back(
        {"ball", std::make_shared<const Mesh>(make_sphere(0.8f, 24, 48)), glm::mat4(1.0f), 1});

    Material wire;
    wire.name = "wire";
    wire.line_width = 1.5f;
    s.materials.push_back(wire);
    const glm::mat4 tilt = glm::rotate(glm::mat4(1.0f), glm::radians(25.0f), glm::vec3(1, 0, 0));
    s.objects.push_back({"wire torus",
                         std::make_shared<const Mesh>(wireframe(
                             make_torus(1.4f, 0.35f, 40, 12),
                             [](const glm::vec3& p) {
                                 const float a = std::atan2(p.z, p.x) / std::numbers::pi_v<float>;
                                 return glm::vec4(0.3f + 0.7f * std::abs(a), 0.9f,
                                                  1.0f - 0.7f * std::abs(a), 1.0f);
                             })),
                         tilt, 2});

    // A helix up through the torus's hole, a strip of segments from red to blue, 3 pixels wide.
    Mesh helix;
    constexpr int kTurns = 4, kSteps = 240;
    for (int i = 0; i <= kSteps; ++i) {
        const float t = static_cast<float>(i) / kSteps;
        const float a = 2.0f * std::numbers::pi_v<float> * kTurns * t;
        helix.positions.push_back({1.05f * std::cos(a), -1.3f + 2.6f * t, 1.05f * std::sin(a)});
        helix.colours.push_back({1.0f - t, 0.2f, t, 1.0f});
        if (i > 0)
            helix.lines.push_back(
                {{static_cast<std::uint32_t>(i - 1), static_cast<std::uint32_t>(i)}});
    }
    Material thick;
    thick.name = "helix";
    thick.line_width = 3.0f;
    s.materials.push_back(thick);
    s.objects.push_back(
        {"helix", std::make_shared<const Mesh>(std::move(helix)), glm::mat4(1.0f), 3});
    // A ring of square points under the torus, 3 pixels a side, inside the picture.
    Mesh cloud;
    constexpr int kPoints = 360;
    for (int i = 0; i < kPoints; ++i) {
        const float a = 2.0f * std::numbers::pi_v<float> * static_cast<float>(i) / kPoints;
        const float r = 1.75f + 0.12f * std::sin(7.0f * a);
        cloud.positions.push_back(
            {r * std::cos(a), -0.85f + 0.08f * std::cos(5.0f * a), r * std::sin(a)});
        cloud.colours.push_back({1.0f, 0.85f, 0.3f + 0.7f * std::abs(std::sin(3.0f * a)), 1.0f});
        cloud.points.push_back(static_cast<std::uint32_t>(i));
    }
    Material dots;
    dots.name = "dots";
    dots.point_size = 3.0f;
    s.materials.push_back(dots);
    s.objects.push_back(
        {"points", std::make_shared<const Mesh>(std::move(cloud)), glm::mat4(1.0f), 4});
    return {
        "lines_wireframe",
        "Tayra's lines and points: a wireframe torus, a helix and a ring of points round a sphere",
        s};
}

}  // namespace tessera

// Clipping and the guard band at any scale (sections 3.5, 3.6): a triangle of any finite size
// must render as the same triangle clipped by hand to a small window around the view. The hand
// clipping is done here, in double, on the triangle's plane (z = 0, facing a look-at camera), and
// the clipped polygon, a few units across, is drawn as a fan. Unlit constant colour: the images
// must agree except for pixels whose centre lies within a pixel of a clipped edge. A clipper that
// interpolates a + t (b - a) in float fails from 3e6 on (docs/architecture.md, clipping).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "tessera/renderer.h"
#include "tessera/scene.h"

namespace tessera {
namespace {

constexpr int kW = 64, kH = 48;
constexpr double kEye = 5.0, kFovy = 45.0;

// A triangle in the z = 0 plane, given by its corners (double, as written; the scene gets their
// float roundings).
struct Tri {
    glm::dvec2 a, b, c;
};

Scene scene_of(const std::vector<glm::vec2>& fan_or_triangle, ClipMode mode) {
    Scene s;
    s.width = kW;
    s.height = kH;
    s.camera = look_at({0, 0, static_cast<float>(kEye)}, {0, 0, 0}, {0, 1, 0},
                       static_cast<float>(kFovy), float(kW) / float(kH), 0.5f, 100.0f);
    Light ambient;
    ambient.type = LightType::Ambient;
    ambient.colour = glm::vec3(1.0f);
    s.lights = {ambient};
    s.options.clip = mode;
    s.options.threads = 1;
    auto mesh = std::make_shared<Mesh>();
    for (const glm::vec2& p : fan_or_triangle) {
        mesh->positions.emplace_back(p.x, p.y, 0.0f);
        mesh->colours.emplace_back(1.0f, 1.0f, 1.0f, 1.0f);  // no normals: unlit, Ia ka colour
    }
    for (std::uint32_t i = 1; i + 1 < fan_or_triangle.size(); ++i)
        mesh->triangles.push_back(Triangle{{0, i, i + 1}});
    s.objects.push_back({"t", mesh, glm::mat4(1.0f), 0});
    return s;
}

// Sutherland-Hodgman in double against the axis-aligned box |x|, |y| <= r.
std::vector<glm::dvec2> clip_to_box(std::vector<glm::dvec2> poly, double r) {
    const auto pass = [&](auto inside, auto cross) {
        std::vector<glm::dvec2> out;
        for (std::size_t i = 0; i < poly.size(); ++i) {
            const glm::dvec2 p = poly[i], q = poly[(i + 1) % poly.size()];
            if (inside(p) && !inside(q)) out.push_back(cross(p, q));
            if (!inside(p) && inside(q)) out.push_back(cross(q, p));
            if (inside(q)) out.push_back(q);
        }
        poly = out;
    };
    for (int axis = 0; axis < 2; ++axis)
        for (const double side : {-1.0, 1.0}) {
            const auto inside = [&](glm::dvec2 p) { return side * p[axis] <= r; };
            // The edge's line met with the box side, from the line's implicit form: with p, q
            // floats their products are exact in double, so the point is accurate however far
            // away the corners are (a lerp from a corner at 1e38 would lose everything).
            const auto cross = [&](glm::dvec2 p, glm::dvec2 q) {
                const int o = 1 - axis;
                const double at = side * r;
                glm::dvec2 x;
                x[axis] = at;
                x[o] = (p[o] * q[axis] - p[axis] * q[o] + at * (q[o] - p[o])) / (q[axis] - p[axis]);
                return x;
            };
            pass(inside, cross);
        }
    return poly;
}

// Screen position (pixels, y down) of a point of the z = 0 plane under the test's camera.
glm::dvec2 to_screen(glm::dvec2 p) {
    const double t = std::tan(kFovy * 0.5 * 3.14159265358979323846 / 180.0);
    const double aspect = double(kW) / kH;
    return {(p.x / (kEye * t * aspect) + 1.0) * 0.5 * kW, (1.0 - p.y / (kEye * t)) * 0.5 * kH};
}

// Distance in pixels from (px, py) to the segment p-q (screen space).
double distance_to_segment(glm::dvec2 x, glm::dvec2 p, glm::dvec2 q) {
    const glm::dvec2 d = q - p;
    const double t = std::clamp(glm::dot(x - p, d) / glm::dot(d, d), 0.0, 1.0);
    return glm::length(x - (p + t * d));
}

struct Case {
    const char* name;
    double scale;
    ClipMode mode;
};

class HugeTriangle : public ::testing::TestWithParam<Case> {};

// Three shapes at each scale: one covering the whole view, one whose long edge crosses the view
// (a slope of 0.4 through (0.3, 0.2)), and one with a vertex inside the view and two far away.
std::vector<Tri> shapes(double s) {
    const double m = 0.4, x0 = 0.3, y0 = 0.2;
    return {
        {{-s, -s}, {s, -s}, {0, s}},
        {{-s, y0 + m * (-s - x0)}, {0, -s}, {s, y0 + m * (s - x0)}},
        {{0.5, 0.25}, {-s, -0.5 * s}, {-0.25 * s, -s}},
    };
}

TEST_P(HugeTriangle, RendersAsItsHandClippedPolygon) {
    const Case c = GetParam();
    for (const Tri& written : shapes(c.scale)) {
        // The corners as the scene holds them (float), and the same in double for the clipping.
        const std::vector<glm::vec2> corners = {glm::vec2(written.a), glm::vec2(written.b),
                                                glm::vec2(written.c)};
        std::vector<glm::dvec2> exact(corners.begin(), corners.end());
        // Counter-clockwise for the hand-clipped fan too (culling is off; order kept anyway).
        const std::vector<glm::dvec2> clipped = clip_to_box(exact, 10.0);
        ASSERT_GE(clipped.size(), 3u) << c.name;
        std::vector<glm::vec2> fan(clipped.begin(), clipped.end());

        Renderer r;
        FrameBuffer huge, reference;
        r.render(scene_of(corners, c.mode), huge);
        r.render(scene_of(fan, c.mode), reference);

        // Pixels may differ only next to an edge of the triangle that crosses the view.
        int differing = 0, unexplained = 0;
        for (int y = 0; y < kH; ++y)
            for (int x = 0; x < kW; ++x) {
                const std::size_t i = (static_cast<std::size_t>(y) * kW + x) * 4;
                if (std::equal(huge.rgba.begin() + i, huge.rgba.begin() + i + 4,
                               reference.rgba.begin() + i))
                    continue;
                ++differing;
                const glm::dvec2 centre(x + 0.5, y + 0.5);
                double nearest = 1e300;
                for (int k = 0; k < 3; ++k)
                    nearest = std::min(nearest, distance_to_segment(centre, to_screen(exact[k]),
                                                                    to_screen(exact[(k + 1) % 3])));
                if (nearest > 1.0) ++unexplained;
            }
        EXPECT_EQ(unexplained, 0) << c.name << ": " << differing << " pixels differ, "
                                  << unexplained << " away from every edge";
    }
}

// From moderate to the largest floats, in both modes.
INSTANTIATE_TEST_SUITE_P(
    Scales, HugeTriangle,
    ::testing::Values(
        Case{"1e3_clip", 1e3, ClipMode::Clip}, Case{"1e3_scissor", 1e3, ClipMode::Scissor},
        Case{"1e5_clip", 1e5, ClipMode::Clip}, Case{"1e5_scissor", 1e5, ClipMode::Scissor},
        Case{"3e6_clip", 3e6, ClipMode::Clip}, Case{"3e6_scissor", 3e6, ClipMode::Scissor},
        Case{"1e8_clip", 1e8, ClipMode::Clip}, Case{"1e8_scissor", 1e8, ClipMode::Scissor},
        Case{"1e12_clip", 1e12, ClipMode::Clip}, Case{"1e12_scissor", 1e12, ClipMode::Scissor},
        Case{"1e20_clip", 1e20, ClipMode::Clip}, Case{"1e20_scissor", 1e20, ClipMode::Scissor},
        Case{"1e37_clip", 1e37, ClipMode::Clip}, Case{"1e37_scissor", 1e37, ClipMode::Scissor},
        Case{"3e38_clip", 3e38, ClipMode::Clip}, Case{"3e38_scissor", 3e38, ClipMode::Scissor}),
    [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace tessera

// The whole pipeline against analytic projections, and its two clipping modes against each other.
#include <cmath>
#include <memory>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "tessera/tessera.h"

namespace tessera {
namespace {

Mesh square(float half) {
    Mesh m;
    m.positions = {{-half, -half, 0}, {half, -half, 0}, {half, half, 0}, {-half, half, 0}};
    m.normals.assign(4, {0, 0, 1});
    m.triangles = {{{0, 1, 2}}, {{0, 2, 3}}};
    return m;
}

Scene unlit_scene(int w, int h) {
    Scene s;
    s.width = w;
    s.height = h;
    s.camera = look_at({0, 0, 10}, {0, 0, 0}, {0, 1, 0}, 60.0f, float(w) / float(h), 1.0f, 100.0f);
    Light amb;
    amb.type = LightType::Ambient;
    amb.colour = {1, 1, 1};
    s.lights = {amb};
    s.materials[0].od = {1, 1, 1};
    return s;
}

TEST(Pipeline, SquareProjectsToItsAnalyticRectangle) {
    for (ClipMode mode : {ClipMode::Clip, ClipMode::Scissor}) {
        const int w = 160, h = 120;
        Scene s = unlit_scene(w, h);
        s.options.clip = mode;
        const float half = 3.0f, d = 10.0f;
        s.objects.push_back(
            {"square", std::make_shared<const Mesh>(square(half)), glm::mat4(1.0f), 0});
        Renderer r;
        FrameBuffer fb;
        const Stats& st = r.render(s, fb);
        // Half the square's side in pixels: (half / (d tan 30deg)) * (h / 2).
        const double px = half / (d * std::tan(glm::radians(30.0))) * (h / 2.0);
        int lit = 0;
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                const double cx = x + 0.5 - w / 2.0, cy = y + 0.5 - h / 2.0;
                const bool in = std::abs(cx) < px && std::abs(cy) < px;
                const bool border =
                    std::abs(std::abs(cx) - px) < 1e-3 || std::abs(std::abs(cy) - px) < 1e-3;
                const bool drawn = fb.rgba[(std::size_t(y) * w + x) * 4] == 255;
                lit += drawn;
                if (!border) ASSERT_EQ(drawn, in) << x << "," << y;
                if (drawn)
                    ASSERT_NEAR(fb.depth[std::size_t(y) * w + x],
                                (d - 1.0) / (100.0 - 1.0) * 100.0 / d, 1e-5);
            }
        // Lazy shading shades each visible pixel once.
        EXPECT_EQ(st.pixels_shaded, std::uint64_t(lit));
        EXPECT_EQ(st.pixels_rasterized, std::uint64_t(lit));
    }
}

// A scene whose geometry crosses every plane of the view volume, the eye plane included.
Scene crossing_scene(ClipMode mode) {
    Scene s = unlit_scene(200, 150);
    s.options.clip = mode;
    Light l;
    l.position = {2, 5, 5};
    s.lights.push_back(l);
    s.lights[0].colour = {0.2f, 0.2f, 0.2f};
    Mesh ground = make_plane(8, 8);
    ground.colours.resize(ground.positions.size());
    for (std::size_t i = 0; i < ground.positions.size(); ++i)
        ground.colours[i] = {0.5f + 0.5f * ground.positions[i].x, 0.5f,
                             0.5f + 0.5f * ground.positions[i].y, 1};
    // A ground plane from far behind the eye to beyond the far plane, wider than the view.
    const glm::mat4 t =
        glm::rotate(glm::scale(glm::translate(glm::mat4(1.0f), {0, -2, 0}), {400, 1, 400}),
                    glm::radians(-90.0f), glm::vec3(1, 0, 0));
    s.objects.push_back({"ground", std::make_shared<const Mesh>(std::move(ground)), t, 0});
    s.objects.push_back({"ball", std::make_shared<const Mesh>(make_sphere(3.0f, 12, 24)),
                         glm::translate(glm::mat4(1.0f), {4, 1, 6}), 0});
    return s;
}

TEST(Pipeline, ClipAndScissorAgree) {
    Renderer r;
    FrameBuffer clip, scissor;
    const Stats a = r.render(crossing_scene(ClipMode::Clip), clip);
    const Stats b = r.render(crossing_scene(ClipMode::Scissor), scissor);
    EXPECT_GT(a.triangles_clipped, 0u);
    EXPECT_GT(b.triangles_clipped, 0u);  // the eye plane still needs clipping when scissoring
    EXPECT_LT(b.triangles_from_clipping, a.triangles_from_clipping);
    std::size_t differ = 0;
    int worst = 0;
    for (std::size_t i = 0; i < clip.rgba.size(); ++i) {
        const int d = std::abs(int(clip.rgba[i]) - int(scissor.rgba[i]));
        worst = std::max(worst, d);
        differ += d > 2;
    }
    // Clipping moves no edge, it only adds vertices along edges, snapped to 1/256 pixel: a few
    // edge pixels may flip, nothing else.
    EXPECT_LE(differ, clip.rgba.size() / 1000) << "worst difference " << worst;
}

TEST(Pipeline, DegenerateTrianglesAreSkippedAndCounted) {
    Scene s = unlit_scene(64, 64);
    Mesh m = square(1.0f);
    m.positions.push_back({0.5f, 0.5f, 0});
    m.normals.push_back({0, 0, 1});
    m.triangles.push_back({{0, 2, 4}});  // collinear with the diagonal
    m.triangles.push_back({{1, 1, 1}});
    s.objects.push_back({"sq", std::make_shared<const Mesh>(std::move(m)), glm::mat4(1.0f), 0});
    Renderer r;
    FrameBuffer fb;
    EXPECT_EQ(r.render(s, fb).triangles_degenerate, 2u);
}

}  // namespace
}  // namespace tessera

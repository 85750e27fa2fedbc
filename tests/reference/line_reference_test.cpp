// Differential tests of lines: tessera's line setup (raster/line_setup.h) against llvmpipe's
// GL_LINES through the reference renderer, aliased, for every slope, several widths, ends on and
// off pixel centres, depth against a triangle, and both clipping modes. Thresholds in
// docs/testing.md ("Lines").
#include <cmath>
#include <cstdint>
#include <iostream>
#include <random>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "differential.h"

namespace tessera::reference {
namespace {

constexpr int kW = 128, kH = 96;

// A parallel camera whose window is the viewport: world (x, y) is window position (x, y) with y
// up, so image pixel (x, kH - y); depth runs from z = 4 (front) to z = -4 (back).
Scene pixel_scene() {
    Scene s;
    s.width = kW;
    s.height = kH;
    s.camera.projection = Projection::Parallel;
    s.camera.vrp = {0, 0, 0};
    s.camera.vpn = {0, 0, 1};
    s.camera.vup = {0, 1, 0};
    s.camera.prp = {kW / 2.0f, kH / 2.0f, 10.0f};
    s.camera.umin = 0;
    s.camera.umax = kW;
    s.camera.vmin = 0;
    s.camera.vmax = kH;
    s.camera.front = 4;
    s.camera.back = -4;
    s.lights.clear();
    s.options.profile = Profile::GL;
    return s;
}

struct Segment {
    glm::vec3 a, b;
    glm::vec4 ca, cb;
};

// One object: the segments as a mesh of lines alone, unlit (vertex colours shown as they are).
void add_lines(Scene& s, const std::vector<Segment>& segments, float width) {
    auto mesh = std::make_shared<Mesh>();
    for (const Segment& g : segments) {
        const auto i = static_cast<std::uint32_t>(mesh->positions.size());
        mesh->positions.insert(mesh->positions.end(), {g.a, g.b});
        mesh->colours.insert(mesh->colours.end(), {g.ca, g.cb});
        mesh->lines.push_back({{i, i + 1}});
    }
    Material m;
    m.line_width = width;
    s.materials.push_back(m);
    Object o;
    o.name = fmt::format("lines{}", s.objects.size());
    o.mesh = mesh;
    o.material = static_cast<std::uint32_t>(s.materials.size() - 1);
    s.objects.push_back(o);
}

// Random segments of every slope: ends anywhere, near pixel centres, or near pixel corners and
// edge midpoints (where the diamond-exit rule decides between neighbours), and axis-aligned and
// diagonal ones; each at its own depth so that no two tie. Ends exactly on those places are a tie
// the last bit of the vertex transform decides, and tessera's matrices are not GL's (the
// reference builds its own): they are kept 1/64 pixel or more away here, and the rule at ties is
// checked on line setup itself (tests/line_test.cpp).
std::vector<Segment> random_segments(int n, std::uint32_t seed, float margin) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> ux(margin, kW - margin), uy(margin, kH - margin);
    std::uniform_real_distribution<float> u01(0.0f, 1.0f);
    const auto off_tie = [&](glm::vec2 p) {
        // 1/64 across, 1/32 up or down: never back on a diamond's edge (|dx| + |dy| = 1/2).
        return p +
               glm::vec2(u01(rng) < 0.5f ? -1.0f : 1.0f, u01(rng) < 0.5f ? -2.0f : 2.0f) / 64.0f;
    };
    std::vector<Segment> out;
    for (int i = 0; i < n; ++i) {
        glm::vec2 a(ux(rng), uy(rng)), b(ux(rng), uy(rng));
        const int kind = i % 4;
        if (kind == 1) {  // near pixel centres
            a = off_tie(glm::floor(a) + 0.5f);
            b = off_tie(glm::floor(b) + 0.5f);
        } else if (kind == 2) {  // near corners and edge midpoints
            a = off_tie(glm::round(a * 2.0f) * 0.5f);
            b = off_tie(glm::round(b * 2.0f) * 0.5f);
        } else if (kind == 3) {  // axis-aligned, and a little off diagonal (an exact diagonal is a
                                 // tie between x-major and y-major, which the transform decides)
            const glm::vec2 d = b - a;
            const float near = d.x * (1.0f + 1.0f / 64.0f);
            const int dir = static_cast<int>(u01(rng) * 4.0f);
            b = dir == 0   ? glm::vec2(b.x, a.y)
                : dir == 1 ? glm::vec2(a.x, b.y)
                : dir == 2 ? a + glm::vec2(d.x, near)
                           : a + glm::vec2(d.x, -near);
        }
        const float z = 3.0f - 6.0f * static_cast<float>(i) / static_cast<float>(n);
        out.push_back({{a, z},
                       {b, z},
                       {u01(rng), u01(rng), u01(rng), 1.0f},
                       {u01(rng), u01(rng), u01(rng), 1.0f}});
    }
    return out;
}

struct LineComparison {
    int ours_only = 0, theirs_only = 0;  // pixels one drew and the other did not
    int both = 0;                        // pixels both drew
    int max_difference = 0;              // largest channel difference where both drew
    int different = 0;                   // pixels both drew, differing by more than 2/255
};

LineComparison compare_lines(const Scene& scene, const std::string& label) {
    Scene s = scene;
    s.options.threads = 1;
    Renderer renderer;
    FrameBuffer ours;
    renderer.render(s, ours);
    const FrameBuffer ref = render_reference(s);
    LineComparison c;
    for (int i = 0; i < kW * kH; ++i) {
        const std::uint8_t* p = &ours.rgba[4 * static_cast<std::size_t>(i)];
        const std::uint8_t* q = &ref.rgba[4 * static_cast<std::size_t>(i)];
        const bool a = p[0] || p[1] || p[2], b = q[0] || q[1] || q[2];
        if (a && !b) ++c.ours_only;
        if (b && !a) ++c.theirs_only;
        if (a && b) {
            ++c.both;
            int d = 0;
            for (int k = 0; k < 3; ++k) d = std::max(d, std::abs(p[k] - q[k]));
            c.max_difference = std::max(c.max_difference, d);
            c.different += d > 2;
        }
    }
    std::cout << fmt::format(
        "[reference] {}: {} pixels both, {} ours only, {} llvmpipe only, "
        "largest difference {}\n",
        label, c.both, c.ours_only, c.theirs_only, c.max_difference);
    if (c.ours_only + c.theirs_only > 0 || c.max_difference > 2) {
        write_png(ours, fmt::format("/tmp/lines_{}_ours.png", label));
        write_png(ref, fmt::format("/tmp/lines_{}_ref.png", label));
    }
    return c;
}

class LineWidths : public ::testing::TestWithParam<float> {};

TEST_P(LineWidths, AliasedLinesCoverLlvmpipesPixels) {
    const float width = GetParam();
    Scene s = pixel_scene();
    add_lines(s, random_segments(200, 7u + static_cast<std::uint32_t>(width * 10.0f), 6.0f), width);
    const LineComparison c = compare_lines(s, fmt::format("width{}", width));
    EXPECT_EQ(c.ours_only, 0);
    EXPECT_EQ(c.theirs_only, 0);
    EXPECT_LE(c.max_difference, 2);
}

INSTANTIATE_TEST_SUITE_P(Reference, LineWidths, ::testing::Values(1.0f, 2.0f, 3.0f, 5.0f),
                         [](const auto& p) {
                             return fmt::format("w{}", static_cast<int>(p.param));
                         });

// Stippled lines (glLineStipple): horizontal and vertical segments both ways, ends at random
// places (kept off the ties as above), several factors and patterns: the same pixels as
// llvmpipe's, which splits a segment at whole pixels from its first vertex as tessera counts.
// Sloped segments: measured, not demanded (docs/testing.md, "Lines").
TEST(Reference, StippledLinesCoverLlvmpipesPixels) {
    std::mt19937 rng(5);
    std::uniform_real_distribution<float> ux(6.0f, kW - 6.0f), uy(6.0f, kH - 6.0f);
    const std::pair<int, std::uint16_t> stipples[] = {
        {1, 0x00ff}, {2, 0x0f0f}, {3, 0xaaaa}, {1, 0x1c47}, {4, 0x3333}};
    for (const bool sloped : {false, true}) {
        Scene s = pixel_scene();
        int k = 0;
        for (const auto& [factor, pattern] : stipples) {
            std::vector<Segment> segs;
            for (int i = 0; i < 8; ++i, ++k) {
                glm::vec2 a(ux(rng), uy(rng)), b(ux(rng), uy(rng));
                a = glm::floor(a) + glm::vec2(0.3f, 0.55f);  // off the diamond-exit ties
                b = glm::floor(b) + glm::vec2(0.8f, 0.45f);
                if (!sloped) b = i % 2 ? glm::vec2(b.x, a.y) : glm::vec2(a.x, b.y);
                const float z = 3.0f - 0.1f * static_cast<float>(k);
                segs.push_back({{a, z}, {b, z}, {1, 1, 1, 1}, {1, 1, 1, 1}});
            }
            add_lines(s, segs, 1.0f);
            s.materials.back().line_stipple = LineStipple{factor, pattern};
        }
        // tessera counts a pixel where the segment leaves its diamond, as llvmpipe's one-pixel
        // pieces do, for every slope: the same pixels, demanded (counted at pixel centres
        // instead, 38 of 869 sloped pixels moved).
        const LineComparison c = compare_lines(s, sloped ? "stipple_sloped" : "stipple_axes");
        EXPECT_EQ(c.ours_only, 0);
        EXPECT_EQ(c.theirs_only, 0);
        EXPECT_GT(c.both, 100);
    }
}

// Stippled strips and loops (axis-aligned segments, so that dash ends are no diamond-exit
// question): llvmpipe's stipple count runs on along a GL_LINE_STRIP, each segment adding its
// length rounded up; the same pixels, demanded. Drawn as independent segments, the same strips
// differ (the check that the comparison sees the count at all).
TEST(Reference, StippledStripsContinueTheCountAsLlvmpipe) {
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> u(8.0f, 0.9f * kW), v(8.0f, 0.9f * kH);
    for (const bool joined : {true, false}) {
        Scene s = pixel_scene();
        for (const auto& [factor, pattern] : {std::pair{1, 0x00ff}, {2, 0x0f0f}, {3, 0x1c47}}) {
            auto mesh = std::make_shared<Mesh>();
            for (int strip = 0; strip < 3; ++strip) {
                glm::vec2 p = glm::floor(glm::vec2(u(rng), v(rng))) + glm::vec2(0.3f, 0.55f);
                const float z = 3.0f - static_cast<float>(s.objects.size() * 3 + strip) * 0.1f;
                for (int k = 0; k < 5; ++k) {
                    const auto i = static_cast<std::uint32_t>(mesh->positions.size());
                    mesh->positions.push_back({p, z});
                    mesh->colours.push_back({1, 1, 1, 1});
                    if (k > 0) {
                        mesh->lines.push_back({{i - 1, i}});
                        mesh->line_continues.push_back(joined && k > 1 ? 1 : 0);
                    }
                    // Alternately along x and y, 7.5 to 19.5 pixels a segment, inside the image:
                    // ends at fractions .3 and .8 across, .55 and .05 along, never on a diamond.
                    const float step = 7.5f + static_cast<float>((k * 5 + strip * 3) % 13);
                    glm::vec2 q = p + (k % 2 ? glm::vec2(0, step) : glm::vec2(step, 0));
                    if (q.x > kW - 4.0f) q.x = p.x - step;
                    if (q.y > kH - 4.0f) q.y = p.y - step;
                    p = q;
                }
            }
            Material m;
            m.line_stipple = LineStipple{factor, static_cast<std::uint16_t>(pattern)};
            s.materials.push_back(m);
            s.objects.push_back({fmt::format("strips{}", s.objects.size()), mesh, glm::mat4(1.0f),
                                 static_cast<std::uint32_t>(s.materials.size() - 1)});
        }
        const LineComparison c = compare_lines(s, joined ? "stipple_strips" : "stipple_apart");
        EXPECT_EQ(c.ours_only, 0) << joined;
        EXPECT_EQ(c.theirs_only, 0) << joined;
        EXPECT_GT(c.both, 150);
    }
}

// Square (aliased) points of several sizes at random places (kept 1/64 pixel or more off the
// places where a square's side falls on a pixel centre, a tie as the lines' ends are), each at
// its own depth: the same pixels as llvmpipe's GL_POINTS, one colour each.
class PointSizes : public ::testing::TestWithParam<float> {};

TEST_P(PointSizes, SquarePointsCoverLlvmpipesPixels) {
    const float size = GetParam();
    Scene s = pixel_scene();
    auto mesh = std::make_shared<Mesh>();
    std::mt19937 rng(3u + static_cast<std::uint32_t>(size * 4.0f));
    std::uniform_real_distribution<float> ux(4.0f, kW - 4.0f), uy(4.0f, kH - 4.0f), u01(0, 1);
    // Aliased points are a whole number of pixels wide (4.5 draws 4, as OpenGL rounds).
    const float half = std::max(1.0f, std::nearbyint(size)) / 2.0f;
    for (int i = 0; i < 150; ++i) {
        glm::vec2 p(ux(rng), uy(rng));
        // Off the ties: the sides at x +- size/2 at least 1/64 pixel from a pixel centre.
        for (int k = 0; k < 2; ++k) {
            const float f = p[k] + half - std::floor(p[k] + half) - 0.5f;
            if (std::abs(f) < 1.0f / 64.0f) p[k] += 1.0f / 32.0f;
        }
        mesh->positions.push_back({p, 3.0f - 6.0f * static_cast<float>(i) / 150.0f});
        mesh->colours.push_back({u01(rng), u01(rng), u01(rng), 1.0f});
        mesh->points.push_back(static_cast<std::uint32_t>(i));
    }
    Material m;
    m.point_size = size;
    s.materials.push_back(m);
    s.objects.push_back({"points", mesh, glm::mat4(1.0f), 1});
    const LineComparison c = compare_lines(s, fmt::format("points{}", size));
    EXPECT_EQ(c.ours_only, 0);
    EXPECT_EQ(c.theirs_only, 0);
    EXPECT_EQ(c.max_difference, 0);  // one colour a point, no interpolation
}

INSTANTIATE_TEST_SUITE_P(Reference, PointSizes, ::testing::Values(1.0f, 2.0f, 3.0f, 4.5f),
                         [](const auto& p) {
                             return fmt::format("s{}", static_cast<int>(p.param * 10.0f));
                         });

// Lines crossing a tilted triangle, each running from behind it to in front of it: the depth test
// decides per pixel, with the line's depth interpolated along it. Where the two depths cross they
// are equal to float rounding (tessera's planes and llvmpipe's are set up differently): at most
// the pixel at each crossing may go either way.
TEST(Reference, LinesAreDepthTestedAgainstTriangles) {
    Scene s = pixel_scene();
    s.lights = {Light{LightType::Ambient, glm::vec3(1.0f)}};
    auto tri = std::make_shared<Mesh>();
    tri->positions = {{4, 4, -3}, {124, 10, 3}, {40, 92, 0}};
    tri->colours = {{0.2f, 0.2f, 0.6f, 1}, {0.2f, 0.6f, 0.2f, 1}, {0.6f, 0.2f, 0.2f, 1}};
    tri->triangles = {{{0, 1, 2}}};
    Material unit;
    unit.ka = 1.0f;
    s.materials = {unit};
    s.objects.push_back({"triangle", tri, glm::mat4(1.0f), 0});
    std::vector<Segment> segments = random_segments(60, 99u, 6.0f);
    for (std::size_t i = 0; i < segments.size(); ++i) {
        segments[i].a.z = i % 2 ? 3.5f : -3.5f;
        segments[i].b.z = -segments[i].a.z;
    }
    add_lines(s, segments, 1.0f);
    const LineComparison c = compare_lines(s, "depth");
    EXPECT_EQ(c.ours_only + c.theirs_only, 0);
    EXPECT_LE(c.different, static_cast<int>(segments.size()));
}

// Lines running off every side of the image and through the front and back planes. A cut end's
// own pixel is the diamond-exit rule's at the new end, which tessera (in world space, in double)
// and llvmpipe (in clip space, in float) place differently by rounding: at most its pixel may
// differ, each way. Scissor mode cuts at the front plane only and discards pixels behind the back
// plane, where llvmpipe cuts: that end's pixel may differ too.
TEST(Reference, ClippedLinesMatchInBothModes) {
    std::vector<Segment> segments;
    std::mt19937 rng(5);
    std::uniform_real_distribution<float> ux(-60.0f, kW + 60.0f), uy(-60.0f, kH + 60.0f);
    std::uniform_real_distribution<float> uz(-6.0f, 6.0f), u01(0.0f, 1.0f);
    for (int i = 0; i < 60; ++i)
        segments.push_back({{ux(rng), uy(rng), uz(rng)},
                            {ux(rng), uy(rng), uz(rng)},
                            {u01(rng), u01(rng), u01(rng), 1.0f},
                            {u01(rng), u01(rng), u01(rng), 1.0f}});
    // Ends cut by the front or back plane (z = 4, -4), and by the image's sides.
    int depth_cuts = 0, side_cuts = 0;
    for (const Segment& g : segments) {
        depth_cuts += (g.a.z > 4) != (g.b.z > 4);
        depth_cuts += (g.a.z < -4) != (g.b.z < -4);
        const auto outside = [](const glm::vec3& p) {
            return p.x < 0 || p.x > kW || p.y < 0 || p.y > kH;
        };
        side_cuts += outside(g.a) + outside(g.b);
    }
    for (const ClipMode mode : {ClipMode::Scissor, ClipMode::Clip}) {
        Scene s = pixel_scene();
        s.options.clip = mode;
        add_lines(s, segments, 1.0f);
        const LineComparison c = compare_lines(s, mode == ClipMode::Clip ? "clip" : "scissor");
        // Scissor mode discards the pixels behind the back plane instead of cutting there.
        const int allowed = 2 * depth_cuts + (mode == ClipMode::Clip ? 2 * side_cuts : 0);
        EXPECT_LE(c.ours_only + c.theirs_only + c.different, allowed);
    }
}

}  // namespace
}  // namespace tessera::reference

// Line setup (raster/line_setup.h) checked against OpenGL's rules computed here: the
// diamond-exit rule's half-open runs at exact pixel centres, strips drawing each column once,
// widths, and the anti-aliased rectangle's coverage counted sample by sample in double; smooth
// points' covered area against the disc's; and the scene keys' polylines, loops and points as the
// segments and points they stand for.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <vector>

#include <gtest/gtest.h>

#include "pixel_scene.h"
#include "raster/coverage.h"
#include "raster/line_setup.h"
#include "raster/point_setup.h"
#include "tessera/loaders.h"
#include "tessera/tessera.h"
#include "test_util.h"

namespace tessera {
namespace {

constexpr int kW = 64, kH = 48;

// The quads of segments between screen points (pixels, y down) as triangles, for coverage_count.
std::vector<ScreenTriangle> quads(const std::vector<std::pair<glm::vec2, glm::vec2>>& segments,
                                  float width, bool rectangle = false) {
    std::vector<ScreenTriangle> tris;
    LineSetupParams lp;
    lp.height = kH;
    lp.width = width;
    lp.rectangle = rectangle;
    for (const auto& [a, b] : segments) {
        const ScreenVertex va{a.x, a.y, 0.5f, 1.0f}, vb{b.x, b.y, 0.5f, 1.0f};
        const VertexAttributes attr{};
        ScreenQuad q;
        if (!line_setup(va, attr, vb, attr, lp, q)) continue;
        const auto p = [&](int i) { return glm::vec2(q.v[i].x, q.v[i].y); };
        tris.push_back({p(0), p(1), p(2)});
        tris.push_back({p(0), p(2), p(3)});
    }
    return tris;
}

std::vector<int> draw(const std::vector<std::pair<glm::vec2, glm::vec2>>& segments,
                      float width = 1.0f) {
    return coverage_count(quads(segments, width), kW, kH, FillRule::BottomLeft);
}

glm::vec2 centre(int x, int y) { return {x + 0.5f, y + 0.5f}; }

// OpenGL 1.x section 3.4.1: a segment between two pixel centres along a row or column, or a
// diagonal, draws the pixel it starts in (it leaves that diamond) and not the one it ends in (it
// ends inside that diamond without leaving it): |major delta| pixels, half-open, in either
// direction.
TEST(LineSetup, DiamondExitIsHalfOpenAtPixelCentres) {
    struct Case {
        glm::ivec2 a, b;
    };
    const Case cases[] = {{{5, 7}, {20, 7}},    {{20, 9}, {5, 9}},    {{8, 4}, {8, 30}},
                          {{9, 30}, {9, 4}},    {{10, 10}, {30, 30}}, {{30, 40}, {10, 20}},
                          {{12, 40}, {32, 20}}, {{40, 5}, {20, 25}}};
    for (const Case& c : cases) {
        SCOPED_TRACE(testing::Message()
                     << c.a.x << "," << c.a.y << " -> " << c.b.x << "," << c.b.y);
        const std::vector<int> n = draw({{centre(c.a.x, c.a.y), centre(c.b.x, c.b.y)}});
        const glm::ivec2 d = c.b - c.a;
        const int steps = std::max(std::abs(d.x), std::abs(d.y));
        const glm::ivec2 step = d / steps;
        std::vector<int> expected(n.size(), 0);
        for (int k = 0; k < steps; ++k) {
            const glm::ivec2 p = c.a + k * step;
            expected[static_cast<std::size_t>(p.y * kW + p.x)] = 1;
        }
        EXPECT_EQ(n, expected);
    }
}

// A strip of x-major segments running left to right through points off the pixel grid: OpenGL
// draws one pixel a column from the first point's column up to the last's, each once (the
// shared ends' pixels are not drawn twice, nor missed).
TEST(LineSetup, StripDrawsEachColumnOnce) {
    const std::vector<glm::vec2> p = {
        {3.3f, 20.2f}, {15.7f, 14.9f}, {27.1f, 25.6f}, {44.6f, 21.3f}, {60.2f, 30.8f}};
    std::vector<std::pair<glm::vec2, glm::vec2>> strip;
    for (std::size_t i = 0; i + 1 < p.size(); ++i) strip.push_back({p[i], p[i + 1]});
    const std::vector<int> n = draw(strip);
    for (int x = 0; x < kW; ++x) {
        int column = 0;
        for (int y = 0; y < kH; ++y) {
            EXPECT_LE(n[static_cast<std::size_t>(y * kW + x)], 1) << x << "," << y;
            column += n[static_cast<std::size_t>(y * kW + x)];
        }
        // Columns whose centre the polyline spans: 3.3 -> 60.2 covers centres 3.5 .. 59.5.
        EXPECT_EQ(column, x >= 3 && x <= 59 ? 1 : 0) << "column " << x;
    }
}

// A wide x-major line is `width` pixels tall in every column it draws (the width rounded to an
// integer, as GL's aliased lines are).
TEST(LineSetup, WideLinesAreWidthPixelsAcross) {
    for (const float width : {1.0f, 2.0f, 3.0f, 4.4f, 7.0f}) {
        SCOPED_TRACE(width);
        const std::vector<int> n = draw({{{4.2f, 20.3f}, {50.9f, 27.6f}}}, width);
        const int rows = static_cast<int>(std::lrint(width));
        for (int x = 4; x <= 50; ++x) {
            int column = 0;
            for (int y = 0; y < kH; ++y) column += n[static_cast<std::size_t>(y * kW + x)];
            EXPECT_EQ(column, rows) << "column " << x;
        }
    }
}

// The anti-aliased line is its rectangle: a sample is covered exactly when it lies inside the
// rectangle of the segment, width wide, computed here in double for every sample of the 4x4
// pattern. The corners are snapped to 1/256 pixel as every vertex is, which moves an edge by at
// most 1/256 x sqrt(2)/2 < 1/256: samples nearer an edge than 1/128 are left out of the count
// (a few; the test says how many).
TEST(LineSetup, RectangleCoversExactlyTheSamplesInside) {
    const SamplePattern& s = sample_pattern(Antialias::ABuffer16);
    const glm::dvec2 a(7.31, 9.77), b(53.63, 36.41);
    const double width = 3.37;
    LineSetupParams lp;
    lp.height = kH;
    lp.width = static_cast<float>(width);
    lp.rectangle = true;
    SetupParams sp;
    sp.fill_rule = FillRule::BottomLeft;
    sp.width = kW;
    sp.height = kH;
    sp.sample_margin = s.margin;
    const ScreenVertex va{float(a.x), float(a.y), 0.5f, 1.0f},
        vb{float(b.x), float(b.y), 0.5f, 1.0f};
    const VertexAttributes attr{};
    ScreenQuad q;
    ASSERT_TRUE(line_setup(va, attr, vb, attr, lp, q));
    Primitive tri[2];
    const int corners[2][3] = {{0, 1, 2}, {0, 2, 3}};
    for (int t = 0; t < 2; ++t) {
        const ScreenVertex v[3] = {q.v[corners[t][0]], q.v[corners[t][1]], q.v[corners[t][2]]};
        const VertexAttributes at[3] = {};
        ASSERT_EQ(setup_triangle(v, at, nullptr, nullptr, sp, tri[t]), SetupResult::Ok);
    }
    const glm::dvec2 along = glm::normalize(b - a), across(-along.y, along.x);
    const double length = glm::length(b - a);
    int samples = 0, mismatched = 0, near_edge = 0;
    for (int py = 0; py < kH; ++py)
        for (int px = 0; px < kW; ++px)
            for (int i = 0; i < s.count; ++i) {
                const glm::dvec2 p(px + 0.5 + s.dx[i] / 256.0, py + 0.5 + s.dy[i] / 256.0);
                const double u = glm::dot(p - a, along), v = glm::dot(p - a, across);
                const bool inside = u > 0 && u < length && std::abs(v) < width / 2;
                const double margin = std::min({u, length - u, width / 2 - std::abs(v)});
                if (std::abs(margin) < 1.0 / 128) {
                    ++near_edge;
                    continue;
                }
                int covered = 0;
                for (const Primitive& t : tri) {
                    const bool in_box =
                        px >= t.xmin && px <= t.xmax && py >= t.ymin && py <= t.ymax;
                    if (!in_box) continue;
                    const CoverageMask m = coverage(t, s, t.edge[0].at(px, py),
                                                    t.edge[1].at(px, py), t.edge[2].at(px, py));
                    covered += (m >> i) & 1;
                }
                samples += inside;
                mismatched += covered != (inside ? 1 : 0);
            }
    // The rectangle's area in samples: length x width x 16.
    EXPECT_NEAR(samples, length * width * 16, length * 2 * 4 + width * 2 * 4);
    EXPECT_EQ(mismatched, 0);
    EXPECT_LT(near_edge, 40);
    std::cout << "[line] rectangle: " << samples << " samples inside, " << near_edge
              << " within 1/128 pixel of an edge\n";
}

// Polylines become their segments (3 indices: 2), loops one more back to the start (4: 4), and a
// mesh of lines and points alone keeps no normals (it is drawn unlit).
TEST(LineScene, LinesLoopsAndPointsBecomeSegmentsAndPoints) {
    const Scene s = parse_scene(R"({"objects": [{"mesh": {
        "positions": [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]],
        "lines": [[0, 1, 2]], "line_loops": [[0, 1, 2, 3]], "points": [3, 1]},
        "material": {"line_width": 2.5, "point_size": 4}}]})",
                                "lines.json", make_temp_dir());
    ASSERT_EQ(s.objects.size(), 1u);
    const Mesh& m = *s.objects[0].mesh;
    const std::vector<std::pair<std::uint32_t, std::uint32_t>> expected = {{0, 1}, {1, 2}, {0, 1},
                                                                           {1, 2}, {2, 3}, {3, 0}};
    ASSERT_EQ(m.lines.size(), expected.size());
    for (std::size_t i = 0; i < expected.size(); ++i) {
        EXPECT_EQ(m.lines[i].v[0], expected[i].first) << i;
        EXPECT_EQ(m.lines[i].v[1], expected[i].second) << i;
    }
    EXPECT_EQ(m.points, (std::vector<std::uint32_t>{3, 1}));
    EXPECT_TRUE(m.triangles.empty());
    EXPECT_TRUE(m.normals.empty());
    const Material& mat = s.materials[s.objects[0].material];
    EXPECT_EQ(mat.line_width, 2.5f);
    EXPECT_EQ(mat.point_size, 4.0f);
}

// A white smooth point on black under abuffer16, against the disc of diameter `size` (OpenGL's
// smooth point) and the polygon's promised 1/32 pixel: the image's sum is the area its samples
// cover, which lies within the disc shrunk and grown by that, by half a sample cell's diagonal
// (each sample is the centre of a 1/4-pixel cell of the 4x4 grid) and the corners' 1/256-pixel
// snapping; a pixel wholly inside the shrunk disc is white, one wholly outside the grown disc
// black.
TEST(Points, SmoothPointCoversTheDiscsArea) {
    constexpr int w = 48, h = 40;
    const glm::dvec2 centre{20.37, 17.81};  // window units, y up
    for (const bool smooth : {true, false})
        for (const float size : {3.0f, 7.5f, 12.0f, 25.0f}) {
            Scene s = window_scene::pixel_scene(w, h);
            s.options.antialias = Antialias::ABuffer16;
            auto mesh = std::make_shared<Mesh>();
            mesh->positions = {glm::vec3(glm::vec2(centre), 0.0f)};
            mesh->colours = {glm::vec4(1.0f)};
            mesh->points = {0};
            Material m;
            m.point_size = size;
            m.point_smooth = smooth;
            s.materials.push_back(m);
            s.objects.push_back({"point", mesh, glm::mat4(1.0f), 1});
            Renderer r;
            FrameBuffer fb;
            r.render(s, fb);
            const double radius = 0.5 * size, slack = 1.0 / 32.0 + 1.0 / 128.0;
            const double cell = 0.25 / std::sqrt(2.0);
            const double lo = M_PI * std::pow(radius - slack - cell, 2.0);
            const double hi = M_PI * std::pow(radius + slack + cell, 2.0);
            double area = 0.0;
            int wrong_pixels = 0;
            for (int row = 0; row < h; ++row)
                for (int x = 0; x < w; ++x) {
                    const int v = fb.rgba[(std::size_t(row) * w + x) * 4];
                    area += v / 255.0;
                    // The pixel's nearest and farthest points from the centre.
                    const double x0 = x, x1 = x + 1.0, y0 = h - row - 1.0, y1 = h - row;
                    const double nx = std::clamp(centre.x, x0, x1) - centre.x;
                    const double ny = std::clamp(centre.y, y0, y1) - centre.y;
                    const double fx = std::max(std::abs(x0 - centre.x), std::abs(x1 - centre.x));
                    const double fy = std::max(std::abs(y0 - centre.y), std::abs(y1 - centre.y));
                    if (std::hypot(fx, fy) < radius - slack) wrong_pixels += v != 255;
                    if (std::hypot(nx, ny) > radius + slack) wrong_pixels += v != 0;
                }
            SCOPED_TRACE(::testing::Message()
                         << "size " << size << (smooth ? " smooth" : " square") << ": area " << area
                         << ", bound [" << lo << ", " << hi << "]");
            if (smooth) {
                EXPECT_GE(area, lo);
                EXPECT_LE(area, hi);
                EXPECT_EQ(wrong_pixels, 0);
            } else if (size > 5.0f) {
                // The square is outside the bound (at 3 pixels the bound's slack is wider than
                // the square's excess).
                EXPECT_GT(area, hi);
                EXPECT_GT(wrong_pixels, 0);
            }
            std::cout << "[points] " << (smooth ? "smooth" : "square") << " " << size << ": area "
                      << area << " in [" << lo << ", " << hi << "], disc " << M_PI * size * size / 4
                      << ", " << wrong_pixels << " pixels off\n";
        }
}

// Line stipple: a stippled segment draws exactly the solid segment's pixels whose fragment index
// i (the pixel centre's distance from the first vertex along the major axis, rounded, as llvmpipe
// counts) has bit (i / factor) mod 16 of the pattern set; every slope, both directions, with and
// without anti-aliasing.
// The stipple index of an aliased line's pixel (px, py) in the image's frame (y down), found by
// walking the segment a -> b in steps of 1/1024 pixel: the number of whole pixels along the major
// axis from a to the last point inside the pixel's diamond (where the line leaves it), as
// llvmpipe cuts a line into one-pixel pieces and the piece leaving a diamond draws its pixel.
int diamond_exit_index(glm::vec2 a, glm::vec2 b, int px, int py) {
    const glm::vec2 c(float(px) + 0.5f, float(py) + 0.5f);
    const bool x_major = std::abs(b.x - a.x) >= std::abs(b.y - a.y);
    const double major = x_major ? std::abs(double(b.x) - a.x) : std::abs(double(b.y) - a.y);
    double exit = -1;
    const int steps = static_cast<int>(major * 1024.0);
    for (int i = 0; i <= steps; ++i) {
        const double t = double(i) / steps;
        const double x = a.x + t * (double(b.x) - a.x), y = a.y + t * (double(b.y) - a.y);
        if (std::abs(x - c.x) + std::abs(y - c.y) < 0.5) exit = t * major;
    }
    return exit <= 0 ? 0 : std::max(0, static_cast<int>(std::ceil(exit)) - 1);
}

TEST(LineStipple, DrawsTheSolidLinesPixelsThePatternKeeps) {
    constexpr int w = 96, h = 72;
    const glm::vec2 ends[][2] = {{{5.3f, 30.55f}, {90.8f, 30.55f}},   // x-major, rightwards
                                 {{88.3f, 12.2f}, {7.6f, 40.9f}},     // x-major, leftwards
                                 {{40.3f, 3.45f}, {52.8f, 69.7f}},    // y-major, up (y up)
                                 {{20.45f, 66.3f}, {20.45f, 4.8f}}};  // y-major, down
    const std::pair<int, std::uint16_t> stipples[] = {{1, 0x00ff}, {3, 0x1c47}, {2, 0xaaaa}};
    for (const Antialias aa : {Antialias::None, Antialias::ABuffer8})
        for (const auto& end : ends)
            for (const auto& stipple : stipples) {
                const auto factor = stipple.first;  // lambdas below may not capture bindings
                const auto pattern = stipple.second;
                const auto render = [&](bool stippled) {
                    Scene s = window_scene::pixel_scene(w, h);
                    s.options.antialias = aa;
                    auto mesh = std::make_shared<Mesh>();
                    mesh->positions = {glm::vec3(end[0], 0.0f), glm::vec3(end[1], 0.0f)};
                    mesh->colours.assign(2, glm::vec4(1.0f));
                    mesh->lines = {{{0, 1}}};
                    Material m;
                    if (stippled) m.line_stipple = LineStipple{factor, pattern};
                    s.materials.push_back(m);
                    s.objects.push_back({"line", mesh, glm::mat4(1.0f), 1});
                    Renderer r;
                    FrameBuffer fb;
                    r.render(s, fb);
                    return fb;
                };
                const FrameBuffer solid = render(false), dashed = render(true);
                // The first vertex and the direction in the image's frame (y down).
                const glm::vec2 a(end[0].x, float(h) - end[0].y), b(end[1].x, float(h) - end[1].y);
                const bool x_major = std::abs(b.x - a.x) >= std::abs(b.y - a.y);
                const float dir = (x_major ? b.x >= a.x : b.y >= a.y) ? 1.0f : -1.0f;
                int kept = 0, wrong = 0;
                for (int y = 0; y < h; ++y)
                    for (int x = 0; x < w; ++x) {
                        const std::size_t i = (std::size_t(y) * w + x) * 4;
                        if (!solid.rgba[i]) continue;
                        // Anti-aliased (a rectangle, no diamond): the pixel's centre along the
                        // major axis, rounded; aliased: where the line leaves its diamond.
                        const float c = (x_major ? float(x) : float(y)) + 0.5f;
                        const float start = x_major ? a.x : a.y;
                        const int index =
                            aa != Antialias::None
                                ? std::max(0, int(std::floor(dir * (c - start) + 0.5f)))
                                : diamond_exit_index(a, b, x, y);
                        const bool on = (pattern >> ((index / factor) % 16)) & 1;
                        const int expected = on ? solid.rgba[i] : 0;
                        wrong += dashed.rgba[i] != expected;
                        kept += on && solid.rgba[i] > 0;
                    }
                EXPECT_EQ(wrong, 0) << to_string(aa) << " factor " << factor << " pattern "
                                    << pattern << " from " << end[0].x << ", " << end[0].y;
                EXPECT_GT(kept, 10);
            }
}

// A strip of two segments along a row, joined at x = 37.8: the second's fragments are counted on
// from the first's, which adds its length rounded up (ceil(37.8 - 5.3) = 33, llvmpipe's rule);
// apart (GL_LINES), the second starts at 0. The pixel whose diamond holds the joint (x = 37) is
// the second segment's first (diamond exit). The row is 0.05 off the pixel centres, so that
// each diamond is left 0.45 past its centre.
TEST(LineStipple, AStripCountsOnFromSegmentToSegment) {
    constexpr int w = 96, h = 24;
    const std::uint16_t pattern = 0x0f0f;
    for (const bool joined : {true, false}) {
        Scene s = window_scene::pixel_scene(w, h);
        auto mesh = std::make_shared<Mesh>();
        mesh->positions = {{5.3f, 12.45f, 0}, {37.8f, 12.45f, 0}, {90.8f, 12.45f, 0}};
        mesh->colours.assign(3, glm::vec4(1.0f));
        mesh->lines = {{{0, 1}}, {{1, 2}}};
        mesh->line_continues = {0, static_cast<std::uint8_t>(joined ? 1 : 0)};
        Material m;
        m.line_stipple = LineStipple{1, pattern};
        s.materials.push_back(m);
        s.objects.push_back({"strip", mesh, glm::mat4(1.0f), 1});
        Renderer r;
        FrameBuffer fb;
        r.render(s, fb);
        const int y = h - 1 - 12;  // the row, y down
        const float yd = float(h) - 12.45f;
        int wrong = 0, on_pixels = 0;
        for (int x = 5; x <= 89; ++x) {
            const bool second = x >= 37;
            const int counter = second && joined ? 33 : 0;
            const int index = second ? diamond_exit_index({37.8f, yd}, {90.8f, yd}, x, y)
                                     : diamond_exit_index({5.3f, yd}, {37.8f, yd}, x, y);
            const bool on = (pattern >> ((counter + index) % 16)) & 1;
            const bool drawn = fb.rgba[(static_cast<std::size_t>(y) * w + x) * 4] > 0;
            wrong += drawn != on;
            on_pixels += on;
        }
        EXPECT_EQ(wrong, 0) << (joined ? "joined" : "apart");
        EXPECT_GT(on_pixels, 30);
    }
}

}  // namespace
}  // namespace tessera

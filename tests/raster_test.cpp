// The rasterizer's exactness: watertight shared edges, the top-left fill rule, exact binning,
// and the depth check's intersection line, each against an independent computation.
#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "raster/bin.h"
#include "raster/depth_check.h"
#include "raster/setup.h"
#include "test_util.h"

namespace tessera {
namespace {

struct Canvas {
    int w, h;
    std::vector<float> depth;
    std::vector<std::uint32_t> id;
    DepthChunk chunk() { return {{0, 0, w, h}, depth.data(), id.data()}; }
    // Padded as the depth check's vector kernels need (DepthChunk).
    Canvas(int w_, int h_)
        : w(w_),
          h(h_),
          depth(std::size_t(w_) * h_ + kMaxSimdLanes),
          id(std::size_t(w_) * h_ + kMaxSimdLanes) {}
};

bool setup(glm::vec2 a, glm::vec2 b, glm::vec2 c, int w, int h, Primitive& p,
           glm::vec3 z = {0.5f, 0.5f, 0.5f}) {
    const ScreenVertex v[3] = {{a.x, a.y, z[0], 1}, {b.x, b.y, z[1], 1}, {c.x, c.y, z[2], 1}};
    VertexAttributes attr[3] = {};
    return setup_triangle(v, attr, nullptr, nullptr,
                          {.cull = CullMode::None, .width = w, .height = h}, p) == SetupResult::Ok;
}

// A pixel centre's position relative to a polygon: inside, outside, or within `eps` of its
// boundary (undecided).
int classify(glm::dvec2 p, const std::vector<glm::dvec2>& poly, double eps) {
    bool inside = false;
    for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
        const glm::dvec2 a = poly[j], b = poly[i];
        const glm::dvec2 ab = b - a;
        const double t = glm::clamp(glm::dot(p - a, ab) / glm::dot(ab, ab), 0.0, 1.0);
        if (glm::length(p - (a + t * ab)) < eps) return 2;
        if ((a.y > p.y) != (b.y > p.y) && p.x < a.x + (p.y - a.y) / (b.y - a.y) * (b.x - a.x))
            inside = !inside;
    }
    return inside ? 1 : 0;
}

TEST(Watertight, RandomFansCoverEachPixelExactlyOnce) {
    std::mt19937 rng(3);
    // Jitter small enough that the rim stays star-shaped around the centre: consecutive rim
    // angles keep 0.4 of a slot apart, more than a 1-pixel move of the centre can turn them.
    std::uniform_real_distribution<float> jitter(-0.3f, 0.3f);
    auto on_grid = [](glm::vec2 p) { return glm::round(p * 256.0f) / 256.0f; };  // as setup snaps
    for (int fan = 0; fan < 30; ++fan) {
        const int w = 96, h = 80, n = 5 + fan % 13;
        const glm::vec2 centre = on_grid({48 + jitter(rng) * 3, 40 + jitter(rng) * 3});
        std::vector<glm::vec2> rim;
        std::uniform_real_distribution<float> radius(15.0f, 38.0f);
        for (int i = 0; i < n; ++i) {
            const float a = 2.0f * 3.14159265f * (i + 0.5f + jitter(rng)) / n;
            rim.push_back(on_grid(centre + radius(rng) * glm::vec2(std::cos(a), std::sin(a))));
        }
        // Snap the rim to 1/4 pixel sometimes, so that edges pass exactly through pixel centres.
        if (fan % 2)
            for (auto& r : rim) r = glm::round(r * 4.0f) / 4.0f;
        std::vector<std::array<glm::vec2, 3>> tris;
        std::vector<glm::dvec2> poly;
        for (int i = 0; i < n; ++i) {
            tris.push_back({centre, rim[i], rim[(i + 1) % n]});
            poly.push_back(glm::dvec2(rim[i]));
        }
        const std::vector<int> count = coverage_count(tris, w, h);
        for (int y = 0; y < h; ++y) {
            for (int x = 0; x < w; ++x) {
                const int c = count[std::size_t(y) * w + x];
                ASSERT_LE(c, 1) << "pixel covered twice: fan " << fan << " at " << x << "," << y;
                const int where = classify({x + 0.5, y + 0.5}, poly, 1e-3);
                if (where == 1) ASSERT_EQ(c, 1) << "gap: fan " << fan << " at " << x << "," << y;
                if (where == 0)
                    ASSERT_EQ(c, 0) << "outside: fan " << fan << " at " << x << "," << y;
            }
        }
    }
}

TEST(Watertight, JitteredGridCoversTheRectangleExactlyOnce) {
    std::mt19937 rng(9);
    // Interior vertices move at most 0.15 of a cell, which keeps every quad convex, so both of
    // its diagonals split it into two triangles that do not overlap.
    std::uniform_real_distribution<float> jitter(-0.15f, 0.15f);
    const int n = 12, w = 128, h = 128;
    const float cell = 9.0f, x0 = 6.25f, y0 = 7.5f;  // the outline passes through pixel centres
    std::vector<glm::vec2> g((n + 1) * (n + 1));
    for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i) {
            const bool border = i == 0 || j == 0 || i == n || j == n;
            g[j * (n + 1) + i] = {x0 + i * cell + (border ? 0 : jitter(rng) * cell),
                                  y0 + j * cell + (border ? 0 : jitter(rng) * cell)};
        }
    const std::vector<ScreenTriangle> tris = grid_triangles(g, n);  // every edge orientation
    const std::vector<int> count = coverage_count(tris, w, h);
    const float x1 = x0 + n * cell, y1 = y0 + n * cell;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const float cx = x + 0.5f, cy = y + 0.5f;
            // Top-left rule on the outline: the left and top edges are in, right and bottom out.
            const bool inside = cx >= x0 && cx < x1 && cy >= y0 && cy < y1;
            ASSERT_EQ(count[std::size_t(y) * w + x], inside ? 1 : 0) << x << "," << y;
        }
}

TEST(FillRule, PixelCentreExactEdgesFollowTopLeft) {
    // The square [2.5, 6.5]^2 as two triangles: its left and top edges run through pixel centres
    // and are drawn, its right and bottom edges too and are not, and the diagonal through centres
    // goes to exactly one of the two triangles. 4 x 4 pixels, columns and rows 2..5.
    const std::vector<std::array<glm::vec2, 3>> tris = {
        {glm::vec2(2.5f, 2.5f), glm::vec2(6.5f, 2.5f), glm::vec2(6.5f, 6.5f)},
        {glm::vec2(2.5f, 2.5f), glm::vec2(6.5f, 6.5f), glm::vec2(2.5f, 6.5f)}};
    const std::vector<int> count = coverage_count(tris, 10, 10);
    for (int y = 0; y < 10; ++y)
        for (int x = 0; x < 10; ++x)
            EXPECT_EQ(count[std::size_t(y) * 10 + x],
                      (x >= 2 && x <= 5 && y >= 2 && y <= 5) ? 1 : 0)
                << x << "," << y;
    // A single triangle whose only pixel centre lies on its bottom edge covers nothing; flipped
    // so that the centre lies on its top edge, it covers that pixel.
    EXPECT_EQ(coverage_count({{glm::vec2(0, 0), glm::vec2(4, 0.5f), glm::vec2(0, 0.5f)}}, 4, 4)[0],
              0);
    EXPECT_EQ(
        coverage_count({{glm::vec2(0, 0.5f), glm::vec2(4, 0.5f), glm::vec2(0, 1.0f)}}, 4, 4)[0], 1);
}

TEST(Bin, ListsATriangleInExactlyTheChunksItOverlaps) {
    std::mt19937 rng(21);
    std::uniform_real_distribution<float> u(-40.0f, 240.0f);
    const int w = 200, h = 168;
    for (int size : {8, 16, 32}) {
        const ChunkGrid grid(size, w, h);
        for (int k = 0; k < 300; ++k) {
            auto on_grid = [](glm::vec2 q) { return glm::round(q * 256.0f) / 256.0f; };
            const glm::vec2 a = on_grid({u(rng), u(rng)}), b = on_grid({u(rng), u(rng)}),
                            c = on_grid({u(rng), u(rng)});
            Primitive p{};
            if (!setup(a, b, c, w, h, p)) continue;
            SliceBins bins;
            bins.add(p, 0, grid);
            bins.finish(grid);
            const std::vector<int> count = coverage_count({{a, b, c}}, w, h);
            for (int ch = 0; ch < grid.count(); ++ch) {
                const ChunkRect r = grid.rect(ch);
                const bool listed = !bins.chunk(ch).empty();
                bool covers = false;
                for (int y = r.y0; y < r.y0 + r.h; ++y)
                    for (int x = r.x0; x < r.x0 + r.w; ++x)
                        covers |= count[std::size_t(y) * w + x] > 0;
                // Every chunk with a covered pixel is listed ...
                if (covers) ASSERT_TRUE(listed) << size << " " << k << " " << ch;
                // ... and a listed chunk's pixel-centre rectangle (within the triangle's box)
                // meets the triangle, by the separating axis theorem in double precision (exact
                // here: every coordinate is a multiple of 1/256 below 2^9).
                if (listed && !covers) {
                    const double x0 = std::max(r.x0, p.xmin) + 0.5,
                                 x1 = std::min(r.x0 + r.w - 1, p.xmax) + 0.5;
                    const double y0 = std::max(r.y0, p.ymin) + 0.5,
                                 y1 = std::min(r.y0 + r.h - 1, p.ymax) + 0.5;
                    auto e = [](glm::dvec2 p0, glm::dvec2 p1, glm::dvec2 q) {
                        return (p1.x - p0.x) * (q.y - p0.y) - (p1.y - p0.y) * (q.x - p0.x);
                    };
                    const glm::dvec2 t[3] = {a, b, c};
                    const double o = e(a, b, c) > 0 ? 1 : -1;
                    bool separated = std::max({t[0].x, t[1].x, t[2].x}) < x0 ||
                                     std::min({t[0].x, t[1].x, t[2].x}) > x1 ||
                                     std::max({t[0].y, t[1].y, t[2].y}) < y0 ||
                                     std::min({t[0].y, t[1].y, t[2].y}) > y1;
                    for (int i = 0; i < 3 && !separated; ++i) {
                        double best = -1e300;
                        for (double qx : {x0, x1})
                            for (double qy : {y0, y1})
                                best = std::max(best, o * e(t[i], t[(i + 1) % 3], {qx, qy}));
                        separated = best < 0;
                    }
                    EXPECT_FALSE(separated) << size << " " << k << " " << ch;
                }
            }
        }
    }
}

TEST(DepthCheck, InterpenetratingTrianglesMeetOnTheAnalyticLine) {
    const int w = 120, h = 90;
    Canvas canvas(w, h);
    DepthChunk dc = canvas.chunk();
    clear_depth_chunk(dc);
    // Two triangles covering the canvas with depths from two planes:
    // A: z = 0.2 + 0.005 x, B: z = 0.7 - 0.002 x - 0.003 y (x, y in pixels).
    auto za = [](double x, double y) { return 0.2 + 0.005 * x + 0.0 * y; };
    auto zb = [](double x, double y) { return 0.7 - 0.002 * x - 0.003 * y; };
    const glm::vec2 p0(-10, -10), p1(3 * w, -10), p2(-10, 3 * h);
    Primitive a, b;
    ASSERT_TRUE(setup(p0, p1, p2, w, h, a,
                      {float(za(p0.x, p0.y)), float(za(p1.x, p1.y)), float(za(p2.x, p2.y))}));
    ASSERT_TRUE(setup(p0, p1, p2, w, h, b,
                      {float(zb(p0.x, p0.y)), float(zb(p1.x, p1.y)), float(zb(p2.x, p2.y))}));
    DepthCheckCounters counters;
    depth_check(a, 1, DepthFunc::Less, false, dc, counters);
    depth_check(b, 2, DepthFunc::Less, false, dc, counters);
    int checked = 0;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const double cx = x + 0.5, cy = y + 0.5;
            const double diff = za(cx, cy) - zb(cx, cy);
            // Distance of the pixel centre from the line za = zb, in pixels.
            const double dist = std::abs(diff) / std::hypot(0.005 + 0.002, 0.003);
            if (dist < 1.0) continue;
            ++checked;
            ASSERT_EQ(canvas.id[std::size_t(y) * w + x], diff < 0 ? 1u : 2u) << x << "," << y;
            ASSERT_NEAR(canvas.depth[std::size_t(y) * w + x], std::min(za(cx, cy), zb(cx, cy)),
                        1e-5);
        }
    EXPECT_GT(checked, w * h / 2);
}

TEST(Setup, CullsByWindingAndSkipsDegenerates) {
    Primitive p{};
    VertexAttributes attr[3] = {};
    // Counter-clockwise as the viewer sees it (y down on screen): front facing.
    const ScreenVertex ccw[3] = {{10, 10, 0.5f, 1}, {10, 30, 0.5f, 1}, {30, 30, 0.5f, 1}};
    const ScreenVertex cw[3] = {ccw[0], ccw[2], ccw[1]};
    EXPECT_EQ(setup_triangle(ccw, attr, nullptr, nullptr,
                             {.cull = CullMode::Back, .width = 64, .height = 64}, p),
              SetupResult::Ok);
    EXPECT_EQ(setup_triangle(cw, attr, nullptr, nullptr,
                             {.cull = CullMode::Back, .width = 64, .height = 64}, p),
              SetupResult::Culled);
    EXPECT_EQ(setup_triangle(ccw, attr, nullptr, nullptr,
                             {.cull = CullMode::Front, .width = 64, .height = 64}, p),
              SetupResult::Culled);
    const ScreenVertex line[3] = {{1, 1, 0, 1}, {2, 2, 0, 1}, {3, 3, 0, 1}};
    EXPECT_EQ(setup_triangle(line, attr, nullptr, nullptr,
                             {.cull = CullMode::None, .width = 64, .height = 64}, p),
              SetupResult::Degenerate);
    const ScreenVertex away[3] = {{-30, 1, 0, 1}, {-20, 1, 0, 1}, {-25, 9, 0, 1}};
    EXPECT_EQ(setup_triangle(away, attr, nullptr, nullptr,
                             {.cull = CullMode::None, .width = 64, .height = 64}, p),
              SetupResult::Offscreen);
}

}  // namespace
}  // namespace tessera

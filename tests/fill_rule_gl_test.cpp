// The gl profile's fill rule (FillRule::BottomLeft): left edges and, in the image's y-down frame,
// bottom edges own the pixel centres on them, as llvmpipe decides in GL's y-up window; and it is
// as watertight as the thesis profile's top-left rule.
#include <array>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "test_util.h"

#include "raster/depth_check.h"
#include "raster/setup.h"

namespace tessera {
namespace {

using Tri = ScreenTriangle;

TEST(FillRuleGL, PixelCentreExactEdgesFollowBottomLeft) {
    // The square [2.5, 6.5]^2 of raster_test's top-left case: now its left and bottom edges are
    // drawn, its right and top edges not: columns 2..5, rows 3..6.
    const std::vector<Tri> tris = {
        {glm::vec2(2.5f, 2.5f), glm::vec2(6.5f, 2.5f), glm::vec2(6.5f, 6.5f)},
        {glm::vec2(2.5f, 2.5f), glm::vec2(6.5f, 6.5f), glm::vec2(2.5f, 6.5f)}};
    const std::vector<int> count = coverage_count(tris, 10, 10, FillRule::BottomLeft);
    for (int y = 0; y < 10; ++y)
        for (int x = 0; x < 10; ++x)
            EXPECT_EQ(count[std::size_t(y) * 10 + x],
                      (x >= 2 && x <= 5 && y >= 3 && y <= 6) ? 1 : 0)
                << x << "," << y;
    // The single-pixel triangles of the top-left case, the other way round.
    EXPECT_EQ(coverage_count({{glm::vec2(0, 0), glm::vec2(4, 0.5f), glm::vec2(0, 0.5f)}}, 4, 4,
                             FillRule::BottomLeft)[0],
              1);
    EXPECT_EQ(coverage_count({{glm::vec2(0, 0.5f), glm::vec2(4, 0.5f), glm::vec2(0, 1.0f)}}, 4, 4,
                             FillRule::BottomLeft)[0],
              0);
    // Vertical edges are decided as by the top-left rule: the left one is in, the right one out.
    const std::vector<Tri> tall = {
        {glm::vec2(1.5f, 0.0f), glm::vec2(1.5f, 4.0f), glm::vec2(3.5f, 2.0f)}};
    const std::vector<int> a = coverage_count(tall, 6, 4, FillRule::BottomLeft);
    const std::vector<int> b = coverage_count(tall, 6, 4, FillRule::TopLeft);
    EXPECT_EQ(a, b);
    EXPECT_EQ(a[2 * 6 + 1], 1);
}

TEST(FillRuleGL, SharedEdgesCoverEachPixelExactlyOnce) {
    // A grid of quads whose vertices lie on pixel centres and quarter pixels, every edge
    // orientation, split along alternating diagonals.
    std::mt19937 rng(4);
    std::uniform_int_distribution<int> quarter(-2, 2);
    const int n = 10, w = 100, h = 100;
    const float cell = 8.0f, x0 = 10.5f, y0 = 10.5f;
    std::vector<glm::vec2> g((n + 1) * (n + 1));
    for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i) {
            const bool border = i == 0 || j == 0 || i == n || j == n;
            g[j * (n + 1) + i] = {x0 + i * cell + (border ? 0 : 0.25f * quarter(rng)),
                                  y0 + j * cell + (border ? 0 : 0.25f * quarter(rng))};
        }
    const std::vector<Tri> tris = grid_triangles(g, n);
    const std::vector<int> count = coverage_count(tris, w, h, FillRule::BottomLeft);
    const float x1 = x0 + n * cell, y1 = y0 + n * cell;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const float cx = x + 0.5f, cy = y + 0.5f;
            // The outline's left and bottom edges are in, its right and top edges out.
            const bool inside = cx >= x0 && cx < x1 && cy > y0 && cy <= y1;
            ASSERT_EQ(count[std::size_t(y) * w + x], inside ? 1 : 0) << x << "," << y;
        }
}

}  // namespace
}  // namespace tessera

// Sutherland-Hodgman clipping: the four cases of figure 1.6, area kept inside, attributes
// interpolated linearly.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "geometry/clip.h"
#include "geometry/trivial_reject.h"

namespace tessera {
namespace {

ClipVertex at(float x, float y, float z = -0.5f) {
    ClipVertex v;
    v.position = {x, y, z, 1.0f};
    v.attr.colour = {x, y, 0.0f, 1.0f};  // colour = position: linear, so checkable anywhere
    return v;
}

const std::uint32_t kIdx[3] = {0, 1, 2};
const ClipPlanes kViewVolume = clip_planes(ClipMode::Clip, 1, 1);

double polygon_area(const ClippedPolygon& p) {
    double a = 0;
    for (int i = 0; i < p.count; ++i) {
        const glm::vec4& u = p.v[i].position;
        const glm::vec4& v = p.v[(i + 1) % p.count].position;
        a += double(u.x) * v.y - double(v.x) * u.y;
    }
    return std::abs(a) / 2;
}

TEST(Clip, FourCasesOfFigure16AgainstTheRightPlane) {
    // Triangle with one vertex right of x = w: edges in->in (kept), in->out (intersection),
    // out->in (intersection then the inside vertex).
    ClippedPolygon p;
    clip_triangle(at(0, 0), at(2, 0), at(0, 0.5f), kIdx, kRight, kViewVolume, p);
    ASSERT_EQ(p.count, 4);
    // Walk: (0,0) -> (2,0) crosses at (1,0); (2,0) -> (0,0.5) crosses at x = 1, y = 0.25.
    EXPECT_EQ(p.source[0], kNewVertex);
    EXPECT_FLOAT_EQ(p.v[0].position.x, 1.0f);
    EXPECT_FLOAT_EQ(p.v[0].position.y, 0.0f);
    EXPECT_FLOAT_EQ(p.v[1].position.x, 1.0f);
    EXPECT_FLOAT_EQ(p.v[1].position.y, 0.25f);
    EXPECT_EQ(p.source[2], 2u);
    EXPECT_EQ(p.source[3], 0u);
    // out->out: two vertices outside, one inside: a triangle remains.
    clip_triangle(at(0, 0), at(2, 0), at(2, 1), kIdx, kRight, kViewVolume, p);
    EXPECT_EQ(p.count, 3);
    // All outside: nothing remains.
    clip_triangle(at(1.5f, 0), at(2, 0), at(2, 1), kIdx, kRight, kViewVolume, p);
    EXPECT_EQ(p.count, 0);
}

// Area of the triangle inside the square [-1,1]^2 by dense point sampling.
double sampled_inside_area(glm::vec2 a, glm::vec2 b, glm::vec2 c, int n) {
    auto edge = [](glm::dvec2 p, glm::dvec2 q, glm::dvec2 r) {
        return (q.x - p.x) * (r.y - p.y) - (q.y - p.y) * (r.x - p.x);
    };
    const double orient = edge(a, b, c) > 0 ? 1 : -1;
    int inside = 0;
    for (int i = 0; i < n; ++i) {
        for (int j = 0; j < n; ++j) {
            const glm::dvec2 p(-1 + 2 * (i + 0.5) / n, -1 + 2 * (j + 0.5) / n);
            if (orient * edge(a, b, p) >= 0 && orient * edge(b, c, p) >= 0 &&
                orient * edge(c, a, p) >= 0)
                ++inside;
        }
    }
    return 4.0 * inside / (double(n) * n);
}

TEST(Clip, KeepsTheAreaInsideTheVolume) {
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> u(-2.5f, 2.5f);
    const int n = 800;
    for (int k = 0; k < 40; ++k) {
        const glm::vec2 a(u(rng), u(rng)), b(u(rng), u(rng)), c(u(rng), u(rng));
        ClippedPolygon p;
        const std::uint8_t crossing =
            outcode({a, -0.5f, 1}) | outcode({b, -0.5f, 1}) | outcode({c, -0.5f, 1});
        clip_triangle(at(a.x, a.y), at(b.x, b.y), at(c.x, c.y), kIdx, crossing, kViewVolume, p);
        const double want = sampled_inside_area(a, b, c, n);
        // Sampling error: about the perimeter times a sample's width.
        EXPECT_NEAR(polygon_area(p), want, 8.0 * 2.0 / n) << k;
        for (int i = 0; i < p.count; ++i) {
            const glm::vec4& q = p.v[i].position;
            EXPECT_LE(std::abs(q.x), 1.0f + 1e-5f);
            EXPECT_LE(std::abs(q.y), 1.0f + 1e-5f);
            // Attributes interpolated linearly: colour still equals position.
            EXPECT_NEAR(p.v[i].attr.colour.r, q.x, 1e-5f);
            EXPECT_NEAR(p.v[i].attr.colour.g, q.y, 1e-5f);
        }
    }
}

TEST(Clip, FrontPlaneInHomogeneousCoordinates) {
    // A triangle crossing z = 0 with w varying: the new vertices lie on z = 0.
    ClipVertex a, b, c;
    a.position = {0, 0, -1, 2};
    b.position = {1, 0, 1, 0.5f};
    c.position = {0, 1, 1, 0.5f};
    a.attr.colour = b.attr.colour = c.attr.colour = {1, 1, 1, 1};
    ClippedPolygon p;
    clip_triangle(a, b, c, kIdx, kFront, kViewVolume, p);
    ASSERT_EQ(p.count, 3);
    for (int i = 0; i < p.count; ++i) {
        EXPECT_LE(p.v[i].position.z, 1e-6f);
        EXPECT_GT(p.v[i].position.w, 0.0f);
    }
    // Walking a -> b -> c -> a: the intersection on a-b (t = 1/2: (0.5, 0, 0, 1.25)), the one on
    // c-a (t = 1/2 from a: (0, 0.5, 0, 1.25)), then a itself. Homogeneous points: the clipper
    // may scale them, so the test compares what the viewport divides out (x/w, y/w) and the
    // attributes, which follow t.
    EXPECT_NEAR(p.v[0].position.x / p.v[0].position.w, 0.4f, 1e-6f);
    EXPECT_NEAR(p.v[0].position.y / p.v[0].position.w, 0.0f, 1e-6f);
    EXPECT_NEAR(p.v[1].position.x / p.v[1].position.w, 0.0f, 1e-6f);
    EXPECT_NEAR(p.v[1].position.y / p.v[1].position.w, 0.4f, 1e-6f);
    EXPECT_EQ(p.source[2], 0u);
}

TEST(Clip, SharedEdgeGetsTheSameIntersectionFromBothSides) {
    std::mt19937 rng(5);
    std::uniform_real_distribution<float> u(-3.0f, 3.0f);
    for (int k = 0; k < 200; ++k) {
        const ClipVertex p = at(u(rng), u(rng)), q = at(u(rng), u(rng));
        const ClipVertex r = at(u(rng), u(rng)), s = at(u(rng), u(rng));
        ClippedPolygon one, two;
        clip_triangle(p, q, r, kIdx, 0x0f, kViewVolume, one);
        clip_triangle(q, p, s, kIdx, 0x0f, kViewVolume, two);
        // Every new vertex of `one` lying on line p-q must appear bit for bit in `two`.
        for (int i = 0; i < one.count; ++i) {
            if (one.source[i] != kNewVertex) continue;
            const glm::vec2 d = glm::vec2(q.position - p.position);
            const glm::vec2 e = glm::vec2(one.v[i].position - p.position);
            if (std::abs(d.x * e.y - d.y * e.x) > 1e-4f) continue;
            bool found = false;
            for (int j = 0; j < two.count; ++j) found |= two.v[j].position == one.v[i].position;
            EXPECT_TRUE(found) << k;
        }
    }
}

}  // namespace
}  // namespace tessera

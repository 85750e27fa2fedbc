// Anti-aliasing and order-independent transparency (sections 4.2, 4.6, 4.8) against independent
// computations: analytic pixel areas, per-sample references blended in double precision, the
// same scene in many submission orders, and the foundation's images.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <memory>
#include <random>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "raster/coverage.h"
#include "raster/setup.h"
#include "tessera/tessera.h"

namespace tessera {
namespace {

// Area of the unit pixel [0,1]^2 on the inner side (n . p + c >= 0) of a line, exactly.
double half_plane_area(glm::dvec2 n, double c) {
    const glm::dvec2 sq[4] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    std::vector<glm::dvec2> poly;
    for (int i = 0; i < 4; ++i) {
        const glm::dvec2 p = sq[i], q = sq[(i + 1) % 4];
        const double dp = glm::dot(n, p) + c, dq = glm::dot(n, q) + c;
        if (dp >= 0) poly.push_back(p);
        if ((dp >= 0) != (dq >= 0)) poly.push_back(p + dp / (dp - dq) * (q - p));
    }
    double a = 0;
    for (std::size_t i = 0; i < poly.size(); ++i) {
        const glm::dvec2 p = poly[i], q = poly[(i + 1) % poly.size()];
        a += p.x * q.y - q.x * p.y;
    }
    return std::abs(a) / 2;
}

// Coverage of random edges through pixel (10, 10). The issue asks for the sample count to match
// the area "within 1/16" (16 samples) and "1/8" (8): no 16-point pattern can do that for every
// half-plane (the discrepancy of N points for half-planes is at least of order N^-3/4, 1/8 here),
// so the test holds the mean error to those bounds and the worst error to the bound a regular
// n x n grid guarantees, half a row of samples: 1/8 for the 4x4 grid, 1/4 for its checkerboard
// (docs/antialiasing.md).
TEST(Coverage, SampleCountsMatchTheAnalyticArea) {
    for (Antialias mode : {Antialias::ABuffer16, Antialias::ABuffer8}) {
        const SamplePattern& pattern = sample_pattern(mode);
        std::mt19937 rng(17);
        std::uniform_real_distribution<double> u(0.0, 1.0);
        double worst = 0, total = 0;
        const int n = 20000;
        for (int k = 0; k < n; ++k) {
            // A huge triangle with one edge through the pixel, snapped to the sub-pixel grid.
            const double th = u(rng) * 2 * M_PI;
            const glm::dvec2 dir(std::cos(th), std::sin(th)), through(10 + u(rng), 10 + u(rng));
            auto snap = [](glm::dvec2 p) { return glm::round(p * 256.0) / 256.0; };
            const glm::dvec2 a = snap(through - 300.0 * dir), b = snap(through + 300.0 * dir);
            const glm::dvec2 side(-dir.y, dir.x);
            const glm::dvec2 c = snap(through + 300.0 * side);
            const ScreenVertex v[3] = {{float(a.x), float(a.y), 0.5f, 1},
                                       {float(b.x), float(b.y), 0.5f, 1},
                                       {float(c.x), float(c.y), 0.5f, 1}};
            VertexAttributes attr[3] = {};
            SetupParams params;
            params.width = params.height = 64;
            params.sample_margin = sample_margin(mode);
            Primitive p{};
            ASSERT_EQ(setup_triangle(v, attr, nullptr, nullptr, params, p), SetupResult::Ok);
            const CoverageMask mask = coverage(p, pattern, p.edge[0].at(10, 10),
                                               p.edge[1].at(10, 10), p.edge[2].at(10, 10));
            // The inner side of line a-b, as the pixel's area, from the snapped endpoints.
            glm::dvec2 normal(-(b.y - a.y), b.x - a.x);
            if (glm::dot(normal, c - a) < 0) normal = -normal;
            const double area = half_plane_area(normal, glm::dot(normal, glm::dvec2(10, 10) - a));
            const double err =
                std::abs(std::popcount(unsigned(mask)) / double(pattern.count) - area);
            worst = std::max(worst, err);
            total += err;
        }
        const double mean = total / n;
        const double mean_bound = mode == Antialias::ABuffer16 ? 1.0 / 16 : 1.0 / 8;
        const double worst_bound = mode == Antialias::ABuffer16 ? 1.0 / 8 : 1.0 / 4;
        EXPECT_LT(mean, mean_bound) << to_string(mode);
        EXPECT_LE(worst, worst_bound + 1e-9) << to_string(mode);
    }
}

Scene flat_scene(int w, int h, Antialias aa) {
    Scene s;
    s.width = w;
    s.height = h;
    s.background = {0, 0, 0};
    // A parallel camera whose window is the viewport in pixels: world (x, y) is pixel (x, h - y).
    s.camera.projection = Projection::Parallel;
    s.camera.umin = 0;
    s.camera.umax = float(w);
    s.camera.vmin = 0;
    s.camera.vmax = float(h);
    s.camera.vrp = {0, 0, 0};
    s.camera.prp = {float(w) / 2, float(h) / 2, 10};
    s.camera.front = 1;
    s.camera.back = -1;
    Light amb;
    amb.type = LightType::Ambient;
    amb.colour = {1, 1, 1};
    s.lights = {amb};
    s.options.antialias = aa;
    return s;
}

std::uint32_t add_colour(Scene& s, glm::vec3 colour, float alpha) {
    Material m;
    m.od = colour;
    m.alpha = alpha;
    s.materials.push_back(m);
    return std::uint32_t(s.materials.size() - 1);
}

Mesh triangle(glm::vec3 a, glm::vec3 b, glm::vec3 c) {
    Mesh m;
    m.positions = {a, b, c};
    m.triangles = {{{0, 1, 2}}};
    return m;
}

TEST(Antialias, SharedEdgesResolveToTheSurfaceColourExactly) {
    for (Antialias aa : {Antialias::ABuffer8, Antialias::ABuffer16}) {
        Scene s = flat_scene(64, 64, aa);
        const std::uint32_t mat = add_colour(s, {0.3f, 0.6f, 0.9f}, 1.0f);
        // A fan of triangles sharing edges that cross many pixels at odd angles.
        Mesh fan;
        fan.positions.push_back({32.3f, 31.7f, 0});
        const int n = 11;
        for (int i = 0; i <= n; ++i) {
            const float t = 2.0f * float(M_PI) * float(i) / n;
            fan.positions.push_back({32.3f + 28 * std::cos(t), 31.7f + 28 * std::sin(t), 0});
        }
        for (int i = 1; i <= n; ++i)
            fan.triangles.push_back({{0, std::uint32_t(i), std::uint32_t(i + 1)}});
        s.objects.push_back(
            {"fan", std::make_shared<const Mesh>(std::move(fan)), glm::mat4(1.0f), mat});
        Renderer r;
        FrameBuffer fb;
        r.render(s, fb);
        const std::uint8_t want[3] = {77, 153, 230};  // round(255 * colour)
        int checked = 0;
        for (int y = 0; y < 64; ++y)
            for (int x = 0; x < 64; ++x) {
                // Pixels well inside the fan's rim (a 28-radius polygon: inscribed radius 27.3).
                const double dx = x + 0.5 - 32.3, dy = (64 - y - 0.5) - 31.7;
                if (std::hypot(dx, dy) > 25.5) continue;
                ++checked;
                for (int k = 0; k < 3; ++k)
                    ASSERT_EQ(fb.rgba[(std::size_t(y) * 64 + x) * 4 + k], want[k])
                        << to_string(aa) << " " << x << "," << y;
            }
        EXPECT_GT(checked, 1500);
    }
}

struct FlatTri {
    glm::vec3 a, b, c;  // pixels, z = depth in [-1, 0] (world; nearer = larger z)
    glm::vec3 colour;
    float alpha;
};

std::vector<FlatTri> random_triangles(int n, int w, int h, std::uint32_t seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> ux(-8.0f, float(w) + 8), uy(-8.0f, float(h) + 8),
        uz(-0.95f, -0.05f), uc(0, 1), ua(0.2f, 0.8f);
    std::vector<FlatTri> t;
    for (int i = 0; i < n; ++i)
        t.push_back({{ux(rng), uy(rng), uz(rng)},
                     {ux(rng), uy(rng), uz(rng)},
                     {ux(rng), uy(rng), uz(rng)},
                     {uc(rng), uc(rng), uc(rng)},
                     ua(rng)});
    return t;
}

Scene transparent_scene(const std::vector<FlatTri>& tris, const std::vector<int>& order, int w,
                        int h, Antialias aa) {
    Scene s = flat_scene(w, h, aa);
    // An opaque background quad, behind everything.
    const std::uint32_t back = add_colour(s, {0.2f, 0.3f, 0.1f}, 1.0f);
    Mesh quad;
    quad.positions = {{-1, -1, -0.99f},
                      {float(w) + 1, -1, -0.99f},
                      {float(w) + 1, float(h) + 1, -0.99f},
                      {-1, float(h) + 1, -0.99f}};
    quad.triangles = {{{0, 1, 2}}, {{0, 2, 3}}};
    s.objects.push_back(
        {"back", std::make_shared<const Mesh>(std::move(quad)), glm::mat4(1.0f), back});
    for (int i : order) {
        const FlatTri& t = tris[std::size_t(i)];
        s.objects.push_back({"t", std::make_shared<const Mesh>(triangle(t.a, t.b, t.c)),
                             glm::mat4(1.0f), add_colour(s, t.colour, t.alpha)});
    }
    return s;
}

TEST(Transparency, AnySubmissionOrderGivesTheSameBits) {
    for (Antialias aa : {Antialias::None, Antialias::ABuffer8}) {
        const int w = 96, h = 72;
        const std::vector<FlatTri> tris = random_triangles(12, w, h, 5);
        std::vector<int> order(tris.size());
        for (std::size_t i = 0; i < order.size(); ++i) order[i] = int(i);
        Renderer r;
        FrameBuffer ref, fb;
        const Stats st = r.render(transparent_scene(tris, order, w, h, aa), ref);
        EXPECT_GT(st.fragments_made, 1000u);
        EXPECT_EQ(st.fragments_merged, 0u);
        std::mt19937 rng(99);
        for (int k = 0; k < 20; ++k) {
            std::shuffle(order.begin(), order.end(), rng);
            r.render(transparent_scene(tris, order, w, h, aa), fb);
            ASSERT_EQ(fb.rgba, ref.rgba) << to_string(aa) << " order " << k;
        }
    }
}

// The resolve against a reference computed here: per sample, the triangles covering it (point in
// triangle in double), sorted by depth, blended back to front in double precision, over the
// background quad; the pixel is the mean of its samples.
TEST(Transparency, ResolveMatchesAPerSampleReference) {
    for (Antialias aa : {Antialias::None, Antialias::ABuffer8, Antialias::ABuffer16}) {
        const int w = 64, h = 48;
        const std::vector<FlatTri> tris = random_triangles(10, w, h, 8);
        std::vector<int> order(tris.size());
        for (std::size_t i = 0; i < order.size(); ++i) order[i] = int(i);
        Renderer r;
        FrameBuffer fb;
        r.render(transparent_scene(tris, order, w, h, aa), fb);
        const SamplePattern& pattern = sample_pattern(aa);
        int skipped = 0;
        for (int py = 0; py < h; ++py) {
            for (int px = 0; px < w; ++px) {
                glm::dvec3 sum(0);
                bool undecided = false;
                for (int s = 0; s < pattern.count; ++s) {
                    // Sample position in world units (y up).
                    const glm::dvec2 q(px + 0.5 + pattern.fx[s], h - (py + 0.5 + pattern.fy[s]));
                    std::vector<std::pair<double, int>> hits;
                    for (std::size_t i = 0; i < tris.size(); ++i) {
                        const FlatTri& t = tris[i];
                        const glm::dvec3 A(t.a), B(t.b), C(t.c);
                        auto e = [](glm::dvec3 p0, glm::dvec3 p1, glm::dvec2 p) {
                            return (p1.x - p0.x) * (p.y - p0.y) - (p1.y - p0.y) * (p.x - p0.x);
                        };
                        const double area = e(A, B, glm::dvec2(C));
                        const double l0 = e(B, C, q) / area, l1 = e(C, A, q) / area,
                                     l2 = e(A, B, q) / area;
                        const double edge_px =
                            std::min({std::abs(e(B, C, q)) / glm::length(glm::dvec2(C - B)),
                                      std::abs(e(C, A, q)) / glm::length(glm::dvec2(A - C)),
                                      std::abs(e(A, B, q)) / glm::length(glm::dvec2(B - A))});
                        if (edge_px < 0.01) undecided = true;  // snapping to 1/256 may flip it
                        if (l0 >= 0 && l1 >= 0 && l2 >= 0)
                            hits.push_back({l0 * A.z + l1 * B.z + l2 * C.z, int(i)});
                    }
                    // Nearer = larger world z: sort far to near and blend back to front.
                    std::sort(hits.begin(), hits.end());
                    for (std::size_t i = 1; i < hits.size(); ++i)
                        if (hits[i].first - hits[i - 1].first < 1e-5)
                            undecided = true;  // float depth may flip
                    glm::dvec3 c(0.2, 0.3, 0.1);
                    for (const auto& [z, i] : hits) {
                        const FlatTri& t = tris[std::size_t(i)];
                        c = glm::mix(c, glm::dvec3(t.colour), double(t.alpha));
                    }
                    sum += c;
                }
                if (undecided) {
                    ++skipped;
                    continue;
                }
                const glm::dvec3 want = sum / double(pattern.count);
                for (int k = 0; k < 3; ++k)
                    ASSERT_NEAR(fb.rgba[(std::size_t(py) * w + px) * 4 + k] / 255.0, want[k],
                                1.0 / 255)
                        << to_string(aa) << " " << px << "," << py;
            }
        }
        EXPECT_LT(skipped, w * h / 4) << to_string(aa);
    }
}

// 1000 full-screen transparent layers: every pixel far past its fragment budget and every
// chunk past its pool. Merging keeps the fragments within the fixed pool; the chunks are rendered
// in parts; and because every layer covers every sample, each merge is an exact "over", so the
// result stays within 2/255 of the exact composite. With one sample a pixel as with eight: the
// vector depth check hands every pixel that must merge to the scalar loop, and the vector resolve
// meets pools that ran out.
TEST(Transparency, ThousandLayersStayWithinTheFixedPool) {
    for (const Antialias mode : {Antialias::ABuffer8, Antialias::None})
        for (bool shuffled : {false, true}) {
            SCOPED_TRACE(to_string(mode));
            const int w = 40, h = 40, layers = 1000;
            Scene s = flat_scene(w, h, mode);
            std::mt19937 rng(3);
            std::uniform_real_distribution<float> uc(0, 1);
            std::vector<std::pair<float, glm::vec4>> stack;  // depth (world z), colour + alpha
            for (int i = 0; i < layers; ++i) {
                const float z = -0.98f + 0.96f * float(i) / layers;
                const glm::vec4 c(uc(rng), uc(rng), uc(rng), 0.01f + 0.02f * uc(rng));
                stack.push_back({z, c});
            }
            if (shuffled) std::shuffle(stack.begin(), stack.end(), rng);
            for (const auto& [z, c] : stack) {
                Mesh quad;
                quad.positions = {{-1, -1, z},
                                  {float(w) + 1, -1, z},
                                  {float(w) + 1, float(h) + 1, z},
                                  {-1, float(h) + 1, z}};
                quad.triangles = {{{0, 1, 2}}, {{0, 2, 3}}};
                s.objects.push_back({"layer", std::make_shared<const Mesh>(std::move(quad)),
                                     glm::mat4(1.0f), add_colour(s, glm::vec3(c), c.a)});
            }
            Renderer r;
            FrameBuffer fb;
            const Stats st = r.render(s, fb);
            EXPECT_GT(st.fragments_merged, 0u);
            EXPECT_GT(st.chunk_splits, 0u);
            EXPECT_LE(st.peak_fragments_per_pixel, 16u);
            // Exact: back to front in double over the black background.
            std::sort(stack.begin(), stack.end(),
                      [](const auto& a, const auto& b) { return a.first < b.first; });
            glm::dvec3 want(0);
            for (const auto& [z, c] : stack)
                want = glm::mix(want, glm::dvec3(glm::vec3(c)), double(c.a));
            double worst = 0;
            for (int i = 0; i < w * h; ++i)
                for (int k = 0; k < 3; ++k)
                    worst = std::max(worst,
                                     std::abs(fb.rgba[std::size_t(i) * 4 + k] / 255.0 - want[k]));
            // Given in depth order, every merge joins neighbours no later fragment falls between:
            // exact up to rounding. Shuffled, later fragments fall inside merged depth ranges and
            // are ordered by the range's front: measured 13.3/255 at worst, bounded here at 16/255
            // (docs/antialiasing.md).
            EXPECT_LE(worst, (shuffled ? 16.0 : 2.0) / 255)
                << (shuffled ? "shuffled" : "in depth order");
        }
}

// Two opaque planes crossing inside pixels: per sample, the nearer one at that sample wins, so a
// pixel's colour is the share of its samples where each plane is nearer.
TEST(Antialias, InterpenetratingSurfacesMixByPerSampleDepth) {
    const int w = 48, h = 32;
    Scene s = flat_scene(w, h, Antialias::ABuffer16);
    const std::uint32_t red = add_colour(s, {1, 0, 0}, 1), blue = add_colour(s, {0, 0, 1}, 1);
    // Red: z = -0.5 - 0.0065 (x - 24); blue: z = -0.6 + 0.004 (x - 24) + 0.005 (y - 16) (world).
    auto zr = [](double x, double) { return -0.5 - 0.0065 * (x - 24); };
    auto zb = [](double x, double y) { return -0.6 + 0.004 * (x - 24) + 0.005 * (y - 16); };
    auto quad = [&](auto z) {
        Mesh m;
        m.positions = {{-2, -2, float(z(-2, -2))},
                       {w + 2.0f, -2, float(z(w + 2.0, -2))},
                       {w + 2.0f, h + 2.0f, float(z(w + 2.0, h + 2.0))},
                       {-2, h + 2.0f, float(z(-2, h + 2.0))}};
        m.triangles = {{{0, 1, 2}}, {{0, 2, 3}}};
        return m;
    };
    s.objects.push_back({"red", std::make_shared<const Mesh>(quad(zr)), glm::mat4(1.0f), red});
    s.objects.push_back({"blue", std::make_shared<const Mesh>(quad(zb)), glm::mat4(1.0f), blue});
    Renderer r;
    FrameBuffer fb;
    r.render(s, fb);
    const SamplePattern& pattern = sample_pattern(Antialias::ABuffer16);
    int mixed = 0;
    for (int py = 0; py < h; ++py)
        for (int px = 0; px < w; ++px) {
            int reds = 0;
            bool close = false;
            for (int k = 0; k < pattern.count; ++k) {
                const double x = px + 0.5 + pattern.fx[k], y = h - (py + 0.5 + pattern.fy[k]);
                close |= std::abs(zr(x, y) - zb(x, y)) < 1e-5;
                reds += zr(x, y) > zb(x, y);  // nearer = larger world z
            }
            if (close) continue;
            mixed += reds > 0 && reds < pattern.count;
            const std::uint8_t* p = &fb.rgba[(std::size_t(py) * w + px) * 4];
            ASSERT_NEAR(p[0], 255.0 * reds / pattern.count, 0.5 + 1e-9) << px << "," << py;
            ASSERT_NEAR(p[2], 255.0 * (pattern.count - reds) / pattern.count, 0.5 + 1e-9)
                << px << "," << py;
        }
    EXPECT_GT(mixed, 10);  // the crossing line runs through many pixels
}

// Without anti-aliasing, opaque scenes render exactly as the foundation did (tests/golden holds
// its images, made before the A-buffer existed and looked at when made).
TEST(Antialias, NoneIsBitwiseTheFoundation) {
    for (const char* name : {"fig5_2_cone", "spheres"}) {
        Scene scene;
        for (GalleryScene& g : gallery(160, 120))
            if (g.name == name) scene = g.scene;
        scene.options.antialias = Antialias::None;
        Renderer r;
        FrameBuffer fb;
        r.render(scene, fb);
        const auto golden =
            load_texture(std::string(TESSERA_SOURCE_DIR) + "/tests/golden/" + name + ".png");
        ASSERT_EQ(golden->width(), 160);
        for (int y = 0; y < 120; ++y)
            for (int x = 0; x < 160; ++x) {
                const std::uint32_t t = golden->texel(0, x, 119 - y);  // texture rows run bottom up
                std::uint32_t got;
                std::memcpy(&got, &fb.rgba[(std::size_t(y) * 160 + x) * 4], 4);
                ASSERT_EQ(got, t) << name << " " << x << "," << y;
            }
    }
}

}  // namespace
}  // namespace tessera

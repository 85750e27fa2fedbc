// The outputs besides colour (docs/outputs.md) against values computed here from the geometry:
// eye depth and normals from ray-plane intersections through the pixel centres, object and
// primitive IDs from which quad and which of its triangles a centre's ray meets first; the same
// IDs for every thread count, chunk size and anti-aliasing mode where a pixel is wholly inside;
// colour unchanged when outputs are asked for.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "tessera/tessera.h"
#include "test_util.h"

namespace tessera {
namespace {

constexpr int kW = 64, kH = 48;
constexpr float kFovy = 60.0f;
const glm::vec3 kEye(0.0f, 0.0f, 5.0f);

// A 2x2 quad in z = 0 of object space, as two triangles split along y = x: triangle 1 (index 0)
// is the part with y < x.
std::shared_ptr<const Mesh> quad() {
    auto m = std::make_shared<Mesh>();
    m->positions = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
    m->normals.assign(4, glm::vec3(0, 0, 1));
    m->triangles = {{{0, 1, 2}}, {{0, 2, 3}}};
    return m;
}

Scene quads_scene(const std::vector<glm::mat4>& transforms) {
    Scene s;
    s.width = kW;
    s.height = kH;
    s.camera =
        look_at(kEye, glm::vec3(0.0f), glm::vec3(0, 1, 0), kFovy, float(kW) / kH, 0.5f, 50.0f);
    s.lights.push_back(Light{LightType::Ambient});
    for (const glm::mat4& t : transforms) s.objects.push_back(Object{"quad", quad(), t, 0});
    return s;
}

// Two overlapping quads at different depths, the front one tilted, and a third off to the side.
std::vector<glm::mat4> three_quads() {
    const glm::mat4 back =
        glm::scale(glm::translate(glm::mat4(1.0f), {-0.6f, 0.2f, -1.0f}), glm::vec3(1.4f));
    glm::mat4 front = glm::translate(glm::mat4(1.0f), {0.5f, -0.3f, 0.5f});
    front = glm::rotate(front, glm::radians(35.0f), glm::vec3(1, 0.3f, 0));
    const glm::mat4 side = glm::scale(glm::translate(glm::mat4(1.0f), {2.2f, 1.2f, -0.5f}),
                                      glm::vec3(0.5f, 0.7f, 1.0f));
    return {back, front, side};
}

struct Expected {
    std::uint32_t object = 0, primitive = 0;  // 0: background
    float depth = std::numeric_limits<float>::infinity();
    glm::vec3 normal{0.0f};
    bool clear = true;  // no edge of any quad or triangle near the centre's ray
};

// What the ray through pixel (px, py)'s centre meets first, computed from the scene's numbers
// alone (look_at's window: tan(fovy / 2) high at distance 1).
Expected expected_at(const Scene& s, int px, int py) {
    const double th = std::tan(glm::radians(double(kFovy)) / 2), tw = th * kW / kH;
    const double xn = (px + 0.5) / kW * 2 - 1, yn = 1 - (py + 0.5) / kH * 2;
    const glm::dvec3 dir(xn * tw, yn * th, -1.0);  // forward component 1: t is eye depth
    Expected e;
    constexpr double kMargin = 0.03;  // object-space units kept from every edge
    for (std::size_t o = 0; o < s.objects.size(); ++o) {
        const glm::dmat4 inv = glm::inverse(glm::dmat4(s.objects[o].transform));
        const glm::dvec3 org = glm::dvec3(inv * glm::dvec4(glm::dvec3(kEye), 1.0));
        const glm::dvec3 d = glm::dvec3(inv * glm::dvec4(dir, 0.0));
        const double t = -org.z / d.z;
        const glm::dvec3 p = org + t * d;
        const double inside = std::min({1 - std::abs(p.x), 1 - std::abs(p.y)});
        const bool hit = t > 0 && inside > 0;
        const bool near_edge = std::abs(inside) < kMargin || (hit && std::abs(p.y - p.x) < kMargin);
        if (hit && t < e.depth) {
            e.object = static_cast<std::uint32_t>(o + 1);
            e.primitive = p.y < p.x ? 1 : 2;
            e.depth = static_cast<float>(t);
            const glm::dvec3 n = glm::transpose(glm::inverse(glm::dmat3(s.objects[o].transform))) *
                                 glm::dvec3(0, 0, 1);
            e.normal = glm::vec3(glm::normalize(n));
        }
        if (near_edge) e.clear = false;
    }
    return e;
}

FrameBuffer render(const Scene& s, RenderOutputs outputs = {true, true, true, true}) {
    Renderer r;
    FrameBuffer fb;
    r.render(s, fb, outputs);
    return fb;
}

TEST(Outputs, EyeDepthOfAQuadFacingTheEyeIsItsDistance) {
    // A quad larger than the view at distance 5: every pixel shows it at eye depth 5.
    const Scene s = quads_scene({glm::scale(glm::mat4(1.0f), glm::vec3(10.0f))});
    const FrameBuffer fb = render(s);
    ASSERT_EQ(fb.eye_depth.size(), std::size_t{kW * kH});
    for (int i = 0; i < kW * kH; ++i) ASSERT_NEAR(fb.eye_depth[i], 5.0f, 5e-4f) << i;
    for (int i = 0; i < kW * kH; ++i) ASSERT_EQ(fb.object_id[i], 1u) << i;
}

TEST(Outputs, EveryOutputMatchesTheRayThroughThePixelCentre) {
    const Scene s = quads_scene(three_quads());
    const FrameBuffer fb = render(s);
    int checked = 0, objects_seen[4] = {};
    for (int py = 0; py < kH; ++py) {
        for (int px = 0; px < kW; ++px) {
            const Expected e = expected_at(s, px, py);
            if (!e.clear) continue;
            ++checked;
            ++objects_seen[e.object];
            const std::size_t i = static_cast<std::size_t>(py) * kW + px;
            ASSERT_EQ(fb.object_id[i], e.object) << px << "," << py;
            ASSERT_EQ(fb.primitive_id[i], e.primitive) << px << "," << py;
            const glm::vec3 n(fb.normal[3 * i], fb.normal[3 * i + 1], fb.normal[3 * i + 2]);
            if (e.object == 0) {
                ASSERT_TRUE(std::isinf(fb.eye_depth[i]) && fb.eye_depth[i] > 0);
                ASSERT_EQ(n, glm::vec3(0.0f));
                continue;
            }
            ASSERT_NEAR(fb.eye_depth[i], e.depth, 1e-4f * e.depth) << px << "," << py;
            ASSERT_NEAR(glm::distance(n, e.normal), 0.0f, 1e-5f) << px << "," << py;
        }
    }
    EXPECT_GT(checked, kW * kH * 3 / 4);
    for (int o = 0; o < 4; ++o) EXPECT_GT(objects_seen[o], 20) << "object " << o;
}

TEST(Outputs, IdsAndDepthAreTheSameForEveryThreadCountAndChunkSize) {
    Scene s = quads_scene(three_quads());
    for (const Antialias aa : {Antialias::None, Antialias::ABuffer8, Antialias::ABuffer16}) {
        s.options.antialias = aa;
        s.options.threads = 1;
        s.options.chunk_size = 32;
        const FrameBuffer ref = render(s);
        for (const int threads : {1, 2, 5})
            for (const int chunk : {8, 16, 64}) {
                s.options.threads = threads;
                s.options.chunk_size = chunk;
                const FrameBuffer fb = render(s);
                EXPECT_TRUE(fb.object_id == ref.object_id) << threads << " " << chunk;
                EXPECT_TRUE(fb.primitive_id == ref.primitive_id) << threads << " " << chunk;
                EXPECT_EQ(std::memcmp(fb.eye_depth.data(), ref.eye_depth.data(),
                                      ref.eye_depth.size() * sizeof(float)),
                          0);
                EXPECT_TRUE(fb.normal == ref.normal);
            }
    }
}

TEST(Outputs, AntialiasingKeepsTheIdsOfPixelsWhollyInsideOneSurface) {
    Scene s = quads_scene(three_quads());
    const FrameBuffer plain = render(s);
    for (const Antialias aa : {Antialias::ABuffer8, Antialias::ABuffer16}) {
        s.options.antialias = aa;
        const FrameBuffer fb = render(s);
        int same = 0;
        for (int py = 0; py < kH; ++py)
            for (int px = 0; px < kW; ++px) {
                // A pixel whose whole square lies on one surface: its corners' rays agree too.
                const Expected e = expected_at(s, px, py);
                bool whole = e.clear;
                for (int dy = -1; dy <= 1 && whole; ++dy)
                    for (int dx = -1; dx <= 1 && whole; ++dx) {
                        if (px + dx < 0 || py + dy < 0 || px + dx >= kW || py + dy >= kH) continue;
                        const Expected n = expected_at(s, px + dx, py + dy);
                        whole = n.object == e.object && n.primitive == e.primitive && n.clear;
                    }
                if (!whole) continue;
                const std::size_t i = static_cast<std::size_t>(py) * kW + px;
                ASSERT_EQ(fb.object_id[i], e.object) << px << "," << py;
                ASSERT_EQ(fb.primitive_id[i], e.primitive) << px << "," << py;
                if (e.object) {
                    ASSERT_NEAR(fb.eye_depth[i], plain.eye_depth[i], 1e-4f * e.depth);
                }
                ++same;
            }
        EXPECT_GT(same, kW * kH / 2);
    }
}

// Two quads side by side facing the eye, meeting on a vertical line through the middle of pixel
// column 32; the right one ends on the middle of column 39, with background beyond. Each quad is
// two triangles (split along its diagonal): coverage counts by object, so they add up.
TEST(Outputs, CoverageSharesPixelsAlongEdgesByTheirArea) {
    const double tw = std::tan(glm::radians(double(kFovy)) / 2) * kW / kH;
    const auto world_x = [&](double sx) { return (sx - kW / 2.0) / (kW / 2.0) * 5.0 * tw; };
    const float a = static_cast<float>(world_x(32.5)), b = static_cast<float>(world_x(39.5));
    const glm::mat4 left =
        glm::scale(glm::translate(glm::mat4(1.0f), {a - 0.6f, 0, 0}), glm::vec3(0.6f, 0.6f, 1.0f));
    const glm::mat4 right = glm::scale(glm::translate(glm::mat4(1.0f), {(a + b) / 2, 0, 0}),
                                       glm::vec3((b - a) / 2, 0.6f, 1.0f));
    Scene s = quads_scene({left, right});
    RenderOutputs wanted;
    wanted.object_id = wanted.coverage = true;
    for (const Antialias aa : {Antialias::None, Antialias::ABuffer8, Antialias::ABuffer16}) {
        s.options.antialias = aa;
        const FrameBuffer fb = render(s, wanted);
        ASSERT_EQ(fb.coverage.size(), static_cast<std::size_t>(kW) * kH * 2);
        for (int py = kH / 2 - 3; py < kH / 2 + 3; ++py) {  // rows well inside both quads
            const auto at = [&](int px, int k) {
                const std::size_t i = (static_cast<std::size_t>(py) * kW + px) * 2 + k;
                return std::pair{fb.coverage_object[i], fb.coverage[i]};
            };
            for (int px = 24; px < 32; ++px) {  // wholly the left quad, its diagonal included
                EXPECT_EQ(at(px, 0), (std::pair{1u, 1.0f})) << px << "," << py;
                EXPECT_EQ(at(px, 1), (std::pair{0u, 0.0f})) << px << "," << py;
            }
            const auto [o0, s0] = at(32, 0);
            const auto [o1, s1] = at(33, 0);
            EXPECT_EQ(o1, 2u);
            EXPECT_EQ(s1, 1.0f);
            if (aa == Antialias::None) {
                // One sample at the centre, on the line: the top-left rule gives it to one quad.
                EXPECT_EQ(s0, 1.0f);
                EXPECT_EQ(o0, fb.object_id[static_cast<std::size_t>(py) * kW + 32]);
                continue;
            }
            // The samples lie on a 4x4 grid, whose columns a line through the middle of the
            // pixel leaves whole: half the samples on each side, give or take the samples of one
            // grid column the rule may move (a quarter).
            const auto [o0b, s0b] = at(32, 1);
            EXPECT_EQ(s0 + s0b, 1.0f) << py;
            EXPECT_NEAR(s0, 0.5f, 0.25f + 1e-6f);
            EXPECT_GE(s0, s0b);
            EXPECT_EQ((std::set<std::uint32_t>{o0, o0b}), (std::set<std::uint32_t>{1u, 2u}));
            // The right quad's far edge: about half of column 39, background for the rest.
            const auto [e0, es] = at(39, 0);
            EXPECT_EQ(e0, 2u);
            EXPECT_NEAR(es, 0.5f, 0.25f + 1e-6f);
            EXPECT_EQ(at(39, 1), (std::pair{0u, 0.0f}));
            EXPECT_EQ(at(41, 0), (std::pair{0u, 0.0f}));
        }
    }
}

TEST(Outputs, ColourIsBitForBitTheSameWhenOutputsAreAskedFor) {
    std::vector<Scene> scenes;
    for (GalleryScene& g : gallery(96, 72)) scenes.push_back(std::move(g.scene));
    scenes.push_back(quads_scene(three_quads()));
    for (Scene& s : scenes) {
        if (!s.layers.empty()) {  // a composited frame is colour only: the outputs are refused
            const std::string e = error_message([&] { render(s); });
            EXPECT_NE(e.find("only the colour output is composited"), std::string::npos) << e;
            continue;
        }
        for (const Antialias aa : {Antialias::None, Antialias::ABuffer16}) {
            s.options.antialias = aa;
            const FrameBuffer plain = render(s, {});
            const FrameBuffer with = render(s);
            EXPECT_TRUE(plain.rgba == with.rgba);
            EXPECT_TRUE(plain.depth == with.depth);
            EXPECT_TRUE(plain.eye_depth.empty() && plain.object_id.empty() &&
                        plain.primitive_id.empty() && plain.normal.empty());
        }
    }
}

TEST(Outputs, OnlyTheOutputsAskedForAreMade) {
    const Scene s = quads_scene(three_quads());
    RenderOutputs only_ids;
    only_ids.object_id = true;
    const FrameBuffer fb = render(s, only_ids);
    EXPECT_EQ(fb.object_id.size(), std::size_t{kW * kH});
    EXPECT_TRUE(fb.eye_depth.empty() && fb.primitive_id.empty() && fb.normal.empty());
    EXPECT_TRUE(fb.object_id == render(s).object_id);
}

TEST(Outputs, ClippedTrianglesKeepTheirMeshTriangle) {
    // A quad crossing the front plane: clipping cuts it into pieces, each reporting its triangle.
    glm::mat4 t = glm::translate(glm::mat4(1.0f), {0.0f, 0.0f, 3.0f});
    t = glm::scale(glm::rotate(t, glm::radians(80.0f), glm::vec3(1, 0, 0)), glm::vec3(3.0f));
    const Scene s = quads_scene({t});
    Renderer r;
    FrameBuffer fb;
    const Stats& st = r.render(s, fb, {true, true, true, true});
    ASSERT_GT(st.triangles_clipped, 0u);
    int checked = 0;
    for (int py = 0; py < kH; ++py)
        for (int px = 0; px < kW; ++px) {
            const Expected e = expected_at(s, px, py);
            if (!e.clear || e.depth < 0.6f) continue;  // in front of the near plane: clipped
            const std::size_t i = static_cast<std::size_t>(py) * kW + px;
            ASSERT_EQ(fb.primitive_id[i], e.primitive) << px << "," << py;
            ++checked;
        }
    EXPECT_GT(checked, 100);
}

TEST(Outputs, NpyHeaderIsVersionOneAlignedTo64) {
    const std::string h = npy_header("<f4", {48, 64});
    ASSERT_EQ(h.size() % 64, 0u);
    EXPECT_EQ(h.substr(0, 8), std::string("\x93NUMPY\x01\x00", 8));
    EXPECT_EQ(static_cast<unsigned char>(h[8]) | static_cast<unsigned char>(h[9]) << 8,
              h.size() - 10);
    EXPECT_NE(h.find("{'descr': '<f4', 'fortran_order': False, 'shape': (48, 64), }"),
              std::string::npos);
    EXPECT_EQ(h.back(), '\n');
    EXPECT_NE(npy_header("<u4", {5}).find("'shape': (5,)"), std::string::npos);
}

}  // namespace
}  // namespace tessera

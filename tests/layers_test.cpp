// Image layers and the compositor (docs/layers.md): the over operator on known colours, warps
// against the analytic bilinear sample at the inverse-mapped point, whole-pixel translations,
// minification against the footprint's mean, priorities, reuse across frames, the same bits for
// every thread count, and one layer in place as the plain render bit for bit.
#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include <fmt/format.h>
#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <glm/gtc/matrix_transform.hpp>
#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <vector>

#include "compositor/compositor.h"
#include "compositor/layer_reuse.h"
#include "layer_test_scenes.h"
#include "tessera/animation.h"
#include "tessera/tessera.h"
#include "test_util.h"

namespace tessera {
namespace {

using namespace layer_test;  // the scene builders both test files use

std::vector<std::uint8_t> composite(const std::vector<LayerImage>& layers, glm::vec3 bg, int w,
                                    int h, int threads = 2) {
    std::vector<std::uint8_t> out(static_cast<std::size_t>(w) * h * 4);
    tbb::task_arena arena(threads);
    arena.execute([&] { composite_layers(layers, bg, w, h, 32, out.data()); });
    return out;
}

// The analytic bilinear reconstruction of `im` at layer point (x, y), texel centres at +0.5,
// outside transparent: channel c in [0, 1], in double.
double bilinear(const Image& im, double x, double y, int c) {
    const auto t = [&](int i, int j) {
        if (i < 0 || j < 0 || i >= im.w || j >= im.h) return 0.0;
        return im.rgba[(static_cast<std::size_t>(j) * im.w + i) * 4 + c] / 255.0;
    };
    const double u = x - 0.5, v = y - 0.5;
    const int i = static_cast<int>(std::floor(u)), j = static_cast<int>(std::floor(v));
    const double a = u - i, b = v - j;
    return (1 - a) * (1 - b) * t(i, j) + a * (1 - b) * t(i + 1, j) + (1 - a) * b * t(i, j + 1) +
           a * b * t(i + 1, j + 1);
}

TEST(Compositor, OverOperatorOnKnownColours) {
    // Premultiplied colours: back (0.2, 0.4, 0.6) at alpha 0.6 -> (0.12, 0.24, 0.36, 0.6),
    // front (0.9, 0.1, 0.5) at alpha 0.3 -> (0.27, 0.03, 0.15, 0.3), in 8 bits.
    const std::array<int, 4> back{31, 61, 92, 153}, front{69, 8, 38, 77};
    const Image b = make_image(8, 8, [&](int, int) { return back; });
    const Image f = make_image(8, 8, [&](int, int) { return front; });
    const glm::dvec3 bg(0.1, 0.7, 0.3);
    const std::vector<std::uint8_t> out = composite({b.layer(), f.layer()}, glm::vec3(bg), 8, 8);
    for (int c = 0; c < 3; ++c) {
        const double fc = front[c] / 255.0, fa = front[3] / 255.0;
        const double bc = back[c] / 255.0, ba = back[3] / 255.0;
        // Porter and Duff's over, twice: front over (back over the opaque background).
        const double expected = fc + (1 - fa) * (bc + (1 - ba) * bg[c]);
        for (int p = 0; p < 64; ++p) EXPECT_NEAR(out[p * 4 + c], expected * 255.0, 0.5 + 1e-3);
    }
    for (int p = 0; p < 64; ++p) EXPECT_EQ(out[p * 4 + 3], 255);
}

TEST(Compositor, WarpsAreTheBilinearSampleAtTheInverseMappedPoint) {
    // An opaque layer of varied texels, warped onto a larger output by rotations, scales up and
    // shears: each pixel is the bilinear sample of the layer at the pixel centre mapped back by
    // the inverse warp, which the test computes with glm's general matrix inverse.
    std::mt19937 rng(17);
    std::uniform_int_distribution<int> v(0, 255);
    const Image im = make_image(37, 29, [&](int, int) {
        return std::array<int, 4>{v(rng), v(rng), v(rng), 255};
    });
    const int W = 70, H = 60;
    const double r = 0.5235987755982988;  // 30 degrees
    const std::vector<Affine2> warps{affine(1.3 * std::cos(r), -1.3 * std::sin(r), 20.25,
                                            1.3 * std::sin(r), 1.3 * std::cos(r), -3.5),
                                     affine(1.0, 0.4, 5.1, 0.0, 1.2, 7.7),
                                     affine(1.5, 0.0, 3.3, 0.0, 1.1, 2.9),
                                     affine(0.95, 0.1, 4.0, -0.2, 1.0, 6.0)};
    for (const Affine2& w : warps) {
        const glm::dmat3 forward(w.m[0], w.m[3], 0, w.m[1], w.m[4], 0, w.m[2], w.m[5], 1);
        const glm::dmat3 inv = glm::inverse(forward);
        ASSERT_EQ(footprint_taps(inverse(w)), glm::ivec2(1, 1));  // one tap: plain bilinear
        const std::vector<std::uint8_t> out = composite({im.layer(w)}, glm::vec3(0.0f), W, H);
        for (int y = 0; y < H; ++y)
            for (int x = 0; x < W; ++x) {
                const glm::dvec3 p = inv * glm::dvec3(x + 0.5, y + 0.5, 1.0);
                for (int c = 0; c < 4; ++c) {
                    // Over opaque black: the colour is the premultiplied sample, alpha 1.
                    const double expected = c == 3 ? 1.0 : bilinear(im, p.x, p.y, c);
                    ASSERT_NEAR(out[(y * W + x) * 4 + c], expected * 255.0, 0.5 + 1e-3)
                        << "pixel " << x << "," << y << " channel " << c;
                }
            }
    }
}

TEST(Compositor, WholePixelTranslationsAreExact) {
    std::mt19937 rng(3);
    std::uniform_int_distribution<int> v(0, 255);
    const Image im = make_image(50, 40, [&](int, int) {
        const int a = v(rng);
        return std::array<int, 4>{a * v(rng) / 255, a * v(rng) / 255, a * v(rng) / 255, a};
    });
    const int W = 64, H = 48;
    const Image bg_layer = make_image(W, H, [](int, int) {
        return std::array<int, 4>{0, 0, 0, 0};
    });
    for (const glm::ivec2 t : {glm::ivec2(5, -3), glm::ivec2(-7, 11), glm::ivec2(0, 0)}) {
        const std::vector<std::uint8_t> out = composite(
            {bg_layer.layer(), im.layer(affine(1, 0, t.x, 0, 1, t.y))}, glm::vec3(0.0f), W, H);
        for (int y = 0; y < H; ++y)
            for (int x = 0; x < W; ++x) {
                const int sx = x - t.x, sy = y - t.y;
                const bool inside = sx >= 0 && sy >= 0 && sx < im.w && sy < im.h;
                for (int c = 0; c < 3; ++c)
                    ASSERT_EQ(out[(y * W + x) * 4 + c],
                              inside ? im.rgba[(sy * im.w + sx) * 4 + c] : 0)
                        << x << "," << y;
            }
    }
}

TEST(Compositor, MinifiedLayersAverageTheirFootprint) {
    // A checkerboard of single texels, black and white, shrunk 4 times (both axes) or 4 times
    // along x only: every pixel's footprint covers as much white as black, so the box filter
    // gives 127.5 whatever the phase; one bilinear tap a pixel would alias to 0 or 255.
    const Image im = make_image(128, 96, [](int x, int y) {
        const int c = (x + y) % 2 ? 255 : 0;
        return std::array<int, 4>{c, c, c, 255};
    });
    const struct {
        Affine2 warp;
        int w, h;
    } cases[] = {{affine(0.25, 0, 0, 0, 0.25, 0), 32, 24}, {affine(0.25, 0, 0, 0, 1, 0), 32, 96}};
    for (const auto& k : cases) {
        EXPECT_EQ(footprint_taps(inverse(k.warp)), glm::ivec2(4, k.warp.m[4] == 1 ? 1 : 4));
        const std::vector<std::uint8_t> out = composite({im.layer(k.warp)}, glm::vec3(0), k.w, k.h);
        for (int y = 0; y < k.h; ++y)
            for (int x = 0; x < k.w; ++x)
                ASSERT_NEAR(out[(y * k.w + x) * 4], 127.5, 0.5 + 1e-3) << x << "," << y;
    }
}

TEST(Compositor, TheSameBitsForEveryThreadCount) {
    std::mt19937 rng(5);
    std::uniform_int_distribution<int> v(0, 255);
    // Large enough (165 chunks) that every worker takes chunks.
    const Image a = make_image(400, 300, [&](int, int) {
        return std::array<int, 4>{v(rng), v(rng), v(rng), 255};
    });
    const Image b = make_image(400, 300, [&](int x, int) {
        const int al = x % 3 ? 128 : 0;
        return std::array<int, 4>{al / 2, al / 3, al, al};
    });
    const std::vector<LayerImage> layers{a.layer(affine(0.8, 0.3, 4, -0.3, 0.8, 20)),
                                         b.layer(affine(0.3, 0.0, 10, 0, 1.7, -5))};
    const std::vector<std::uint8_t> one = composite(layers, glm::vec3(0.2f), 480, 352, 1);
    for (int t : {2, 3, 5}) EXPECT_EQ(composite(layers, glm::vec3(0.2f), 480, 352, t), one);
}

// --- layers of a scene -----------------------------------------------------------------------

const std::uint8_t* pixel(const FrameBuffer& fb, int x, int y) {
    return fb.rgba.data() + (static_cast<std::size_t>(y) * fb.width + x) * 4;
}

TEST(Layers, TransparentLayerOverAnOpaqueOneIsTheOverOperator) {
    // The front quad (on the left, alpha 0.4) alone in a front layer, the back quad in the back
    // layer: left pixels are 0.4 front + 0.6 back, right ones the back colour. Two roundings to
    // 8 bits (the front layer's premultiplied colour, then the composite): within 1.
    const Scene s = parse_scene(
        quads_scene(R"([{"name": "far", "priority": 0}, {"name": "near", "priority": 1}])",
                    R"("layer": "far",)", R"("layer": "near",)", 0.4),
        "quads.json", ".");
    const FrameBuffer fb = render(s);
    const glm::dvec3 back(0.8, 0.3, 0.2), front(0.1, 0.6, 0.9);
    for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(pixel(fb, 10, 20)[c], (0.4 * front[c] + 0.6 * back[c]) * 255, 1.0) << c;
        EXPECT_NEAR(pixel(fb, 50, 20)[c], back[c] * 255, 0.5) << c;
    }
}

TEST(Layers, PrioritiesDecideWhatIsInFront) {
    // The opaque front quad's layer behind the back quad's: the back quad (and its layer's
    // background) covers everything, though its depth is farther.
    for (const bool swapped : {false, true}) {
        const std::string layers =
            swapped ? R"([{"name": "far", "priority": 2}, {"name": "near", "priority": 1}])"
                    : R"([{"name": "far", "priority": 1}, {"name": "near", "priority": 2}])";
        const FrameBuffer fb = render(parse_scene(
            quads_scene(layers, R"("layer": "far",)", R"("layer": "near",)", 1.0), "q.json", "."));
        const glm::dvec3 want = swapped ? glm::dvec3(0.8, 0.3, 0.2) : glm::dvec3(0.1, 0.6, 0.9);
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(pixel(fb, 10, 20)[c], want[c] * 255, 0.5);
    }
}

TEST(Layers, DepthLayersAreSortedPerPixelByDepth) {
    // Both layers composited by depth: the nearer front quad shows whichever layer is given the
    // higher priority.
    const FrameBuffer fb =
        render(parse_scene(quads_scene(R"([{"name": "far", "priority": 2, "depth": true},
                        {"name": "near", "priority": 1, "depth": true}])",
                                       R"("layer": "far",)", R"("layer": "near",)", 1.0),
                           "q.json", "."));
    const glm::dvec3 front(0.1, 0.6, 0.9), back(0.8, 0.3, 0.2);
    for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(pixel(fb, 10, 20)[c], front[c] * 255, 0.5);
        EXPECT_NEAR(pixel(fb, 50, 20)[c], back[c] * 255, 0.5);
    }
}

TEST(Layers, OneLayerInPlaceIsThePlainRenderBitForBit) {
    int checked = 0;
    for (GalleryScene& g : gallery(160, 120)) {
        Scene& s = g.scene;
        if (!s.passes.empty() || !s.rects.empty() || s.options.arithmetic != Arithmetic::Float ||
            s.options.organisation != Organisation::Tessera)
            continue;
        if (!s.layers.empty()) continue;  // layered already: its own warps and priorities
        const FrameBuffer plain = render(s);
        Scene layered = s;
        layered.layers.push_back(Layer{});
        layered.layers.back().name = "default";
        for (Object& o : layered.objects) o.layer = 0;
        for (int threads : {1, 3}) {
            layered.options.threads = threads;
            EXPECT_EQ(render(layered).rgba, plain.rgba) << g.name << " threads " << threads;
        }
        ++checked;
    }
    EXPECT_GE(checked, 5);
}

TEST(Layers, LayeredFramesAreTheSameBitsForEveryThreadCount) {
    Scene s =
        parse_scene(quads_scene(R"([{"name": "far", "priority": 0}, {"name": "near", "priority": 1,
                          "warp": [0.9, 0.2, 3.5, -0.2, 0.9, 6.25]}])",
                                R"("layer": "far",)", R"("layer": "near",)", 0.6),
                    "q.json", ".");
    s.options.antialias = Antialias::ABuffer8;
    s.options.threads = 1;
    const FrameBuffer one = render(s);
    for (int t : {2, 4}) {
        s.options.threads = t;
        EXPECT_EQ(render(s).rgba, one.rgba) << t;
    }
}

// --- reuse across frames ---------------------------------------------------------------------

TEST(LayerReuse, TheFitsErrorIsTheHatMatrixResidual) {
    // Points carried by a known affine map are fitted exactly (error 0); one point moved by e
    // off the map leaves residuals (I - H) e at every point, H = X (X^T X)^-1 X^T the
    // least-squares hat matrix of the rows [x y 1], which the test forms itself.
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(-200.0, 900.0);
    std::vector<glm::dvec2> from(8), to(8);
    const auto map = [](glm::dvec2 p) {
        return glm::dvec2(1.02 * p.x - 0.05 * p.y + 3.25, 0.04 * p.x + 0.98 * p.y - 7.5);
    };
    for (int i = 0; i < 8; ++i) from[i] = {u(rng), u(rng)}, to[i] = map(from[i]);
    WarpFit fit = fit_affine(from, to);
    EXPECT_LT(fit.error, 1e-9);
    EXPECT_NEAR(fit.warp.m[0], 1.02, 1e-12);
    EXPECT_NEAR(fit.warp.m[5], -7.5, 1e-9);

    const int k = 3;
    const glm::dvec2 e(0.6, -0.8);  // |e| = 1
    to[k] += e;
    glm::dmat3 xtx(0.0);
    for (const glm::dvec2& p : from) xtx += glm::outerProduct(glm::dvec3(p, 1), glm::dvec3(p, 1));
    const glm::dmat3 inv = glm::inverse(xtx);
    double worst = 0.0;
    for (int i = 0; i < 8; ++i) {
        const double h = glm::dot(glm::dvec3(from[i], 1), inv * glm::dvec3(from[k], 1));
        worst = std::max(worst, std::abs((i == k ? 1.0 : 0.0) - h));
    }
    fit = fit_affine(from, to);
    EXPECT_NEAR(fit.error, worst * glm::length(e), 1e-9);
    EXPECT_LE(fit.error, glm::length(e) + 1e-12);  // a projection: never more than the move
}

TEST(LayerReuse, PointsThatDidNotMoveGiveTheIdentityExactly) {
    const std::vector<glm::dvec2> p{{1.1, 2.2}, {5.3, 1.7}, {3.3, 9.1}};
    const WarpFit fit = fit_affine(p, p);
    EXPECT_TRUE(fit.warp.identity());
    EXPECT_EQ(fit.error, 0.0);
    // Collinear points that moved have no fit.
    const std::vector<glm::dvec2> line{{0, 0}, {1, 1}, {2, 2}}, moved{{0, 1}, {1, 2}, {2, 3}};
    EXPECT_TRUE(std::isinf(fit_affine(line, moved).error));
}

TEST(LayerReuse, TheBudgetTakesHighestPriorityThenLargestError) {
    // Layer 0 unrendered (always rendered, outside the budget); 1..4 want rendering.
    const std::vector<LayerCheck> checks{{true, false, 0, 0.0},  {false, true, 1, 3.0},
                                         {false, true, 5, 0.7},  {false, true, 1, 9.0},
                                         {false, false, 9, 0.1}, {false, true, 1, 9.0}};
    EXPECT_EQ(plan_updates(checks, 2), (std::vector<bool>{true, false, true, true, false, false}));
    EXPECT_EQ(plan_updates(checks, 3), (std::vector<bool>{true, false, true, true, false, true}));
    EXPECT_EQ(plan_updates(checks, 0), (std::vector<bool>{true, true, true, true, false, true}));
}

// A perspective scene of a still ground quad ("still" layer) and a cube ("mover") travelling
// across the view over `frames` frames.
std::string moving_scene(const std::string& reuse) {
    return R"({"viewport": {"width": 96, "height": 64, "background": [0.1, 0.1, 0.15]},
      "camera": {"look_at": {"eye": [0, 1.5, 6], "target": [0, 0, 0], "fovy": 40,
                             "near": 0.5, "far": 30}},
      "lights": [{"type": "ambient", "colour": [0.3, 0.3, 0.3]},
                 {"type": "directional", "direction": [-0.3, -1, -0.5], "colour": [0.8, 0.8, 0.8]}],
      "materials": [{"name": "m", "kd": 1, "od": [0.7, 0.6, 0.4]}],
      "layers": [{"name": "still", "priority": 0}, {"name": "mover", "priority": 1}],
      "layer_reuse": )" +
           reuse + R"(,
      "objects": [
        {"name": "ground", "material": "m", "layer": "still", "pattern": "checker",
         "mesh": {"generator": "plane", "nx": 4, "ny": 4},
         "transforms": [{"rotate_x": -90}, {"scale": 3}, {"translate": [0, -1, 0]}]},
        {"name": "cube", "material": "m", "layer": "mover", "mesh": {"generator": "cube"},
         "transforms": [{"scale": 0.5}]}],
      "animation": {"frames": {"count": 6},
                    "objects": {"cube": [{"frame": 0, "translate": [-1, 0, 0]},
                                         {"frame": 5, "translate": [1, 0.2, 0]}]}}})";
}

std::vector<FrameBuffer> frames(const std::string& text, int threads, std::vector<Stats>* stats) {
    const std::string path = write_temp_file("moving.json", text);
    Scene s = load_scene(path);
    s.options.threads = threads;
    const Animation a = load_animation(path);
    Renderer r;
    std::vector<FrameBuffer> out(a.frames);
    for (int k = 0; k < a.frames; ++k) {
        r.render(scene_at_frame(s, a, k), out[k]);
        if (stats) stats->push_back(r.stats());
    }
    return out;
}

TEST(LayerReuse, AStillLayerIsReusedAndTheFrameIsTheFullRender) {
    // Threshold 0: the still layer (bounding points unchanged) is re-used in place, the moving
    // one is rendered every frame; the frames are the full render's bit for bit.
    std::vector<Stats> st;
    const std::vector<FrameBuffer> reuse = frames(moving_scene(R"({"threshold": 0})"), 2, &st);
    const std::vector<FrameBuffer> full = frames(moving_scene(R"({"enabled": false})"), 2, nullptr);
    for (std::size_t k = 0; k < reuse.size(); ++k) {
        EXPECT_EQ(reuse[k].rgba, full[k].rgba) << k;
        EXPECT_EQ(st[k].layers_rendered, k == 0 ? 2u : 1u) << k;
    }
}

TEST(LayerReuse, WithinTheThresholdAMovingLayerIsWarpedAndStaysClose) {
    // A large threshold: after frame 0 no layer is rendered again; the moving cube is its frame-0
    // rendering warped by the fitted affine map. Its pixels stay near the full render's (the
    // warp error of its corners is at most a few pixels here), and the frames do not depend on
    // the thread count.
    std::vector<Stats> st;
    const std::string scene = moving_scene(R"({"threshold": 100})");
    const std::vector<FrameBuffer> reuse = frames(scene, 1, &st);
    const std::vector<FrameBuffer> full = frames(moving_scene(R"({"enabled": false})"), 1, nullptr);
    for (std::size_t k = 1; k < reuse.size(); ++k) EXPECT_EQ(st[k].layers_rendered, 0u) << k;
    EXPECT_EQ(reuse[0].rgba, full[0].rgba);
    // The cube's centre pixel in the last frame: covered by the cube in both.
    double diff = 0.0;
    std::size_t n = 0;
    for (std::size_t i = 0; i < full[5].rgba.size(); i += 4, ++n)
        for (int c = 0; c < 3; ++c)
            diff += std::abs(int(full[5].rgba[i + c]) - int(reuse[5].rgba[i + c])) / 255.0;
    EXPECT_LT(diff / double(3 * n), 0.05);  // mean absolute error below 5%
    EXPECT_GT(diff, 0.0);                   // warped, not rendered
    for (int t : {2, 3}) {
        const std::vector<FrameBuffer> other = frames(scene, t, nullptr);
        for (std::size_t k = 0; k < reuse.size(); ++k) EXPECT_EQ(other[k].rgba, reuse[k].rgba);
    }
}

TEST(LayerReuse, AnExactMotionIsWarpedToTheFullRenderBitForBit) {
    // Under the parallel camera 16 pixels are one unit: the front quad moving 0.5 units right
    // moves its image exactly 8 pixels, which the fit finds (error 0), and the re-used layer
    // warped by the whole-pixel translation is the full render of frame 1 bit for bit.
    const std::string scene =
        quads_scene(R"([{"name": "far", "priority": 0}, {"name": "near", "priority": 1}])",
                    R"("layer": "far",)", R"("layer": "near",)", 0.5,
                    R"(, "layer_reuse": {"threshold": 0.01},
                       "animation": {"frames": {"count": 2}, "objects": {"front": [
                         {"frame": 0}, {"frame": 1, "translate": [0.5, 0, 0]}]}})");
    std::vector<Stats> st;
    const std::vector<FrameBuffer> reuse = frames(scene, 2, &st);
    const std::string full_scene =
        std::string(scene).replace(scene.find("0.01}"), 5, "0.01, \"enabled\": false}");
    const std::vector<FrameBuffer> full = frames(full_scene, 2, nullptr);
    EXPECT_EQ(st[1].layers_rendered, 0u);
    EXPECT_EQ(reuse[1].rgba, full[1].rgba);
    EXPECT_NE(full[1].rgba, full[0].rgba);  // it did move
    std::vector<glm::dvec2> before, after;
    const Scene s0 = parse_scene(scene, "q.json", ".");
    ASSERT_TRUE(layer_bounding_points(s0, 1, before));
    Scene s1 = s0;
    s1.objects[1].transform = glm::translate(glm::mat4(1.0f), glm::vec3(0.5f, 0, 0));
    ASSERT_TRUE(layer_bounding_points(s1, 1, after));
    const WarpFit fit = fit_affine(before, after);
    EXPECT_LT(fit.error, 1e-9);
    EXPECT_NEAR(fit.warp.m[2], 8.0, 1e-9);
    EXPECT_NEAR(fit.warp.m[5], 0.0, 1e-9);
}

TEST(LayerReuse, AMarginBringsInWhatWasOffScreen) {
    // The front quad now reaching past the left edge moves 8 pixels right. Without a margin its
    // re-used image has nothing for the 8 columns the move uncovers (they show the back quad);
    // with a 16-pixel margin they hold the front quad as the full render does (within 1: the
    // widened window rounds the viewport mapping differently).
    std::string scene =
        quads_scene(R"([{"name": "far", "priority": 0}, {"name": "near", "priority": 1}])",
                    R"("layer": "far",)", R"("layer": "near",)", 0.5,
                    R"(, "layer_reuse": {"threshold": 0.01, "margin": MARGIN},
                       "animation": {"frames": {"count": 2}, "objects": {"front": [
                         {"frame": 0}, {"frame": 1, "translate": [0.5, 0, 0]}]}})");
    const std::string quad = "[[-1.5, -1, 1], [0, -1, 1], [0, 1, 1], [-1.5, 1, 1]]";
    scene.replace(scene.find(quad), quad.size(),
                  "[[-3, -1, 1], [0, -1, 1], [0, 1, 1], [-3, 1, 1]]");
    const auto with = [&](const std::string& margin) {
        std::string s = scene;
        return s.replace(s.find("MARGIN"), 6, margin);
    };
    std::vector<Stats> st;
    const std::vector<FrameBuffer> none = frames(with("0"), 2, &st);
    const std::vector<FrameBuffer> margin = frames(with("16"), 2, &st);
    std::string full_scene = with("0");
    full_scene.replace(full_scene.find("0.01,"), 5, "0.01, \"enabled\": false,");
    const std::vector<FrameBuffer> full = frames(full_scene, 2, nullptr);
    EXPECT_EQ(st[1].layers_rendered, 0u);
    EXPECT_EQ(st[3].layers_rendered, 0u);
    for (int y = 10; y < 38; ++y)
        for (int x = 0; x < 8; ++x)
            for (int c = 0; c < 3; ++c) {
                const int want = pixel(full[1], x, y)[c];
                ASSERT_NEAR(pixel(margin[1], x, y)[c], want, 1) << x << "," << y;
                ASSERT_NE(pixel(none[1], x, y)[c], want) << x << "," << y;
            }
}

TEST(LayerReuse, ResumedFramesAreTheSameBitsAndBadFlagsExit2) {
    // With reuse a frame depends on those before it: a run resumed after frames were deleted
    // renders the written ones again (without writing them) and writes the same bits.
    const std::string dir = make_temp_dir();
    const std::string scene = write_file(dir, "moving.json", moving_scene(R"({"threshold": 2})"));
    const std::string cli = std::string(TESSERA_CLI) + " render " + scene + " --frames 0:5 ";
    const auto slurp = [](const std::string& p) {
        std::ifstream f(p, std::ios::binary);
        return std::string(std::istreambuf_iterator<char>(f), {});
    };
    ASSERT_EQ(std::system((cli + "-o " + dir + "/a/f_{:02d}.png >/dev/null").c_str()), 0);
    ASSERT_EQ(std::system((cli + "-o " + dir + "/b/f_{:02d}.png >/dev/null").c_str()), 0);
    for (const char* f : {"/b/f_03.png", "/b/f_05.png"}) std::filesystem::remove(dir + f);
    ASSERT_EQ(std::system((cli + "-o " + dir + "/b/f_{:02d}.png >/dev/null").c_str()), 0);
    for (int k = 0; k <= 5; ++k) {
        const std::string name = fmt::format("/f_{:02d}.png", k);
        EXPECT_EQ(slurp(dir + "/a" + name), slurp(dir + "/b" + name)) << k;
    }
    // Each shard starts fresh at its first frame: shard 1/2's frame 1 renders every layer, so
    // it is frame 1 without reuse.
    ASSERT_EQ(std::system((cli + "--shard 1/2 -o " + dir + "/s/f_{:02d}.png >/dev/null").c_str()),
              0);
    ASSERT_EQ(
        std::system((cli + "--layer-reuse off -o " + dir + "/n/f_{:02d}.png >/dev/null").c_str()),
        0);
    EXPECT_EQ(slurp(dir + "/s/f_01.png"), slurp(dir + "/n/f_01.png"));
    EXPECT_NE(slurp(dir + "/a/f_01.png"), slurp(dir + "/n/f_01.png"));  // re-used in one process
    const std::string err = dir + "/err";
    const int raw = std::system(
        (cli + "-o " + dir + "/c/f_{:02d}.png --layer-reuse abc >/dev/null 2>" + err).c_str());
    EXPECT_EQ(WEXITSTATUS(raw), 2);
    const std::string msg = slurp(err);
    EXPECT_NE(msg.find("--layer-reuse: 'abc'"), std::string::npos) << msg;
    EXPECT_EQ(std::count(msg.begin(), msg.end(), '\n'), 1);
}

TEST(LayerReuse, SceneKeysAreCheckedAndNameTheKey) {
    const auto load = [](const std::string& layers, const std::string& front_layer,
                         const std::string& extra = "") {
        return error_message(
            [&] { parse_scene(quads_scene(layers, "", front_layer, 1.0, extra), "q.json", "."); });
    };
    EXPECT_NE(load(R"([{"name": "a"}])", R"("layer": "b",)").find("objects[1].layer"),
              std::string::npos);
    EXPECT_NE(load(R"([{"name": "a", "warp": [1, 2, 0, 2, 4, 0]}])", "").find("layers[0].warp"),
              std::string::npos);
    EXPECT_NE(load(R"([{"name": "a", "threshold": -1}])", "").find("layers[0].threshold"),
              std::string::npos);
    EXPECT_NE(load(R"([{"name": "a", "update": "sometimes"}])", "").find("layers[0].update"),
              std::string::npos);
    EXPECT_NE(load(R"([{"name": "a"}, {"name": "a"}])", "").find("layers[1].name"),
              std::string::npos);
    EXPECT_NE(load(R"([{"name": "a"}])", "", R"(, "layer_reuse": {"budget": -1})")
                  .find("layer_reuse.budget"),
              std::string::npos);
    EXPECT_NE(load(R"([{"name": "a"}])", "", R"(, "options": {"arithmetic": "fixed"})")
                  .find("q.json: layers: need options.arithmetic float"),
              std::string::npos);
    Scene shadowed =
        parse_scene(quads_scene(R"([{"name": "a"}, {"name": "b"}])", "", "", 1.0), "q.json", ".");
    Light sun;
    sun.type = LightType::Directional;
    sun.shadow = LightShadow{};
    shadowed.lights.push_back(sun);
    EXPECT_NE(error_message([&] {
                  render(shadowed);
              }).find("layers: cannot be combined with shadows (lights[1].shadow"),
              std::string::npos);
    const std::string msg = load(R"([{"name": "a", "colour": 1}])", "");
    EXPECT_NE(msg.find("q.json"), std::string::npos) << msg;
}

}  // namespace
}  // namespace tessera

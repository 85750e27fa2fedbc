// The stencil stage (raster/stencil.h) and passes (passes.h): OpenGL's eight comparisons and
// eight operations against their definitions; overlapping rectangles counted into the stencil
// buffer per sample, with and without anti-aliasing, and hidden layers counted by depth-fail,
// each read back through passes that show the stencil values as colours, against counts made
// here from the rectangles and the sample positions; the scene keys and their refusals.
#include <algorithm>
#include <cmath>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "pixel_scene.h"
#include "raster/coverage.h"
#include "raster/stencil.h"
#include "test_util.h"

namespace tessera {
namespace {

using namespace window_scene;

TEST(Stencil, ComparisonsAreGlStencilFunc) {
    for (int ref = 0; ref < 256; ref += 17)
        for (int stored = 0; stored < 256; stored += 13)
            for (const int mask : {0xff, 0x0f, 0xf0, 0x00}) {
                const int r = ref & mask, s = stored & mask;
                const auto pass = [&](StencilFunc f) {
                    return stencil_passes(f, std::uint8_t(ref), std::uint8_t(stored),
                                          std::uint8_t(mask));
                };
                EXPECT_FALSE(pass(StencilFunc::Never));
                EXPECT_EQ(pass(StencilFunc::Less), r < s);
                EXPECT_EQ(pass(StencilFunc::LessEqual), r <= s);
                EXPECT_EQ(pass(StencilFunc::Greater), r > s);
                EXPECT_EQ(pass(StencilFunc::GreaterEqual), r >= s);
                EXPECT_EQ(pass(StencilFunc::Equal), r == s);
                EXPECT_EQ(pass(StencilFunc::NotEqual), r != s);
                EXPECT_TRUE(pass(StencilFunc::Always));
            }
}

TEST(Stencil, OperationsAreGlStencilOpUnderTheWriteMask) {
    const std::uint8_t ref = 0x5a;
    for (const int stored : {0x00, 0x01, 0x7f, 0x80, 0xfe, 0xff})
        for (const int mask : {0xff, 0x0f, 0x00}) {
            const auto op = [&](StencilOp o) {
                return int(stencil_apply(o, std::uint8_t(stored), ref, std::uint8_t(mask)));
            };
            const auto masked = [&](int v) { return (stored & ~mask) | (v & mask); };
            EXPECT_EQ(op(StencilOp::Keep), stored);
            EXPECT_EQ(op(StencilOp::Zero), masked(0));
            EXPECT_EQ(op(StencilOp::Replace), masked(ref));
            EXPECT_EQ(op(StencilOp::Incr), masked(std::min(stored + 1, 255)));
            EXPECT_EQ(op(StencilOp::IncrWrap), masked((stored + 1) % 256));
            EXPECT_EQ(op(StencilOp::Decr), masked(std::max(stored - 1, 0)));
            EXPECT_EQ(op(StencilOp::DecrWrap), masked((stored + 255) % 256));
            EXPECT_EQ(op(StencilOp::Invert), masked(255 - stored));
        }
}

constexpr int kW = 80, kH = 56;

std::vector<Rect> random_rects(int n, std::uint32_t seed, float z) {
    std::mt19937 rng(seed);
    // Edges at 0.3 and 0.7 of a pixel, never on a sample of either pattern (which sit at
    // multiples of 1/8 from the pixel centre): no coverage decided by a tie.
    std::uniform_int_distribution<int> ux(0, kW - 10), uy(0, kH - 10), size(6, 40);
    std::vector<Rect> r;
    for (int i = 0; i < n; ++i) {
        const float x0 = float(ux(rng)) + 0.3f, y0 = float(uy(rng)) + 0.7f;
        r.push_back({x0, y0, x0 + float(size(rng)) + 0.4f, y0 + float(size(rng)) - 0.4f, z});
    }
    return r;
}

// Each pixel: the mean over the pattern's samples of colour(sample position in window
// coordinates), within half a unit of the 8-bit rounding.
template <typename Colour>
void expect_image(const FrameBuffer& fb, Antialias aa, Colour&& colour, const std::string& label) {
    const SamplePattern& pattern = sample_pattern(aa);
    int bad = 0;
    for (int row = 0; row < kH; ++row)
        for (int x = 0; x < kW; ++x) {
            glm::dvec3 sum(0.0);
            for (int s = 0; s < pattern.count; ++s) {
                const float wx = float(x) + 0.5f + pattern.fx[s];
                const float wy = float(kH - row) - 0.5f - pattern.fy[s];
                sum += glm::dvec3(colour(wx, wy));
            }
            const glm::dvec3 e = sum / double(pattern.count);
            for (int k = 0; k < 3; ++k) {
                const double got = fb.rgba[(std::size_t(row) * kW + x) * 4 + k];
                if (std::abs(got - 255.0 * e[k]) > 0.5 + 1e-3 && bad++ < 5)
                    ADD_FAILURE() << label << ": pixel (" << x << ", " << row << ") channel " << k
                                  << " is " << got << ", expected " << 255.0 * e[k];
            }
        }
    EXPECT_EQ(bad, 0) << label;
}

TEST(Stencil, IncrCountsOverlappingRectanglesPerSample) {
    const std::vector<Rect> rects = random_rects(7, 3, 0.0f);
    for (const Antialias aa : {Antialias::None, Antialias::ABuffer8, Antialias::ABuffer16}) {
        Scene s = pixel_scene(kW, kH);
        s.options.antialias = aa;
        Pass count;
        count.colour_write = false;
        count.depth_write = false;
        count.depth_func = DepthFunc::Always;
        Stencil incr;
        incr.pass = StencilOp::Incr;
        count.stencil = incr;
        for (std::size_t i = 0; i < rects.size(); ++i) {
            add_rect(s, "rect" + std::to_string(i), rects[i], glm::vec3(1.0f));
            count.objects.push_back("rect" + std::to_string(i));
        }
        s.passes.push_back(count);
        std::vector<int> values;
        for (int v = 0; v <= int(rects.size()); ++v) values.push_back(v);
        add_stencil_view(s, values);
        for (const int threads : {1, 3}) {
            s.options.threads = threads;
            Renderer r;
            FrameBuffer fb;
            const Stats& st = r.render(s, fb);
            EXPECT_EQ(st.passes, s.passes.size());
            expect_image(
                fb, aa,
                [&](float x, float y) {
                    int n = 0;
                    for (const Rect& q : rects) n += q.covers(x, y);
                    return value_colour(n);
                },
                std::string(to_string(aa)) + " threads " + std::to_string(threads));
        }
    }
}

// An occluder drawn first; rectangles behind it bump the stencil only where the depth test
// fails (behind the occluder), and are not drawn in colour.
TEST(Stencil, DepthFailCountsHiddenLayers) {
    const std::vector<Rect> rects = random_rects(5, 11, -1.0f);
    const Rect occluder{20.3f, 10.7f, 61.3f, 44.7f, 2.0f};
    const glm::vec3 grey(0.5f);
    for (const Antialias aa : {Antialias::None, Antialias::ABuffer8}) {
        Scene s = pixel_scene(kW, kH);
        s.options.antialias = aa;
        add_rect(s, "occluder", occluder, grey);
        Pass first;
        first.objects = {"occluder"};
        Pass hidden;
        hidden.colour_write = false;
        Stencil st;
        st.depth_fail = StencilOp::Incr;
        st.pass = StencilOp::Invert;  // where visible: 0 -> 255, not shown
        hidden.stencil = st;
        for (std::size_t i = 0; i < rects.size(); ++i) {
            add_rect(s, "rect" + std::to_string(i), rects[i], glm::vec3(1.0f));
            hidden.objects.push_back("rect" + std::to_string(i));
        }
        s.passes = {first, hidden};
        std::vector<int> values;
        for (int v = 1; v <= int(rects.size()); ++v) values.push_back(v);
        add_stencil_view(s, values);
        Renderer r;
        FrameBuffer fb;
        r.render(s, fb);
        expect_image(
            fb, aa,
            [&](float x, float y) {
                int n = 0;
                for (const Rect& q : rects) n += q.covers(x, y);
                if (!occluder.covers(x, y)) return glm::vec3(0.0f);  // background
                return n ? value_colour(n) : grey;
            },
            std::string(to_string(aa)));
    }
}

// A later pass that clears depth draws over what an earlier pass left nearer.
TEST(Stencil, PassClearsDepth) {
    Scene s = pixel_scene(kW, kH);
    add_rect(s, "near", {10.3f, 10.3f, 50.3f, 40.3f, 3.0f}, {1, 0, 0});
    add_rect(s, "far", {30.3f, 20.3f, 70.3f, 50.3f, -3.0f}, {0, 1, 0});
    Pass a, b;
    a.objects = {"near"};
    b.objects = {"far"};
    b.clear_depth = true;
    s.passes = {a, b};
    Renderer r;
    FrameBuffer fb;
    r.render(s, fb);
    expect_image(
        fb, Antialias::None,
        [&](float x, float y) {
            if (Rect{30.3f, 20.3f, 70.3f, 50.3f, 0}.covers(x, y)) return glm::vec3(0, 1, 0);
            if (Rect{10.3f, 10.3f, 50.3f, 40.3f, 0}.covers(x, y)) return glm::vec3(1, 0, 0);
            return glm::vec3(0.0f);
        },
        "clear_depth");
}

// A stencil test that always passes and keeps changes nothing: the stencil stage's coverage and
// depths are the vector depth check's, bit for bit, with and without anti-aliasing.
TEST(Stencil, AlwaysKeepIsTheImageWithoutStencil) {
    for (const char* name : {"fig5_2_cone", "spheres", "lines_wireframe"})
        for (const Antialias aa : {Antialias::None, Antialias::ABuffer8}) {
            Scene s;
            for (GalleryScene& g : gallery(120, 90))
                if (g.name == name) s = g.scene;
            ASSERT_FALSE(s.objects.empty()) << name;
            s.options.antialias = aa;
            Renderer r;
            FrameBuffer plain, stenciled;
            r.render(s, plain);
            for (Material& m : s.materials) m.stencil = Stencil{};
            const Stats& st = r.render(s, stenciled);
            EXPECT_GT(st.samples_stencil_tested, 0u);
            EXPECT_EQ(plain.rgba, stenciled.rgba) << name << " " << to_string(aa);
            EXPECT_EQ(plain.depth, stenciled.depth) << name << " " << to_string(aa);
        }
}

TEST(Stencil, SceneKeysAreReadAndBadOnesRefused) {
    const std::string objects =
        "\"objects\": [{\"name\": \"a\", \"mesh\": {\"generator\": \"cube\"}, \"material\": "
        "{\"stencil\": {\"func\": \"notequal\", \"ref\": 3, \"read_mask\": 7, \"write_mask\": "
        "12, \"fail\": \"incr_wrap\", \"depth_fail\": \"decr\", \"pass\": \"invert\"}}}]";
    const Scene s = parse_scene(
        "{" + objects +
            ", \"passes\": [{\"objects\": [\"a\"], \"colour_write\": false, \"depth_write\": "
            "false, \"depth_func\": \"always\", \"clear_depth\": true, \"transforms\": "
            "[{\"scale\": [1, 1, -1]}], \"stencil\": {\"pass\": \"replace\", \"ref\": 1}}, {}]}",
        "s.json", ".");
    ASSERT_EQ(s.passes.size(), 2u);
    const Stencil& m = *s.materials.back().stencil;
    EXPECT_EQ(m.func, StencilFunc::NotEqual);
    EXPECT_EQ(m.ref, 3);
    EXPECT_EQ(m.read_mask, 7);
    EXPECT_EQ(m.write_mask, 12);
    EXPECT_EQ(m.fail, StencilOp::IncrWrap);
    EXPECT_EQ(m.depth_fail, StencilOp::Decr);
    EXPECT_EQ(m.pass, StencilOp::Invert);
    const Pass& p = s.passes[0];
    EXPECT_EQ(p.objects, std::vector<std::string>{"a"});
    EXPECT_FALSE(p.colour_write);
    EXPECT_FALSE(p.depth_write);
    EXPECT_EQ(p.depth_func, DepthFunc::Always);
    EXPECT_TRUE(p.clear_depth);
    EXPECT_EQ(p.transform[2][2], -1.0f);
    EXPECT_EQ(p.stencil->pass, StencilOp::Replace);
    EXPECT_TRUE(s.passes[1].objects.empty());
    EXPECT_TRUE(s.passes[1].colour_write);
    const auto refused = [&](const std::string& extra, const std::string& objs) {
        return error_message([&] { parse_scene("{" + objs + extra + "}", "s.json", "."); });
    };
    for (const auto& [extra, key] :
         {std::pair<std::string, std::string>{", \"passes\": [{\"objects\": [\"b\"]}]", "'b'"},
          {", \"passes\": [{\"depth_func\": \"sometimes\"}]", "passes[0].depth_func"},
          {", \"passes\": [{\"stencil\": {\"func\": \"lt\"}}]", "passes[0].stencil.func"},
          {", \"passes\": [{\"stencil\": {\"pass\": \"incr_clamp\"}}]", "passes[0].stencil.pass"},
          {", \"passes\": [{\"stencil\": {\"ref\": 256}}]", "passes[0].stencil.ref"},
          {", \"passes\": [{\"colour\": true}]", "colour"},
          {", \"options\": {\"organisation\": \"heresy\"}", "no stencil stage"}}) {
        const std::string e = refused(extra, objects);
        EXPECT_NE(e.find("s.json"), std::string::npos) << e;
        EXPECT_NE(e.find(key), std::string::npos) << extra << ": " << e;
    }
    const std::string glass =
        "\"objects\": [{\"name\": \"g\", \"mesh\": {\"generator\": \"cube\"}, \"material\": "
        "{\"alpha\": 0.5}}]";
    EXPECT_NE(refused(", \"passes\": [{}]", glass).find("transparent"), std::string::npos);
    EXPECT_NE(refused(", \"options\": {\"arithmetic\": \"fixed\"}", objects).find("stencil"),
              std::string::npos);
}

}  // namespace
}  // namespace tessera

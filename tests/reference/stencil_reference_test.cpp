// Differential tests of the stencil buffer (raster/stencil.h) and passes against llvmpipe's
// glStencilFunc, glStencilOp and glStencilMask through the reference renderer: for each of the
// eight comparisons and each of the eight operations (as fail, depth-fail and pass operation in
// turn), a probe drawn over a stencil buffer holding counts 0..3 and an occluder, the result
// shown as colours by passes that draw where the stencil holds a value; and the gallery's mirror
// under anti-aliasing. Unlit constant colours: the same pixels must get the same bits
// (docs/testing.md, "Stencil").
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "../pixel_scene.h"
#include "differential.h"

namespace tessera::reference {
namespace {

using namespace window_scene;

constexpr int kW = 96, kH = 72;
constexpr StencilOp kOps[] = {StencilOp::Keep,     StencilOp::Zero,     StencilOp::Replace,
                              StencilOp::Incr,     StencilOp::IncrWrap, StencilOp::Decr,
                              StencilOp::DecrWrap, StencilOp::Invert};
constexpr StencilFunc kFuncs[] = {
    StencilFunc::Never,        StencilFunc::Less,  StencilFunc::LessEqual, StencilFunc::Greater,
    StencilFunc::GreaterEqual, StencilFunc::Equal, StencilFunc::NotEqual,  StencilFunc::Always};

// Three overlapping layers counted into the stencil (0..3 per pixel), an occluder in front of
// part of the probe, then the probe with `probe` as its stencil state (colour and depth written),
// then every value the operations can leave shown as a colour.
Scene probe_scene(const Stencil& probe) {
    Scene s = pixel_scene(kW, kH);
    s.options.profile = Profile::GL;
    const Rect layers[] = {{4.3f, 6.7f, 60.3f, 50.7f, -2.0f},
                           {30.3f, 20.7f, 90.3f, 66.7f, -2.0f},
                           {20.3f, 30.7f, 70.3f, 60.7f, -2.0f}};
    Pass count;
    count.colour_write = false;
    count.depth_write = false;
    Stencil incr;
    incr.pass = StencilOp::Incr;
    count.stencil = incr;
    for (int i = 0; i < 3; ++i) {
        add_rect(s, "layer" + std::to_string(i), layers[i], glm::vec3(1.0f));
        count.objects.push_back("layer" + std::to_string(i));
    }
    add_rect(s, "occluder", {40.3f, 2.7f, 94.3f, 40.7f, 2.0f}, {0.5f, 0.5f, 0.5f});
    Pass occlude;
    occlude.objects = {"occluder"};
    add_rect(s, "probe", {10.3f, 12.7f, 84.3f, 58.7f, 0.0f}, {1.0f, 1.0f, 1.0f});
    Pass draw;
    draw.objects = {"probe"};
    draw.stencil = probe;
    s.passes = {count, occlude, draw};
    std::vector<int> values;
    for (int v = 0; v < 8; ++v) values.push_back(v);
    for (int v = 248; v < 256; ++v) values.push_back(v);
    values.push_back(0x5a);
    add_stencil_view(s, values);
    return s;
}

class StencilFuncs : public ::testing::TestWithParam<StencilFunc> {};

TEST_P(StencilFuncs, EveryOperationMatchesLlvmpipe) {
    for (std::size_t i = 0; i < std::size(kOps); ++i) {
        Stencil st;
        st.func = GetParam();
        st.ref = 2;
        st.read_mask = 0x03;
        st.write_mask = i % 2 ? 0xff : 0x5f;
        st.fail = kOps[i];
        st.depth_fail = kOps[(i + 3) % 8];
        st.pass = kOps[(i + 5) % 8];
        const std::string label =
            fmt::format("stencil/{}_{}_{}_{}_mask{:02x}", to_string(st.func), to_string(st.fail),
                        to_string(st.depth_fail), to_string(st.pass), st.write_mask);
        expect_within(probe_scene(st), label, kIdentical);
    }
}

INSTANTIATE_TEST_SUITE_P(Reference, StencilFuncs, ::testing::ValuesIn(kFuncs),
                         [](const auto& p) { return std::string(to_string(p.param)); });

// Anti-aliased: the reference draws 4x as wide and high, its stencil per pixel there being
// tessera's per sample. The rectangles' edges lie 0.3 and 0.7 of a pixel off the pixel grid
// under a parallel camera: both sides see the same samples covered, so the same stencil values.
TEST(Reference, StencilPerSampleUnderAntialiasing) {
    for (const Antialias aa : {Antialias::ABuffer8, Antialias::ABuffer16})
        for (const StencilFunc f : {StencilFunc::Less, StencilFunc::Equal, StencilFunc::NotEqual}) {
            Stencil st;
            st.func = f;
            st.ref = 2;
            st.read_mask = 0x03;
            st.fail = StencilOp::IncrWrap;
            st.depth_fail = StencilOp::Invert;
            st.pass = StencilOp::DecrWrap;
            Scene s = probe_scene(st);
            s.options.antialias = aa;
            expect_within(s, fmt::format("stencil/{}_{}", to_string(f), to_string(aa)),
                          kNoOutliers);
        }
}

}  // namespace
}  // namespace tessera::reference

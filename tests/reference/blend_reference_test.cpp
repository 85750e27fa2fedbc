// Differential tests of transparency and anti-aliasing: the reference's exact per-pixel layers
// and its supersampling at tessera's sample positions (reference.cpp, resolve.cpp). Thresholds
// in docs/testing.md.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <glm/gtc/matrix_transform.hpp>
#include <iostream>
#include <string>

#include "differential.h"
#include "resolve.h"

namespace tessera::reference {
namespace {

// ---- transparency ------------------------------------------------------------------------------

// A see-through ball drawn with both faces, an opaque ring through it, a tinted quad cutting into
// it, a checkered film in front, given in no depth order: the reference composites each pixel's
// layers by depth (intersections included), as tessera's A-buffer does.
TEST(Reference, TransparentSurfacesThroughEachOtherInAnyOrder) {
    expect_within(load("transparent"), "transparent", kLit);
}

// The comparison has teeth: GL blending in submission order (what an application without
// sorting gets) is wrong where surfaces overlap out of order, and fails the same threshold.
TEST(Reference, BlendingInSubmissionOrderIsToldApart) {
    ReferenceOptions submission;
    submission.transparency = Transparency::Submission;
    for (const char* name : {"fig5_4_transparent_front_to_back", "fig5_4_transparent_shuffled"}) {
        const Comparison c = render_and_compare(gallery_scene(name),
                                                fmt::format("{} blended in submission order", name),
                                                nullptr, submission);
        EXPECT_TRUE(c.psnr < kLit.min_psnr || c.over_fraction() > kLit.max_over) << name;
    }
    const Comparison c = render_and_compare(
        load("transparent"), "transparent blended in submission order", nullptr, submission);
    EXPECT_TRUE(c.psnr < kLit.min_psnr || c.over_fraction() > kLit.max_over);
}

// Tayra's immediate-mode organisation blends transparent primitives as they arrive, after the
// opaque ones, without writing depth: what llvmpipe does with GL's blending in submission order.
// The same threshold as tessera's own against the layers; GL blends in 8-bit unorm, Tayra in
// float, one rounding at the end (docs/testing.md).
TEST(Reference, TayraBlendsInSubmissionOrderAsOpenGl) {
    ReferenceOptions submission;
    submission.transparency = Transparency::Submission;
    for (const char* name : {"fig5_4_transparent_front_to_back", "fig5_4_transparent_shuffled"}) {
        Scene s = gallery_scene(name);
        s.options.organisation = Organisation::Tayra;
        expect_within(s, fmt::format("{} under tayra", name), kLit, submission);
    }
}

// The oracle itself: the reference's layers give the same bits whatever order the panes come in,
// and GL's own blending agrees with them when the panes are given back to front.
TEST(Reference, ReferenceLayersDoNotDependOnOrder) {
    const FrameBuffer a = render_reference(gallery_scene("fig5_4_transparent_back_to_front"));
    const FrameBuffer b = render_reference(gallery_scene("fig5_4_transparent_front_to_back"));
    const FrameBuffer c = render_reference(gallery_scene("fig5_4_transparent_shuffled"));
    EXPECT_EQ(a.rgba, b.rgba);
    EXPECT_EQ(a.rgba, c.rgba);
    ReferenceOptions submission;
    submission.transparency = Transparency::Submission;
    const FrameBuffer blended =
        render_reference(gallery_scene("fig5_4_transparent_back_to_front"), submission);
    const Comparison d = compare(a, blended);
    EXPECT_GE(d.psnr, kLit.min_psnr);
    EXPECT_LE(d.over_fraction(), kLit.max_over);
}

// The compositing arithmetic on hand-made layers: two layers over an opaque pixel, given in
// either order, against the over operator written out.
TEST(ReferenceResolve, CompositesLayersNearestFirst) {
    const std::uint8_t base[4] = {200, 100, 0, 255};
    const Layer near{0, 0.25f, {255, 0, 0, 128}}, far{0, 0.5f, {0, 0, 255, 64}};
    for (bool reversed : {false, true}) {
        std::vector<Layer> layers =
            reversed ? std::vector<Layer>{far, near} : std::vector<Layer>{near, far};
        std::vector<std::uint8_t> pixel(base, base + 4);
        composite_layers(layers, pixel);
        const double an = 128 / 255.0, af = 64 / 255.0;
        for (int k = 0; k < 3; ++k) {
            const double expected =
                an * near.rgba[k] + (1 - an) * af * far.rgba[k] + (1 - an) * (1 - af) * base[k];
            EXPECT_NEAR(pixel[k], expected, 0.5 + 1e-9) << k;
        }
        EXPECT_EQ(pixel[3], 255);
    }
}

// The downsample averages the 16 samples of each block, or the 8 of its checkerboard whose
// (column + row from the top) is even; GL's rows count from the bottom.
TEST(ReferenceResolve, DownsampleAveragesTesserasSamples) {
    constexpr int f = 4;
    std::vector<std::uint8_t> src(f * f * 4, 0);
    for (int j = 0; j < f; ++j)      // row from the top
        for (int i = 0; i < f; ++i)  // column
            src[((f - 1 - j) * f + i) * 4] = (i + j) % 2 == 0 ? 200 : 40;
    EXPECT_EQ(downsample(src, 1, 1, f, Antialias::ABuffer16)[0], 120);
    EXPECT_EQ(downsample(src, 1, 1, f, Antialias::ABuffer8)[0], 200);
}

// ---- anti-aliasing -----------------------------------------------------------------------------

// The reference draws an anti-aliased scene 4 times as wide and high and averages each 4x4 block
// over tessera's samples: the block's pixel centres are tessera's sample positions, GL's fill
// rule decides the ties at them, so coverage can be compared exactly.
Scene antialiased(Scene s, Antialias a) {
    s.options.antialias = a;
    return s;
}

// Triangles of every slope and size, overlapping at distinct constant depths, with their vertices
// on the 1/256-pixel grid under a parallel camera whose window is the viewport (one unit, one
// pixel). Both sides then snap every vertex to itself (tessera to 1/256 of a pixel, llvmpipe to
// 1/256 of a supersampled pixel, a finer grid holding the same points), edges pass exactly
// through sample positions where the fill rule decides, and coverage must agree to the sample.
Scene snapped_triangles(int count) {
    Scene s = load("edges");
    s.objects.clear();
    Mesh m;
    std::uint32_t state = 12345;
    const auto next = [&state](int n) {
        state = state * 1664525u + 1013904223u;
        return static_cast<int>((state >> 8) % static_cast<std::uint32_t>(n));
    };
    for (int i = 0; i < count; ++i) {
        const int size = 5 + next(56);  // pixels
        const int cx = 8 + next(240), cy = 8 + next(176);
        const float z = -4.0f + 8.0f * (float(next(count * 4)) + 0.5f) / float(count * 4);
        for (int k = 0; k < 3; ++k) {
            const int x = std::clamp(cx * 256 + next(2 * size * 256) - size * 256, 0, 256 * 256);
            const int y = std::clamp(cy * 256 + next(2 * size * 256) - size * 256, 0, 192 * 256);
            m.positions.push_back({float(x) / 256.0f, float(y) / 256.0f, z});
        }
        const auto v = static_cast<std::uint32_t>(3 * i);
        m.triangles.push_back({{v, v + 1, v + 2}});
    }
    s.objects.push_back(
        {"snapped triangles", std::make_shared<const Mesh>(std::move(m)), glm::mat4(1.0f), 0});
    return s;
}

// Teeth: each anti-aliasing threshold must reject tessera's image under the other sample count
// (8 samples against the 16-sample reference, and the other way round), so that a renderer that
// sampled wrongly could not pass it (docs/testing.md, "Thresholds and their teeth"). Compared
// with the reference image the test itself rendered.
void expect_rejected(const Scene& base, Antialias reference_aa, const FrameBuffer& reference,
                     Threshold t, const std::string& label) {
    Scene ours = antialiased(
        base, reference_aa == Antialias::ABuffer16 ? Antialias::ABuffer8 : Antialias::ABuffer16);
    ours.options.threads = 1;
    Renderer r;
    FrameBuffer fb;
    r.render(ours, fb);
    const Comparison c = compare(fb, reference);
    std::cout << fmt::format("[teeth] {}: PSNR {:.2f} dB, {} of {} pixels over 2/255\n", label,
                             c.psnr, c.over, c.pixels);
    EXPECT_FALSE(c.psnr >= t.min_psnr && c.over_fraction() <= t.max_over)
        << label << ": the wrong sample count passes (" << c.psnr << " dB, " << c.over << " over)";
}

struct CoverageCase {
    const char* scene;  // a gallery scene, "edges", or "snapped"
    Antialias antialias;
    Threshold threshold;
};
class AntialiasedCoverage : public ::testing::TestWithParam<CoverageCase> {};

TEST_P(AntialiasedCoverage, MatchesSupersampledLlvmpipe) {
    const CoverageCase& p = GetParam();
    const std::string name = p.scene;
    const Scene base = name == "edges"     ? load(name)
                       : name == "snapped" ? snapped_triangles(400)
                                           : gallery_scene(name);
    const std::string label = fmt::format("coverage/{} {}", name, to_string(p.antialias));
    FrameBuffer reference;
    expect_within(antialiased(constant_colours(base), p.antialias), label, p.threshold, {},
                  &reference);
    expect_rejected(constant_colours(base), p.antialias, reference, p.threshold, label);
}

// Perspective scenes: their vertices land off the 1/256 grid, and llvmpipe snaps them to a grid
// 4 times finer than tessera's, so an edge can sit up to 1/512 pixel apart on the two sides and a
// sample that close to it flips (docs/testing.md). Measured, then set a little above.
const CoverageCase kCoverageCases[] = {
    {"edges", Antialias::ABuffer16, kNoOutliers},
    {"edges", Antialias::ABuffer8, kNoOutliers},
    {"snapped", Antialias::ABuffer16, kNoOutliers},
    {"snapped", Antialias::ABuffer8, kNoOutliers},
    {"fig5_2_cone", Antialias::ABuffer16, {58.0, 0.001}},
    {"fig5_2_cone", Antialias::ABuffer8, {55.0, 0.0005}},
    {"fig5_4_ring_cube", Antialias::ABuffer16, {58.0, 0.001}},
    {"spheres", Antialias::ABuffer16, {45.0, 0.03}},
    {"spheres", Antialias::ABuffer8, {42.0, 0.018}},
};
INSTANTIATE_TEST_SUITE_P(Reference, AntialiasedCoverage, ::testing::ValuesIn(kCoverageCases),
                         [](const auto& p) {
                             return fmt::format("{}_{}", p.param.scene,
                                                to_string(p.param.antialias));
                         });

// Lit and textured, anti-aliased: tessera shades a primitive once a pixel (lazily, at the pixel
// centre) where the supersampled reference shades each of its 16 samples, and filters a texture
// once at level lambda where the reference averages 16 probes two levels finer. The thresholds
// are set from those differences (docs/testing.md, "Anti-aliasing").
struct LitCase {
    const char* scene;
    Antialias antialias;
    Threshold threshold;
};
class AntialiasedLit : public ::testing::TestWithParam<LitCase> {};

TEST_P(AntialiasedLit, MatchesSupersampledLlvmpipe) {
    const LitCase& p = GetParam();
    const std::string name = p.scene;
    const Scene base = name == "transparent" || name == "lights" ? load(name) : gallery_scene(name);
    const std::string label = fmt::format("antialiased/{} {}", name, to_string(p.antialias));
    FrameBuffer reference;
    expect_within(antialiased(base, p.antialias), label, p.threshold, {}, &reference);
    expect_rejected(base, p.antialias, reference, p.threshold, label);
}

// Each threshold lies midway, in dB and in pixels over, between tessera's 16-sample image
// (differing only by the shading point, item 14) and its 8-sample image (which adds the coverage
// error of up to 1/8 of the contrast in every edge pixel): both sit half the gap from it
// (docs/testing.md, "Thresholds and their teeth", gives the two measurements of each).
const LitCase kLitCases[] = {
    {"fig5_2_cone", Antialias::ABuffer16, {62.5, 0.0007}},  // 65.49 / 14 vs 59.78 / 55
    {"lights", Antialias::ABuffer16, {50.5, 0.0187}},       // 52.37 / 801 vs 48.85 / 1,044
    {"spheres", Antialias::ABuffer16, {43.3, 0.113}},       // 44.44 / 5,205 vs 42.21 / 5,941
    {"transparent", Antialias::ABuffer16, {53.7, 0.013}},   // 56.00 / 429 vs 51.48 / 864
    {"fig5_4_transparent_shuffled", Antialias::ABuffer16, {54.5, 0.0085}},  // 258 vs 582
    {"fig5_4_ring_cube", Antialias::ABuffer16, {52.9, 0.0165}},  // 54.84 / 677 vs 51.04 / 954
    // The gallery's default: 8 samples, lit and textured; the wrong setting is 16.
    {"fig5_4_ring_cube", Antialias::ABuffer8, {53.0, 0.0154}},  // 54.88 / 621 vs 51.15 / 894
};
INSTANTIATE_TEST_SUITE_P(Reference, AntialiasedLit, ::testing::ValuesIn(kLitCases),
                         [](const auto& p) {
                             return fmt::format("{}_{}", p.param.scene,
                                                to_string(p.param.antialias));
                         });

}  // namespace
}  // namespace tessera::reference

// The compositor in the instrumented model (docs/architecture-model.md): its counts against
// values worked out here (the covered area at the identity, the footprint formula's taps, a
// quarter-texel shift's reads by hand), the renderer's layers rendered and re-used, and the
// report's figures and section.
#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "compositor/compositor.h"
#include "layer_test_scenes.h"
#include "tessera/tessera.h"
#include "test_util.h"

namespace tessera {
namespace {

using namespace layer_test;  // the scene builders both test files use

CompositorCounters composite_counted(const std::vector<LayerImage>& layers, int w, int h) {
    std::vector<std::uint8_t> out(static_cast<std::size_t>(w) * h * 4);
    tbb::task_arena arena(2);
    return arena.execute(
        [&] { return composite_layers(layers, glm::vec3(0.0f), w, h, 32, out.data()); });
}

// At the identity every tap lies on a texel centre: one texel read a tap, one tap a pixel; an
// opaque layer is composited at every pixel, a layer holding one opaque rectangle at the
// rectangle's pixels exactly.
TEST(CompositorCounts, AtTheIdentityPixelsCompositedAreTheCoveredArea) {
    const int w = 96, h = 64, rx = 5, ry = 7, rw = 37, rh = 23;
    const Image back = make_image(w, h, [](int, int) { return std::array{10, 20, 30, 255}; });
    const Image rect = make_image(w, h, [&](int x, int y) {
        const bool in = x >= rx && x < rx + rw && y >= ry && y < ry + rh;
        return in ? std::array{200, 100, 50, 255} : std::array{0, 0, 0, 0};
    });
    const CompositorCounters c = composite_counted({back.layer(), rect.layer()}, w, h);
    ASSERT_EQ(c.layers.size(), 2u);
    EXPECT_EQ(c.pixels, std::uint64_t(w * h));
    EXPECT_EQ(c.layers[0].samples, std::uint64_t(w * h));
    EXPECT_EQ(c.layers[0].covered, std::uint64_t(w * h));
    EXPECT_EQ(c.layers[1].covered, std::uint64_t(rw * rh));
    // The rectangle's layer is skipped only where it has nothing: sampled at least at its area.
    EXPECT_GE(c.layers[1].samples, std::uint64_t(rw * rh));
    EXPECT_LE(c.layers[1].samples, std::uint64_t(w * h));
    for (const LayerCounters& l : c.layers) {
        EXPECT_EQ(l.taps, l.samples);
        EXPECT_EQ(l.texels_read, l.samples);
        EXPECT_EQ(l.depth_reads, 0u);
        EXPECT_EQ(l.footprint_texels, 34u * 34u);  // (32 + 2)^2: docs/layers.md
    }
    EXPECT_EQ(c.covered, std::uint64_t(w * h + rw * rh));
    EXPECT_EQ(c.taps, c.layers[0].taps + c.layers[1].taps);
    EXPECT_EQ(c.texels_scanned, std::uint64_t(2 * w * h));
}

// A layer shrunk by s (both axes, and x only) onto the whole frame: ceil(1/s - 0.25) taps along
// each shrunk axis at every pixel (docs/layers.md's footprint rule, evaluated here). At s = 1/4
// the taps lie on texel centres (4x + i + 1/2): one read each.
TEST(CompositorCounts, MinifiedTapsAreTheFootprintFormula) {
    const int w = 40, h = 30;
    struct Case {
        double sx, sy;
    };
    for (const Case k : {Case{0.25, 0.25}, Case{0.25, 1.0}, Case{0.4, 0.4}, Case{0.125, 0.5}}) {
        const int lw = static_cast<int>(std::lround(w / k.sx));
        const int lh = static_cast<int>(std::lround(h / k.sy));
        const Image im = make_image(lw, lh, [](int, int) { return std::array{9, 99, 199, 255}; });
        const CompositorCounters c =
            composite_counted({im.layer(affine(k.sx, 0, 0, 0, k.sy, 0))}, w, h);
        const auto per_axis = [](double s) {
            return std::clamp(static_cast<std::uint64_t>(std::ceil(1.0 / s - 0.25)),
                              std::uint64_t{1}, std::uint64_t{8});
        };
        const std::uint64_t expected = std::uint64_t(w * h) * per_axis(k.sx) * per_axis(k.sy);
        EXPECT_EQ(c.taps, expected) << k.sx << " " << k.sy;
        EXPECT_EQ(c.layers[0].samples, std::uint64_t(w * h));
        if (k.sx == 0.25 && k.sy == 0.25) EXPECT_EQ(c.texels_read, c.taps);
        EXPECT_LE(c.texels_read, 4 * c.taps);
        // The chunk's footprint: (32 / s + 2) texels a side.
        EXPECT_EQ(c.layers[0].footprint_texels, std::uint64_t(std::ceil(32 / k.sx) + 2) *
                                                    std::uint64_t(std::ceil(32 / k.sy) + 2));
    }
}

// A quarter-texel shift: pixel x samples between texels x - 1 and x, both inside but at the
// image's first row and column, where one of them is outside: (2W - 1)(2H - 1) texels read in
// all, counted by hand per row and column.
TEST(CompositorCounts, ASubTexelShiftReadsTheTexelsInsideTheImage) {
    const int w = 50, h = 34;
    const Image im = make_image(w, h, [](int x, int y) { return std::array{x, y, 7, 255}; });
    const CompositorCounters c =
        composite_counted({im.layer(affine(1, 0, 0.25, 0, 1, 0.25))}, w, h);
    EXPECT_EQ(c.taps, std::uint64_t(w * h));
    EXPECT_EQ(c.texels_read, std::uint64_t(2 * w - 1) * std::uint64_t(2 * h - 1));
}

// Through the renderer: two frames with reuse of the two-quad scene (no anti-aliasing). The
// front quad is pixels 8..32 by 8..40 (24 x 32), the back one fills the 64 x 48 frame: their
// layers shade and composite exactly those areas; the second, unchanged frame re-uses both.
TEST(CompositorCounts, TheRendererReportsLayersRenderedReusedAndTheirPixels) {
    Scene s = parse_scene(
        quads_scene(R"([{"name": "far", "priority": 0}, {"name": "near", "priority": 1}])",
                    R"("layer": "far",)", R"("layer": "near",)", 1.0,
                    R"(, "layer_reuse": {"threshold": 0.5})"),
        "q.json", ".");
    s.options.antialias = Antialias::None;
    s.options.counters = true;
    Renderer r;
    FrameBuffer fb;
    const Stats first = r.render(s, fb);
    const std::uint64_t frame = 64 * 48, quad = 24 * 32;
    EXPECT_EQ(first.layers_rendered, 2u);
    EXPECT_EQ(first.layers_reused, 0u);
    ASSERT_EQ(first.layer_figures.size(), 2u);
    const LayerFigures &far = first.layer_figures[0], &near = first.layer_figures[1];
    EXPECT_EQ(far.name, "far");
    EXPECT_TRUE(far.rendered && near.rendered);
    EXPECT_EQ(far.pixels_shaded, frame);
    EXPECT_EQ(near.pixels_shaded, quad);
    EXPECT_EQ(first.pixels_shaded, frame + quad);
    EXPECT_EQ(far.covered, frame);
    EXPECT_EQ(near.covered, quad);
    EXPECT_EQ(first.compositor_layer_pixels, frame + quad);
    EXPECT_EQ(first.compositor_pixels, frame);
    EXPECT_EQ(far.image_bytes, frame * 8);  // RGBA8 and a float depth
    EXPECT_EQ(first.layer_image_bytes, 2 * frame * 8);
    // The traffic and memory rows of the model carry the same figures.
    std::uint64_t written = 0, held = 0;
    for (const TrafficFigure& t : traffic_per_frame(first, first.options))
        if (t.stage == "compositor, frame") written = t.written;
    for (const MemoryFigure& m : memory_per_unit(first, first.options))
        if (m.unit == "layer images (frame)") held = m.bytes;
    EXPECT_EQ(written, 4 * frame);
    EXPECT_EQ(held, 2 * frame * 8);

    const Stats second = r.render(s, fb);
    EXPECT_EQ(second.layers_rendered, 0u);
    EXPECT_EQ(second.layers_reused, 2u);
    ASSERT_EQ(second.layer_figures.size(), 2u);
    EXPECT_FALSE(second.layer_figures[0].rendered || second.layer_figures[1].rendered);
    EXPECT_EQ(second.layer_figures[1].pixels_shaded, 0u);
    EXPECT_EQ(second.layer_figures[1].covered, quad);  // composited all the same
    EXPECT_EQ(second.pixels_shaded, 0u);
}

// `tessera report` of a layered scene: the compositor's figures in report.json (its operation
// row, its memory and traffic rows, one entry a layer) and its section on the page, with every
// layer rendered (none re-used from the warm frame) and the frame's pixels written once.
TEST(CompositorCounts, TheReportHasTheCompositorsFiguresAndSection) {
    const std::string dir = make_temp_dir();
    const std::string scene = write_file(
        dir, "q.json",
        quads_scene(R"([{"name": "far", "priority": 0}, {"name": "near", "priority": 1}])",
                    R"("layer": "far",)", R"("layer": "near",)", 1.0,
                    R"(, "layer_reuse": {"threshold": 0.5})"));
    ASSERT_EQ(std::system((std::string(TESSERA_CLI) + " report " + scene + " -o " + dir +
                           "/r --no-sweep --antialias none >/dev/null")
                              .c_str()),
              0);
    std::ifstream f(dir + "/r/report.json");
    const nlohmann::json j = nlohmann::json::parse(f);
    const nlohmann::json& st = j["frame"]["stats"];
    EXPECT_EQ(st["layers_rendered"], 2);
    EXPECT_EQ(st["layers_reused"], 0);
    EXPECT_EQ(st["compositor_pixels"], 64 * 48);
    ASSERT_EQ(st["layer_figures"].size(), 2u);
    EXPECT_EQ(st["layer_figures"][1]["covered"], 24 * 32);
    EXPECT_EQ(j["frame"]["operations"].back()["stage"], "compositor");
    EXPECT_GT(j["frame"]["operations"].back()["ours"]["total"].get<double>(), 0);
    int rows = 0;
    for (const auto& m : j["frame"]["memory_per_unit"])
        rows += m["unit"] == "layer images (frame)" && m["bytes"] == 2 * 64 * 48 * 8;
    for (const auto& t : j["frame"]["traffic_per_frame"])
        rows += t["stage"] == "compositor, frame" && t["written"] == 4 * 64 * 48;
    EXPECT_EQ(rows, 2);
    std::ifstream page(dir + "/r/index.html");
    const std::string html(std::istreambuf_iterator<char>(page), {});
    EXPECT_NE(html.find("Compositor (image layers)"), std::string::npos);
}

}  // namespace
}  // namespace tessera

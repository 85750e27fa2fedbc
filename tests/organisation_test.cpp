// The raster organisations of the thesis's three machines (docs/three-machines.md): the same
// image bits as tessera's chunks for what each supports, at two thread counts, and the work each
// does checked against counts derived here from the scene's geometry.
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "tessera/tessera.h"
#include "test_util.h"

namespace tessera {
namespace {

constexpr Organisation kOthers[] = {Organisation::Heresy, Organisation::Talisman,
                                    Organisation::Tayra};

FrameBuffer render(Scene s, Organisation o, int threads, Stats* stats = nullptr) {
    s.options.organisation = o;
    s.options.threads = threads;
    Renderer r;
    FrameBuffer fb;
    const Stats& st = r.render(s, fb);
    if (stats) *stats = st;
    return fb;
}

// Tessera's and Talisman's fragments blend in depth order, whatever the order of arrival;
// Tayra blends in submission order (TayraBlendsTransparencyInSubmissionOrder); Heresy refuses.
bool blends_in_depth_order(Organisation o) {
    return o == Organisation::Tessera || o == Organisation::Talisman;
}

// Every gallery scene without anti-aliasing (opaque, textured, lit per pixel, lines; the
// transparent ones where the organisation blends), and with it for Talisman.
TEST(Organisation, SameImageAsTesseraOnTheGallery) {
    for (const Antialias aa : {Antialias::None, Antialias::ABuffer8}) {
        for (GalleryScene& g : gallery(83, 61)) {  // odd sizes: partial chunks and bands
            g.scene.options.antialias = aa;
            g.scene.options.chunk_size = 16;
            Stats ref_stats;
            const FrameBuffer ref = render(g.scene, Organisation::Tessera, 1, &ref_stats);
            const bool transparent = ref_stats.fragments_made + ref_stats.fragments_discarded_early;
            for (const Organisation o : kOthers) {
                if (aa != Antialias::None && o != Organisation::Talisman) continue;
                for (const int threads : {1, 2}) {
                    SCOPED_TRACE(g.name + " " + std::string(to_string(o)) + " threads " +
                                 std::to_string(threads) + " " + std::string(to_string(aa)));
                    if (!g.scene.passes.empty()) {
                        const std::string e = error_message([&] { render(g.scene, o, threads); });
                        EXPECT_NE(e.find("has no stencil stage"), std::string::npos) << e;
                        continue;
                    }
                    if (!g.scene.layers.empty()) {  // the compositor is tessera's alone
                        const std::string e = error_message([&] { render(g.scene, o, threads); });
                        EXPECT_NE(e.find("need organisation tessera"), std::string::npos) << e;
                        continue;
                    }
                    if (transparent && o == Organisation::Heresy) {
                        const std::string e = error_message([&] { render(g.scene, o, threads); });
                        EXPECT_NE(e.find("draws no transparent primitive"), std::string::npos);
                        continue;
                    }
                    if (transparent && !blends_in_depth_order(o)) continue;
                    const FrameBuffer fb = render(g.scene, o, threads);
                    ASSERT_EQ(fb.rgba, ref.rgba);
                    ASSERT_EQ(fb.depth, ref.depth);
                }
            }
        }
    }
}

// A bench scene (textured, trilinear) at a small size, band and chunk sizes other than 16.
// Tayra draws transparent primitives after the opaque ones, each blended over the colour buffer
// as it arrives, without writing depth. Given back to front that is the exact composite: tessera's
// image, to within one rounding of the 8-bit result (the two evaluate the same over operators in
// float, front to back and back to front: a few ulps apart). Given front to back it is wrong where
// panes overlap, and the same whatever the thread count.
TEST(Organisation, TayraBlendsTransparencyInSubmissionOrder) {
    const auto scene = [](const std::string& name) {
        for (GalleryScene& g : gallery(83, 61)) {
            if (g.name != name) continue;
            g.scene.options.antialias = Antialias::None;  // Tayra's single pass has none
            return g.scene;
        }
        ADD_FAILURE() << name;
        return Scene{};
    };
    const Scene back_to_front = scene("fig5_4_transparent_back_to_front");
    Stats st, ours_st;
    const FrameBuffer ours = render(back_to_front, Organisation::Tessera, 1, &ours_st);
    const FrameBuffer tayra = render(back_to_front, Organisation::Tayra, 2, &st);
    ASSERT_EQ(tayra.rgba.size(), ours.rgba.size());
    int worst = 0;
    for (std::size_t i = 0; i < ours.rgba.size(); ++i)
        worst = std::max(worst, std::abs(int(ours.rgba[i]) - int(tayra.rgba[i])));
    EXPECT_LE(worst, 1);
    EXPECT_EQ(tayra.depth, ours.depth);  // the opaque surface's: transparent passes write none
    // Each transparent pass reads and writes one colour and no depth: as many passes as
    // tessera makes fragments (the same depth test against the same opaque depths).
    EXPECT_GT(ours_st.fragments_made, 1000u);
    EXPECT_EQ(st.organisation.colour_bytes_read, 4 * ours_st.fragments_made);
    EXPECT_EQ(st.organisation.depth_bytes_written,
              4 * (83 * 61 + st.pixels_depth_passed - ours_st.fragments_made));

    const Scene front_to_back = scene("fig5_4_transparent_front_to_back");
    const FrameBuffer exact = render(front_to_back, Organisation::Tessera, 1);
    const FrameBuffer wrong = render(front_to_back, Organisation::Tayra, 1);
    int differing = 0;
    for (std::size_t i = 0; i < exact.rgba.size(); ++i)
        differing += std::abs(int(exact.rgba[i]) - int(wrong.rgba[i])) > 8;
    EXPECT_GT(differing, 100);
    EXPECT_EQ(render(front_to_back, Organisation::Tayra, 2).rgba, wrong.rgba);
}

TEST(Organisation, SameImageOnTheTexturedBenchScene) {
    LoadOptions lo;
    Scene s = load_scene(source_path("bench/textured.json"), lo);
    s.width = 150;
    s.height = 97;
    for (const int chunk : {8, 64}) {
        s.options.chunk_size = chunk;
        const FrameBuffer ref = render(s, Organisation::Tessera, 2);
        for (const Organisation o : kOthers) {
            const FrameBuffer fb = render(s, o, 2);
            EXPECT_EQ(fb.rgba, ref.rgba) << to_string(o) << " chunk " << chunk;
            EXPECT_EQ(fb.depth, ref.depth) << to_string(o) << " chunk " << chunk;
        }
    }
}

// Rectangles with their corners at whole pixels, facing the camera at depth z (world units
// towards it), so that a pixel is covered exactly when its centre is inside and every covered
// pixel of one rectangle has the same depth order against another's.
constexpr int kW = 64, kH = 48;
struct PixelRect {
    int x0, y0, x1, y1;  // corners, pixels; covers centres x0..x1-1, y0..y1-1
    float z;
};

Mesh rect_mesh(const PixelRect& r) {
    // Seen from z = 10 with a 60-degree vertical field of view: at depth z one world unit is
    // (kH / 2) / ((10 - z) tan 30deg) pixels.
    const float s = kH / 2.0f / ((10.0f - r.z) * std::tan(glm::radians(30.0f)));
    const auto at = [&](int x, int y) {
        return glm::vec3((float(x) - kW / 2.0f) / s, (kH / 2.0f - float(y)) / s, r.z);
    };
    Mesh m;
    m.positions = {at(r.x0, r.y0), at(r.x1, r.y0), at(r.x1, r.y1), at(r.x0, r.y1)};
    m.triangles = {{{0, 3, 2}}, {{0, 2, 1}}};
    return m;
}

Scene rect_scene(const std::vector<PixelRect>& rects, int chunk) {
    Scene s;
    s.width = kW;
    s.height = kH;
    s.camera = look_at({0, 0, 10}, {0, 0, 0}, {0, 1, 0}, 60.0f, float(kW) / kH, 1.0f, 100.0f);
    Light amb;
    amb.type = LightType::Ambient;
    amb.colour = {1, 1, 1};
    s.lights = {amb};
    s.options.chunk_size = chunk;
    for (const PixelRect& r : rects)
        s.objects.push_back({"r", std::make_shared<const Mesh>(rect_mesh(r)), glm::mat4(1.0f), 0});
    return s;
}

// Known overdraw: a far rectangle, a nearer one over it, a farther one under both, the nearest
// last. Counted here by a z-buffer of the rectangles' own depths: pixels that pass the depth test
// when their rectangle arrives (what shading as generated shades) and pixels visible at the end
// (what lazy shading shades).
TEST(Organisation, ShadingAsGeneratedShadesEveryPassOnArrival) {
    const std::vector<PixelRect> rects = {{8, 8, 40, 40, 0.0f},
                                          {16, 16, 48, 44, 1.0f},
                                          {24, 4, 60, 30, -1.0f},
                                          {4, 20, 30, 46, 2.0f}};
    std::uint64_t covered = 0, passed = 0, visible = 0;
    for (int y = 0; y < kH; ++y) {
        for (int x = 0; x < kW; ++x) {
            bool any = false;
            float nearest = -1e9f;
            for (const PixelRect& r : rects) {
                if (x < r.x0 || x >= r.x1 || y < r.y0 || y >= r.y1) continue;
                ++covered;
                any = true;
                if (r.z > nearest) {
                    nearest = r.z;
                    ++passed;
                }
            }
            visible += any;
        }
    }
    ASSERT_GT(passed, visible);  // the scene has overdraw that lazy shading saves
    for (const Organisation o : {Organisation::Tessera, Organisation::Heresy,
                                 Organisation::Talisman, Organisation::Tayra}) {
        Stats st;
        render(rect_scene(rects, 16), o, 2, &st);
        const bool lazy = o == Organisation::Tessera || o == Organisation::Heresy;
        EXPECT_EQ(st.pixels_rasterized, covered) << to_string(o);
        EXPECT_EQ(st.pixels_depth_passed, passed) << to_string(o);
        EXPECT_EQ(st.pixels_shaded, lazy ? visible : passed) << to_string(o);
    }
}

// Primitives read more than once: Heresy reads a primitive once per band its rows span (the
// active list), Talisman once per chunk it overlaps (the bins), Tayra once. Counted here from the
// rectangles' pixel rows and columns.
TEST(Organisation, VisitsAndUnitBuffers) {
    const std::vector<PixelRect> rects = {
        {3, 5, 37, 19, 0.0f}, {20, 17, 63, 47, 1.0f}, {0, 0, 64, 48, -1.0f}};
    const int b = 8;
    std::uint64_t band_visits = 0, chunk_visits = 0;
    for (const PixelRect& r : rects) {
        // Both triangles of a rectangle span all its rows and, one way or the other, every chunk
        // its box spans except where a triangle misses a chunk corner; a rectangle's triangles
        // each reach every band of its rows.
        band_visits += 2 * static_cast<std::uint64_t>((r.y1 - 1) / b - r.y0 / b + 1);
        for (int cy = r.y0 / b; cy <= (r.y1 - 1) / b; ++cy)
            for (int cx = r.x0 / b; cx <= (r.x1 - 1) / b; ++cx) chunk_visits += 1;
    }
    Stats heresy, talisman, tayra;
    const Scene s = rect_scene(rects, b);
    render(s, Organisation::Heresy, 1, &heresy);
    render(s, Organisation::Talisman, 1, &talisman);
    render(s, Organisation::Tayra, 1, &tayra);
    EXPECT_EQ(heresy.organisation.visits, band_visits);
    EXPECT_EQ(heresy.organisation.bucket_entries, 6u);
    EXPECT_EQ(heresy.organisation.units, static_cast<std::uint64_t>(kH / b));
    EXPECT_EQ(tayra.organisation.visits, 6u);
    EXPECT_EQ(tayra.organisation.units, 1u);
    // Tayra's work by scan line: both triangles of each rectangle covering the row.
    ASSERT_EQ(tayra.organisation.unit_work.size(), std::size_t{kH});
    std::uint64_t tested = 0, shaded = 0;
    for (int y = 0; y < kH; ++y) {
        std::uint64_t reaching = 0;
        for (const PixelRect& r : rects) reaching += 2 * (y >= r.y0 && y < r.y1);
        EXPECT_EQ(tayra.organisation.unit_work[std::size_t(y)].visits, reaching) << y;
        tested += tayra.organisation.unit_work[std::size_t(y)].rasterized;
        shaded += tayra.organisation.unit_work[std::size_t(y)].shaded;
    }
    EXPECT_EQ(tested, tayra.pixels_rasterized);
    EXPECT_EQ(shaded, tayra.pixels_shaded);
    // Each chunk of a rectangle's box holds one or both of its triangles.
    EXPECT_GE(talisman.organisation.visits, chunk_visits);
    EXPECT_LE(talisman.organisation.visits, 2 * chunk_visits);
    EXPECT_EQ(talisman.organisation.visits, talisman.bin_entries);
    // One unit's depth (4 bytes), ID (4) and colour (16, RGBA floats): a band the screen wide,
    // a chunk, the frame.
    const std::uint64_t per_pixel = 4 + 4 + 16;
    EXPECT_EQ(heresy.organisation.unit_buffer_bytes, std::uint64_t{kW} * b * per_pixel);
    EXPECT_EQ(talisman.organisation.unit_buffer_bytes, std::uint64_t{b} * b * per_pixel);
    EXPECT_EQ(tayra.organisation.unit_buffer_bytes, std::uint64_t{kW} * kH * per_pixel);
    // The model's formula, which the comparison extrapolates to 16384 x 16384, is the allocation.
    EXPECT_EQ(unit_buffer_bytes(Organisation::Heresy, kW, kH, b, 1),
              heresy.organisation.unit_buffer_bytes);
    EXPECT_EQ(unit_buffer_bytes(Organisation::Talisman, kW, kH, b, 1),
              talisman.organisation.unit_buffer_bytes);
    EXPECT_EQ(unit_buffer_bytes(Organisation::Tayra, kW, kH, b, 1),
              tayra.organisation.unit_buffer_bytes);
    // Tayra's frame buffers in external memory: a depth read per test, a depth and a colour
    // written per pass, both cleared once.
    EXPECT_EQ(tayra.organisation.depth_bytes_read, 4 * tayra.pixels_rasterized);
    EXPECT_EQ(tayra.organisation.depth_bytes_written, 4 * (kW * kH + tayra.pixels_depth_passed));
}

// The throughput model on hand-made units of 10, 20, 30 and 40 cycles: two raster units take
// 10 + 30 and 20 + 40, four take one each.
TEST(Organisation, ThroughputModelOfAlternatingUnits) {
    // A unit: a visit costs kVisitCost, a pixel tested one cycle, a pixel shaded one.
    const std::vector<UnitWork> work = {
        {0, 10, 0}, {0, 15, 5}, {1, 30 - kVisitCost, 0}, {0, 40, 0}};
    const double total = 100;
    const ParallelFigure two = parallel_figure(work, 2);
    EXPECT_DOUBLE_EQ(two.speedup, total / 60.0);
    EXPECT_DOUBLE_EQ(two.balance, total / 2.0 / 60.0);
    EXPECT_EQ(two.cycles, 60u);
    EXPECT_DOUBLE_EQ(parallel_figure(work, 4).speedup, total / 40.0);
    EXPECT_DOUBLE_EQ(parallel_figure(work, 64).speedup, total / 40.0);
    EXPECT_DOUBLE_EQ(parallel_figure(work, 1).speedup, 1.0);
}

TEST(Organisation, RefusesWhatItCannotDraw) {
    Scene s = rect_scene({{0, 0, 8, 8, 0.0f}}, 16);
    s.options.organisation = Organisation::Heresy;
    s.options.antialias = Antialias::ABuffer8;
    Renderer r;
    FrameBuffer fb;
    EXPECT_NE(
        error_message([&] { r.render(s, fb); }).find("organisation heresy has no anti-aliasing"),
        std::string::npos);
    s.options.organisation = Organisation::Tayra;
    EXPECT_NE(error_message([&] { r.render(s, fb); }).find("organisation tayra has no"),
              std::string::npos);
}

}  // namespace
}  // namespace tessera

// Shadow maps and the shadow pass (raster/shadow_map.h, shadow_pass.h) below the image: the map's
// depths against the scene's geometry, the depth-only frame, the pass's counts, and the scene
// keys and validations that refuse bad shadows (the images themselves: shadow_test.cpp).
#include <cmath>
#include <functional>
#include <iostream>
#include <string>
#include <utility>

#include <gtest/gtest.h>

#include "geometry/viewport.h"
#include "pipeline.h"
#include "shadow_pass.h"
#include "shadow_scene.h"
#include "tessera/tessera.h"
#include "test_util.h"

namespace tessera {
namespace {

using namespace shadow_scenes;

// A map's texels hold the window depth of the caster nearest the light along each texel's ray.
// The light is directional, so its view is orthographic and a level plane's map window (x, y)
// and depth are affine in the world (x, z): the test takes that map from three points 10 units
// apart (the face's matrix and the viewport mapping, stages of their own), inverts it at each
// texel centre and so knows the world point the square and the ground show there and the depth
// of each. Texels whose point lies within 3 texels (the oblique rays' footprint on a plane) of an
// edge are left out; the rest must be the square's depth inside it, else the ground's inside the
// ground, else 1 (nothing drawn), to within 2e-5 (float interpolation over the map).
TEST(Shadows, MapDepthsAreTheNearestCastersSeenFromTheLight) {
    const int size = 256;
    const Scene s = shadow_scene(directional_light(2, size), {kLevel});
    ShadowPass pass;
    Stats total;
    render_shadow_maps(s, pass, total);
    ASSERT_EQ(pass.maps.maps.size(), 1u);
    const ShadowMap& m = pass.maps.maps[0];
    ASSERT_EQ(m.faces.size(), 1u);
    const ShadowFace& face = m.faces[0];
    ASSERT_EQ(face.depth.size(), std::size_t(size) * size);
    const auto screen = [&](double x, double y, double z) {
        const ScreenVertex v = to_screen(
            face.world_to_clip * glm::vec4(float(x), float(y), float(z), 1.0f), size, size);
        return glm::dvec3(v.x, v.y, v.z);
    };
    struct Plane {
        glm::dvec3 o, dx, dz;  // window of world (-5, h, -5), and per world unit along x and z
    };
    const auto plane = [&](double h) {
        const glm::dvec3 o = screen(-5, h, -5);
        return Plane{o, (screen(5, h, -5) - o) / 10.0, (screen(-5, h, 5) - o) / 10.0};
    };
    // The world (x, z) plane p shows at window (wx, wy), and its depth there.
    const auto at = [](const Plane& p, double wx, double wy, glm::dvec2& xz) {
        const double det = p.dx.x * p.dz.y - p.dz.x * p.dx.y;
        const double rx = wx - p.o.x, ry = wy - p.o.y;
        const glm::dvec2 ab{(p.dz.y * rx - p.dz.x * ry) / det, (p.dx.x * ry - p.dx.y * rx) / det};
        xz = ab - glm::dvec2(5.0);
        return p.o.z + ab.x * p.dx.z + ab.y * p.dz.z;
    };
    const Plane top = plane(1.0), ground = plane(0.0);
    const double margin = 3.0 * m.texel;
    const auto inside = [](glm::dvec2 xz, double half) {
        return std::abs(xz.x) < half && std::abs(xz.y) < half;
    };
    int wrong = 0, on_square = 0, on_ground = 0, empty = 0;
    std::string first_wrong;
    for (int j = 0; j < size; ++j)
        for (int i = 0; i < size; ++i) {
            glm::dvec2 xz;
            double want = at(top, i + 0.5, j + 0.5, xz);
            if (inside(xz, 1.0 + margin)) {
                if (!inside(xz, 1.0 - margin)) continue;
                ++on_square;
            } else {
                want = at(ground, i + 0.5, j + 0.5, xz);
                if (inside(xz, 6.0 - margin)) {
                    ++on_ground;
                } else if (!inside(xz, 6.0 + margin)) {
                    want = 1.0;
                    ++empty;
                } else {
                    continue;
                }
            }
            const float got = face.depth[std::size_t(j) * size + i];
            if (!(std::abs(got - want) <= 2e-5)) {
                if (!wrong++)
                    first_wrong = "texel (" + std::to_string(i) + ", " + std::to_string(j) +
                                  "): " + std::to_string(got) + ", want " + std::to_string(want);
            }
        }
    EXPECT_EQ(wrong, 0) << first_wrong;
    EXPECT_GT(on_square, 300);
    EXPECT_GT(on_ground, size * size / 4);
    std::cout << "[shadows] map texels checked: " << on_square << " on the square, " << on_ground
              << " on the ground, " << empty << " empty\n";
}

// A depth-only frame (the shadow pass's) is the depth chunk alone: of a textured, lit scene it
// writes the depths the colour frame writes, bit for bit, no colour, and no stage after the depth
// check runs (their times are exactly 0: their timers never start) or counts anything.
TEST(Shadows, DepthOnlyFrameDrawsTheDepthChunkAlone) {
    Light light = directional_light(2, 64);
    light.shadow.reset();
    Scene s = shadow_scene(light, {kTilted});
    std::vector<std::uint8_t> rgba(8 * 8 * 4, 200);
    s.materials[0].texture = Texture::create("t", 8, 8, rgba);
    FrameMemoryPtr memory = make_frame_memory();
    FrameBuffer colour, depth;
    const Stats c = render_frame(s, RenderOutputs{}, *memory, colour);
    const Stats d = render_frame(s, RenderOutputs{}, *memory, depth, nullptr, FrameKind::DepthOnly);
    ASSERT_GT(c.pixels_shaded, 0u);
    ASSERT_GT(c.texels_fetched, 0u);
    EXPECT_TRUE(depth.rgba.empty());
    EXPECT_TRUE(depth.depth == colour.depth);
    EXPECT_EQ(d.pixels_depth_passed, c.pixels_depth_passed);
    EXPECT_EQ(d.pixels_shaded + d.fragments_shaded + d.pixels_textured + d.texels_fetched, 0u);
    EXPECT_EQ(d.stage_ms.texture_level, 0.0);
    EXPECT_EQ(d.stage_ms.shade, 0.0);
    EXPECT_EQ(d.stage_ms.texture_map, 0.0);
    EXPECT_EQ(d.stage_ms.fog, 0.0);
    EXPECT_EQ(d.stage_ms.blend, 0.0);
    EXPECT_GT(d.stage_ms.depth_check, 0.0);
    s.options.antialias = Antialias::ABuffer8;
    EXPECT_NE(error_message([&] {
                  render_frame(s, RenderOutputs{}, *memory, depth, nullptr, FrameKind::DepthOnly);
              }).find("depth-only"),
              std::string::npos);
}

// The shadow pass's figures: the maps' bytes, the texels their depth checks tested, and with
// counters one lookup per ground pixel lit per pixel reading the filter's texels.
TEST(Shadows, CountsTheShadowPass) {
    const int size = 128;
    Scene s = shadow_scene(directional_light(2, size), {});
    // The bounds' box seen along the light covers the whole square map: the ground, tilted to
    // it, covers part of it; every map texel is depth-tested at most once (one object).
    s.options.counters = true;
    Renderer r;
    FrameBuffer fb;
    const Stats& st = r.render(s, fb);
    EXPECT_EQ(st.shadow_maps, 1u);
    EXPECT_EQ(st.shadow_map_bytes, std::uint64_t(size) * size * 4);
    EXPECT_GT(st.shadow_pixels_rasterized, std::uint64_t(size) * size / 4);
    EXPECT_LE(st.shadow_pixels_rasterized, std::uint64_t(size) * size);
    EXPECT_EQ(st.shadow_pixels_depth_passed, st.shadow_pixels_rasterized);
    EXPECT_EQ(st.shadow_lookups, st.pixels_lit_per_pixel);  // the ground fills the image
    EXPECT_EQ(st.shadow_texel_reads, 4 * st.shadow_lookups);
    EXPECT_NE(format_stats_text(st).find("shadow pass"), std::string::npos);
}

TEST(Shadows, SceneKeysAreReadAndBadOnesRefused) {
    const auto scene = [](const std::string& light) {
        return "{\"objects\": [{\"mesh\": {\"generator\": \"cube\"}}], \"lights\": [" + light +
               "]}";
    };
    const Scene ok = parse_scene(
        scene("{\"type\": \"directional\", \"direction\": [0, -1, 0], \"colour\": [1, 1, 1], "
              "\"shadow\": {\"size\": 256, \"pcf\": \"5x5\", \"bias\": 0.01, \"slope_bias\": 2, "
              "\"bounds\": [[-1, -1, -1], [1, 1, 1]]}}"),
        "s.json", ".");
    ASSERT_TRUE(ok.lights[0].shadow);
    EXPECT_EQ(ok.lights[0].shadow->size, 256);
    EXPECT_EQ(ok.lights[0].shadow->pcf, 5);
    EXPECT_EQ(*ok.lights[0].shadow->bias, 0.01f);
    EXPECT_EQ(ok.lights[0].shadow->slope_bias, 2.0f);
    const std::pair<std::string, std::string> bad[] = {
        {"{\"type\": \"point\", \"position\": [0, 2, 0], \"colour\": [1, 1, 1], \"shadow\": "
         "{\"size\": 8}}",
         "lights[0].shadow.size"},
        {"{\"type\": \"point\", \"position\": [0, 2, 0], \"colour\": [1, 1, 1], \"shadow\": "
         "{\"pcf\": \"4x4\"}}",
         "lights[0].shadow.pcf"},
        {"{\"type\": \"point\", \"position\": [0, 2, 0], \"colour\": [1, 1, 1], \"shadow\": "
         "{\"bias\": -1}}",
         "lights[0].shadow.bias"},
        {"{\"type\": \"point\", \"position\": [0, 2, 0], \"colour\": [1, 1, 1], \"shadow\": "
         "{\"bounds\": [[0, 0, 0], [1, 1, 1]]}}",
         "lights[0].shadow.bounds"},
        {"{\"type\": \"directional\", \"direction\": [0, -1, 0], \"colour\": [1, 1, 1], "
         "\"shadow\": {\"bounds\": [[0, 0, 0], [1, -1, 1]]}}",
         "lights[0].shadow.bounds"},
        {"{\"type\": \"directional\", \"direction\": [0, -1, 0], \"colour\": [1, 1, 1], "
         "\"shadow\": {\"near\": 1}}",
         "lights[0].shadow.near"},
        {"{\"type\": \"spot\", \"position\": [0, 2, 0], \"direction\": [0, -1, 0], \"colour\": "
         "[1, 1, 1], \"shadow\": {\"sise\": 64}}",
         "sise"},
    };
    for (const auto& bad_key : bad) {
        const std::string& light = bad_key.first;
        const std::string& key = bad_key.second;
        const std::string msg = error_message([&] { parse_scene(scene(light), "s.json", "."); });
        EXPECT_NE(msg.find("s.json"), std::string::npos) << msg;
        EXPECT_NE(msg.find(key), std::string::npos) << msg;
        EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
    }
}

// A scene built in code meets the same limits when it is rendered.
TEST(Shadows, ValidationRefusesBadShadowsBuiltInCode) {
    const std::pair<std::function<void(LightShadow&)>, std::string> bad[] = {
        {[](LightShadow& s) { s.size = 8; }, "shadow size"},
        {[](LightShadow& s) { s.pcf = 4; }, "shadow pcf"},
        {[](LightShadow& s) { s.bias = -1.0f; }, "shadow bias"},
        {[](LightShadow& s) { s.slope_bias = std::nanf(""); }, "shadow slope_bias"},
        {[](LightShadow& s) {
             s.bounds = ShadowBounds{{0, 0, 0}, {1, 0, 1}};
         },
         "shadow bounds"},
    };
    for (const auto& b : bad) {
        Scene s = shadow_scene(directional_light(2, 64), {});
        b.first(*s.lights[1].shadow);
        Renderer r;
        FrameBuffer fb;
        const std::string msg = error_message([&] { r.render(s, fb); });
        EXPECT_NE(msg.find("lights[1]"), std::string::npos) << msg;
        EXPECT_NE(msg.find(b.second), std::string::npos) << msg;
    }
}

TEST(Shadows, FixedArithmeticRefusesShadows) {
    Scene s = shadow_scene(directional_light(2, 64), {});
    s.options.shading = Shading::Gouraud;
    s.options.arithmetic = Arithmetic::Fixed;
    Renderer r;
    FrameBuffer fb;
    const std::string msg = error_message([&] { r.render(s, fb); });
    EXPECT_NE(msg.find("fixed does not support shadows (lights[1]"), std::string::npos) << msg;
}

}  // namespace
}  // namespace tessera

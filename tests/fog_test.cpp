// Fog (raster/fog.h): a flat quad facing the eye at a known distance, its colour against OpenGL's
// fog equations evaluated here in double, on the opaque path, the fragment path and through a
// transparent quad (fog before blending); the coordinate as |z| and as the distance from the eye;
// and the scene keys' refusals.
#include <algorithm>
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "tessera/tessera.h"
#include "test_util.h"

namespace tessera {
namespace {

constexpr int kW = 64, kH = 48;
constexpr float kFovy = 60.0f;
constexpr double kDepth = 4.0;  // the quad's distance from the eye, along the view direction
const glm::vec4 kColour{0.9f, 0.5f, 0.2f, 1.0f};
const glm::vec3 kFogColour{0.2f, 0.4f, 0.7f};
const glm::vec3 kBackground{0.1f, 0.1f, 0.1f};

// The eye at the origin looking down -z; a quad at z = -kDepth filling the view, one unlit
// colour, alpha `alpha`.
Scene quad_scene(float alpha) {
    return facing_quad_scene({kW, kH, glm::vec3(0.0f), float(kDepth), 10.0f, kFovy, 0.5f, 50.0f,
                              glm::vec4(glm::vec3(kColour), alpha), kBackground});
}

// OpenGL's fog factor, in double, clamped.
double gl_fog_factor(const Fog& f, double c) {
    double v = 1.0;
    if (f.mode == FogMode::Linear) v = (f.end - c) / (f.end - f.start);
    if (f.mode == FogMode::Exp) v = std::exp(-f.density * c);
    if (f.mode == FogMode::Exp2) v = std::exp(-(f.density * c) * (f.density * c));
    return std::clamp(v, 0.0, 1.0);
}

// The fog coordinate at the centre of pixel (px, py): the quad's point there, seen from the eye.
double coordinate(FogCoordinate k, int px, int py) {
    const double t = std::tan(kFovy * M_PI / 360.0);
    const double x = (2.0 * (px + 0.5) / kW - 1.0) * t * kW / kH * kDepth;
    const double y = (1.0 - 2.0 * (py + 0.5) / kH) * t * kDepth;
    return k == FogCoordinate::Depth ? kDepth : std::sqrt(x * x + y * y + kDepth * kDepth);
}

// Every pixel within half a unit of the 8-bit rounding (plus float's rounding) of `expected`.
template <typename Expected>
void expect_pixels(const FrameBuffer& fb, Expected&& expected, const std::string& label) {
    int worst_x = -1, worst_y = -1;
    double worst = 0.0;
    for (int y = 0; y < kH; ++y)
        for (int x = 0; x < kW; ++x) {
            const glm::dvec3 e = expected(x, y);
            for (int k = 0; k < 3; ++k) {
                const double d =
                    std::abs(double(fb.rgba[(std::size_t(y) * kW + x) * 4 + k]) - 255.0 * e[k]);
                if (d > worst) worst = d, worst_x = x, worst_y = y;
            }
        }
    EXPECT_LE(worst, 0.5 + 1e-3) << label << ": worst at (" << worst_x << ", " << worst_y << ")";
}

glm::dvec3 fogged(const Fog& f, glm::dvec3 c, double factor) {
    return factor * c + (1.0 - factor) * glm::dvec3(f.colour);
}

struct FogCase {
    FogMode mode;
    float start, end, density;
};
const FogCase kCases[] = {{FogMode::Linear, 1.0f, 9.0f, 1.0f},
                          {FogMode::Linear, 5.0f, 12.0f, 1.0f},  // clamped at 1: no fog
                          {FogMode::Exp, 0.0f, 1.0f, 0.2f},
                          {FogMode::Exp2, 0.0f, 1.0f, 0.2f},
                          {FogMode::Exp2, 0.0f, 1.0f, 0.45f}};

Fog make_fog(const FogCase& c, FogCoordinate k) {
    Fog f;
    f.mode = c.mode;
    f.start = c.start;
    f.end = c.end;
    f.density = c.density;
    f.colour = kFogColour;
    f.coordinate = k;
    return f;
}

TEST(Fog, OpaqueQuadAtKnownDepthMatchesTheEquations) {
    for (const Antialias aa : {Antialias::None, Antialias::ABuffer8})
        for (const FogCoordinate k : {FogCoordinate::Depth, FogCoordinate::Distance})
            for (const FogCase& c : kCases) {
                Scene s = quad_scene(1.0f);
                s.options.antialias = aa;
                s.fog = make_fog(c, k);
                Renderer r;
                FrameBuffer fb;
                r.render(s, fb);
                const std::string label = std::string(to_string(c.mode)) + " " +
                                          std::string(to_string(k)) + " " +
                                          std::string(to_string(aa));
                expect_pixels(
                    fb,
                    [&](int x, int y) {
                        return fogged(*s.fog, glm::dvec3(kColour),
                                      gl_fog_factor(*s.fog, coordinate(k, x, y)));
                    },
                    label);
            }
}

// Fog is applied to the fragment before blending: a half-transparent quad is fogged, then laid
// over the (unfogged) background.
TEST(Fog, TransparentQuadIsFoggedBeforeBlending) {
    for (const FogCase& c : kCases) {
        Scene s = quad_scene(0.5f);
        s.fog = make_fog(c, FogCoordinate::Distance);
        Renderer r;
        FrameBuffer fb;
        r.render(s, fb);
        expect_pixels(
            fb,
            [&](int x, int y) {
                const glm::dvec3 f =
                    fogged(*s.fog, glm::dvec3(kColour),
                           gl_fog_factor(*s.fog, coordinate(FogCoordinate::Distance, x, y)));
                return 0.5 * f + 0.5 * glm::dvec3(kBackground);
            },
            std::string(to_string(c.mode)));
    }
}

TEST(Fog, CountsTheFoggedPixels) {
    Scene s = quad_scene(1.0f);
    s.fog = make_fog(kCases[0], FogCoordinate::Depth);
    Renderer r;
    FrameBuffer fb;
    EXPECT_EQ(r.render(s, fb).pixels_fogged, std::uint64_t{kW} * kH);
    // Anti-aliased: each (primitive, pixel) colour shaded is fogged once, edge pixels' several.
    s.options.antialias = Antialias::ABuffer8;
    const Stats& st = r.render(s, fb);
    EXPECT_EQ(st.pixels_fogged, st.pixels_shaded);
    EXPECT_GT(st.pixels_fogged, std::uint64_t{kW} * kH);
    s.fog.reset();
    EXPECT_EQ(r.render(s, fb).pixels_fogged, 0u);
}

TEST(Fog, SceneKeysAreReadAndBadOnesRefused) {
    const auto scene = [](const std::string& fog) {
        return "{\"objects\": [{\"mesh\": {\"generator\": \"cube\"}}], \"fog\": " + fog + "}";
    };
    const Scene s = parse_scene(
        scene("{\"mode\": \"linear\", \"coordinate\": \"distance\", \"start\": 2, \"end\": 7, "
              "\"colour\": [0.5, 0.25, 1]}"),
        "f.json", ".");
    ASSERT_TRUE(s.fog);
    EXPECT_EQ(s.fog->mode, FogMode::Linear);
    EXPECT_EQ(s.fog->coordinate, FogCoordinate::Distance);
    EXPECT_EQ(s.fog->start, 2.0f);
    EXPECT_EQ(s.fog->end, 7.0f);
    EXPECT_EQ(s.fog->colour, glm::vec3(0.5f, 0.25f, 1.0f));
    const Scene d = parse_scene(scene("{}"), "f.json", ".");
    ASSERT_TRUE(d.fog);  // OpenGL's defaults
    EXPECT_EQ(d.fog->mode, FogMode::Exp);
    EXPECT_EQ(d.fog->density, 1.0f);
    for (const auto& [fog, key] :
         {std::pair<std::string, std::string>{"{\"mode\": \"fast\"}", "fog.mode"},
          {"{\"coordinate\": \"radial\"}", "fog.coordinate"},
          {"{\"density\": -1}", "fog.density"},
          {"{\"mode\": \"linear\", \"start\": 3, \"end\": 3}", "fog.end"},
          {"{\"colour\": [2, 0, 0]}", "fog.colour"},
          {"{\"start\": 1, \"far\": 2}", "far"},
          {"{\"mode\": \"ground\"}", "height or layer"},
          {"{\"mode\": \"height\", \"scale_height\": 0}", "fog.scale_height"},
          {"{\"mode\": \"height\", \"scale_height\": -2}", "fog.scale_height"},
          {"{\"mode\": \"height\", \"scale_height\": 1e39}", "fog.scale_height"},
          {"{\"mode\": \"layer\", \"height\": -1e40}", "fog.height"},
          {"{\"mode\": \"height\", \"up\": [0, 0, 0]}", "fog.up"},
          {"{\"mode\": \"height\", \"up\": [0, 1]}", "fog.up"}}) {
        const std::string text = scene(fog);  // a lambda may not capture a structured binding
        const std::string e = error_message([&] { parse_scene(text, "f.json", "."); });
        EXPECT_NE(e.find("f.json"), std::string::npos) << e;
        EXPECT_NE(e.find(key), std::string::npos) << fog << ": " << e;
    }
    const Scene g = parse_scene(scene("{\"mode\": \"height\", \"density\": 0.5, \"height\": "
                                      "-2, \"scale_height\": 3, \"up\": [0, 0, 2]}"),
                                "f.json", ".");
    ASSERT_TRUE(g.fog);
    EXPECT_EQ(g.fog->mode, FogMode::Height);
    EXPECT_EQ(g.fog->density, 0.5f);
    EXPECT_EQ(g.fog->height, -2.0f);
    EXPECT_EQ(g.fog->scale_height, 3.0f);
    EXPECT_EQ(g.fog->up, glm::vec3(0, 0, 2));  // the raster half takes its direction
    EXPECT_EQ(parse_scene(scene("{\"mode\": \"layer\"}"), "f.json", ".").fog->mode, FogMode::Layer);
    // Scenes built in code are checked too: a zero scale height or up, a non-finite height.
    for (int k = 0; k < 3; ++k) {
        Scene bad = quad_scene(1.0f);
        bad.fog = Fog{};
        bad.fog->mode = FogMode::Height;
        if (k == 0) bad.fog->scale_height = 0.0f;
        if (k == 1) bad.fog->up = glm::vec3(0.0f);
        if (k == 2) bad.fog->height = INFINITY;
        const std::string e = error_message([&] {
            Renderer r;
            FrameBuffer fb;
            r.render(bad, fb);
        });
        EXPECT_NE(e.find("fog"), std::string::npos) << k << ": " << e;
    }
    Scene fixed = quad_scene(1.0f);
    fixed.fog = Fog{};
    fixed.options.arithmetic = Arithmetic::Fixed;
    EXPECT_NE(error_message([&] {
                  Renderer r;
                  FrameBuffer fb;
                  r.render(fixed, fb);
              }).find("fog"),
              std::string::npos);
}

}  // namespace
}  // namespace tessera

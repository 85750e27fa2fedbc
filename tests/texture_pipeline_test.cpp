// Texture coordinates and levels of detail as the pipeline computes them, against the camera's
// geometry inverted in the test, and against the texel-to-pixel ratios the scenes are built with.
#include <gtest/gtest.h>

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <memory>

#include "geometry/viewing.h"
#include "geometry/viewport.h"
#include "raster/setup.h"
#include "raster/texture_level.h"
#include "tessera/tessera.h"
#include "test_util.h"

namespace tessera {
namespace {

// A screen-aligned square of `side` pixels with texture coordinates 0..1 over it.
Primitive screen_square_half(float side, bool upper) {
    const ScreenVertex v[4] = {{8, 8, 0.5f, 1},
                               {8 + side, 8, 0.5f, 1},
                               {8 + side, 8 + side, 0.5f, 1},
                               {8, 8 + side, 0.5f, 1}};
    const glm::vec2 uv[4] = {{0, 1}, {1, 1}, {1, 0}, {0, 0}};  // y down on screen, v up
    const int idx[2][3] = {{0, 1, 2}, {0, 2, 3}};
    const int* t = idx[upper ? 0 : 1];
    ScreenVertex sv[3];
    VertexAttributes a[3];
    for (int i = 0; i < 3; ++i) {
        sv[i] = v[t[i]];
        a[i] = {{1, 1, 1, 1}, uv[t[i]]};
    }
    Primitive p{};
    const glm::vec2 size(64, 64);  // the caller's texture size only matters for the ratio
    SetupParams params;
    params.width = params.height = 1024;
    EXPECT_EQ(setup_triangle(sv, a, nullptr, &size, params, p), SetupResult::Ok);
    return p;
}

TEST(TextureLevel, OneTexelPerPixelIsLevelZeroAndEachHalvingOneLevelMore) {
    for (LodRule rule : {LodRule::Pixel, LodRule::Primitive}) {
        Sampler s;
        s.lod = rule;
        for (int k = 0; k <= 4; ++k) {
            for (bool upper : {true, false}) {
                // 64 pixels show a texture of 64 * 2^k texels: 2^k texels per pixel.
                const Primitive p = screen_square_half(64.0f, upper);
                const float texels = 64.0f * float(1 << k);
                Primitive scaled = p;
                scaled.texel_area_ratio = p.texel_area_ratio * (texels / 64.0f) * (texels / 64.0f);
                const TexelFootprint f = texel_footprint(scaled, 40, 40, s, {texels, texels});
                EXPECT_NEAR(f.lambda, float(k), 1e-4f) << to_string(rule) << " k=" << k;
            }
        }
    }
}

// level_log2 against log2 in double. Error model (texture_level.h): the fraction log2 m, |.| <=
// 1/2, is t s 2/ln 2 with t and s each within a few float roundings (t: a subtraction, an
// addition, a division; s: eight operations on terms that shrink with t^2), so within 2^-21
// (4.8e-7) of its exact value; adding the exponent then rounds once more, half an ulp of the
// result. Powers of two are exact (t = 0).
TEST(TextureLevel, LevelLog2IsLog2WithinItsErrorModel) {
    for (float x = 1e-30f; x < 1e30f; x *= 1.0009765625f) {
        const double exact = std::log2(static_cast<double>(x));
        const float got = level_log2(x);
        const double ulp = std::nextafter(std::fabs(got), 1e30f) - std::fabs(got);
        ASSERT_LE(std::fabs(got - exact), std::ldexp(1.0, -21) + 0.5 * ulp) << "x " << x;
    }
    for (int e = -99; e < 100; ++e) EXPECT_EQ(level_log2(std::ldexp(1.0f, e)), float(e));
    EXPECT_EQ(level_log2(INFINITY), INFINITY);
    EXPECT_TRUE(std::isnan(level_log2(NAN)));
}

TEST(TextureLevel, BiasAndClampApply) {
    Sampler s;
    s.lod_bias = 1.5f;
    s.max_lod = 2.0f;
    const Primitive p = screen_square_half(64.0f, true);
    EXPECT_NEAR(texel_footprint(p, 40, 40, s, {64, 64}).lambda, 1.5f, 1e-4f);
    EXPECT_NEAR(texel_footprint(p, 40, 40, s, {256, 256}).lambda, 2.0f, 1e-4f);  // 2 + 1.5 > 2
    s.lod_bias = 0;
    s.min_lod = 0.5f;
    EXPECT_NEAR(texel_footprint(p, 40, 40, s, {64, 64}).lambda, 0.5f, 1e-4f);
}

// Anisotropic filtering spreads probes only over a minified footprint: a texture of 256 x 64
// texels over the 64-pixel square is 4 texels a pixel across and 1 down, so 4 probes at level 0;
// 32 x 8 texels is magnified both ways (1/2 and 1/8 texel a pixel), one probe at the major
// axis's level, log2(1/2) = -1: OpenGL's magnification, where more probes would only blur.
TEST(TextureLevel, AnisotropicProbesOnlyWhereMinified) {
    Sampler s;
    s.filter = TextureFilter::Anisotropic;
    s.min_lod = -1000.0f;  // OpenGL's default, so that lambda below 0 shows
    const Primitive p = screen_square_half(64.0f, true);
    const TexelFootprint minified = texel_footprint(p, 40, 40, s, {256, 64});
    EXPECT_EQ(minified.taps, 4);
    EXPECT_NEAR(minified.lambda, 0.0f, 1e-4f);
    const TexelFootprint magnified = texel_footprint(p, 40, 40, s, {32, 8});
    EXPECT_EQ(magnified.taps, 1);
    EXPECT_NEAR(magnified.lambda, -1.0f, 1e-4f);
}

// A texture so large that the footprint overflows to infinity along both axes: its ratio is
// inf / inf, no number, and the footprint takes the most probes the sampler allows (the cast of
// that NaN to an integer would be undefined behaviour).
TEST(TextureLevel, AnInfiniteFootprintTakesTheMostProbes) {
    Sampler s;
    s.filter = TextureFilter::Anisotropic;
    s.max_anisotropy = 8;
    const Primitive p = screen_square_half(64.0f, true);
    const TexelFootprint f = texel_footprint(p, 40, 40, s, {3e38f, 3e38f});
    EXPECT_EQ(f.taps, 8);
    EXPECT_LE(f.lambda, s.max_lod);
}

// A quad at a steep angle to the view: the floor y = -1, x in [-2, 2], z in [-30, -2], with
// u = (x + 2) / 4 and v = (z + 30) / 28.
struct Floor {
    Camera camera = look_at({0, 0.5f, 0}, {0, -0.3f, -10}, {0, 1, 0}, 60.0f, 1.0f, 0.5f, 100.0f);
    int size = 128;
    glm::vec3 corner[4] = {{-2, -1, -2}, {2, -1, -2}, {2, -1, -30}, {-2, -1, -30}};
    glm::vec2 uv_of(glm::vec3 p) const { return {(p.x + 2) / 4, (p.z + 30) / 28}; }
};

TEST(Perspective, TextureCoordinatesMatchTheInverseProjection) {
    const Floor f;
    const ViewTransform view = view_transform(f.camera);
    const glm::mat4 inverse = glm::inverse(view.world_to_clip);
    for (Interpolation mode : {Interpolation::Perspective, Interpolation::Affine}) {
        double worst = 0;
        int checked = 0;
        for (int tri = 0; tri < 2; ++tri) {
            const int idx[2][3] = {{0, 1, 2}, {0, 2, 3}};
            ScreenVertex sv[3];
            VertexAttributes a[3];
            for (int i = 0; i < 3; ++i) {
                const glm::vec3 w = f.corner[idx[tri][i]];
                sv[i] = to_screen(view.world_to_clip * glm::vec4(w, 1), f.size, f.size);
                a[i] = {{1, 1, 1, 1}, f.uv_of(w)};
            }
            Primitive p{};
            const glm::vec2 tex(256, 256);
            SetupParams params;
            params.width = params.height = f.size;
            params.interpolation = mode;
            ASSERT_EQ(setup_triangle(sv, a, nullptr, &tex, params, p), SetupResult::Ok);
            for (int py = p.ymin; py <= p.ymax; ++py) {
                for (int px = p.xmin; px <= p.xmax; ++px) {
                    if (p.edge[0].at(px, py) < 0 || p.edge[1].at(px, py) < 0 ||
                        p.edge[2].at(px, py) < 0)
                        continue;
                    // The ray through the pixel centre, from the near plane to the far plane,
                    // meets the floor plane y = -1 at the point this pixel shows.
                    const float nx = (px + 0.5f) / f.size * 2 - 1,
                                ny = 1 - (py + 0.5f) / f.size * 2;
                    glm::dvec4 a4 = glm::dvec4(inverse * glm::vec4(nx, ny, 0.0f, 1)),
                               b4 = glm::dvec4(inverse * glm::vec4(nx, ny, -1.0f, 1));
                    const glm::dvec3 a3 = glm::dvec3(a4) / a4.w, b3 = glm::dvec3(b4) / b4.w;
                    const double t = (-1.0 - a3.y) / (b3.y - a3.y);
                    const glm::dvec3 hit = a3 + t * (b3 - a3);
                    const glm::dvec2 want((hit.x + 2) / 4, (hit.z + 30) / 28);
                    const TexelFootprint fp = texel_footprint(p, px, py, Sampler{}, tex);
                    worst = std::max({worst, std::abs(fp.u - want.x), std::abs(fp.v - want.y)});
                    ++checked;
                }
            }
        }
        ASSERT_GT(checked, 1000);
        if (mode == Interpolation::Perspective)
            EXPECT_LT(worst, 2e-4) << "perspective-correct coordinates off by " << worst;
        else
            EXPECT_GT(worst, 0.02) << "affine interpolation should visibly differ; worst " << worst;
    }
}

// A screen-filling quad showing a texture at exactly 2^k texels per pixel, nearest filtering:
// every texel read comes from level k.
TEST(TextureLevel, WholePipelineReadsTheLevelTheScaleAsksFor) {
    for (LodRule rule : {LodRule::Pixel, LodRule::Primitive}) {
        for (int k = 0; k <= 3; ++k) {
            Scene s = parallel_ambient_scene(64, 64);
            Mesh quad = make_plane(1, 1);  // [-1,1]^2: the whole parallel view window
            s.materials[0].texture = make_procedural_texture("checker", 64 << k);
            s.materials[0].sampler.filter = TextureFilter::Nearest;
            s.materials[0].sampler.lod = rule;
            s.objects.push_back(
                {"quad", std::make_shared<const Mesh>(std::move(quad)), glm::mat4(1.0f), 0});
            Renderer r;
            FrameBuffer fb;
            const Stats& st = r.render(s, fb);
            ASSERT_EQ(st.pixels_textured, 64u * 64u);
            EXPECT_EQ(st.mip_level_reads[k], st.texels_fetched) << to_string(rule) << " k=" << k;
            EXPECT_EQ(st.texels_fetched, 64u * 64u);  // nearest: one texel per pixel
        }
    }
}

}  // namespace
}  // namespace tessera

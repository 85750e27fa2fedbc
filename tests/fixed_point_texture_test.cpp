// The golden model's texture level determination (docs/fixed-point.md) worked by hand: section
// 4.3.1's primitive rule and EXT_texture_filter_anisotropic's probes, from the formats'
// formulas, and against the float pipeline's texel_footprint of the same primitive.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <utility>

#include "golden/fixed_stages.h"
#include "raster/texture_level.h"
#include "tessera/tessera.h"

namespace tessera {
namespace {

using namespace golden;

// A textured primitive by hand: texel area ratio `ratio`, the primitive rule, u = v = 1/2.
FixedPrimitive primitive_rule(float ratio, float bias = 0, float max_lod = 1000) {
    SetupInput in{};  // every field zero: Primitive leaves its members uninitialised
    in.primitive.textured = true;
    in.primitive.inv_w = {0, 0, 1};
    in.primitive.uv_w[0] = in.primitive.uv_w[1] = {0, 0, 0.5f};
    in.primitive.texel_area_ratio = ratio;
    in.texture.width = in.texture.height = 64;
    in.texture.levels = 7;
    in.texture.lod_rule = static_cast<std::int32_t>(LodRule::Primitive);
    in.lod_bias = bias, in.min_lod = -1000, in.max_lod = max_lod;
    return fixed_setup(in);
}

// Section 4.3.1's lambda = log2(texel area / pixel area) / 2, in 2^-8: floor(2^7 log2 ratio),
// exact for powers of two and never more than one unit below the exact value.
TEST(FixedPoint, PrimitiveLambdaIsTheFloorOfHalfTheLog2OfTheAreaRatio) {
    for (const auto& [ratio, lambda] : {std::pair{1.0f, 0},
                                        {2.0f, 128},
                                        {4.0f, 256},
                                        {0.25f, -256},
                                        {0x1p20f, 2560},
                                        {0x1p-30f, -3840},
                                        {0.5f, -128}}) {
        EXPECT_EQ(primitive_rule(ratio).primitive_lambda, lambda) << ratio;
        // Through texture level determination: the same at every pixel, then bias and clamp.
        EXPECT_EQ(fixed_texture_level(primitive_rule(ratio), 3, 5).lambda, lambda) << ratio;
    }
    // 2^7 log2 3 = 202.87; the float 1/3 is a little above 1/3: -202.87.
    EXPECT_EQ(primitive_rule(3.0f).primitive_lambda, 202);
    EXPECT_EQ(primitive_rule(1.0f / 3.0f).primitive_lambda, -203);
    // Below 2^-100 (the float pipeline's 1e-30): -50; infinity saturates.
    for (float r : {0.0f, 1e-35f, -1.0f, std::nanf("")})
        EXPECT_EQ(primitive_rule(r).primitive_lambda, -50 * 256) << r;
    EXPECT_EQ(primitive_rule(INFINITY).primitive_lambda, 64 * 256);
    EXPECT_EQ(primitive_rule(INFINITY).saturated, 1);
    // The bound against the exact value, over ratios from 2^-27 to 2^27.
    for (int i = -60; i <= 60; ++i) {
        const float r = static_cast<float>(std::pow(1.37, i));
        const double exact = 256.0 * 0.5 * std::log2(static_cast<double>(r));
        const double l = static_cast<double>(primitive_rule(r).primitive_lambda);
        EXPECT_LE(l, exact) << r;
        EXPECT_GT(l, exact - 1.0) << r;
    }
    // Bias 1/4 (64 units), then the clamp to max_lod 1.5.
    EXPECT_EQ(fixed_texture_level(primitive_rule(2.0f, 0.25f), 0, 0).lambda, 128 + 64);
    EXPECT_EQ(fixed_texture_level(primitive_rule(0x1p20f, 0.25f, 1.5f), 0, 0).lambda, 384);
    // u, v still per pixel.
    EXPECT_EQ(fixed_texture_level(primitive_rule(2.0f), 7, 9).u, 1 << 23);
}

// An affine primitive by hand whose footprint is `rx` texels along x and `ry` along y of a 64x64
// texture, anisotropic filtering with at most `most` probes.
Primitive footprint_primitive(float rx, float ry) {
    Primitive p{};
    p.textured = true;
    p.xmax = p.ymax = 15;
    p.inv_w = {0, 0, 1};
    p.uv_w[0] = {rx / 64, 0, 0.5f};
    p.uv_w[1] = {0, ry / 64, 0.5f};
    return p;
}

FixedFootprint anisotropic(float rx, float ry, int most) {
    SetupInput in{};
    in.primitive = footprint_primitive(rx, ry);
    in.texture.width = in.texture.height = 64;
    in.texture.levels = 7;
    in.texture.filter = static_cast<std::int32_t>(TextureFilter::Anisotropic);
    in.texture.max_anisotropy = most;
    in.min_lod = -1000, in.max_lod = 1000;
    return fixed_texture_level(fixed_setup(in), 2, 3);
}

// EXT_texture_filter_anisotropic: N = min(ceil(major / minor), limit) probes along the major
// axis, lambda = log2(major / N); the probes at (k + 1/2) / N - 1/2 of the axis. Worked by hand
// and against the float pipeline's texel_footprint of the same primitive.
TEST(FixedPoint, AnisotropicProbesWorkedByHand) {
    struct Case {
        float rx, ry;
        int most, taps;
        std::int64_t lambda;
    };
    // 8 by 2 texels: 4 probes at log2(8 / 4) = 1; 8 by 3: ceil(2.67) = 3 at log2(8 / 3) = 1.415
    // (362.25 units); a limit of 2: 2 at log2 4; 2 by 8: the y axis; magnified: one probe.
    for (const Case& c :
         {Case{8, 2, 16, 4, 256}, Case{8, 3, 16, 3, 362}, Case{8, 2, 2, 2, 512},
          Case{2, 8, 16, 4, 256}, Case{0.5f, 0.25f, 16, 1, -256}, Case{3, 3, 16, 1, 405}}) {
        const FixedFootprint f = anisotropic(c.rx, c.ry, c.most);
        EXPECT_EQ(f.taps, c.taps) << c.rx << " x " << c.ry;
        EXPECT_EQ(f.lambda, c.lambda) << c.rx << " x " << c.ry;
        Sampler s;
        s.filter = TextureFilter::Anisotropic;
        s.max_anisotropy = c.most;
        s.min_lod = -1000;
        const TexelFootprint t =
            texel_footprint(footprint_primitive(c.rx, c.ry), 2, 3, s, {64, 64});
        EXPECT_EQ(f.taps, t.taps) << c.rx << " x " << c.ry;
        EXPECT_NEAR(static_cast<double>(f.lambda), 256.0 * t.lambda, 1.0) << c.rx;
        if (c.taps > 1) {
            EXPECT_EQ(f.axis_u, std::llround(t.axis_u * 0x1p24)) << c.rx << " x " << c.ry;
            EXPECT_EQ(f.axis_v, std::llround(t.axis_v * 0x1p24)) << c.rx << " x " << c.ry;
        }
    }
    // The 4 probes of 8 by 2 at pixel (2, 3), u = 3/4 and v = 19/32, at u + (2k - 3) / 8 of 1/8
    // in level 1 (32 texels, lambda exactly 1: one level): u 32 - 1/2 = 22, 23, 24, 25 exactly,
    // weight 0; v 32 - 1/2 = 18.5.
    FixedTexture t;
    t.width = t.height = 64, t.levels = 7;
    t.filter = static_cast<std::int32_t>(TextureFilter::Anisotropic);
    const FixedFootprint f = anisotropic(8, 2, 16);
    for (int k = 0; k < 4; ++k) {
        const TexelAddress a = fixed_texel_address(t, f, k);
        EXPECT_EQ(a.count, 1);
        EXPECT_EQ(a.level[0], 1);
        EXPECT_EQ(a.x0[0], 22 + k) << k;
        EXPECT_EQ(a.wx[0], 0) << k;
        EXPECT_EQ(a.y0[0], 18);
        EXPECT_EQ(a.wy[0], 128);
    }
    // Their mean: four texels of 0, 64, 128, 255 in red give (0 + 64 + 128 + 255) / 4 / 255.
    TexelProbe probes[4];
    const std::uint32_t reds[4] = {0, 64, 128, 255};
    for (int k = 0; k < 4; ++k) {
        probes[k].address = fixed_texel_address(t, f, k);
        for (std::uint32_t& x : probes[k].texels[0]) x = reds[k] | 0xff000000u;
    }
    t.mode = static_cast<std::int32_t>(TextureMode::Replace);
    const FixedColour c = fixed_texture_filter(t, probes, FixedColour{});
    EXPECT_EQ(c.c[0], std::llround(447.0 / 4.0 / 255.0 * 65536.0));
    EXPECT_EQ(c.c[3], kColourOne);
}

}  // namespace
}  // namespace tessera

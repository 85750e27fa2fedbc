// Texture sampling (section 4.7): nearest, bilinear, trilinear and anisotropic filters, level
// selection and the three wrap modes, each against values computed here from the texels.
#include "raster/texture_sample.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>

#include "raster/texture_storage.h"
#include "tessera/error.h"

namespace tessera {
namespace {

using TexelFn = std::function<std::uint32_t(int x, int y)>;

std::uint32_t rgba(int r, int g, int b, int a) {
    return static_cast<std::uint32_t>(r) | static_cast<std::uint32_t>(g) << 8 |
           static_cast<std::uint32_t>(b) << 16 | static_cast<std::uint32_t>(a) << 24;
}

// A texture whose texel (x, y) (y = 0 at v = 0) is f(x, y).
std::shared_ptr<const Texture> make(int w, int h, const TexelFn& f) {
    std::vector<std::uint8_t> bytes(static_cast<std::size_t>(w) * h * 4);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const std::uint32_t t = f(x, y);
            std::uint8_t* p = bytes.data() + (static_cast<std::size_t>(h - 1 - y) * w + x) * 4;
            for (int k = 0; k < 4; ++k) p[k] = static_cast<std::uint8_t>(t >> (8 * k));
        }
    return Texture::create("test", w, h, bytes);
}

// Distinct texels in every channel.
std::uint32_t distinct(int x, int y) {
    return rgba(x * 60, y * 60, (x + 4 * y) * 10, 255 - 5 * (x + 4 * y));
}

glm::dvec4 texel_colour(const Texture& t, int level, int x, int y) {
    const std::uint32_t p = t.texel(level, x, y);
    // In float, as the sampler returns it: nearest gives exactly these values.
    return glm::dvec4(glm::vec4(p & 0xff, (p >> 8) & 0xff, (p >> 16) & 0xff, p >> 24) / 255.0f);
}

// GL_LINEAR by hand: the four texels around (u w - 1/2, v h - 1/2), no wrapping needed.
glm::dvec4 bilinear_by_hand(const Texture& t, int level, double u, double v) {
    const double x = u * t.level_width(level) - 0.5, y = v * t.level_height(level) - 0.5;
    const int i = static_cast<int>(std::floor(x)), j = static_cast<int>(std::floor(y));
    const double a = x - i, b = y - j;
    return (1 - a) * (1 - b) * texel_colour(t, level, i, j) +
           a * (1 - b) * texel_colour(t, level, i + 1, j) +
           (1 - a) * b * texel_colour(t, level, i, j + 1) +
           a * b * texel_colour(t, level, i + 1, j + 1);
}

void expect_near(glm::vec4 got, glm::dvec4 want, double tol = 1e-5) {
    for (int k = 0; k < 4; ++k) EXPECT_NEAR(got[k], want[k], tol) << "channel " << k;
}

Sampler sampler(TextureFilter f, TextureWrap s = TextureWrap::Repeat,
                TextureWrap t = TextureWrap::Repeat) {
    Sampler sm;
    sm.filter = f;
    sm.wrap_s = s;
    sm.wrap_t = t;
    return sm;
}

glm::vec4 at(const Texture& t, const Sampler& sm, float u, float v, float lambda = 0.0f) {
    SampleCounters c;
    return sample(t, sm, u, v, lambda, c);
}

TEST(TextureSample, NearestPicksTheTexelContainingThePoint) {
    const auto t = make(4, 4, distinct);
    const Sampler sm = sampler(TextureFilter::Nearest);
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 4; ++x) {
            const glm::dvec4 want = texel_colour(*t, 0, x, y);
            // Centre and just inside two corners of the texel.
            expect_near(at(*t, sm, (x + 0.5f) / 4, (y + 0.5f) / 4), want, 0);
            expect_near(at(*t, sm, (x + 0.01f) / 4, (y + 0.99f) / 4), want, 0);
            expect_near(at(*t, sm, (x + 0.99f) / 4, (y + 0.01f) / 4), want, 0);
        }
}

TEST(TextureSample, BilinearWeightsByHand) {
    const auto t = make(4, 4, distinct);
    const Sampler sm = sampler(TextureFilter::Bilinear);
    // (0.3, 0.6): x = 0.7, y = 1.9, so texels (0..1, 1..2) with weights a = 0.7, b = 0.9.
    const glm::dvec4 want =
        0.3 * 0.1 * texel_colour(*t, 0, 0, 1) + 0.7 * 0.1 * texel_colour(*t, 0, 1, 1) +
        0.3 * 0.9 * texel_colour(*t, 0, 0, 2) + 0.7 * 0.9 * texel_colour(*t, 0, 1, 2);
    expect_near(at(*t, sm, 0.3f, 0.6f), want);
    for (float u : {0.2f, 0.5f, 0.61f, 0.8f})
        for (float v : {0.15f, 0.45f, 0.7f, 0.86f})
            expect_near(at(*t, sm, u, v), bilinear_by_hand(*t, 0, u, v));
    // At a texel centre bilinear is that texel.
    expect_near(at(*t, sm, 2.5f / 4, 1.5f / 4), texel_colour(*t, 0, 2, 1));
}

TEST(TextureSample, TrilinearBlendsTwoLevelsByTheFraction) {
    const auto t =
        make(16, 16, [](int x, int y) { return rgba(x * 16, y * 16, (x * y) % 256, 200); });
    const Sampler sm = sampler(TextureFilter::Trilinear);
    for (float lambda : {0.25f, 1.5f, 2.75f}) {
        const int d = static_cast<int>(std::floor(lambda));
        const double f = lambda - d;
        for (float u : {0.33f, 0.52f})
            for (float v : {0.41f, 0.6f}) {
                const glm::dvec4 want =
                    (1 - f) * bilinear_by_hand(*t, d, u, v) + f * bilinear_by_hand(*t, d + 1, u, v);
                SampleCounters c;
                expect_near(sample(*t, sm, u, v, lambda, c), want);
                EXPECT_EQ(c.texels, 8u);
                EXPECT_EQ(c.level_reads[d], 4u);
                EXPECT_EQ(c.level_reads[d + 1], 4u);
            }
    }
    // Past the last level: bilinear in the 1x1 level alone.
    SampleCounters c;
    expect_near(sample(*t, sm, 0.3f, 0.3f, 9.0f, c), texel_colour(*t, 4, 0, 0));
    EXPECT_EQ(c.level_reads[4], 4u);
    EXPECT_EQ(c.texels, 4u);
}

// The level each filter reads at lambda, from the counters.
int level_read(const Texture& t, TextureFilter f, float lambda) {
    SampleCounters c;
    sample(t, sampler(f), 0.4f, 0.4f, lambda, c);
    int level = -1;
    for (int l = 0; l < kMaxMipLevels; ++l)
        if (c.level_reads[l] != 0) {
            EXPECT_EQ(level, -1) << "more than one level read";
            level = l;
        }
    return level;
}

TEST(TextureSample, NearestLevelIsCeilOfLambdaPlusHalfMinusOne) {
    const auto t = make(16, 16, distinct);  // levels 0..4
    for (TextureFilter f : {TextureFilter::Nearest, TextureFilter::Bilinear}) {
        EXPECT_EQ(level_read(*t, f, -3.0f), 0);
        EXPECT_EQ(level_read(*t, f, 0.0f), 0);
        EXPECT_EQ(level_read(*t, f, 0.5f), 0);
        EXPECT_EQ(level_read(*t, f, 0.51f), 1);
        EXPECT_EQ(level_read(*t, f, 1.5f), 1);
        EXPECT_EQ(level_read(*t, f, 1.51f), 2);
        EXPECT_EQ(level_read(*t, f, 3.6f), 4);
        EXPECT_EQ(level_read(*t, f, 100.0f), 4);
        EXPECT_EQ(level_read(*t, f, std::numeric_limits<float>::infinity()), 4);
    }
}

TEST(TextureSample, MagnificationThresholdIsZero) {
    const auto t = make(8, 8, distinct);
    const Sampler tri = sampler(TextureFilter::Trilinear);
    // lambda <= 0: GL_LINEAR in level 0 alone.
    for (float lambda : {-2.0f, 0.0f}) {
        SampleCounters c;
        expect_near(sample(*t, tri, 0.3f, 0.6f, lambda, c), bilinear_by_hand(*t, 0, 0.3, 0.6));
        EXPECT_EQ(c.level_reads[0], 4u);
        EXPECT_EQ(c.texels, 4u);
    }
    // Just above: minification, level 1 blended in by the fraction.
    SampleCounters c;
    sample(*t, tri, 0.3f, 0.6f, 0.001f, c);
    EXPECT_EQ(c.level_reads[0], 4u);
    EXPECT_EQ(c.level_reads[1], 4u);
    // Magnified nearest is GL_NEAREST, one texel.
    SampleCounters n;
    expect_near(sample(*t, sampler(TextureFilter::Nearest), 0.3f, 0.6f, -1.0f, n),
                texel_colour(*t, 0, 2, 4), 0);
    EXPECT_EQ(n.texels, 1u);
}

// Texel columns that nearest and bilinear read at the borders of a 4-wide texture, per mode.
struct BorderCase {
    float u;
    int nearest[3];    // repeat, clamp, mirror
    int i0[3], i1[3];  // bilinear's two columns
    float a;           // bilinear's weight of i1
};

TEST(TextureSample, WrapModesAtTheBorders) {
    const auto t = make(4, 4, distinct);
    const TextureWrap modes[3] = {TextureWrap::Repeat, TextureWrap::Clamp, TextureWrap::Mirror};
    const BorderCase cases[] = {
        // u = -0.1: nearest index -1; bilinear x = -0.9, indices -1 and 0.
        {-0.1f, {3, 0, 0}, {3, 0, 0}, {0, 0, 0}, 0.1f},
        // u = 0: nearest 0; bilinear x = -0.5, indices -1 and 0.
        {0.0f, {0, 0, 0}, {3, 0, 0}, {0, 0, 0}, 0.5f},
        // u = 1: nearest index 4; bilinear x = 3.5, indices 3 and 4.
        {1.0f, {0, 3, 3}, {3, 3, 3}, {0, 3, 3}, 0.5f},
        // u = 1.1: nearest 4; bilinear x = 3.9, indices 3 and 4.
        {1.1f, {0, 3, 3}, {3, 3, 3}, {0, 3, 3}, 0.9f},
        // u = 1.3: nearest 5 (mirror: 2); bilinear x = 4.7, indices 4 and 5.
        {1.3f, {1, 3, 2}, {0, 3, 3}, {1, 3, 2}, 0.7f},
        // u = -0.3: nearest -2 (mirror: 1); bilinear x = -1.7, indices -2 and -1.
        {-0.3f, {2, 0, 1}, {2, 0, 1}, {3, 0, 0}, 0.3f},
    };
    const int row = 2;
    const float v = (row + 0.5f) / 4;
    for (const BorderCase& bc : cases)
        for (int m = 0; m < 3; ++m) {
            SCOPED_TRACE(::testing::Message()
                         << "u = " << bc.u << ", mode " << to_string(modes[m]));
            // Along u (wrap_s), the other axis at a texel centre.
            expect_near(
                at(*t, sampler(TextureFilter::Nearest, modes[m], TextureWrap::Clamp), bc.u, v),
                texel_colour(*t, 0, bc.nearest[m], row), 0);
            const glm::dvec4 want = (1.0 - bc.a) * texel_colour(*t, 0, bc.i0[m], row) +
                                    static_cast<double>(bc.a) * texel_colour(*t, 0, bc.i1[m], row);
            expect_near(
                at(*t, sampler(TextureFilter::Bilinear, modes[m], TextureWrap::Clamp), bc.u, v),
                want, 1e-5);
            // Along v (wrap_t): the same indices, as rows.
            const float u = (row + 0.5f) / 4;
            expect_near(
                at(*t, sampler(TextureFilter::Nearest, TextureWrap::Clamp, modes[m]), u, bc.u),
                texel_colour(*t, 0, row, bc.nearest[m]), 0);
            const glm::dvec4 want_t =
                (1.0 - bc.a) * texel_colour(*t, 0, row, bc.i0[m]) +
                static_cast<double>(bc.a) * texel_colour(*t, 0, row, bc.i1[m]);
            expect_near(
                at(*t, sampler(TextureFilter::Bilinear, TextureWrap::Clamp, modes[m]), u, bc.u),
                want_t, 1e-5);
        }
}

TEST(TextureSample, WrapModesOnAnOddSizedTexture) {
    const auto t = make(5, 3, distinct);
    // Repeat is periodic with the texture, mirror with twice the texture.
    for (float u : {0.1f, 0.37f, 0.5f, 0.93f})
        for (float v : {0.2f, 0.5f, 0.77f}) {
            const Sampler rep = sampler(TextureFilter::Bilinear);
            expect_near(at(*t, rep, u + 3.0f, v - 2.0f), glm::dvec4(at(*t, rep, u, v)), 1e-4);
            const Sampler mir =
                sampler(TextureFilter::Bilinear, TextureWrap::Mirror, TextureWrap::Mirror);
            expect_near(at(*t, mir, -u, v), glm::dvec4(at(*t, mir, u, v)), 1e-4);
            expect_near(at(*t, mir, 2.0f - u, 2.0f + v), glm::dvec4(at(*t, mir, u, v)), 1e-4);
        }
}

TEST(TextureSample, AnisotropicWithOneTapIsTrilinear) {
    const auto t = make(16, 8, distinct);
    const Sampler sm = sampler(TextureFilter::Anisotropic);
    for (float lambda : {-1.0f, 0.0f, 0.7f, 1.5f, 2.2f, 5.0f})
        for (float u : {0.1f, 0.45f, 0.9f}) {
            SampleCounters ca, ct;
            const glm::vec4 a = sample_anisotropic(*t, sm, u, 0.3f, lambda, {0.2f, 0.1f}, 1, ca);
            const glm::vec4 tr = sample(*t, sampler(TextureFilter::Trilinear), u, 0.3f, lambda, ct);
            EXPECT_EQ(a, tr);
            EXPECT_EQ(ca.texels, ct.texels);
        }
}

TEST(TextureSample, AnisotropicAlongAConstantAxisIsTrilinear) {
    // Constant along u: probes spread along u all see the same colours.
    const auto t = make(16, 16, [](int, int y) { return rgba(y * 15, 255 - y * 10, 40, 255); });
    const Sampler sm = sampler(TextureFilter::Anisotropic);
    for (int taps : {2, 5, 16})
        for (float lambda : {0.0f, 0.5f, 1.25f}) {
            SampleCounters c;
            const glm::vec4 a =
                sample_anisotropic(*t, sm, 0.4f, 0.55f, lambda, {0.3f, 0.0f}, taps, c);
            expect_near(a,
                        glm::dvec4(at(*t, sampler(TextureFilter::Trilinear), 0.4f, 0.55f, lambda)),
                        1e-6);
            EXPECT_EQ(c.texels, static_cast<std::uint64_t>(taps) *
                                    (lambda == 0.0f || lambda == 1.0f ? 4 : 8));
        }
}

TEST(TextureSample, AnisotropicAveragesProbesSpreadAlongTheAxis) {
    const auto t = make(16, 16, distinct);
    const Sampler tri = sampler(TextureFilter::Trilinear);
    const glm::vec2 axis(0.2f, -0.08f);
    // Four probes at -3/8, -1/8, 1/8, 3/8 of the axis.
    glm::dvec4 want(0.0);
    for (float k : {-0.375f, -0.125f, 0.125f, 0.375f})
        want += glm::dvec4(at(*t, tri, 0.5f + axis.x * k, 0.5f + axis.y * k, 0.6f)) / 4.0;
    SampleCounters c;
    expect_near(sample_anisotropic(*t, tri, 0.5f, 0.5f, 0.6f, axis, 4, c), want, 1e-5);
    EXPECT_EQ(c.texels, 32u);
}

TEST(TextureSample, NonFiniteInputsStayInsideTheTexture) {
    const auto t = make(5, 3, distinct);
    const float inf = std::numeric_limits<float>::infinity(), nan = std::nanf("");
    for (TextureFilter f :
         {TextureFilter::Nearest, TextureFilter::Bilinear, TextureFilter::Trilinear})
        for (TextureWrap w : {TextureWrap::Repeat, TextureWrap::Clamp, TextureWrap::Mirror})
            for (float u : {nan, inf, -inf, 1e30f, -1e30f, 123456.7f})
                for (float lambda : {nan, -inf, inf, 0.5f}) {
                    const glm::vec4 c = at(*t, sampler(f, w, w), u, u, lambda);
                    for (int k = 0; k < 4; ++k) {
                        EXPECT_GE(c[k], 0.0f);
                        EXPECT_LE(c[k], 1.0f);
                    }
                }
    SampleCounters c;
    sample_anisotropic(*t, sampler(TextureFilter::Anisotropic), 0.5f, 0.5f, 1.0f, {inf, nan}, 16,
                       c);
    EXPECT_EQ(c.texels, 16u * 4u);
}

TEST(TextureSample, StorageIsTiledFourByFour) {
    const auto t = make(5, 3, distinct);
    const Texture::Storage& s = t->storage();
    EXPECT_EQ(s.levels, 3);
    EXPECT_EQ(s.level[0].tiles_x, 2);
    EXPECT_EQ(s.level[1].first_tile, 2u);  // 5x3 fills 2x1 tiles
    EXPECT_EQ(s.bytes(), 4u * 64u);        // 2 tiles + the 2x1 level + the 1x1 level
    // Texel (4, 2) is in the second tile, row 2, column 0.
    EXPECT_EQ(s.tiles[1].texel[2 * 4 + 0], t->texel(0, 4, 2));
    EXPECT_EQ(t->texel(0, 4, 2), distinct(4, 2));
}

TEST(TextureNames, RoundTrip) {
    for (TextureFilter f : {TextureFilter::Nearest, TextureFilter::Bilinear,
                            TextureFilter::Trilinear, TextureFilter::Anisotropic})
        EXPECT_EQ(parse_texture_filter(to_string(f)), f);
    for (TextureWrap w : {TextureWrap::Repeat, TextureWrap::Clamp, TextureWrap::Mirror})
        EXPECT_EQ(parse_texture_wrap(to_string(w)), w);
    for (TextureMode m :
         {TextureMode::Off, TextureMode::Replace, TextureMode::Blend, TextureMode::Decal})
        EXPECT_EQ(parse_texture_mode(to_string(m)), m);
    for (LodRule r : {LodRule::Pixel, LodRule::Primitive})
        EXPECT_EQ(parse_lod_rule(to_string(r)), r);
    EXPECT_EQ(to_string(TextureFilter::Anisotropic), "anisotropic");
    EXPECT_EQ(to_string(TextureWrap::Mirror), "mirror");
    EXPECT_EQ(to_string(TextureMode::Decal), "decal");
    EXPECT_EQ(to_string(LodRule::Primitive), "primitive");
    EXPECT_FALSE(parse_texture_filter("linear"));
    EXPECT_FALSE(parse_texture_wrap("Repeat"));
    EXPECT_FALSE(parse_texture_mode(""));
    EXPECT_FALSE(parse_lod_rule("vertex"));
}

}  // namespace
}  // namespace tessera

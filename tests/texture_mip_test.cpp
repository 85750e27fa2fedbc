// The mip-map chain (sections 1.16, 4.3): level sizes, the box filter in linear light with
// fractional weights for odd sizes, orientation, and the size limits of Texture::create.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

#include "tessera/error.h"
#include "tessera/texture.h"
#include "test_util.h"

namespace tessera {
namespace {

double decode(double c) { return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4); }
double encode(double l) {
    return l <= 0.0031308 ? 12.92 * l : 1.055 * std::pow(l, 1 / 2.4) - 0.055;
}
int encode8(double l) { return static_cast<int>(std::floor(encode(l) * 255.0 + 0.5)); }

int channel(std::uint32_t t, int k) { return static_cast<int>((t >> (8 * k)) & 0xffu); }

// An image as files store it: row 0 at the top.
struct Image {
    int w, h;
    std::vector<std::uint8_t> rgba;
    Image(int width, int height) : w(width), h(height), rgba(static_cast<std::size_t>(w) * h * 4) {}
    std::uint8_t* px(int x, int row) {
        return rgba.data() + (static_cast<std::size_t>(row) * w + x) * 4;
    }
    void set(int x, int row, int r, int g, int b, int a) {
        std::uint8_t* p = px(x, row);
        p[0] = static_cast<std::uint8_t>(r), p[1] = static_cast<std::uint8_t>(g);
        p[2] = static_cast<std::uint8_t>(b), p[3] = static_cast<std::uint8_t>(a);
    }
    std::shared_ptr<const Texture> texture() const { return Texture::create("mip", w, h, rgba); }
};

// The mean of a level in linear light (RGB) and byte units (alpha).
glm::dvec4 linear_mean(const Texture& t, int level) {
    glm::dvec4 sum(0.0);
    const int w = t.level_width(level), h = t.level_height(level);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const std::uint32_t p = t.texel(level, x, y);
            for (int k = 0; k < 3; ++k) sum[k] += decode(channel(p, k) / 255.0);
            sum[3] += channel(p, 3);
        }
    return sum / static_cast<double>(w * h);
}

// A deterministic scramble for test texels.
std::uint32_t lcg(std::uint32_t& s) {
    s = s * 1664525u + 1013904223u;
    return s >> 24;
}

TEST(TextureMip, LevelSizesHalveDownToOne) {
    const struct {
        int w, h;
        std::vector<std::pair<int, int>> sizes;
    } cases[] = {
        {16, 16, {{16, 16}, {8, 8}, {4, 4}, {2, 2}, {1, 1}}},
        {5, 3, {{5, 3}, {2, 1}, {1, 1}}},
        {7, 1, {{7, 1}, {3, 1}, {1, 1}}},
        {1, 9, {{1, 9}, {1, 4}, {1, 2}, {1, 1}}},
        {1, 1, {{1, 1}}},
    };
    for (const auto& c : cases) {
        const auto t = Image(c.w, c.h).texture();
        ASSERT_EQ(t->levels(), static_cast<int>(c.sizes.size())) << c.w << "x" << c.h;
        for (int l = 0; l < t->levels(); ++l) {
            EXPECT_EQ(t->level_width(l), c.sizes[l].first);
            EXPECT_EQ(t->level_height(l), c.sizes[l].second);
        }
    }
    EXPECT_EQ(Image(kMaxTextureSize, 1).texture()->levels(), kMaxMipLevels);
}

TEST(TextureMip, ConstantTextureStaysConstantExactly) {
    for (auto [w, h] : {std::pair{16, 16}, {5, 3}, {7, 1}, {13, 9}, {1, 6}, {33, 17}}) {
        Image img(w, h);
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) img.set(x, y, 37, 200, 123, 77);
        const auto t = img.texture();
        for (int l = 0; l < t->levels(); ++l)
            for (int y = 0; y < t->level_height(l); ++y)
                for (int x = 0; x < t->level_width(l); ++x)
                    ASSERT_EQ(t->texel(l, x, y), 37u | 200u << 8 | 123u << 16 | 77u << 24)
                        << w << "x" << h << " level " << l << " (" << x << ", " << y << ")";
    }
}

TEST(TextureMip, AveragesInLinearLight) {
    // Black and white average to half the light, sRGB 188, not 128; alpha averages linearly.
    Image img(2, 1);
    img.set(0, 0, 0, 0, 0, 0);
    img.set(1, 0, 255, 255, 255, 255);
    const auto t = img.texture();
    const std::uint32_t p = t->texel(1, 0, 0);
    EXPECT_EQ(channel(p, 0), encode8(0.5));
    EXPECT_EQ(channel(p, 0), 188);
    EXPECT_EQ(channel(p, 3), 128);  // 127.5 rounds up
}

TEST(TextureMip, CheckerboardConvergesToItsMean) {
    const int c1[4] = {230, 30, 60, 255}, c2[4] = {20, 90, 200, 100};
    int mean[4];
    for (int k = 0; k < 3; ++k)
        mean[k] = encode8((decode(c1[k] / 255.0) + decode(c2[k] / 255.0)) / 2);
    mean[3] = (c1[3] + c2[3] + 1) / 2;
    for (int square : {1, 8}) {
        Image img(64, 64);
        for (int y = 0; y < 64; ++y)
            for (int x = 0; x < 64; ++x) {
                const int* c = ((x / square + y / square) % 2 == 0) ? c1 : c2;
                img.set(x, y, c[0], c[1], c[2], c[3]);
            }
        const auto t = img.texture();
        const int last = t->levels() - 1;
        ASSERT_EQ(last, 6);
        // From the level where a texel covers a whole pair of squares on, every texel is the mean.
        const int from = square == 1 ? 1 : 4;
        for (int l = from; l <= last; ++l)
            for (int y = 0; y < t->level_height(l); ++y)
                for (int x = 0; x < t->level_width(l); ++x)
                    for (int k = 0; k < 4; ++k)
                        EXPECT_NEAR(channel(t->texel(l, x, y), k), mean[k], 1)
                            << "square " << square << " level " << l << " channel " << k;
    }
}

TEST(TextureMip, FractionalBoxWeightsForOddSizes) {
    // 5 -> 2: texel 0 covers source [0, 2.5): weights 0.4, 0.4, 0.2; texel 1 [2.5, 5): 0.2, 0.4,
    // 0.4. One white texel in the middle of black gives 0.2 of its light to each.
    Image img(5, 1);
    for (int x = 0; x < 5; ++x) img.set(x, 0, 0, 0, 0, 255);
    img.set(2, 0, 255, 0, 0, 0);
    img.set(4, 0, 0, 255, 0, 255);
    const auto t = img.texture();
    ASSERT_EQ(t->level_width(1), 2);
    const std::uint32_t a = t->texel(1, 0, 0), b = t->texel(1, 1, 0);
    EXPECT_NEAR(channel(a, 0), encode8(0.2), 1);
    EXPECT_NEAR(channel(b, 0), encode8(0.2), 1);
    EXPECT_EQ(channel(a, 1), 0);
    EXPECT_NEAR(channel(b, 1), encode8(0.4), 1);
    EXPECT_NEAR(channel(a, 3), 0.8 * 255, 0.5 + 1e-9);
    EXPECT_NEAR(channel(b, 3), 0.8 * 255, 0.5 + 1e-9);
    // 1x1: the mean of all five, in linear light.
    const std::uint32_t m = t->texel(2, 0, 0);
    EXPECT_NEAR(channel(m, 0), encode8(0.2), 1);
    EXPECT_NEAR(channel(m, 1), encode8(0.2), 1);
    EXPECT_NEAR(channel(m, 3), 0.8 * 255, 0.5 + 1e-9);
}

TEST(TextureMip, OddSizesKeepTheMeanAtEveryLevel) {
    for (auto [w, h] : {std::pair{5, 3}, {7, 1}, {1, 7}, {13, 9}, {9, 17}, {255, 3}, {31, 33}}) {
        // A ramp along x plus noise: losing an edge column or row would shift the mean visibly.
        Image img(w, h);
        std::uint32_t s = static_cast<std::uint32_t>(w * 131 + h);
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                const int ramp = w > 1 ? 255 * x / (w - 1) : 128;
                img.set(x, y, ramp, static_cast<int>(lcg(s)), (ramp + static_cast<int>(lcg(s))) / 2,
                        static_cast<int>(lcg(s)));
            }
        const auto t = img.texture();
        const glm::dvec4 m0 = linear_mean(*t, 0);
        for (int l = 1; l < t->levels(); ++l) {
            const glm::dvec4 m = linear_mean(*t, l);
            // Each texel's 8-bit rounding moves linear light by at most half a step of the
            // steepest part of the sRGB curve (2.3 / 255 / 2); alpha by half a unit.
            for (int k = 0; k < 3; ++k)
                EXPECT_NEAR(m[k], m0[k], 2.3 / 255 / 2)
                    << w << "x" << h << " level " << l << " ch " << k;
            EXPECT_NEAR(m[3], m0[3], 0.5) << w << "x" << h << " level " << l;
        }
    }
}

TEST(TextureMip, TopRowOfTheImageIsTheLastTexelRow) {
    Image img(3, 4);
    for (int row = 0; row < 4; ++row)
        for (int x = 0; x < 3; ++x) img.set(x, row, row * 10, x * 10, 0, 255);
    const auto t = img.texture();
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 3; ++x) {
            EXPECT_EQ(channel(t->texel(0, x, y), 0), (3 - y) * 10);
            EXPECT_EQ(channel(t->texel(0, x, y), 1), x * 10);
        }
}

TEST(TextureMip, CreateRefusesBadSizes) {
    const std::vector<std::uint8_t> none;
    for (const auto& size :
         {std::pair{0, 4}, {4, 0}, {-1, 3}, {kMaxTextureSize + 1, 1}, {1, 100000}}) {
        // Not a structured binding: clang 14 cannot capture those in a lambda.
        const int w = size.first, h = size.second;
        const std::string msg = error_message([&] { Texture::create("brick.png", w, h, none); });
        EXPECT_EQ(msg.rfind("brick.png: ", 0), 0u) << msg;
        EXPECT_NE(msg.find("out of range"), std::string::npos) << msg;
    }
    const std::string msg =
        error_message([&] { Texture::create("brick.png", 2, 2, std::vector<std::uint8_t>(15)); });
    EXPECT_EQ(msg.rfind("brick.png: ", 0), 0u) << msg;
    EXPECT_THROW(Image(2, 2).texture()->texel(0, 2, 0), std::out_of_range);
    EXPECT_THROW(Image(2, 2).texture()->level_width(2), std::out_of_range);
}

}  // namespace
}  // namespace tessera

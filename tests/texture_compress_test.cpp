// Compressed textures (docs/textures.md, Compressed textures): the BC1 and BC3 decoders against
// libsquish's decoder, a BC7 block laid out here bit by bit from the specification, the encoders'
// quality (PSNR) on a photograph, sampling through the decoded-block cache against bilinear
// filtering by hand, the cache's counts, .dds files, and the scene key. Mesa's decoders are the
// other oracle: tests/reference/texture_reference_test.cpp, CompressedBlocks.
#include <gtest/gtest.h>
#include <squish.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <random>
#include <vector>

#include "raster/texture_block.h"
#include "raster/texture_sample.h"
#include "raster/texture_storage.h"
#include "tessera/error.h"
#include "tessera/loaders.h"
#include "test_util.h"

namespace tessera {
namespace {

std::uint32_t channel(std::uint32_t t, int k) { return (t >> (8 * k)) & 0xFF; }

// Random blocks decoded by tessera and by libsquish (its own integer arithmetic, the same
// rounding, written independently): exactly equal.
void expect_as_squish(TextureFormat format, int flags, int bytes) {
    std::mt19937 rng(7);
    int wrong = 0;
    for (int k = 0; k < 2000; ++k) {
        std::uint8_t block[16];
        for (int i = 0; i < bytes; ++i) block[i] = static_cast<std::uint8_t>(rng());
        std::uint32_t ours[16];
        decode_block(format, block, ours);
        std::uint8_t theirs[64];
        squish::Decompress(theirs, block, flags);
        for (int i = 0; i < 16; ++i)
            for (int c = 0; c < 4; ++c)
                if (channel(ours[i], c) != theirs[4 * i + c] && wrong++ < 5)
                    ADD_FAILURE() << "block " << k << " texel " << i << " channel " << c << ": "
                                  << channel(ours[i], c) << " vs " << int(theirs[4 * i + c]);
    }
    EXPECT_EQ(wrong, 0);
}

TEST(CompressedBlocks, Bc1DecodesAsLibsquish) {
    expect_as_squish(TextureFormat::BC1, squish::kDxt1, 8);
}
TEST(CompressedBlocks, Bc3DecodesAsLibsquish) {
    expect_as_squish(TextureFormat::BC3, squish::kDxt5, 16);
}

// BC1 by hand: red (0xF800) and blue (0x001F), four colours, texel i takes index i % 4.
TEST(CompressedBlocks, Bc1HandBlock) {
    const std::uint8_t block[8] = {0x00, 0xF8, 0x1F, 0x00, 0xE4, 0xE4, 0xE4, 0xE4};
    std::uint32_t t[16];
    decode_bc1(block, t);
    // 0xE4 = indices 0, 1, 2, 3 from the low bits; 31 widens to 255; (2*255 + 0) / 3 = 170.
    const std::uint32_t want[4] = {0xFF0000FF, 0xFFFF0000, 0xFF5500AA, 0xFFAA0055};
    for (int i = 0; i < 16; ++i) EXPECT_EQ(t[i], want[i % 4]) << i;
}

// BC7 mode 6 laid out from the specification's table: mode bits 0000001, then R0 R1 G0 G1 B0 B1
// A0 A1 (7 bits each), P0 P1, then 16 indices of 4 bits (texel 0's of 3). Endpoints 0 (p 0) and
// 255 (q 127, p 1) in every channel; texel i has index i (texel 0: 0): its value is
// (64 - w) * 0 + w * 255 + 32 >> 6 for the 4-bit weight w = table 114's entry i.
TEST(CompressedBlocks, Bc7Mode6HandBlock) {
    std::uint8_t block[16] = {};
    int pos = 0;
    const auto put = [&](std::uint32_t v, int n) {
        for (int i = 0; i < n; ++i, ++pos)
            if (v >> i & 1) block[pos / 8] |= static_cast<std::uint8_t>(1 << (pos % 8));
    };
    put(0x40, 7);
    for (int c = 0; c < 4; ++c) {
        put(0, 7);
        put(127, 7);
    }
    put(0, 1);
    put(1, 1);
    put(0, 3);
    for (int i = 1; i < 16; ++i) put(static_cast<std::uint32_t>(i), 4);
    ASSERT_EQ(pos, 128);
    const int weight[16] = {0, 4, 9, 13, 17, 21, 26, 30, 34, 38, 43, 47, 51, 55, 60, 64};
    std::uint32_t t[16];
    decode_bc7(block, t);
    for (int i = 0; i < 16; ++i) {
        const std::uint32_t v = (weight[i] * 255 + 32) >> 6;
        EXPECT_EQ(t[i], v | v << 8 | v << 16 | v << 24) << i;
    }
}

// A 64x64 crop of a photograph (cracked ground, assimp-testmodels), RGBA8, as a texture.
std::shared_ptr<const Texture> photo() {
    const auto full = load_texture("/usr/share/assimp/models/IRRMesh/crackedground_1-6.jpg");
    constexpr int n = 64;
    std::vector<std::uint8_t> rgba(n * n * 4);
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x)
            for (int k = 0; k < 4; ++k)
                rgba[(static_cast<std::size_t>(n - 1 - y) * n + x) * 4 + k] =
                    static_cast<std::uint8_t>(full->texel(0, x + 100, y + 100) >> (8 * k));
    return Texture::create("photo", n, n, rgba);
}

// The photograph and its three encodings, made once for the tests that read them.
struct Encoded {
    std::shared_ptr<const Texture> src, bc1, bc3, bc7;
};
const Encoded& encoded() {
    static const Encoded e = [] {
        Encoded x;
        x.src = photo();
        x.bc1 = Texture::compress(x.src, TextureFormat::BC1);
        x.bc3 = Texture::compress(x.src, TextureFormat::BC3);
        x.bc7 = Texture::compress(x.src, TextureFormat::BC7);
        return x;
    }();
    return e;
}

// PSNR of level `l` of b against a, over R, G, B.
double psnr(const Texture& a, const Texture& b, int l) {
    double se = 0;
    const int w = a.level_width(l), h = a.level_height(l);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            for (int k = 0; k < 3; ++k) {
                const double d =
                    double(channel(a.texel(l, x, y), k)) - double(channel(b.texel(l, x, y), k));
                se += d * d;
            }
    const double mse = se / (3.0 * w * h);
    return 10.0 * std::log10(255.0 * 255.0 / mse);
}

// The simplest legal encodings, worked here: each 4x4 block's endpoints the corners of its
// colours' bounding box at the format's endpoint precision, each texel the nearest colour of the
// palette they make. An encoder searches for its endpoints and this does not, so over an image it
// must do at least as well: the baselines' PSNR are the thresholds, not figures the encoders once
// reached. BC1: RGB565 endpoints (5 and 6 bits widened by repeating the top bits), the two
// colours between at 1/3 and 2/3 (the opaque four-colour palette). BC7 mode 6: RGBA endpoints of
// 7 bits and a p bit each (the four p choices, the best by RGBA error, which the encoder also
// minimises), 16 weights. PSNR over R, G, B of both.
struct Baseline {
    double bc1 = 0, bc7 = 0;  // PSNR over R, G, B
};

Baseline baseline_psnr(const Texture& src, int l) {
    const int w = src.level_width(l), h = src.level_height(l);
    const int weight[16] = {0, 4, 9, 13, 17, 21, 26, 30, 34, 38, 43, 47, 51, 55, 60, 64};
    double se1 = 0, se7 = 0;
    for (int by = 0; by < h; by += 4)
        for (int bx = 0; bx < w; bx += 4) {
            int px[16][4], n = 0, lo[4] = {255, 255, 255, 255}, hi[4] = {0, 0, 0, 0};
            for (int y = by; y < std::min(by + 4, h); ++y)
                for (int x = bx; x < std::min(bx + 4, w); ++x, ++n)
                    for (int k = 0; k < 4; ++k) {
                        px[n][k] = static_cast<int>(channel(src.texel(l, x, y), k));
                        lo[k] = std::min(lo[k], px[n][k]);
                        hi[k] = std::max(hi[k], px[n][k]);
                    }
            // Each texel's nearest palette entry over the channels the format fits (BC1 RGB,
            // BC7 RGBA, as the encoders measure): the squared errors over those and over RGB.
            struct Error {
                double fitted = 0, rgb = 0;
            };
            const auto nearest = [&](const std::vector<std::array<int, 4>>& palette, int chans) {
                Error total;
                for (int i = 0; i < n; ++i) {
                    double best = 1e30, best_rgb = 0;
                    for (const auto& c : palette) {
                        double d = 0, rgb = 0;
                        for (int k = 0; k < chans; ++k) {
                            const double e = px[i][k] - c[k];
                            d += e * e;
                            if (k < 3) rgb += e * e;
                        }
                        if (d < best) best = d, best_rgb = rgb;
                    }
                    total.fitted += best;
                    total.rgb += best_rgb;
                }
                return total;
            };
            const auto widen = [](int v, int bits) {
                const int q = (v * ((1 << bits) - 1) + 127) / 255;
                return q << (8 - bits) | q >> (2 * bits - 8);
            };
            std::array<int, 4> e0{}, e1{};
            for (int k = 0; k < 3; ++k) {
                e0[k] = widen(hi[k], k == 1 ? 6 : 5);
                e1[k] = widen(lo[k], k == 1 ? 6 : 5);
            }
            std::vector<std::array<int, 4>> p1 = {e0, e1, {}, {}};
            for (int k = 0; k < 3; ++k) {
                p1[2][k] = (2 * e0[k] + e1[k]) / 3;
                p1[3][k] = (e0[k] + 2 * e1[k]) / 3;
            }
            se1 += nearest(p1, 3).rgb;
            Error best7{1e30, 0};
            for (int p0 = 0; p0 < 2; ++p0)
                for (int q1 = 0; q1 < 2; ++q1) {
                    std::array<int, 4> a{}, b{};
                    for (int k = 0; k < 4; ++k) {
                        a[k] = std::clamp((lo[k] - p0 + 1) / 2, 0, 127) << 1 | p0;
                        b[k] = std::clamp((hi[k] - q1 + 1) / 2, 0, 127) << 1 | q1;
                    }
                    std::vector<std::array<int, 4>> p7(16);
                    for (int i = 0; i < 16; ++i)
                        for (int k = 0; k < 4; ++k)
                            p7[i][k] = ((64 - weight[i]) * a[k] + weight[i] * b[k] + 32) >> 6;
                    if (const Error e = nearest(p7, 4); e.fitted < best7.fitted) best7 = e;
                }
            se7 += best7.rgb;
        }
    const auto to_psnr = [&](double se) {
        return 10.0 * std::log10(255.0 * 255.0 * 3.0 * w * h / std::max(se, 1e-9));
    };
    return {to_psnr(se1), to_psnr(se7)};
}

// Level l of src through libsquish's range fit (endpoints at the extremes of the colours' principal
// axis, no search), decoded by libsquish: PSNR over R, G, B. The cluster fit tessera asks for
// searches the orderings of the colours along that axis, so over an image it must do better.
double squish_range_fit_psnr(const Texture& src, int l) {
    const int w = src.level_width(l), h = src.level_height(l);
    double se = 0;
    for (int by = 0; by < h; by += 4)
        for (int bx = 0; bx < w; bx += 4) {
            std::uint8_t rgba[64] = {}, out[64];
            int mask = 0;
            for (int i = 0; i < 16; ++i) {
                const int x = bx + i % 4, y = by + i / 4;
                if (x >= w || y >= h) continue;
                mask |= 1 << i;
                for (int k = 0; k < 4; ++k)
                    rgba[4 * i + k] = static_cast<std::uint8_t>(channel(src.texel(l, x, y), k));
            }
            std::uint8_t block[8];
            squish::CompressMasked(rgba, mask, block, squish::kDxt1 | squish::kColourRangeFit);
            squish::Decompress(out, block, squish::kDxt1);
            for (int i = 0; i < 16; ++i)
                if (mask >> i & 1)
                    for (int k = 0; k < 3; ++k) {
                        const double d = double(rgba[4 * i + k]) - double(out[4 * i + k]);
                        se += d * d;
                    }
        }
    return 10.0 * std::log10(255.0 * 255.0 * 3.0 * w * h / std::max(se, 1e-9));
}

TEST(CompressedTextures, EncodersBeatTheBoundingBoxEncodingOfAPhotograph) {
    const Encoded& e = encoded();
    const double bc1 = psnr(*e.src, *e.bc1, 0);
    const double bc3 = psnr(*e.src, *e.bc3, 0);
    const double bc7 = psnr(*e.src, *e.bc7, 0);
    const Baseline base = baseline_psnr(*e.src, 0);
    std::cout << "[psnr] photo 64x64: bc1 " << bc1 << " dB, bc3 " << bc3 << " dB, bc7 " << bc7
              << " dB; bounding-box encodings: bc1 " << base.bc1 << " dB, bc7 " << base.bc7
              << " dB\n";
    EXPECT_GE(bc1, base.bc1);
    EXPECT_GE(bc3, base.bc1);  // the same colour fit; alpha is 255 throughout
    EXPECT_GT(bc1, squish_range_fit_psnr(*e.src, 0));
    EXPECT_GE(bc7, base.bc7);
    EXPECT_GT(bc7, bc1);  // 7-bit endpoints and 16 steps against 5-6 bits and 4
}

// Every level is encoded, each at least as well as its bounding-box encoding, and the compressed
// chain keeps the source's sizes.
TEST(CompressedTextures, EveryLevelIsEncodedCloseToTheSource) {
    const auto& src = encoded().src;
    const auto& c = encoded().bc7;
    EXPECT_EQ(c->format(), TextureFormat::BC7);
    ASSERT_EQ(c->levels(), src->levels());
    for (int l = 0; l < c->levels(); ++l) {
        EXPECT_EQ(c->level_width(l), src->level_width(l));
        EXPECT_GE(psnr(*src, *c, l), baseline_psnr(*src, l).bc7) << "level " << l;
    }
    // 64 -> 1: blocks per level 256, 64, 16, 4, 1, 1, 1 of 16 bytes.
    EXPECT_EQ(c->storage().bytes(), (256 + 64 + 16 + 4 + 1 + 1 + 1) * 16u);
}

glm::dvec4 texel_colour(const Texture& t, int level, int x, int y) {
    const std::uint32_t p = t.texel(level, x, y);
    return glm::dvec4(channel(p, 0), channel(p, 1), channel(p, 2), channel(p, 3)) / 255.0;
}

// Bilinear filtering of a compressed texture is bilinear filtering of its decoded texels
// (texel(), which decodes a block on its own, outside the cache), evaluated here in double.
TEST(CompressedTextures, SamplingFiltersTheDecodedTexels) {
    const auto& c = encoded().bc1;
    Sampler sm;
    sm.filter = TextureFilter::Bilinear;
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> uv(0.1, 0.9);  // no wrap down to level 3 (8x8)
    SampleCounters counters;
    for (int k = 0; k < 500; ++k) {
        const int l = k % 4;
        const double u = uv(rng), v = uv(rng);
        const glm::vec4 got = sample(*c, sm, float(u), float(v), float(l), counters);
        const double x = float(u) * c->level_width(l) - 0.5,
                     y = float(v) * c->level_height(l) - 0.5;
        const int i = int(std::floor(x)), j = int(std::floor(y));
        const double a = x - i, b = y - j;
        const glm::dvec4 want = (1 - a) * (1 - b) * texel_colour(*c, l, i, j) +
                                a * (1 - b) * texel_colour(*c, l, i + 1, j) +
                                (1 - a) * b * texel_colour(*c, l, i, j + 1) +
                                a * b * texel_colour(*c, l, i + 1, j + 1);
        for (int ch = 0; ch < 4; ++ch) EXPECT_NEAR(got[ch], want[ch], 1e-5) << k;
    }
    EXPECT_EQ(counters.compressed_texels, counters.texels);
    EXPECT_EQ(counters.blocks.hits + counters.blocks.misses, counters.texels);
    EXPECT_EQ(counters.blocks.bytes_read, counters.blocks.misses * 8);
}

// The cache: the same texel twice is one miss and one hit. In a 512-texel-wide texture a block
// and the one below it are 128 blocks apart, the cache's size: a map by index modulo 128 would
// put them in one entry and evict the first; the hashed map keeps both, so going back to the
// first is a hit.
TEST(CompressedTextures, DecodedBlockCacheCounts) {
    const auto c = Texture::from_blocks("t", TextureFormat::BC3, 512, 8,
                                        {std::vector<std::uint8_t>(128 * 2 * 16, 0x55)});
    Sampler sm;
    sm.filter = TextureFilter::Nearest;
    SampleCounters n;
    const float top = 6.5f / 8, bottom = 1.5f / 8;  // texel rows 6 and 1: two rows of blocks
    sample(*c, sm, 0.5f, top, 0.0f, n);
    EXPECT_EQ(n.blocks.misses, 1u);
    sample(*c, sm, 0.5f, top, 0.0f, n);
    EXPECT_EQ(n.blocks.hits, 1u);
    sample(*c, sm, 0.5f, bottom, 0.0f, n);
    sample(*c, sm, 0.5f, top, 0.0f, n);
    EXPECT_EQ(n.blocks.misses, 2u);
    EXPECT_EQ(n.blocks.hits, 2u);
    EXPECT_EQ(n.blocks.bytes_read, 32u);
}

// ---- .dds files --------------------------------------------------------------------------------

// A .dds file laid out from Microsoft's DDS_HEADER documentation: "DDS ", dwSize 124 at 4,
// dwFlags at 8, dwHeight 12, dwWidth 16, dwMipMapCount 28, the pixel format at 76 (dwSize 32,
// dwFlags 80 with DDPF_FOURCC 0x4, dwFourCC 84), dwCaps2 at 112; data from 128.
std::string dds(int w, int h, const char* fourcc, int mips, std::uint32_t caps2,
                const std::vector<std::uint8_t>& data) {
    std::string f(128, '\0');
    const auto put = [&](int at, std::uint32_t v) {
        for (int k = 0; k < 4; ++k) f[at + k] = static_cast<char>(v >> (8 * k));
    };
    f.replace(0, 4, "DDS ");
    put(4, 124);
    put(8, 0x1 | 0x2 | 0x4 | 0x1000 | (mips ? 0x20000 : 0));
    put(12, static_cast<std::uint32_t>(h));
    put(16, static_cast<std::uint32_t>(w));
    put(28, static_cast<std::uint32_t>(mips));
    put(76, 32);
    put(80, 0x4);
    f.replace(84, 4, fourcc);
    put(112, caps2);
    f.append(data.begin(), data.end());
    return f;
}

std::vector<std::uint8_t> random_bytes(std::size_t n) {
    std::mt19937 rng(11);
    std::vector<std::uint8_t> v(n);
    for (auto& b : v) b = static_cast<std::uint8_t>(rng());
    return v;
}

// An 8x8 BC1 file with level 0 only: the file's first block is the picture's top-left corner,
// so texel(0, x, 7 - r) is its texel r * 4 + x; the chain is completed down to 1x1.
TEST(DdsFiles, Bc1LevelZeroIsReadAndTheChainCompleted) {
    const auto blocks = random_bytes(4 * 8);
    const std::string dir = make_temp_dir();
    const std::string path = write_file(dir, "t.dds", dds(8, 8, "DXT1", 1, 0, blocks));
    const auto t = load_texture(path);
    EXPECT_EQ(t->format(), TextureFormat::BC1);
    EXPECT_EQ(t->levels(), 4);
    std::uint32_t first[16], second[16];
    decode_bc1(blocks.data(), first);
    decode_bc1(blocks.data() + 8, second);
    for (int r = 0; r < 4; ++r)
        for (int x = 0; x < 4; ++x) {
            EXPECT_EQ(t->texel(0, x, 7 - r), first[r * 4 + x]);
            EXPECT_EQ(t->texel(0, x + 4, 7 - r), second[r * 4 + x]);
        }
}

TEST(DdsFiles, BadFilesAreRefusedInOneLine) {
    const std::string dir = make_temp_dir();
    const auto refused = [&](const std::string& name, const std::string& bytes,
                             const std::string& why) {
        const std::string path = write_file(dir, name, bytes);
        const std::string m = error_message([&] { load_texture(path); });
        EXPECT_NE(m.find(path + ": cannot read DDS: " + why), std::string::npos) << m;
        EXPECT_EQ(m.find('\n'), std::string::npos) << m;
    };
    refused("short.dds", dds(8, 8, "DXT1", 1, 0, random_bytes(31)), "the file has 159 bytes");
    refused("cube.dds", dds(8, 8, "DXT1", 1, 0x200, random_bytes(32)), "cube maps");
    refused("ati2.dds", dds(8, 8, "ATI2", 1, 0, random_bytes(64)), "FourCC is not");
    refused("mips.dds", dds(8, 8, "DXT5", 5, 0, random_bytes(1000)), "5 mip levels for 8x8");
    refused("huge.dds", dds(20000, 8, "DXT5", 1, 0, {}), "size 20000x8 is out of range");
    refused("header.dds", dds(8, 8, "DXT1", 1, 0, {}).substr(0, 100), "the header is truncated");
}

// ---- the scene key -----------------------------------------------------------------------------

TEST(CompressedTextures, SceneKeyChoosesTheFormat) {
    const std::string scene = R"({"viewport": {"width": 16, "height": 16},
        "textures": [{"name": "t", "procedural": "stone", "size": 32, "format": "bc7"}],
        "materials": [{"name": "m", "texture": "t"}],
        "objects": [{"mesh": {"generator": "plane"}, "material": "m"}]})";
    const std::string path = write_temp_file("s.json", scene);
    const Scene s = load_scene(path);
    ASSERT_TRUE(s.materials.back().texture);
    EXPECT_EQ(s.materials.back().texture->format(), TextureFormat::BC7);

    std::string bad = scene;
    bad.replace(bad.find("bc7"), 3, "bc9");
    const std::string bad_path = write_temp_file("bad.json", bad);
    const std::string m = error_message([&] { load_scene(bad_path); });
    EXPECT_NE(
        m.find("textures[0].format: unknown value 'bc9' (expected rgba8, bc1, bc3, bc7 or trec)"),
        std::string::npos)
        << m;
}

}  // namespace
}  // namespace tessera

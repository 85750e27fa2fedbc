// The vector kernels against their scalar references, bit for bit, on every SIMD target this
// machine runs (tessera/simd.h): random triangles of every size (each kernel has a path for small
// and for large ones), every depth function, chunks of every size, with and without depth clip.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "random_primitives.h"
#include "raster/blend.h"
#include "raster/coverage.h"
#include "raster/depth_check.h"
#include "raster/fragment.h"
#include "raster/framebuffer.h"
#include "raster/setup.h"
#include "raster/shade.h"
#include "raster/surface.h"
#include "raster/texture_sample.h"
#include "tessera/loaders.h"
#include "tessera/simd.h"
#include "test_util.h"

namespace tessera {
namespace {

// The bound the 32-bit kernels rely on: for a primitive setup marks small, every edge value over
// its box, 17 pixels past its right side and at samples up to the largest margin around, is below
// 2^30 in magnitude. Checked on the worst shapes (vertices at the limit, edges near the axes) and
// random ones anywhere in a large viewport.
TEST(SimdKernels, SmallPrimitivesEdgeValuesFitIn30Bits) {
    std::mt19937 rng(9);
    std::uniform_real_distribution<float> pos(0.0f, 8000.0f), spread(0.0f, 64.0f),
        tiny(-0.01f, 0.01f);
    const int margin = sample_pattern(Antialias::ABuffer16).margin;
    int small = 0;
    for (int trial = 0; trial < 20000; ++trial) {
        const float x = pos(rng), y = pos(rng);
        ScreenVertex v[3];
        if (trial % 2) {  // a right triangle with 64-pixel legs along the axes, any orientation
            const float sx = trial % 4 == 1 ? 64.0f : -64.0f, sy = trial % 8 < 4 ? 64.0f : -64.0f;
            v[0] = {x, y, 0.5f, 1};
            v[1] = {x + sx + tiny(rng), y + tiny(rng), 0.5f, 1};
            v[2] = {x + tiny(rng), y + sy + tiny(rng), 0.5f, 1};
        } else {
            for (ScreenVertex& s : v) s = {x + spread(rng), y + spread(rng), 0.5f, 1};
        }
        VertexAttributes a[3] = {};
        SetupParams params;
        params.width = params.height = 8192;
        params.sample_margin = margin;
        Primitive p{};
        if (setup_triangle(v, a, nullptr, nullptr, params, p) != SetupResult::Ok || !p.small)
            continue;
        ++small;
        for (const EdgeFunction& e : p.edge) {
            const std::int64_t reach = e.reach(margin);
            for (int px : {p.xmin, p.xmax + 17})
                for (int py : {p.ymin, p.ymax}) {
                    const std::int64_t value = e.at(px, py);
                    ASSERT_LT(std::abs(value) + reach, std::int64_t{1} << 30) << "trial " << trial;
                }
        }
    }
    EXPECT_GT(small, 9000);
}

TEST(SimdKernels, DepthCheckIsTheScalarReferenceBitForBit) {
    const DepthFunc funcs[] = {DepthFunc::Never,        DepthFunc::Less,    DepthFunc::Equal,
                               DepthFunc::LessEqual,    DepthFunc::Greater, DepthFunc::NotEqual,
                               DepthFunc::GreaterEqual, DepthFunc::Always};
    for_each_simd_target([&] {
        RandomPrimitives random;
        std::mt19937 rng(5);
        const int sizes[] = {8, 16, 32, 64, 128};
        int tested = 0;
        for (int trial = 0; trial < 300; ++trial) {
            const int size = sizes[trial % 5];
            const ChunkRect rect = random_chunk(rng, size);
            if (rect.w <= 0 || rect.h <= 0) continue;
            const std::size_t n = static_cast<std::size_t>(size) * size + kMaxSimdLanes;
            std::vector<float> depth_a(n, 1.0f), depth_b(n, 1.0f);
            std::vector<std::uint32_t> id_a(n, kNoPrimitive), id_b(n, kNoPrimitive);
            DepthChunk a{rect, depth_a.data(), id_a.data(), 1},
                b{rect, depth_b.data(), id_b.data(), 1};
            const DepthFunc func = funcs[trial % 8];
            const bool clip = trial % 3 == 0;
            DepthCheckCounters ca, cb;
            for (std::uint32_t id = 0; id < 40; ++id) {
                Primitive p{};
                if (!random.next(p)) continue;
                // Every other primitive drawn with Less, so that Equal and the rest meet depths
                // a primitive wrote.
                const DepthFunc f = id % 2 ? func : DepthFunc::Less;
                depth_check(p, id, f, clip, a, ca);
                depth_check_scalar(p, id, f, clip, b, cb);
            }
            ASSERT_EQ(0, std::memcmp(depth_a.data(), depth_b.data(), n * sizeof(float)))
                << "trial " << trial;
            ASSERT_EQ(id_a, id_b) << "trial " << trial;
            ASSERT_EQ(ca.rasterized, cb.rasterized) << "trial " << trial;
            ASSERT_EQ(ca.passed, cb.passed) << "trial " << trial;
            tested += ca.rasterized > 0;
        }
        EXPECT_GT(tested, 150);
    });
}

// The frame buffer's quantization: every channel as quantize() gives it, including values outside
// [0, 1], exactly 0.5/255 apart and the edges of the rounding, for every chunk width.
TEST(SimdKernels, WriteChunkQuantizesAsQuantize) {
    for_each_simd_target([] {
        std::mt19937 rng(3);
        std::uniform_real_distribution<float> c(-0.2f, 1.2f);
        std::vector<glm::vec4> colours(128 * 128);
        for (std::size_t i = 0; i < colours.size(); ++i) {
            glm::vec4& v = colours[i];
            v = {c(rng), c(rng), c(rng), c(rng)};
            if (i % 7 == 0) v.x = static_cast<float>(i % 256) / 255.0f;            // exact levels
            if (i % 11 == 0) v.y = (static_cast<float>(i % 255) + 0.5f) / 255.0f;  // ties
        }
        std::vector<float> depth(128 * 128, 0.25f);
        for (int w : {1, 5, 8, 13, 16, 31, 32, 128}) {
            const int h = 3;
            std::vector<std::uint8_t> rgba(static_cast<std::size_t>(w + 7) * h * 4, 0xAB);
            std::vector<float> fb_depth(static_cast<std::size_t>(w + 7) * h, 9.0f);
            const FrameTarget fb{rgba.data(), fb_depth.data(), w + 7, h};
            const ColourChunk cc{{2, 0, w, h}, colours.data()};
            write_chunk(cc, depth.data(), fb);
            for (int y = 0; y < h; ++y)
                for (int x = 0; x < w + 7; ++x) {
                    const std::size_t i = static_cast<std::size_t>(y) * (w + 7) + x;
                    std::uint32_t got;
                    std::memcpy(&got, &rgba[i * 4], 4);
                    const bool inside = x >= 2 && x < 2 + w;
                    const std::uint32_t want =
                        inside ? pack_rgba8(colours[y * w + x - 2]) : 0xABABABABu;
                    ASSERT_EQ(got, want) << "w " << w << " x " << x << " y " << y;
                    ASSERT_EQ(fb_depth[i], inside ? 0.25f : 9.0f);
                }
        }
    });
}

// A random Gouraud primitive whose colours leave [0, 1] as well, so that the clamp matters.
bool random_gouraud(RandomPrimitives& random, Primitive& p) {
    if (!random.next(p)) return false;
    for (int k = 0; k < 4; ++k) p.colour_w[k] = {0.01f * (k - 1.5f), -0.004f * k, 0.3f * k - 0.2f};
    return true;
}

// Gouraud runs of every length against the per-pixel reference.
TEST(SimdKernels, ShadeRunIsShadePixelBitForBit) {
    for_each_simd_target([] {
        RandomPrimitives random;
        std::mt19937 rng(8);
        int runs = 0;
        for (int trial = 0; trial < 400; ++trial) {
            Primitive p{};
            if (!random_gouraud(random, p)) continue;
            const int py = (p.ymin + p.ymax) / 2, px0 = p.xmin,
                      n = 1 + static_cast<int>(rng() % 64);
            glm::vec4 run[64];
            shade_run(p, px0, py, n, run);
            for (int j = 0; j < n; ++j) {
                const glm::vec4 one = shade_pixel(p, px0 + j, py);
                ASSERT_EQ(0, std::memcmp(&one, &run[j], sizeof one))
                    << "trial " << trial << " pixel " << j;
            }
            ++runs;
        }
        EXPECT_GT(runs, 300);
    });
}

// Runs of one primitive's fragments, each at its own pixel of a chunk of any width (the pixel's
// row found by a division in lanes), against shade_pixel at that pixel; the colours past the run
// are left as they were.
TEST(SimdKernels, ShadeFragmentRunIsShadePixelBitForBit) {
    for_each_simd_target([] {
        RandomPrimitives random;
        std::mt19937 rng(81);
        const int widths[] = {1, 7, 24, 32, 37, 64, 100, 128};
        int runs = 0;
        for (int trial = 0; trial < 400; ++trial) {
            Primitive p{};
            if (!random_gouraud(random, p)) continue;
            const int w = widths[trial % 8], h = 1 + static_cast<int>(rng() % 128);
            const ChunkRect rect{static_cast<int>(rng() % 400), static_cast<int>(rng() % 400), w,
                                 h};
            const int n = 1 + static_cast<int>(rng() % 100);
            std::vector<Fragment> fragments(static_cast<std::size_t>(n + kMaxSimdLanes));
            for (Fragment& f : fragments)
                f = {3, kNoFragment, 0.5f, 1,
                     static_cast<std::uint16_t>(rng() % static_cast<unsigned>(w * h))};
            std::vector<glm::vec4> out(fragments.size(), glm::vec4(7.0f));
            shade_fragment_run(p, fragments.data(), n, rect, out.data());
            for (int j = 0; j < n; ++j) {
                const int pixel = fragments[static_cast<std::size_t>(j)].pixel;
                const glm::vec4 one =
                    shade_pixel(p, rect.x0 + pixel % rect.w, rect.y0 + pixel / rect.w);
                ASSERT_EQ(0, std::memcmp(&one, &out[static_cast<std::size_t>(j)], sizeof one))
                    << "trial " << trial << " fragment " << j << " pixel " << pixel;
            }
            for (std::size_t j = static_cast<std::size_t>(n); j < out.size(); ++j)
                ASSERT_EQ(out[j], glm::vec4(7.0f)) << "trial " << trial;
            ++runs;
        }
        EXPECT_GT(runs, 300);
    });
}

// Shading straight into the frame against shading into the float chunk and write_chunk's
// quantization: the same bytes in the chunk's pixels, none outside it, and the same counts; on
// rows of runs of random Gouraud primitives (colours out of [0, 1], and 1/w through zero, so
// NaN and infinities, where a plane is evaluated past its triangle), flat ones and background,
// runs from one pixel to the whole row, partial chunks at every offset.
TEST(SimdKernels, ShadeChunkToFrameIsShadeChunkThenWriteChunk) {
    for_each_simd_target([] {
        RandomPrimitives random;
        std::mt19937 rng(21);
        std::vector<Primitive> prims;
        while (prims.size() < 24) {
            Primitive p{};
            if (!random.next(p)) continue;
            for (int k = 0; k < 4; ++k)
                p.colour_w[k] = {0.01f * (k - 1.5f), -0.004f * k, 0.3f * k - 0.2f};
            if (prims.size() % 5 == 0) {
                p.flat = true;
                p.flat_colour = {1.2f, 0.5f, -0.1f, 0.75f};
            }
            prims.push_back(p);
        }
        const ShadingContext ctx;
        const glm::vec4 background(0.25f, 0.5f, 0.75f, 1.0f);
        const int fw = 200, fh = 90;
        int chunks = 0;
        for (int trial = 0; trial < 60; ++trial) {
            const int w = 1 + static_cast<int>(rng() % 64), h = 1 + static_cast<int>(rng() % 8);
            const ChunkRect rect{static_cast<int>(rng() % (fw - w)),
                                 static_cast<int>(rng() % (fh - h)), w, h};
            // Padded as DepthChunk says, with IDs that must not be read as the chunk's.
            const std::size_t pixels = static_cast<std::size_t>(w) * h;
            std::vector<std::uint32_t> id(pixels + kMaxSimdLanes, 3);
            for (std::size_t i = 0; i < pixels;) {
                const std::size_t run = 1 + rng() % (trial % 3 == 0 ? 64 : 6);
                const std::uint32_t pick = static_cast<std::uint32_t>(rng() % (prims.size() + 1));
                for (std::size_t j = 0; j < run && i < pixels; ++j, ++i)
                    id[i] = pick == prims.size() ? kNoPrimitive : pick;
            }
            std::vector<float> depth(pixels + kMaxSimdLanes, 0.5f);
            const DepthChunk dc{rect, depth.data(), id.data(), 1};
            std::vector<glm::vec4> colours(pixels);
            ColourChunk cc{rect, colours.data()};
            std::vector<std::uint8_t> want(fw * fh * 4, 0xCD), got(fw * fh * 4, 0xCD);
            std::vector<float> want_depth(fw * fh, 7.0f), got_depth(fw * fh, 7.0f);
            const ShadeCounters a = shade_chunk(dc, prims, ctx, background, cc);
            write_chunk(cc, depth.data(), {want.data(), want_depth.data(), fw, fh});
            const ShadeCounters b =
                shade_chunk_to_frame(dc, prims, ctx, background, {got.data(), nullptr, fw, fh});
            write_chunk_depth(rect, depth.data(), {nullptr, got_depth.data(), fw, fh});
            ASSERT_EQ(0, std::memcmp(want.data(), got.data(), want.size())) << "trial " << trial;
            ASSERT_EQ(want_depth, got_depth) << "trial " << trial;
            ASSERT_EQ(a.shaded, b.shaded);
            ++chunks;
        }
        EXPECT_EQ(chunks, 60);
    });
}

// Classify's kernel against classify_pixel, on every target: IDs all equal or one differing at
// any sample, and depths with ties, both zeros, NaN and infinities at any sample (where the
// minimum of lanes and the running std::min could part), over regions of chunks.
TEST(SimdKernels, ClassifyPixelsIsClassifyPixelBitForBit) {
    for_each_simd_target([] {
        std::mt19937 rng(31);
        const float specials[] = {0.0f,
                                  -0.0f,
                                  std::numeric_limits<float>::quiet_NaN(),
                                  std::numeric_limits<float>::infinity(),
                                  0.5f,
                                  1.0f};
        for (int n : {1, 8, 16}) {
            const ChunkRect rect{0, 0, 32, 7};
            std::vector<std::uint32_t> id(rect.w * rect.h * n);
            std::vector<float> depth(id.size());
            for (int p = 0; p < rect.w * rect.h; ++p) {
                const std::uint32_t base = static_cast<std::uint32_t>(rng() % 4);
                for (int s = 0; s < n; ++s) {
                    id[p * n + s] =
                        p % 3 == 0 && s == static_cast<int>(rng() % n) ? base + 1 : base;
                    depth[p * n + s] = rng() % 4 == 0 ? specials[rng() % 6]
                                                      : static_cast<float>(rng() % 5) * 0.25f;
                }
            }
            const DepthChunk dc{rect, depth.data(), id.data(), n};
            for (const ChunkRect region : {rect, ChunkRect{3, 2, 17, 4}}) {
                std::vector<std::uint32_t> s1(rect.w * rect.h, 7), s2(s1);
                std::vector<float> d1(s1.size(), 9.0f), d2(d1);
                classify_pixels(dc, region, s1.data(), d1.data());
                classify_pixels_reference(dc, region, s2.data(), d2.data());
                ASSERT_EQ(s1, s2) << n << " samples";
                ASSERT_EQ(0, std::memcmp(d1.data(), d2.data(), d1.size() * sizeof(float)))
                    << n << " samples";
            }
        }
    });
}

// Composite's kernel (the pixels without fragments) against composite_reference, on every
// target: mixed pixels whose samples are all equal (the first sample exactly) and not (the sum in
// sample order over n: a sum in another order, or of fewer samples, rounds differently in most of
// them), one surface's pixels and empty ones, each channel 0, -0, 1, past 1, negative, NaN, an
// infinity or a subnormal that the mean takes to 0; opaque sample opacities and transparent ones
// over a layer's background; beside pixels with fragments, which the scalar pass resolves after
// the kernel; over regions of chunks, written apart from the colours and over them.
TEST(SimdKernels, CompositeIsTheScalarReferenceBitForBit) {
    const float nan = std::numeric_limits<float>::quiet_NaN(),
                inf = std::numeric_limits<float>::infinity(),
                tiny = std::numeric_limits<float>::denorm_min();
    const float specials[] = {0.0f, -0.0f, 1.0f, 1.75f, -0.25f, nan, inf, -inf, tiny, -tiny};
    for_each_simd_target([&] {
        std::mt19937 rng(47);
        std::uniform_real_distribution<float> unit(0.0f, 1.0f);
        auto channel = [&] { return rng() % 5 == 0 ? specials[rng() % 10] : unit(rng); };
        int mixed = 0, alike_off_mean = 0;
        for (Antialias mode : {Antialias::ABuffer8, Antialias::ABuffer16}) {
            const SamplePattern& pattern = sample_pattern(mode);
            const int n = pattern.count;
            for (const glm::vec4 background :
                 {glm::vec4(0.05f, 0.05f, 0.08f, 1.0f), glm::vec4(0.0f)}) {
                for (const bool fragments : {false, true}) {
                    const ChunkRect rect{64, 32, 37, 6};
                    const int pixels = rect.w * rect.h;
                    std::vector<std::uint32_t> surface(pixels);
                    std::vector<glm::vec4> colour(pixels), sample_colour(pixels * n);
                    FragmentPool pool;
                    pool.reset(pixels, pixels);
                    FragmentCounters counters;
                    for (int p = 0; p < pixels; ++p) {
                        const int kind = static_cast<int>(rng() % 8);
                        surface[p] = kind < 5    ? kMixedSurface
                                     : kind == 5 ? kNoPrimitive
                                                 : static_cast<std::uint32_t>(rng() % 50);
                        colour[p] = {channel(), channel(), channel(), channel()};
                        for (int s = 0; s < n; ++s) {
                            glm::vec4& c = sample_colour[p * n + s];
                            c = {channel(), channel(), channel(), rng() % 3 ? 1.0f : channel()};
                            if (background.a == 0.0f && rng() % 4 == 0) c = background;
                        }
                        if (surface[p] == kMixedSurface && rng() % 4 == 0) {
                            // All samples alike: some in colour and opacity, some in colour only.
                            for (int s = 1; s < n; ++s)
                                sample_colour[p * n + s] = sample_colour[p * n];
                            if (rng() % 3 == 0)
                                sample_colour[p * n + rng() % n].a = 1.0f - sample_colour[p * n].a;
                        }
                        if (fragments && rng() % 6 == 0) {
                            const std::uint32_t f = static_cast<std::uint32_t>(pool.used());
                            pool.add(
                                p, kNoPrimitive, unit(rng),
                                static_cast<CoverageMask>(1 + rng() % ((1u << n) - 1)),
                                [](const Fragment&, glm::vec4&) {}, counters);
                            pool.colour(f) = {unit(rng), unit(rng), unit(rng), unit(rng)};
                        }
                    }
                    pool.order_by_pixel();
                    // The mixed pixels' colours as shading leaves them (MixedColours): slots in
                    // another order than the pixels', and each slot's colours in another order
                    // than its samples' (sample s shows entry 3s + 1 mod n, a permutation).
                    std::vector<std::uint16_t> slot(pixels);
                    std::vector<glm::vec4> slot_colour(pixels * n);
                    std::vector<std::uint8_t> entry(pixels * n);
                    for (int p = 0; p < pixels; ++p) {
                        slot[p] = static_cast<std::uint16_t>(pixels - 1 - p);
                        for (int s = 0; s < n; ++s) {
                            const int e = (3 * s + 1) % n;
                            entry[slot[p] * n + s] = static_cast<std::uint8_t>(e);
                            slot_colour[slot[p] * n + e] = sample_colour[p * n + s];
                        }
                    }
                    const MixedColours mixed_colours{slot.data(), slot_colour.data(), entry.data()};
                    for (int p = 0; p < pixels; ++p) {
                        if (surface[p] != kMixedSurface || pool.count(p)) continue;
                        ++mixed;
                        // The samples alike where their mean is not the first's colour: the
                        // pixels that tell the exact first sample from the mean.
                        const glm::vec4 first = sample_colour[p * n];
                        glm::vec4 sum(0.0f);
                        bool alike = true;
                        for (int s = 0; s < n; ++s) {
                            sum += sample_colour[p * n + s];
                            alike = alike && sample_colour[p * n + s] == first;
                        }
                        alike_off_mean += alike && sum / static_cast<float>(n) != first;
                    }
                    const DepthChunk dc{rect, nullptr, nullptr, n};
                    for (const ChunkRect region : {rect, ChunkRect{67, 33, 29, 4}}) {
                        for (const bool in_place : {false, true}) {
                            std::vector<glm::vec4> a(
                                in_place ? colour : std::vector<glm::vec4>(pixels, glm::vec4(7))),
                                b(a);
                            composite(dc, region, pool, pattern, nullptr, surface.data(),
                                      in_place ? a.data() : colour.data(), mixed_colours,
                                      background, a.data());
                            composite_reference(dc, region, pool, pattern, nullptr, surface.data(),
                                                in_place ? b.data() : colour.data(), mixed_colours,
                                                background, b.data());
                            for (int p = 0; p < pixels; ++p)
                                ASSERT_TRUE(same_bits_or_both_nan(a[p], b[p]))
                                    << n << " samples, background alpha " << background.a
                                    << ", pixel " << p << " surface " << surface[p] << " fragments "
                                    << pool.count(p) << ": " << a[p].r << " " << a[p].g << " "
                                    << a[p].b << " " << a[p].a << " != " << b[p].r << " " << b[p].g
                                    << " " << b[p].b << " " << b[p].a;
                        }
                    }
                }
            }
        }
        EXPECT_GT(mixed, 900);
        EXPECT_GT(alike_off_mean, 100);
    });
}

// Trilinear runs in power-of-two textures (square and not, a 1x1 one) against one sample() per
// footprint and combine() with a shaded colour: every texture mode, every wrap, levels of detail
// from magnified to past the last level, exact level boundaries, coordinates far outside the
// texture and NaN.
TEST(SimdKernels, TrilinearRunIsSampleBitForBit) {
    const auto checker = make_procedural_texture("checker", 256);
    std::vector<std::uint8_t> wide(64 * 16 * 4);
    for (std::size_t i = 0; i < wide.size(); ++i)
        wide[i] = static_cast<std::uint8_t>(i * 37 + i / 7);
    const auto rect = Texture::create("wide", 64, 16, wide);
    const auto one = Texture::create("one", 1, 1, {10, 200, 30, 255});
    for_each_simd_target([&] {
        std::mt19937 rng(17);
        std::uniform_real_distribution<float> coord(-6.0f, 6.0f), lambda(-2.0f, 12.0f),
            unit(0.0f, 1.0f);
        constexpr TextureMode kModes[] = {TextureMode::Blend, TextureMode::Decal,
                                          TextureMode::Replace, TextureMode::Off};
        int modes = 0;
        for (const auto& texture : {checker, rect, one}) {
            for (TextureWrap wrap :
                 {TextureWrap::Repeat, TextureWrap::Clamp, TextureWrap::Mirror}) {
                Sampler s;
                s.filter = TextureFilter::Trilinear;
                s.wrap_s = wrap;
                s.wrap_t = wrap == TextureWrap::Clamp ? TextureWrap::Mirror : wrap;
                TexelFootprint f[64];
                FootprintArray<64> run_f;
                for (int j = 0; j < 64; ++j) {
                    f[j] = {coord(rng), coord(rng), lambda(rng), 0.0f, 0.0f, 1};
                    if (j % 9 == 0) f[j].lambda = static_cast<float>(j % 5);  // on a level
                    if (j % 13 == 0) f[j].u = 3.0e9f * (j % 2 ? 1.0f : -1.0f);
                    if (j == 20) f[j].v = std::numeric_limits<float>::quiet_NaN();
                    if (j == 21) f[j].lambda = std::numeric_limits<float>::quiet_NaN();
                    run_f.view().set(static_cast<std::size_t>(j), f[j]);
                }
                for (int n : {1, 7, 16, 33, 64}) {
                    // Each run combined by the next mode with shaded colours drawn per pixel;
                    // the pixels past the run must keep theirs.
                    const TextureMode mode = kModes[modes++ % 4];
                    glm::vec4 shaded[64], run[64];
                    for (glm::vec4& c : shaded) c = {unit(rng), unit(rng), unit(rng), unit(rng)};
                    std::copy_n(shaded, 64, run);
                    SampleCounters run_counters, one_counters;
                    sample_run(*texture, s, run_f.view(), n, mode, run, run_counters);
                    for (int j = 0; j < 64; ++j) {
                        const glm::vec4 want = j < n ? combine(mode, shaded[j],
                                                               sample(*texture, s, f[j].u, f[j].v,
                                                                      f[j].lambda, one_counters))
                                                     : shaded[j];
                        ASSERT_EQ(0, std::memcmp(&want, &run[j], sizeof want))
                            << texture->name() << " " << to_string(wrap) << " " << to_string(mode)
                            << " n " << n << " pixel " << j;
                    }
                    ASSERT_EQ(run_counters.texels, one_counters.texels);
                    for (int l = 0; l < kMaxMipLevels; ++l)
                        ASSERT_EQ(run_counters.level_reads[l], one_counters.level_reads[l]) << l;
                }
            }
        }
    });
}

}  // namespace
}  // namespace tessera

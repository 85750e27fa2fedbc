// The raster loops that work on a run of pixels (or a row's span) at once, written so that the
// compiler vectorizes them, against the per-pixel reference functions they stand beside: the
// same bits, on random triangles, textures and samplers (DESIGN.md: a vector version is tested
// against its scalar reference bit for bit).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <random>
#include <vector>

#include "organisation/region_buffers.h"
#include "raster/edge_span.h"
#include "raster/setup.h"
#include "raster/shade.h"
#include "raster/texture_level.h"
#include "raster/texture_map.h"
#include "raster/texture_sample.h"
#include "tessera/tessera.h"
#include "test_util.h"

namespace tessera {
namespace {

bool same_bits(const void* a, const void* b, std::size_t n) { return std::memcmp(a, b, n) == 0; }

// Random perspective triangles over a 256x256 viewport (w from 0.5 to 20, so 1/w varies across
// them), with random colours and texture coordinates.
struct RandomTriangles {
    std::mt19937 rng{20261213};
    std::uniform_real_distribution<float> pos{-40.0f, 296.0f}, unit{0.0f, 1.0f}, tex{-3.0f, 5.0f},
        w{0.5f, 20.0f};

    bool next(Primitive& p, bool textured, glm::vec2 size) {
        ScreenVertex v[3];
        VertexAttributes a[3];
        for (int i = 0; i < 3; ++i) {
            v[i] = {pos(rng), pos(rng), unit(rng), 1.0f / w(rng)};
            // Colours a little outside [0, 1] too, so that the clamp is exercised.
            a[i].colour = {unit(rng) * 1.2f - 0.1f, unit(rng) * 1.2f - 0.1f, unit(rng), unit(rng)};
            a[i].uv = {tex(rng), tex(rng)};
        }
        SetupParams params;
        params.width = params.height = 256;
        return setup_triangle(v, a, nullptr, textured ? &size : nullptr, params, p) ==
               SetupResult::Ok;
    }
};

// A chunk's primitive IDs in pixel order, into id[0 .. pixels): runs of 1 to `longest` pixels,
// each of one of `primitives` primitives or (one in eight) of none.
void random_runs(std::mt19937& rng, int longest, std::size_t primitives, std::uint32_t* id,
                 int pixels) {
    for (int i = 0; i < pixels;) {
        const int n = 1 + static_cast<int>(rng() % static_cast<unsigned>(longest));
        const std::uint32_t which =
            rng() % 8 == 0 ? kNoPrimitive : static_cast<std::uint32_t>(rng() % primitives);
        std::fill(id + i, id + std::min(pixels, i + n), which);
        i += n;
    }
}

TEST(RowSpans, InsideSpanHoldsExactlyThePixelsWhoseEdgeValueIsNonNegative) {
    std::mt19937_64 rng(7);
    std::uniform_int_distribution<std::int64_t> big(-(std::int64_t{1} << 46),
                                                    std::int64_t{1} << 46);
    std::uniform_int_distribution<std::int64_t> step(-(std::int64_t{1} << 30),
                                                     std::int64_t{1} << 30);
    std::uniform_int_distribution<int> small(-3, 3), len(0, 300);
    for (int trial = 0; trial < 20000; ++trial) {
        const std::int64_t last = len(rng);
        std::int64_t dx = trial % 3 == 0 ? small(rng) * 256 : step(rng);
        // Edge values near the span's ends as well as far off.
        std::int64_t e = trial % 2 ? big(rng) : -dx * (last / 2) + small(rng);
        const Span s = inside_span(e, dx, last);
        for (std::int64_t n = 0; n <= last; ++n) {
            const bool inside = e + n * dx >= 0;
            ASSERT_EQ(inside, n >= s.first && n < s.end)
                << "e " << e << " dx " << dx << " last " << last << " n " << n;
        }
    }
}

TEST(RunPaths, ShadeRunIsShadePixelBitForBit) {
    RandomTriangles t;
    int runs = 0;
    for (int trial = 0; trial < 400; ++trial) {
        Primitive p{};
        if (!t.next(p, false, {})) continue;
        const int py = (p.ymin + p.ymax) / 2, px0 = p.xmin, n = std::min(64, p.xmax - p.xmin + 1);
        glm::vec4 run[64];
        shade_run(p, px0, py, n, run);
        for (int j = 0; j < n; ++j) {
            const glm::vec4 one = shade_pixel(p, px0 + j, py);
            ASSERT_TRUE(same_bits(&one, &run[j], sizeof one))
                << "trial " << trial << " pixel " << j;
        }
        ++runs;
    }
    EXPECT_GT(runs, 300);
}

// On every SIMD target this machine runs: the isotropic per-pixel rule is a vector kernel.
TEST(RunPaths, FootprintRunIsTexelFootprintBitForBit) {
    for_each_simd_target([] {
        RandomTriangles t;
        const glm::vec2 size(256, 128);
        int runs = 0;
        for (int trial = 0; trial < 400; ++trial) {
            Primitive p{};
            if (!t.next(p, true, size)) continue;
            Sampler s;
            s.lod_bias = trial % 4 == 0 ? 0.75f : 0.0f;
            s.min_lod = trial % 5 == 0 ? -2.0f : 0.0f;
            s.filter = trial % 7 == 0 ? TextureFilter::Anisotropic : TextureFilter::Trilinear;
            s.lod = trial % 11 == 0 ? LodRule::Primitive : LodRule::Pixel;
            const int py = (p.ymin + p.ymax) / 2, px0 = p.xmin,
                      n = std::min(64, p.xmax - p.xmin + 1);
            // The pixels past the run keep what they held: the next run's, in a chunk.
            const TexelFootprint past{-1.0f, -2.0f, -3.0f, -4.0f, -5.0f, 77};
            FootprintArray<64> run;
            for (std::size_t j = 0; j < 64; ++j) run.view().set(j, past);
            footprint_run(p, px0, py, n, s, size, run.view());
            for (int j = 0; j < 64; ++j) {
                const TexelFootprint one = j < n ? texel_footprint(p, px0 + j, py, s, size) : past;
                const TexelFootprint got = run.view()[static_cast<std::size_t>(j)];
                ASSERT_TRUE(same_bits(&one, &got, sizeof one))
                    << "trial " << trial << " pixel " << j << " of " << n;
            }
            ++runs;
        }
        EXPECT_GT(runs, 300);
    });
}

// A whole chunk through texture_level, which hands its per-pixel isotropic runs to the vector
// kernel in batches: every textured pixel's footprint is texel_footprint's at that pixel, under
// four materials (per-pixel trilinear, with a bias, the primitive rule, anisotropic) and between
// untextured and empty pixels. The chunk's rows are 48 pixels with runs cut at 64, so the
// batches of 64 runs fill and flush several times a chunk.
TEST(RunPaths, TextureLevelIsTexelFootprintPerPixel) {
    for_each_simd_target([] {
        RandomTriangles t;
        std::mt19937 rng(5);
        const glm::vec2 size(256, 128);
        std::vector<Primitive> prims;
        std::vector<RasterMaterial> materials(4);
        materials[1].sampler.lod_bias = 0.75f;
        materials[2].sampler.lod = LodRule::Primitive;
        materials[3].sampler.filter = TextureFilter::Anisotropic;
        for (RasterMaterial& m : materials) m.texture_size = size;
        while (prims.size() < 40) {
            Primitive p{};
            const bool textured = prims.size() % 5 != 4;
            if (!t.next(p, textured, size)) continue;
            p.material = static_cast<std::uint32_t>(prims.size() % materials.size());
            prims.push_back(p);
        }
        const ChunkRect rect{96, 80, 48, 40};
        const int pixels = rect.w * rect.h;
        RegionBuffers chunk;  // a raster unit's buffers, the chunk's own kind
        chunk.ensure(static_cast<std::size_t>(pixels));
        random_runs(rng, 70, prims.size(), chunk.id.data(), pixels);
        const std::vector<std::uint32_t>& id = chunk.id;
        const DepthChunk dc = chunk.depth_chunk(rect);
        FootprintChunk out = chunk.footprint_chunk(rect);
        const std::uint64_t done = texture_level(dc, prims, materials, out);
        std::uint64_t textured = 0;
        for (int i = 0; i < pixels; ++i) {
            const std::uint32_t which = id[static_cast<std::size_t>(i)];
            if (which == kNoPrimitive || !prims[which].textured) continue;
            ++textured;
            const Primitive& p = prims[which];
            const TexelFootprint want = texel_footprint(
                p, rect.x0 + i % rect.w, rect.y0 + i / rect.w, materials[p.material].sampler, size);
            const TexelFootprint got = out.footprint[static_cast<std::size_t>(i)];
            ASSERT_TRUE(same_bits(&want, &got, sizeof want)) << "pixel " << i;
        }
        EXPECT_EQ(done, textured);
        EXPECT_GT(textured, 1000u);
    });
}

// A whole chunk through texture_map, whose runs are the pixels of one material whichever
// primitive shows them: every textured pixel is map_texel's colour at its footprint, every other
// pixel keeps its colour, and the texel counts are the pixels' one by one. Two primitives share
// each material, and materials differ in texture (a power of two or not), mode and filter.
TEST(RunPaths, TextureMapIsMapTexelPerPixel) {
    const auto checker = make_procedural_texture("checker", 256);
    const auto stone = make_procedural_texture("stone", 96);
    for_each_simd_target([&] {
        RandomTriangles t;
        std::mt19937 rng(8);
        std::uniform_real_distribution<float> unit(0.0f, 1.0f);
        std::vector<RasterMaterial> materials(4);
        materials[0].texture = checker.get();
        materials[1].texture = checker.get();
        materials[1].sampler.mode = TextureMode::Decal;
        materials[2].texture = stone.get();
        materials[3].texture = checker.get();
        materials[3].sampler.filter = TextureFilter::Anisotropic;
        for (RasterMaterial& m : materials)
            m.texture_size = {m.texture->width(), m.texture->height()};
        std::vector<Primitive> prims;
        while (prims.size() < 10) {
            const std::size_t k = prims.size();
            // The untextured ones (4 and 9) share materials 1 and 0 with textured ones.
            const std::uint32_t material = static_cast<std::uint32_t>(k == 4   ? 1
                                                                      : k == 9 ? 0
                                                                               : k % 4);
            Primitive p{};
            if (!t.next(p, k % 5 != 4, materials[material].texture_size)) continue;
            p.material = material;
            prims.push_back(p);
        }
        const ChunkRect rect{64, 96, 32, 32};
        const int pixels = rect.w * rect.h;
        RegionBuffers chunk;
        chunk.ensure(static_cast<std::size_t>(pixels));
        random_runs(rng, 40, prims.size(), chunk.id.data(), pixels);
        const std::vector<std::uint32_t>& id = chunk.id;
        const DepthChunk dc = chunk.depth_chunk(rect);
        // Footprints where texture_level writes none: what a pixel wrongly sampled would read.
        std::fill(chunk.footprint_fields.begin(), chunk.footprint_fields.end(), 0.37f);
        std::fill(chunk.footprint_taps.begin(), chunk.footprint_taps.end(), 1);
        FootprintChunk footprints = chunk.footprint_chunk(rect);
        texture_level(dc, prims, materials, footprints);
        std::vector<glm::vec4> before(static_cast<std::size_t>(pixels));
        for (glm::vec4& c : before) c = {unit(rng), unit(rng), unit(rng), unit(rng)};
        std::vector<glm::vec4> colour = before;
        ColourChunk cc{rect, colour.data()};
        SampleCounters chunk_counters, one_counters;
        texture_map(dc, footprints, prims, materials, cc, chunk_counters);
        int textured = 0;
        for (std::size_t i = 0; i < before.size(); ++i) {
            glm::vec4 want = before[i];
            if (id[i] != kNoPrimitive && prims[id[i]].textured) {
                ++textured;
                want = map_texel(materials[prims[id[i]].material], footprints.footprint[i],
                                 before[i], one_counters);
            }
            ASSERT_TRUE(same_bits(&want, &colour[i], sizeof want)) << "pixel " << i;
        }
        EXPECT_EQ(chunk_counters.texels, one_counters.texels);
        EXPECT_GT(textured, 500);
    });
}

TEST(RunPaths, SampleRunIsSampleBitForBit) {
    std::mt19937 rng(99);
    std::uniform_real_distribution<float> coord(-4.0f, 4.0f), lambda(-1.5f, 10.0f),
        axis(-0.05f, 0.05f);
    std::uniform_int_distribution<int> taps(1, 6);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    constexpr TextureMode kModes[] = {TextureMode::Replace, TextureMode::Blend, TextureMode::Decal,
                                      TextureMode::Off};
    int modes = 0;
    const auto checker = make_procedural_texture("checker", 256);
    const auto stone = make_procedural_texture("stone", 96);  // not a power of two
    for (const auto& texture : {checker, stone}) {
        for (TextureFilter filter : {TextureFilter::Nearest, TextureFilter::Bilinear,
                                     TextureFilter::Trilinear, TextureFilter::Anisotropic}) {
            for (TextureWrap wrap :
                 {TextureWrap::Repeat, TextureWrap::Clamp, TextureWrap::Mirror}) {
                Sampler s;
                s.filter = filter;
                s.wrap_s = wrap;
                s.wrap_t = wrap == TextureWrap::Repeat ? TextureWrap::Mirror : wrap;
                TexelFootprint f[64];
                FootprintArray<64> run_f;
                for (int j = 0; j < 64; ++j) {
                    f[j] = {coord(rng), coord(rng), lambda(rng), axis(rng), axis(rng), 1};
                    if (filter == TextureFilter::Anisotropic) f[j].taps = taps(rng);
                    run_f.view().set(static_cast<std::size_t>(j), f[j]);
                }
                // Each run combined by the next mode with shaded colours drawn per pixel.
                const TextureMode mode = kModes[modes++ % 4];
                glm::vec4 shaded[64], run[64];
                for (glm::vec4& c : shaded) c = {unit(rng), unit(rng), unit(rng), unit(rng)};
                std::copy_n(shaded, 64, run);
                SampleCounters run_counters, one_counters;
                sample_run(*texture, s, run_f.view(), 64, mode, run, run_counters);
                for (int j = 0; j < 64; ++j) {
                    const glm::vec4 texel =
                        f[j].taps > 1
                            ? sample_anisotropic(*texture, s, f[j].u, f[j].v, f[j].lambda,
                                                 {f[j].axis_u, f[j].axis_v}, f[j].taps,
                                                 one_counters)
                            : sample(*texture, s, f[j].u, f[j].v, f[j].lambda, one_counters);
                    const glm::vec4 one = combine(mode, shaded[j], texel);
                    ASSERT_TRUE(same_bits(&one, &run[j], sizeof one))
                        << to_string(filter) << " " << to_string(wrap) << " " << to_string(mode)
                        << " pixel " << j;
                }
                EXPECT_EQ(run_counters.texels, one_counters.texels);
            }
        }
    }
}

}  // namespace
}  // namespace tessera

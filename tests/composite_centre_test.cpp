// The resolve with one sample a pixel (raster/blend.h): composite's vector kernel, a pixel a lane,
// against composite_reference bit for bit on every SIMD target this machine runs. Pools are made
// as the depth check makes them, rows of a primitive's fragments, so that layers are both runs of
// consecutive records (which the kernel loads) and scattered ones (which it gathers); up to
// kMaxFragmentsPerPixel a pixel, depths that tie (+0 and -0 among them) or are NaN, colours with
// every special value, over opaque and layer backgrounds, regions of chunks, in place or not.
#include <gtest/gtest.h>

#include <limits>
#include <random>
#include <vector>

#include "raster/blend.h"
#include "raster/coverage.h"
#include "raster/fragment.h"
#include "tessera/simd.h"
#include "test_util.h"

namespace tessera {
namespace {

TEST(CompositeCentre, IsTheScalarReferenceBitForBit) {
    const float nan = std::numeric_limits<float>::quiet_NaN(),
                inf = std::numeric_limits<float>::infinity(),
                tiny = std::numeric_limits<float>::denorm_min();
    const float specials[] = {0.0f, -0.0f, 1.0f, 1.75f, -0.25f, nan, inf, -inf, tiny, -tiny};
    const SamplePattern& pattern = sample_pattern(Antialias::None);
    for_each_simd_target([&] {
        std::mt19937 rng(20261222);
        std::uniform_real_distribution<float> unit(0.0f, 1.0f);
        const auto channel = [&] { return rng() % 8 == 0 ? specials[rng() % 10] : unit(rng); };
        int tied = 0, deep = 0, compared = 0;
        for (int trial = 0; trial < 40; ++trial) {
            const ChunkRect rect{64, 32, trial % 2 ? 32 : 37, trial % 3 ? 32 : 9};
            const int pixels = rect.w * rect.h;
            std::vector<std::uint32_t> surface(static_cast<std::size_t>(pixels));
            std::vector<glm::vec4> colour(static_cast<std::size_t>(pixels));
            for (int p = 0; p < pixels; ++p) {
                surface[p] = rng() % 6 == 0 ? kNoPrimitive : static_cast<std::uint32_t>(rng() % 50);
                colour[p] = {channel(), channel(), channel(), rng() % 2 ? 1.0f : channel()};
                if (rng() % 5 == 0) colour[p].a = 0.0f;  // a layer's background shows here
            }
            FragmentPool pool;
            pool.reset(pixels, pixels * kMaxFragmentsPerPixel);
            FragmentCounters counters;
            // Rows of "primitives": mostly unbroken runs, some with gaps; a few rows crowded so
            // that their pixels reach kMaxFragmentsPerPixel (and merge past it).
            const int rows = 1 + static_cast<int>(rng() % 4);
            for (std::uint32_t prim = 0; prim < 120; ++prim) {
                const int y = static_cast<int>(rng() % static_cast<unsigned>(rows * 2)) % rect.h;
                const int x0 = static_cast<int>(rng() % static_cast<unsigned>(rect.w));
                const int x1 = x0 + static_cast<int>(rng() % static_cast<unsigned>(rect.w - x0));
                const bool gaps = rng() % 4 == 0;
                const float shared = unit(rng);  // a depth several fragments tie at
                int px[kMaxChunkSize];
                float z[kMaxChunkSize];
                int n = 0;
                for (int x = x0; x <= x1; ++x) {
                    if (gaps && rng() % 3 == 0) continue;
                    px[n] = y * rect.w + x;
                    const unsigned kind = rng() % 40;
                    z[n] = kind == 0   ? nan
                           : kind == 1 ? 0.0f
                           : kind == 2 ? -0.0f
                           : kind < 6  ? shared
                                       : unit(rng);
                    ++n;
                }
                pool.add_row(
                    px, z, n, prim, CoverageMask{1},
                    [&](const Fragment&, glm::vec4& c) {
                        c = {channel(), channel(), channel(), channel()};
                    },
                    counters);
            }
            for (int i = 0; i < pool.used(); ++i)
                if (pool.at(static_cast<std::uint32_t>(i)).prim != kNoPrimitive)
                    pool.colour(static_cast<std::uint32_t>(i)) = {channel(), channel(), channel(),
                                                                  rng() % 3 ? 0.5f : channel()};
            for (int p = 0; p < pixels; ++p) {
                deep += pool.count(p) >= 8;
                // Two of the pixel's depths equal: the order composite_centre takes from colour.
                std::vector<float> seen;
                for (std::uint32_t f = pool.head(p); f != kNoFragment; f = pool.at(f).next) {
                    for (const float d : seen) tied += d == pool.at(f).depth;
                    seen.push_back(pool.at(f).depth);
                }
            }
            const DepthChunk dc{rect, nullptr, nullptr, 1};
            for (const glm::vec4 background :
                 {glm::vec4(0.05f, 0.05f, 0.08f, 1.0f), glm::vec4(0.0f)}) {
                for (const ChunkRect region : {rect, ChunkRect{67, 33, 21, 5}}) {
                    if (region.y0 + region.h > rect.y0 + rect.h) continue;
                    for (const bool in_place : {false, true}) {
                        std::vector<glm::vec4> a(
                            in_place ? colour
                                     : std::vector<glm::vec4>(colour.size(), glm::vec4(7.0f))),
                            b(a);
                        composite(dc, region, pool, pattern, nullptr, surface.data(),
                                  in_place ? a.data() : colour.data(), MixedColours{}, background,
                                  a.data());
                        composite_reference(dc, region, pool, pattern, nullptr, surface.data(),
                                            in_place ? b.data() : colour.data(), MixedColours{},
                                            background, b.data());
                        for (int p = 0; p < pixels; ++p)
                            ASSERT_TRUE(same_bits_or_both_nan(a[p], b[p]))
                                << "trial " << trial << " pixel " << p << " fragments "
                                << pool.count(p) << ": " << a[p].r << " " << a[p].g << " " << a[p].b
                                << " " << a[p].a << " != " << b[p].r << " " << b[p].g << " "
                                << b[p].b << " " << b[p].a;
                        ++compared;
                    }
                }
            }
        }
        // Deep pixels and ties were met, many times each.
        EXPECT_GT(deep, 500);
        EXPECT_GT(tied, 200);
        EXPECT_GT(compared, 200);
    });
}

}  // namespace
}  // namespace tessera

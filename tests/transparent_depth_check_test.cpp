// The depth check of transparent primitives with one sample a pixel (raster/depth_check.h): rows in
// vector lanes make the same fragment pool, record for record, and the same counts as the scalar
// loop, on every SIMD target this machine runs (tessera/simd.h), through the merges of a pixel
// past kMaxFragmentsPerPixel and the pool running out part-way along a row.
#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <vector>

#include "fragment_pools.h"
#include "random_primitives.h"
#include "raster/depth_check.h"
#include "raster/fragment.h"
#include "raster/setup.h"
#include "tessera/simd.h"
#include "test_util.h"

namespace tessera {
namespace {

// A triangle over much of `rect` (vertices up to a chunk's width outside it), so that pixels
// collect enough fragments to merge; depths partly outside [0, 1], so that depth clip matters.
bool primitive_over(std::mt19937& rng, const ChunkRect& rect, Primitive& p) {
    std::uniform_real_distribution<float> x(static_cast<float>(rect.x0 - rect.w),
                                            static_cast<float>(rect.x0 + 2 * rect.w)),
        y(static_cast<float>(rect.y0 - rect.h), static_cast<float>(rect.y0 + 2 * rect.h)),
        z(-0.2f, 1.2f), w(0.5f, 1.5f);
    ScreenVertex v[3];
    VertexAttributes a[3] = {};
    for (ScreenVertex& s : v) s = {x(rng), y(rng), z(rng), w(rng)};
    SetupParams params;
    params.width = params.height = 512;
    return setup_triangle(v, a, nullptr, nullptr, params, p) == SetupResult::Ok;
}

TEST(TransparentDepthCheck, RowsInLanesAreTheScalarRows) {
    const DepthFunc funcs[] = {DepthFunc::Less,     DepthFunc::LessEqual, DepthFunc::Greater,
                               DepthFunc::NotEqual, DepthFunc::Always,    DepthFunc::Equal};
    for_each_simd_target([&] {
        std::mt19937 rng(20261222);
        std::uniform_real_distribution<float> opaque(0.3f, 1.0f);
        const int sizes[] = {8, 16, 32, 64, 128};
        int merged = 0, ran_out = 0;
        for (int trial = 0; trial < 60; ++trial) {
            const int size = sizes[trial % 5];
            const ChunkRect rect = random_chunk(rng, size);
            if (rect.w <= 0 || rect.h <= 0) continue;
            // The opaque surface the fragments are tested against: a depth per pixel, the
            // far plane at some.
            const int pixels = rect.w * rect.h;
            std::vector<float> depth(static_cast<std::size_t>(pixels + kMaxSimdLanes), 1.0f);
            for (int i = 0; i < pixels; ++i)
                if (rng() % 3) depth[static_cast<std::size_t>(i)] = opaque(rng);
            std::vector<std::uint32_t> ids(depth.size(), kNoPrimitive);
            const DepthChunk dc{rect, depth.data(), ids.data(), 1};
            // Half the trials over a part of the chunk only (a region of a split chunk).
            ChunkRect region = rect;
            if (trial % 2) {
                region.w = 1 + static_cast<int>(rng() % static_cast<unsigned>(rect.w));
                region.h = 1 + static_cast<int>(rng() % static_cast<unsigned>(rect.h));
            }
            // Fragments a pixel the pool holds: plenty, or few enough that it runs out.
            const int per_pixel[3] = {24, 4, 12};
            FragmentPool a, b;
            a.reset(pixels, pixels * per_pixel[trial % 3]);
            b.reset(pixels, pixels * per_pixel[trial % 3]);
            const DepthFunc func = funcs[trial % 6];
            const bool clip = trial % 4 == 0;
            DepthCheckCounters ca, cb;
            FragmentCounters fa, fb;
            const auto shade = [](const Fragment& f, glm::vec4& colour, int, int) {
                shade_for_merge(f, colour);
            };
            for (std::uint32_t id = 0; id < 80; ++id) {
                Primitive p{};
                if (!primitive_over(rng, rect, p)) continue;
                const bool in_a = depth_check_transparent_centre(p, id, func, clip, dc, region, a,
                                                                 shade, ca, fa, true);
                const bool in_b = depth_check_transparent_centre(p, id, func, clip, dc, region, b,
                                                                 shade, cb, fb, false);
                ASSERT_EQ(in_a, in_b) << "trial " << trial << " primitive " << id;
                ASSERT_EQ(ca.rasterized, cb.rasterized) << "trial " << trial;
                ASSERT_EQ(ca.passed, cb.passed) << "trial " << trial;
                ASSERT_EQ(fa.discarded_early, fb.discarded_early) << "trial " << trial;
                if (!in_a) {
                    ++ran_out;
                    break;
                }
            }
            ASSERT_NO_FATAL_FAILURE(expect_same_pools(a, b, pixels, fa, fb)) << "trial " << trial;
            merged += fa.merged > 0;
        }
        // Both of the scalar loop's cases were met, in several trials each.
        EXPECT_GE(merged, 10);
        EXPECT_GE(ran_out, 5);
    });
}

// The kernel takes every row itself while no pixel must merge and the pool has room: the
// comparison above is not the scalar loop against itself.
TEST(TransparentDepthCheck, KernelTakesEveryRowThatNeedsNoMerge) {
    for_each_simd_target([&] {
        std::mt19937 rng(7);
        const ChunkRect rect{32, 64, 32, 32};
        std::vector<float> depth(1024 + kMaxSimdLanes, 1.0f);
        std::vector<std::uint32_t> ids(depth.size(), kNoPrimitive);
        const DepthChunk dc{rect, depth.data(), ids.data(), 1};
        int tested = 0;
        for (int trial = 0; trial < 20; ++trial) {
            Primitive p{};
            if (!primitive_over(rng, rect, p)) continue;
            FragmentPool pool;
            pool.reset(1024, 1024);
            DepthCheckCounters counters;
            FragmentCounters fragments;
            const PixelBox box = overlap(p, rect);
            const TransparentStop stop = depth_check_transparent_rows(
                p, 0, DepthFunc::Always, false, dc, box, box.y0, pool, counters, fragments);
            EXPECT_GT(stop.y, box.y1) << "trial " << trial;
            EXPECT_EQ(fragments.made, counters.rasterized) << "trial " << trial;
            EXPECT_EQ(static_cast<std::uint64_t>(pool.used()), fragments.made);
            tested += fragments.made > 0;
        }
        EXPECT_GT(tested, 10);
    });
}

}  // namespace
}  // namespace tessera

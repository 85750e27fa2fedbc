// The fragment pool (raster/fragment.h): a row of fragments added at once is the same pool as the
// fragments added one by one, through the merges of a pixel past kMaxFragmentsPerPixel, the slots
// those merges free, and the pool running out part-way along a row.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "fragment_pools.h"
#include "raster/fragment.h"

namespace tessera {
namespace {

TEST(FragmentPool, AddRowIsAddAfterAdd) {
    std::mt19937 rng(20261222);
    std::uniform_real_distribution<float> depth(0.0f, 1.0f);
    constexpr int kWidth = 16, kHeight = 8, kPixels = kWidth * kHeight;
    int merges = 0, ran_out = 0;
    for (int trial = 0; trial < 40; ++trial) {
        // Capacities from plenty down to a few fragments a pixel, so that some trials run out:
        // rows fall on 48 pixels, so 5 a pixel of the 128 fills the pool with some of them at
        // kMaxFragmentsPerPixel, where an add merges before it needs a slot.
        const int per_pixel[4] = {20, 3, 20, 5};
        const int capacity = kPixels * per_pixel[trial % 4];
        FragmentPool a, b;
        a.reset(kPixels, capacity);
        b.reset(kPixels, capacity);
        FragmentCounters ca, cb;
        bool full = false;
        for (std::uint32_t prim = 0; prim < 200 && !full; ++prim) {
            // A row span of passing pixels, gaps where the depth test failed; rows crowd a few
            // pixels so that they pass kMaxFragmentsPerPixel.
            const int y = static_cast<int>(rng() % 3);
            const int x0 = static_cast<int>(rng() % kWidth);
            const int x1 = x0 + static_cast<int>(rng() % (kWidth - x0));
            int pixels[kWidth];
            float depths[kWidth];
            int n = 0;
            for (int x = x0; x <= x1; ++x) {
                if (rng() % 5 == 0) continue;
                pixels[n] = y * kWidth + x;
                depths[n] = depth(rng);
                ++n;
            }
            const CoverageMask mask = static_cast<CoverageMask>(1u + rng() % 255);
            const int added = a.add_row(pixels, depths, n, prim, mask, shade_for_merge, ca);
            int one_by_one = 0;
            while (one_by_one < n &&
                   b.add(pixels[one_by_one], prim, depths[one_by_one], mask, shade_for_merge, cb))
                ++one_by_one;
            ASSERT_EQ(added, one_by_one) << "trial " << trial << " primitive " << prim;
            full = added < n;
            ASSERT_NO_FATAL_FAILURE(expect_same_pools(a, b, kPixels, ca, cb));
        }
        merges += ca.merged > 0;
        ran_out += full;
    }
    // Both rare paths were taken, in several trials each.
    EXPECT_GE(merges, 10);
    EXPECT_GE(ran_out, 3);
}

}  // namespace
}  // namespace tessera

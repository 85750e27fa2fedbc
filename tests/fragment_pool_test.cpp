// The fragment pool (raster/fragment.h): a row of fragments added at once is the same pool as the
// fragments added one by one, through the merges of a pixel past kMaxFragmentsPerPixel, the slots
// those merges free, and the pool running out part-way along a row.
#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <vector>

#include "raster/fragment.h"

namespace tessera {
namespace {

// A merge needs both fragments' colours: a made-up colour from the primitive and the pixel, so
// that merged colours differ from fragment to fragment.
void shade_for_merge(const Fragment& f, glm::vec4& colour) {
    colour = {static_cast<float>(f.prim % 7) / 7.0f, static_cast<float>(f.pixel % 5) / 5.0f, 0.25f,
              0.5f};
}

void expect_same_pools(const FragmentPool& a, const FragmentPool& b, int pixels,
                       const FragmentCounters& ca, const FragmentCounters& cb) {
    ASSERT_EQ(a.used(), b.used());
    for (int i = 0; i < a.used(); ++i) {
        const Fragment& x = a.at(static_cast<std::uint32_t>(i));
        const Fragment& y = b.at(static_cast<std::uint32_t>(i));
        ASSERT_EQ(x.prim, y.prim) << "fragment " << i;
        ASSERT_EQ(x.next, y.next) << "fragment " << i;
        ASSERT_EQ(0, std::memcmp(&x.depth, &y.depth, sizeof x.depth)) << "fragment " << i;
        ASSERT_EQ(x.mask, y.mask) << "fragment " << i;
        ASSERT_EQ(x.pixel, y.pixel) << "fragment " << i;
        // A colour is defined once a merge made it (the fragment then has no primitive).
        if (x.prim == kNoPrimitive)
            ASSERT_EQ(0, std::memcmp(&a.colour(static_cast<std::uint32_t>(i)),
                                     &b.colour(static_cast<std::uint32_t>(i)), sizeof(glm::vec4)))
                << "fragment " << i;
    }
    for (int p = 0; p < pixels; ++p) {
        ASSERT_EQ(a.head(p), b.head(p)) << "pixel " << p;
        ASSERT_EQ(a.count(p), b.count(p)) << "pixel " << p;
    }
    EXPECT_EQ(ca.made, cb.made);
    EXPECT_EQ(ca.merged, cb.merged);
}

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

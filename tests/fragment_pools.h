// Two fragment pools compared record by record (tests/fragment_pool_test.cpp,
// tests/transparent_depth_check_test.cpp), and a made-up colour for the merges they make.
#pragma once

#include <gtest/gtest.h>

#include <cstring>

#include "raster/fragment.h"

namespace tessera {

// A merge needs both fragments' colours: a made-up colour from the primitive and the pixel, so
// that merged colours differ from fragment to fragment.
inline void shade_for_merge(const Fragment& f, glm::vec4& colour) {
    colour = {static_cast<float>(f.prim % 7) / 7.0f, static_cast<float>(f.pixel % 5) / 5.0f, 0.25f,
              0.5f};
}

inline void expect_same_pools(const FragmentPool& a, const FragmentPool& b, int pixels,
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

}  // namespace tessera

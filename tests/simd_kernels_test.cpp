// The vector kernels against their scalar references, bit for bit, on every SIMD target this
// machine runs (tessera/simd.h): random triangles of every size (each kernel has a path for small
// and for large ones), every depth function, chunks of every size, with and without depth clip.
#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "tessera/simd.h"
#include "raster/depth_check.h"
#include "raster/setup.h"

namespace tessera {
namespace {

// Runs `body` once per SIMD target, with the dispatch restricted to it.
template <typename Body>
void for_each_target(Body&& body) {
    const std::vector<std::string> targets = simd_targets();
    ASSERT_FALSE(targets.empty());
    for (const std::string& t : targets) {
        ASSERT_TRUE(use_simd_target(t));
        ASSERT_EQ(simd_target(), t);
        SCOPED_TRACE("SIMD target " + t);
        body();
    }
    use_simd_target("");
}

// Random triangles over a 512x512 viewport: a third a few pixels across, a third tens, a third
// hundreds, with depths partly outside [0, 1] so that depth clip matters.
struct RandomPrimitives {
    std::mt19937 rng{20261215};

    bool next(Primitive& p) {
        std::uniform_real_distribution<float> centre(-20.0f, 532.0f), unit(0.0f, 1.0f), z(-0.2f, 1.2f);
        const float sizes[3] = {4.0f, 40.0f, 400.0f};
        const float size = sizes[rng() % 3];
        std::uniform_real_distribution<float> offset(-size, size);
        const float cx = centre(rng), cy = centre(rng);
        ScreenVertex v[3];
        VertexAttributes a[3] = {};
        for (int i = 0; i < 3; ++i) v[i] = {cx + offset(rng), cy + offset(rng), z(rng), 0.5f + unit(rng)};
        SetupParams params;
        params.width = params.height = 512;
        return setup_triangle(v, a, nullptr, nullptr, params, p) == SetupResult::Ok;
    }
};

TEST(SimdKernels, DepthCheckIsTheScalarReferenceBitForBit) {
    const DepthFunc funcs[] = {DepthFunc::Never,   DepthFunc::Less,     DepthFunc::Equal,
                               DepthFunc::LessEqual, DepthFunc::Greater, DepthFunc::NotEqual,
                               DepthFunc::GreaterEqual, DepthFunc::Always};
    for_each_target([&] {
        RandomPrimitives random;
        std::mt19937 rng(5);
        const int sizes[] = {8, 16, 32, 64, 128};
        int tested = 0;
        for (int trial = 0; trial < 300; ++trial) {
            const int size = sizes[trial % 5];
            // A chunk of the grid, the frame's last ones cut short by its edge.
            const int x0 = static_cast<int>(rng() % (512 / size)) * size;
            const int y0 = static_cast<int>(rng() % (512 / size)) * size;
            const ChunkRect rect{x0, y0, std::min(size, 500 - x0), std::min(size, 500 - y0)};
            if (rect.w <= 0 || rect.h <= 0) continue;
            const std::size_t n = static_cast<std::size_t>(size) * size + kMaxSimdLanes;
            std::vector<float> depth_a(n, 1.0f), depth_b(n, 1.0f);
            std::vector<std::uint32_t> id_a(n, kNoPrimitive), id_b(n, kNoPrimitive);
            DepthChunk a{rect, depth_a.data(), id_a.data(), 1}, b{rect, depth_b.data(), id_b.data(), 1};
            const DepthFunc func = funcs[trial % 8];
            const bool clip = trial % 3 == 0;
            DepthCheckCounters ca, cb;
            for (std::uint32_t id = 0; id < 40; ++id) {
                Primitive p;
                if (!random.next(p)) continue;
                // Every other primitive drawn with Less, so that Equal and the rest meet depths
                // a primitive wrote.
                const DepthFunc f = id % 2 ? func : DepthFunc::Less;
                depth_check(p, id, f, clip, a, ca);
                depth_check_scalar(p, id, f, clip, b, cb);
            }
            ASSERT_EQ(0, std::memcmp(depth_a.data(), depth_b.data(), n * sizeof(float))) << "trial " << trial;
            ASSERT_EQ(id_a, id_b) << "trial " << trial;
            ASSERT_EQ(ca.rasterized, cb.rasterized) << "trial " << trial;
            ASSERT_EQ(ca.passed, cb.passed) << "trial " << trial;
            tested += ca.rasterized > 0;
        }
        EXPECT_GT(tested, 150);
    });
}

}  // namespace
}  // namespace tessera

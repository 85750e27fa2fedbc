// The per-sample depth check's vector kernel against its scalar reference, bit for bit, on every
// SIMD target this machine runs (tessera/simd.h): random triangles, and axis-aligned, sliver and
// large ones, both sample counts, depth functions and depth clip, counts included.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <random>
#include <vector>

#include "random_primitives.h"
#include "raster/coverage.h"
#include "raster/depth_check.h"
#include "raster/setup.h"
#include "tessera/simd.h"
#include "test_util.h"

namespace tessera {
namespace {

// Two depth chunks of one rectangle (buffers for a chunk `size` pixels square), one drawn by
// depth_check_samples and one by its scalar reference, with their counts.
struct SampleChunkPair {
    std::size_t len;
    std::vector<float> depth_a, depth_b;
    std::vector<std::uint32_t> id_a, id_b;
    DepthChunk a, b;
    DepthCheckCounters ca, cb;

    SampleChunkPair(const ChunkRect& rect, int size, int n)
        : len(static_cast<std::size_t>(size) * size * n + kMaxSimdLanes),
          depth_a(len, 1.0f),
          depth_b(len, 1.0f),
          id_a(len, kNoPrimitive),
          id_b(len, kNoPrimitive),
          a{rect, depth_a.data(), id_a.data(), n},
          b{rect, depth_b.data(), id_b.data(), n} {}
    SampleChunkPair(const SampleChunkPair&) = delete;

    void draw(const Primitive& p, std::uint32_t id, DepthFunc f, bool clip,
              const SamplePattern& pattern) {
        depth_check_samples(p, id, f, clip, pattern, a, ca);
        depth_check_samples_scalar(p, id, f, clip, pattern, b, cb);
    }
    // The same depths, IDs and counts.
    void expect_same(const std::string& where) const {
        ASSERT_EQ(0, std::memcmp(depth_a.data(), depth_b.data(), len * sizeof(float))) << where;
        ASSERT_EQ(id_a, id_b) << where;
        ASSERT_EQ(ca.rasterized, cb.rasterized) << where;
        ASSERT_EQ(ca.passed, cb.passed) << where;
    }
};

TEST(SimdKernels, SampleDepthCheckIsTheScalarReferenceBitForBit) {
    const DepthFunc funcs[] = {DepthFunc::Less, DepthFunc::LessEqual, DepthFunc::Greater,
                               DepthFunc::NotEqual, DepthFunc::Always};
    for_each_simd_target([&] {
        for (Antialias mode : {Antialias::ABuffer8, Antialias::ABuffer16}) {
            const SamplePattern& pattern = sample_pattern(mode);
            const int n = pattern.count;
            RandomPrimitives random;
            random.margin = pattern.margin;
            std::mt19937 rng(6);
            const int sizes[] = {8, 16, 32, 64};
            std::uint64_t rasterized = 0;
            for (int trial = 0; trial < 200; ++trial) {
                const int size = sizes[trial % 4];
                const ChunkRect rect = random_chunk(rng, size);
                if (rect.w <= 0 || rect.h <= 0) continue;
                SampleChunkPair chunks(rect, size, n);
                const DepthFunc func = funcs[trial % 5];
                const bool clip = trial % 3 == 0;
                for (std::uint32_t id = 0; id < 30; ++id) {
                    Primitive p{};
                    if (!random.next(p)) continue;
                    chunks.draw(p, id, id % 2 ? func : DepthFunc::Less, clip, pattern);
                }
                ASSERT_NO_FATAL_FAILURE(chunks.expect_same(std::to_string(n) + " samples, trial " +
                                                           std::to_string(trial)));
                rasterized += chunks.ca.rasterized;
            }
            EXPECT_GT(rasterized, 10000u);
        }
    });
}

// The per-sample kernel's other paths against the scalar reference: rows found by their span
// (boxes 17 pixels wide and more) next to whole rows (narrower boxes), edges along a row or a
// column (dx = 0 or dy = 0, the span's special case), slivers thinner than a pixel whose span is
// a pixel or two, vertices on the 1/16-pixel grid of the sample positions (edge values exactly 0
// at samples: the fill rule's ties), and primitives too large to be small whose edge values fit
// 32 bits or do not (the scalar walk), with both sample counts, depth clip and depth functions
// that meet equal depths.
TEST(SimdKernels, SampleDepthCheckOnAxisAlignedThinAndLargePrimitives) {
    const DepthFunc funcs[] = {DepthFunc::Less, DepthFunc::Equal, DepthFunc::GreaterEqual,
                               DepthFunc::Always};
    for_each_simd_target([&] {
        for (Antialias mode : {Antialias::ABuffer8, Antialias::ABuffer16}) {
            const SamplePattern& pattern = sample_pattern(mode);
            const int n = pattern.count;
            std::mt19937 rng(17);
            std::uniform_real_distribution<float> unit(0.0f, 1.0f), z(-0.2f, 1.2f);
            const auto grid = [&](float lo, float hi) {  // on the samples' 1/16-pixel grid
                return std::round((lo + (hi - lo) * unit(rng)) * 16.0f) / 16.0f;
            };
            std::uint64_t rasterized = 0;
            int wide = 0, narrow = 0, large_fits = 0, large_overflows = 0, flat = 0;
            for (int trial = 0; trial < 120; ++trial) {
                const int size = trial % 6 == 0 ? 128 : trial % 3 == 0 ? 64 : 32;
                const int x0 = static_cast<int>(rng() % (512 / size)) * size;
                const int y0 = static_cast<int>(rng() % (512 / size)) * size;
                const ChunkRect rect{x0, y0, size, size};
                SampleChunkPair chunks(rect, size, n);
                const DepthFunc func = funcs[trial % 4];
                const bool clip = trial % 2 == 0;
                for (std::uint32_t id = 0; id < 24; ++id) {
                    const float cx = grid(x0 - 8.0f, x0 + size + 8.0f),
                                cy = grid(y0 - 8.0f, y0 + size + 8.0f);
                    ScreenVertex v[3];
                    const int shape = static_cast<int>(id % 4);
                    if (shape == 0) {  // legs along the axes, 4 to 40 pixels, any orientation
                        const float sx = grid(4.0f, 40.0f) * (rng() % 2 ? 1.0f : -1.0f);
                        const float sy = grid(4.0f, 40.0f) * (rng() % 2 ? 1.0f : -1.0f);
                        v[0] = {cx, cy, 0, 1};
                        v[1] = {cx + sx, cy, 0, 1};
                        v[2] = {cx, cy + sy, 0, 1};
                    } else if (shape == 1) {  // a sliver 20 to 60 pixels long, under a pixel wide
                        const float angle = 6.2831853f * unit(rng),
                                    length = 20.0f + 40.0f * unit(rng);
                        const float across = 0.05f + 0.75f * unit(rng);
                        const float dx = std::cos(angle), dy = std::sin(angle);
                        v[0] = {cx, cy, 0, 1};
                        v[1] = {cx + length * dx, cy + length * dy, 0, 1};
                        v[2] = {cx + length * dx - across * dy, cy + length * dy + across * dx, 0,
                                1};
                    } else {  // 65 to 180 or 400 to 1500 pixels across: not small
                        const float spread =
                            shape == 2 ? 65.0f + 115.0f * unit(rng) : 400.0f + 1100.0f * unit(rng);
                        for (ScreenVertex& s : v)
                            s = {grid(cx - spread / 2, cx + spread / 2),
                                 grid(cy - spread / 2, cy + spread / 2), 0, 1};
                    }
                    for (ScreenVertex& s : v) {
                        s.z = id % 3 == 0 ? 0.5f : z(rng);  // equal depths for Equal and ties
                        s.inv_w = 0.5f + unit(rng);
                    }
                    VertexAttributes attrs[3] = {};
                    SetupParams params;
                    params.width = params.height = 512;
                    params.sample_margin = pattern.margin;
                    Primitive p{};
                    if (setup_triangle(v, attrs, nullptr, nullptr, params, p) != SetupResult::Ok)
                        continue;
                    const PixelBox box = overlap(p, rect);
                    if (box.x1 >= box.x0 && box.y1 >= box.y0) {
                        (box.x1 - box.x0 >= 16 ? wide : narrow) += 1;
                        // Where a large one's edge values fit 32 bits (with a bit to spare),
                        // the kernel takes it; elsewhere the scalar walk.
                        if (!p.small) {
                            std::int64_t most = 0;
                            for (const EdgeFunction& e : p.edge)
                                for (int px : {box.x0, box.x1 + 1})
                                    for (int py : {box.y0, box.y1})
                                        most = std::max(
                                            most, std::abs(e.at(px, py)) + e.reach(pattern.margin));
                            (most < (std::int64_t{1} << 30) ? large_fits : large_overflows) += 1;
                        }
                        flat += p.edge[0].dx == 0 || p.edge[1].dx == 0 || p.edge[2].dx == 0;
                    }
                    chunks.draw(p, id, id % 2 ? func : DepthFunc::Less, clip, pattern);
                }
                ASSERT_NO_FATAL_FAILURE(chunks.expect_same(std::to_string(n) + " samples, trial " +
                                                           std::to_string(trial)));
                rasterized += chunks.ca.rasterized;
            }
            // Every path taken, often.
            EXPECT_GT(wide, 200);
            EXPECT_GT(narrow, 200);
            EXPECT_GT(large_fits, 100);
            EXPECT_GT(large_overflows, 100);
            EXPECT_GT(flat, 200);
            EXPECT_GT(rasterized, 50000u);
        }
    });
}

}  // namespace
}  // namespace tessera

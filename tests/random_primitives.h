// Random triangles for the vector kernels' tests against their scalar references
// (tests/simd_kernels_test.cpp, tests/sample_depth_check_test.cpp).
#pragma once

#include <algorithm>
#include <random>

#include "raster/setup.h"

namespace tessera {

// Random triangles over a 512x512 viewport, a few pixels across, tens, and hundreds, with depths
// partly outside [0, 1] so that depth clip matters.
struct RandomPrimitives {
    std::mt19937 rng{20261215};
    int margin = 0;  // setup's sample margin (anti-aliasing), 1/256 pixel

    bool next(Primitive& p) {
        std::uniform_real_distribution<float> centre(-20.0f, 532.0f), unit(0.0f, 1.0f),
            z(-0.2f, 1.2f);
        // 32: vertices up to 64 pixels apart, at the edge of what the kernels take as small.
        const float sizes[4] = {4.0f, 32.0f, 40.0f, 400.0f};
        const float size = sizes[rng() % 4];
        std::uniform_real_distribution<float> offset(-size, size);
        const float cx = centre(rng), cy = centre(rng);
        ScreenVertex v[3];
        VertexAttributes a[3] = {};
        for (int i = 0; i < 3; ++i)
            v[i] = {cx + offset(rng), cy + offset(rng), z(rng), 0.5f + unit(rng)};
        SetupParams params;
        params.width = params.height = 512;
        params.sample_margin = margin;
        return setup_triangle(v, a, nullptr, nullptr, params, p) == SetupResult::Ok;
    }
};

// A chunk of a `size`-pixel grid over RandomPrimitives' viewport, chosen at random, cut short by a
// frame edge at 500 pixels (so that some chunks are partial); empty when the edge leaves none.
inline ChunkRect random_chunk(std::mt19937& rng, int size) {
    const int x0 = static_cast<int>(rng() % static_cast<unsigned>(512 / size)) * size;
    const int y0 = static_cast<int>(rng() % static_cast<unsigned>(512 / size)) * size;
    return {x0, y0, std::min(size, 500 - x0), std::min(size, 500 - y0)};
}

}  // namespace tessera

// What the reference does on the CPU after llvmpipe has drawn: composite the transparent layers
// it drew one triangle at a time, and average a supersampled image down to the scene's size.
// Both are a few lines of arithmetic, kept apart from the GL state so that tests can check them
// on hand-made inputs (blend_reference_test.cpp).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "tessera/options.h"

namespace tessera::reference {

// One transparent triangle's colour and window depth at one pixel of the drawing buffer, as
// llvmpipe computed them (lit, textured, clamped, 8 bits a channel).
struct Layer {
    std::uint32_t pixel;
    float depth;
    std::uint8_t rgba[4];
};

// Composites `layers` over `base` (the opaque image, RGBA8) in place: at each pixel the layers
// in depth order, nearest first, each weighted by its alpha and by what the nearer ones leave
// (c += (1 - a) As Cs, a += (1 - a) As), then the opaque colour by what is left. Equal depths go
// by colour, as tessera's resolve does, so the result does not depend on the layers' order.
// Reorders `layers`.
void composite_layers(std::vector<Layer>& layers, std::span<std::uint8_t> base);

// Whether a fragment at depth `z` passes `func` against the depth `stored` (GL's comparisons).
bool depth_passes(DepthFunc func, float z, float stored);

// Averages each factor x factor block of `src` (RGBA8, `width` * `factor` wide, row 0 at the
// bottom as GL reads) into one pixel of the returned image (row 0 at the top, as tessera's),
// over the block's samples that `antialias` uses: all 16 of the 4x4 grid for abuffer16, the 8 of
// its checkerboard for abuffer8 (tessera's sample positions: docs/antialiasing.md). `factor` is
// 4 for both.
std::vector<std::uint8_t> downsample(std::span<const std::uint8_t> src, int width, int height,
                                     int factor, Antialias antialias);

}  // namespace tessera::reference

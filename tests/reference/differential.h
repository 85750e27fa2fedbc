// What the differential tests share (reference_test.cpp and the files beside it): the image
// size, thresholds, the scene helpers, and the comparison that prints its figures and writes the
// three images on a failure (to $TESSERA_REFERENCE_OUT or a temporary folder; with
// TESSERA_REFERENCE_OUT set, every comparison's). Thresholds are justified in docs/testing.md.
#pragma once

#include <limits>
#include <string>

#include "reference.h"
#include "tessera/tessera.h"

namespace tessera::reference {

inline constexpr int kWidth = 256, kHeight = 192;
inline constexpr double kExact = std::numeric_limits<double>::infinity();

// A scene's thresholds: PSNR over RGB at least `min_psnr` dB, and at most `max_over` of the
// pixels differing by more than 2/255 in a channel.
struct Threshold {
    double min_psnr;
    double max_over;  // fraction of the pixels
};
// Gouraud-lit opaque scenes (docs/testing.md: where their few differing pixels come from).
inline constexpr Threshold kLit{55.0, 0.0002};
// Scenes without specular highlights or depth ties (flat faces whose centroid and provoking
// vertex get the same colour; unlit meshes): no pixel over 2/255.
inline constexpr Threshold kNoOutliers{55.0, 0.0};
// Coverage and constant colours only: the same pixels, the same bits.
inline constexpr Threshold kIdentical{kExact, 0.0};

// A scene of scenes/ at kWidth x kHeight.
Scene load(const std::string& name);

// The scene under the gl profile with only the options the reference models (clip, shading,
// depth function, culling); every other option at its default, so anti-aliasing is off (the
// anti-aliased comparisons turn it on themselves).
Scene gl_profile(const Scene& in);

// A gallery scene at kWidth x kHeight under gl_profile.
Scene gallery_scene(const std::string& name);

// Every triangle one constant, unlit colour: what each pixel shows is then its samples' coverage
// alone, and the two sides must agree to rounding.
Scene constant_colours(const Scene& in);

// Renders with both (tessera on one thread) and prints the figures docs/testing.md quotes.
Comparison render_and_compare(const Scene& scene, const std::string& label,
                              FrameBuffer* ours_out = nullptr, const ReferenceOptions& ro = {},
                              FrameBuffer* reference_out = nullptr);

// render_and_compare, then EXPECTs the threshold; writes the images on a failure.
// `reference_out`, when given, receives the reference image (for a second comparison with it).
void expect_within(const Scene& scene, const std::string& label, Threshold t,
                   const ReferenceOptions& ro = {}, FrameBuffer* reference_out = nullptr);

// Textured scenes: measured, then set a little below (docs/testing.md, "Textures", gives each
// figure and where its differences come from). Level selection: llvmpipe computes lambda once per
// 2x2 quad from finite differences, tessera per pixel from the analytic derivatives, so pixels
// near a level boundary read different levels (large differences, few pixels). Filtering:
// llvmpipe's bilinear weights are 8-bit fixed point, and minified far texels are sensitive to the
// different interpolation set-up (snapped or unsnapped vertices).
inline Threshold textured_plane_threshold(TextureFilter f) {
    switch (f) {
        case TextureFilter::Nearest:
            return {45.0, 0.001};  // 47.76 dB, 24 pixels over (level boundaries)
        case TextureFilter::Bilinear:
            return {42.0, 0.008};      // 44.81 dB, 289 pixels over (level boundaries)
        default: return {50.0, 0.04};  // 52.11 dB, 1,526 pixels over (blend weight frac(lambda))
    }
}
}  // namespace tessera::reference

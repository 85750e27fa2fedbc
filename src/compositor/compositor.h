// Compositor (thesis section 1.2.1, Talisman's image layers; docs/layers.md): the layers' images
// -> the output image, chunk by chunk. Each layer is warped by its affine map with filtered
// sampling (bilinear, supersampled over the pixel's footprint where the warp minifies) and laid
// over the layers behind it by priority, or sorted per pixel by depth within a run of depth
// layers; last, the whole over the opaque background.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "tessera/layers.h"

namespace tessera {

// One layer as the compositor reads it: a rendering and where it goes.
struct LayerImage {
    int width = 0, height = 0;
    const std::uint8_t* rgba = nullptr;  // width*height*4, premultiplied, row 0 at the top
    const float* depth = nullptr;        // width*height window depth; needed when by_depth
    Affine2 warp;                        // layer pixels -> output pixels
    bool by_depth = false;
};

// One layer's part of the compositor's work (docs/architecture-model.md, the compositor).
struct LayerCounters {
    std::uint64_t samples = 0;  // output pixels the layer was sampled at (its chunks not skipped)
    std::uint64_t covered = 0;  // of those, the sample not transparent: pixels composited
    std::uint64_t taps = 0;     // bilinear samples taken
    std::uint64_t texels_read = 0;       // its texels those taps read (outside the image: none)
    std::uint64_t depth_reads = 0;       // depth texels read to sort a run of depth layers
    std::uint64_t footprint_texels = 0;  // texels one chunk's pixels sample: (32 (|j00| + |j01|)
                                         // + 2) x (32 (|j10| + |j11|) + 2) for a 32-pixel chunk
    LayerCounters& operator+=(const LayerCounters& o);
};

// Work done, for the statistics: totals and, in the order the layers were given, per layer.
struct CompositorCounters {
    std::uint64_t taps = 0;             // bilinear samples taken, every layer and pixel
    std::uint64_t pixels = 0;           // output pixels written
    std::uint64_t samples = 0;          // (output pixel, layer) pairs sampled
    std::uint64_t covered = 0;          // of those, not transparent: laid over what is behind
    std::uint64_t texels_read = 0;      // layer texels read by the taps, 4 bytes each
    std::uint64_t depth_lookups = 0;    // depth samples taken by runs of depth layers
    std::uint64_t depth_reads = 0;      // of those, inside the image: a 4-byte depth read
    std::uint64_t texels_scanned = 0;   // texels the occupancy pass read (every layer's, once)
    std::vector<LayerCounters> layers;  // by the order of `layers`
};

// The inverse of an affine map; throws tessera::Error when `a` is singular (a layer warped onto
// a line has no inverse to sample it by).
Affine2 inverse(const Affine2& a);

// Supersamples per output pixel along output x and y for the inverse map `inv` (layer pixels per
// output pixel): ceil(L - 0.25) for a footprint edge of L texels, so that neighbouring taps lie
// at most 1.25 texels apart, from 1 up to kMaxCompositorTaps. A footprint up to 1.25 texels is
// one bilinear tap: the near-identity warps of reuse (a layer shrinking by a few percent) are
// not blurred by a second tap.
glm::ivec2 footprint_taps(const Affine2& inv);
inline constexpr double kOneTapFootprint = 1.25;  // texels
inline constexpr int kMaxCompositorTaps = 8;      // per axis: minification past 8 aliases

// The layer's premultiplied colour (each channel in [0, 1]) sampled bilinearly at layer point
// (x, y) (pixel centres at +0.5); texels outside the image are transparent black.
glm::vec4 sample_bilinear(const LayerImage& layer, double x, double y);
// The same, adding to `reads` the texels it read (0 to 4: one on a texel centre, none outside).
glm::vec4 sample_bilinear(const LayerImage& layer, double x, double y, std::uint64_t& reads);

// Composites `layers` (back first: the order of priority) over `background` into `out`
// (width*height*4 RGBA8), in square chunks of `chunk` pixels, chunks on the calling arena's
// threads. Each output pixel depends on nothing but the layers: the same bits on any thread
// count.
CompositorCounters composite_layers(std::span<const LayerImage> layers, const glm::vec3& background,
                                    int width, int height, int chunk, std::uint8_t* out);

}  // namespace tessera

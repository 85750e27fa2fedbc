// Gouraud shading (section 4.4), and the per-pixel lighting of Phong and Fast Phong shading
// (4.5, pixel_lighting.h), lazily: after the depth check, each pixel's colour is
// interpolated from the one primitive its ID names, so hidden pixels are never shaded (Heresy's
// lazy shading, section 1.12.1). Interpolation is perspective-correct: colour/w and 1/w are
// affine in screen space, their ratio is the colour.
#pragma once

#include <cstdint>
#include <span>

#include <glm/glm.hpp>

#include "raster/fragment.h"
#include "raster/pixel_lighting.h"
#include "raster/types.h"

namespace tessera {

// The colour of primitive p at pixel (px, py).
glm::vec4 shade_pixel(const Primitive& p, int px, int py);

// shade_pixel for pixels px0 .. px0 + n - 1 of row py, into out[0 .. n-1]: the same values, in
// vector code where p is Gouraud-shaded (not flat).
void shade_run(const Primitive& p, int px0, int py, int n, glm::vec4* out);

// shade_pixel for the n fragments (consecutive records) of Gouraud-shaded, not flat, primitive p
// in the chunk `rect`, each at its own pixel, into out[0 .. n): in vector code, a fragment a lane.
// The records are read a vector at a time past the n-th (the pool is padded for it).
void shade_fragment_run(const Primitive& p, const Fragment* fragments, int n, const ChunkRect& rect,
                        glm::vec4* out);

struct ShadeCounters {
    std::uint64_t shaded = 0;            // (primitive, pixel) colours computed: visible ones only
    std::uint64_t fragments_shaded = 0;  // of those, transparent fragments
    std::uint64_t lit_per_pixel = 0;     // of those, lit per pixel (Phong, Fast Phong)
    std::uint64_t fast_phong = 0;        // of those, by Fast Phong
    std::uint64_t fogged = 0;            // of those, fogged (the fragment path fogs as it shades)
    std::uint64_t reflected = 0;         // of those, environment-mapped (fragment path)

    ShadeCounters& operator+=(const ShadeCounters& o) {
        shaded += o.shaded;
        fragments_shaded += o.fragments_shaded;
        lit_per_pixel += o.lit_per_pixel;
        fast_phong += o.fast_phong;
        fogged += o.fogged;
        reflected += o.reflected;
        return *this;
    }
};

// Shades every pixel of the chunk that has a primitive; the rest get `background`. Primitives
// with p.lit != None are lit per pixel through `ctx` (pixel_lighting.h).
ShadeCounters shade_chunk(const DepthChunk& dc, std::span<const Primitive> primitives,
                          const ShadingContext& ctx, const glm::vec4& background, ColourChunk& out);

// shade_chunk then write_chunk's colours (framebuffer.h), for a chunk where no stage follows
// shading (no texture mapping, reflection or fog): the same RGBA8 in the frame, the same counts,
// without the chunk's float colours between (a Gouraud run is quantized in the registers that
// shaded it). The chunk's depths are still write_chunk_depth's to copy.
ShadeCounters shade_chunk_to_frame(const DepthChunk& dc, std::span<const Primitive> primitives,
                                   const ShadingContext& ctx, const glm::vec4& background,
                                   const FrameTarget& fb);

}  // namespace tessera

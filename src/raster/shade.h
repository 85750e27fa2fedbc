// Gouraud shading (section 4.4), lazily: after the depth check, each pixel's colour is
// interpolated from the one primitive its ID names, so hidden pixels are never shaded (Heresy's
// lazy shading, section 1.12.1). Interpolation is perspective-correct: colour/w and 1/w are
// affine in screen space, their ratio is the colour.
#pragma once

#include <cstdint>
#include <span>

#include <glm/glm.hpp>

#include "raster/types.h"

namespace tessera {

// The colour of primitive p at pixel (px, py).
glm::vec4 shade_pixel(const Primitive& p, int px, int py);

// Shades every pixel of the chunk that has a primitive; the rest get `background`.
// Returns the number of pixels shaded.
std::uint64_t shade_chunk(const DepthChunk& dc, std::span<const Primitive> primitives,
                          const glm::vec4& background, ColourChunk& out);

}  // namespace tessera

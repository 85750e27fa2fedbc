// The colour of one primitive at one pixel: shading (section 4.4), texture level (4.3) and
// texture mapping (4.7) for a single pixel. The anti-aliased and transparent path calls it once
// per primitive a pixel shows, only for what survives the depth check and reaches the resolve.
#pragma once

#include <span>

#include "raster/pixel_lighting.h"
#include "raster/texture_sample.h"
#include "raster/types.h"
#include "tessera/scene.h"

namespace tessera {

// `id` is p's index (for the per-pixel lighting data in `ctx`).
glm::vec4 surface_colour(const Primitive& p, std::uint32_t id, int px, int py,
                         const ShadingContext& ctx, SampleCounters& counters);

}  // namespace tessera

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

// surface_colour for pixels px0 .. px0 + n - 1 of row py (n <= 64), into out[0 .. n-1]: the same
// values, by the stages' run functions (vector code) where p is lit per vertex.
void surface_run(const Primitive& p, std::uint32_t id, int px0, int py, int n,
                 const ShadingContext& ctx, SampleCounters& counters, glm::vec4* out);

}  // namespace tessera

// The colour of one primitive at one pixel: shading (section 4.4), texture level (4.3) and
// texture mapping (4.7) for a single pixel. The anti-aliased and transparent path calls it once
// per primitive a pixel shows, only for what survives the depth check and reaches the resolve.
#pragma once

#include <span>

#include "raster/texture_sample.h"
#include "raster/types.h"
#include "tessera/scene.h"

namespace tessera {

glm::vec4 surface_colour(const Primitive& p, int px, int py, std::span<const Material> materials,
                         SampleCounters& counters);

}  // namespace tessera

// Texture mapping (section 4.7, figure 4.11): after shading, each visible pixel of a textured
// primitive fetches its filtered texel at the footprint the texture level stage found, and
// combines it with the shaded colour by the sampler's mode (off, replace, blend, decal).
#pragma once

#include <span>

#include "raster/texture_sample.h"
#include "raster/types.h"

namespace tessera {

// One pixel: the texel at footprint `f` of material m's texture, filtered by its sampler and
// combined with the shaded colour `cf`.
glm::vec4 map_texel(const RasterMaterial& m, const TexelFootprint& f, const glm::vec4& cf,
                    SampleCounters& counters);

void texture_map(const DepthChunk& dc, const FootprintChunk& footprints,
                 std::span<const Primitive> primitives, std::span<const RasterMaterial> materials,
                 ColourChunk& colour, SampleCounters& counters);

}  // namespace tessera

// Scan conversion with shading as the pixels are generated (Talisman's rasterizer, thesis
// 1.15.5; Tayra's scan conversion module, 1.12.3): one primitive over a unit's depth and colour
// buffers, each pixel that passes the depth test shaded, textured and written at once, whether or
// not a later primitive hides it. No lazy shading: the image is the same, the work is not.
#pragma once

#include <cstdint>
#include <span>

#include "organisation/region_buffers.h"
#include "raster/raster_params.h"
#include "raster/types.h"
#include "tessera/stats.h"

namespace tessera {

// Primitive `id` over the unit `unit` (its depths, IDs and colours, row-major over unit.rect):
// its pixels that pass the depth test take its depth, ID and shaded, textured colour. The
// stages are tessera's own (depth_check, texture_level, shade_chunk, texture_map), run on the
// part of the unit inside the primitive's box, in `box` (scratch), so every pixel gets the bits
// tessera's lazy path gives it when it wins. Counts into `st`, and when `rows` is not empty
// (one per row of the unit) into each of the rows its box spans: a visit, its pixels tested and
// shaded. A transparent primitive (Tayra's, after the opaque ones) instead blends its passing
// pixels over the unit's colours, source alpha over, and writes no depth or ID: OpenGL's
// glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA) with glDepthMask(GL_FALSE).
void immediate_primitive(std::span<const Primitive> primitives, std::uint32_t id,
                         const RasterParams& params, DepthChunk& unit, glm::vec4* colour,
                         RegionBuffers& box, std::span<UnitWork> rows, Stats& st);

}  // namespace tessera

// The golden model's chunk (docs/fixed-point.md): chapter 4 for one chunk in fixed point, stage by
// stage in the thesis's order, every pixel through the same path (per-sample depth check,
// fragments for transparent primitives, shading at the pixel centre, blending per sample, the
// resolve), recording each stage's vectors when asked.
#pragma once

#include "raster/chunk.h"

namespace tessera::golden {

void raster_chunk_fixed(const BinnedFrame& frame, const RasterParams& params, int chunk,
                        const FrameTarget& fb);

}  // namespace tessera::golden

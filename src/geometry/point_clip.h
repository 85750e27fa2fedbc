// Trivial accept/reject of points (sections 3.2 and 3.5 for Tayra's points): a point is kept
// when its centre lies inside the planes its clipping mode clips against (clip: the view volume,
// as OpenGL and llvmpipe drop a point whose centre is outside it; scissor: the front plane and
// the guard band), else dropped whole. Consumes outcodes, produces the
// kept points' vertex indices.
#pragma once

#include <cstdint>
#include <span>

#include "geometry/types.h"

namespace tessera {

// A kept point: its vertex, and the index of the mesh point it is.
struct IndexPoint {
    std::uint32_t v;
    std::uint32_t source;
};

// The points that may be seen into `out` (cleared first); their vertices marked in `used`.
void select_points(std::span<const std::uint32_t> points, std::span<const std::uint8_t> codes,
                   const ClipPlanes& planes, std::span<std::uint8_t> used,
                   FrameVector<IndexPoint>& out);

}  // namespace tessera

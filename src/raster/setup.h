// Triangle setup, the first half of active primitive determination (section 4.1): three screen
// vertices -> a Primitive. Snaps the vertices to the sub-pixel grid, culls by winding, drops
// zero-area triangles, and builds the edge functions and the plane equations that replace the
// thesis's edge walking (chapter 6's planar interpolation).
#pragma once

#include "geometry/types.h"
#include "raster/types.h"
#include "tessera/options.h"

namespace tessera {

enum class SetupResult { Ok, Culled, Degenerate, Offscreen };

// `attrs` are the vertices' attributes; `flat_colour` is used instead when non-null.
SetupResult setup_triangle(const ScreenVertex v[3], const VertexAttributes attrs[3],
                           const glm::vec4* flat_colour, CullMode cull, int width, int height,
                           Primitive& out);

// Snapping to the sub-pixel grid (round to nearest).
std::int64_t snap(float coordinate);

}  // namespace tessera

// Point setup, Tayra's points brought to the triangle rasterizer as lines are (line_setup.h): a
// screen point -> the square of `size` pixels centred on it (OpenGL's aliased point: the size
// rounded to a whole number of pixels, at least one, as llvmpipe draws it), two triangles whose
// fill rule makes it half-open, one colour and one depth throughout. Under anti-aliasing
// (`exact`) the square of the size as it is, its coverage measured by the sample masks (a square,
// not OpenGL's smooth disc).
#pragma once

#include "raster/line_setup.h"

namespace tessera {

// The square of the point at `v` -> `out`, every corner with `attr` and v's depth and 1/w.
void point_setup(const ScreenVertex& v, const VertexAttributes& attr, float size, bool exact,
                 ScreenQuad& out);

}  // namespace tessera

// Point setup: the square, snapped as llvmpipe snaps it.
#include "raster/point_setup.h"

#include <algorithm>
#include <cmath>

#include "core/limits.h"

namespace tessera {

void point_setup(const ScreenVertex& v, const VertexAttributes& attr, float size, bool exact,
                 ScreenQuad& out) {
    const auto one = static_cast<float>(kSubpixelOne);
    // The side in 1/256 pixel, at least one pixel (aliased: a whole number of pixels); the corner
    // from the centre moved by half of it, on tessera's grid (pixel centres at +128). llvmpipe's
    // corner is half the side below the centre in GL's y-up window, which is half the side above
    // it, minus the side, here.
    const long side = exact ? std::max(static_cast<long>(kSubpixelOne), std::lrint(one * size))
                            : std::max(1L, std::lrint(size)) * kSubpixelOne;
    const long x0 = std::lrint(one * v.x) - side / 2;
    const long y0 = std::lrint(one * v.y) + side / 2 - side;
    const long xs[4] = {x0, x0 + side, x0 + side, x0};
    const long ys[4] = {y0, y0, y0 + side, y0 + side};
    for (int i = 0; i < 4; ++i) {
        out.v[i] = {static_cast<float>(xs[i]) / one, static_cast<float>(ys[i]) / one, v.z, v.inv_w};
        out.attr[i] = attr;
    }
}

}  // namespace tessera

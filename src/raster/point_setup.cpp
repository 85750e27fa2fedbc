// Point setup: the square, snapped as llvmpipe snaps it.
#include "raster/point_setup.h"

#include <algorithm>
#include <cmath>
#include <numbers>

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

int smooth_point_sides(float size) {
    const double r = 0.5 * size;
    for (int n = 8; n < kMaxSmoothPointSides; n += 2) {
        const double corner = smooth_point_corner_radius(size, n);
        // The polygon's farthest from the circle: its corners outside, its edges' middles inside.
        const double out = corner - r, in = r - corner * std::cos(std::numbers::pi / n);
        if (std::max(out, in) <= 1.0 / 32.0) return n;
    }
    return kMaxSmoothPointSides;
}

double smooth_point_corner_radius(float size, int sides) {
    const double n = sides;
    return 0.5 * size *
           std::sqrt(2.0 * std::numbers::pi / (n * std::sin(2.0 * std::numbers::pi / n)));
}

int smooth_point_setup(const ScreenVertex& v, const VertexAttributes& attr, float size,
                       ScreenQuad out[kMaxSmoothPointQuads]) {
    const int n = smooth_point_sides(size);
    const double radius = smooth_point_corner_radius(size, n);
    const auto corner = [&](int i) {
        const double a = 2.0 * std::numbers::pi * (i % n) / n;
        return ScreenVertex{static_cast<float>(v.x + radius * std::cos(a)),
                            static_cast<float>(v.y + radius * std::sin(a)), v.z, v.inv_w};
    };
    for (int k = 0; k < n / 2; ++k) {
        ScreenQuad& q = out[k];
        q.v[0] = v;
        q.v[1] = corner(2 * k);
        q.v[2] = corner(2 * k + 1);
        q.v[3] = corner(2 * k + 2);
        for (VertexAttributes& a : q.attr) a = attr;
    }
    return n / 2;
}

}  // namespace tessera

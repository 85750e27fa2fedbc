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

// A smooth (round) point, OpenGL's GL_POINT_SMOOTH: the disc of diameter `size` centred at `v`,
// as the regular polygon of smooth_point_sides(size) sides and the disc's area, a fan of
// triangles about the centre, two a quad: (centre, p[2k], p[2k+1], p[2k+2]). Its coverage is
// then measured by the sample masks as any triangle's (exactly, to the polygon); aliased, it is
// the pixels whose centres the polygon holds. Returns the quads written to `out`.
inline constexpr int kMaxSmoothPointSides = 128;
inline constexpr int kMaxSmoothPointQuads = kMaxSmoothPointSides / 2;
int smooth_point_setup(const ScreenVertex& v, const VertexAttributes& attr, float size,
                       ScreenQuad out[kMaxSmoothPointQuads]);

// The polygon's sides: the fewest (even, at least 8) whose polygon of the disc's area lies within
// 1/32 pixel of the circle, or kMaxSmoothPointSides (0.04 pixel at the largest size, 255).
int smooth_point_sides(float size);

// The radius of that polygon's corners: the disc's area, pi r^2 = (n/2) R^2 sin(2 pi / n).
double smooth_point_corner_radius(float size, int sides);

}  // namespace tessera

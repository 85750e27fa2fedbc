// Line setup: the diamond-exit quad or the rectangle of a segment, and its attributes.
#include "raster/line_setup.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <utility>

#include "core/limits.h"

namespace tessera {

namespace {

// The fill rule llvmpipe's line set-up assumes (its bottom_edge_rule), in its y-up frame: the
// top-left rule there, which is the gl profile's bottom-left rule in tessera's y-down frame
// (FillRule::BottomLeft). It decides whether a y-major segment's end on a row of pixel centres
// keeps its pixel; with it the ends follow OpenGL's half-open rule (tests/line_test.cpp).
constexpr bool kBottomEdgeRule = false;

int subpixel(float a) { return static_cast<int>(std::lrint(static_cast<float>(kSubpixelOne) * a)); }

bool nonnegative(float x) { return x >= 0.0f; }
float fraction(float f) { return f - std::floor(f); }

// The corners of the aliased quad in GL's window, fixed point with pixel centres on multiples of
// 256: the ends moved along the major axis so that the quad starts at the first pixel whose
// diamond the segment leaves and stops before the last one it stays in (OpenGL 1.x 3.4.1,
// llvmpipe's lp_setup_line.c), and the quad `width` pixels across the minor axis. Single
// precision throughout, in llvmpipe's order, so that the ends fall where llvmpipe's fall.
void diamond_quad(float x1, float y1, float x2, float y2, float width, int x[4], int y[4]) {
    const float dx = x1 - x2, dy = y1 - y2;
    float x_offset = 0, y_offset = 0, x_offset_end = 0, y_offset_end = 0;
    const float x1diff = x1 - std::floor(x1) - 0.5f;
    const float y1diff = y1 - std::floor(y1) - 0.5f;
    float x2diff = x2 - std::floor(x2) - 0.5f;
    float y2diff = y2 - std::floor(y2) - 0.5f;
    const int fixed_width = static_cast<int>(std::lrint(std::max(1.0f, width))) * kSubpixelOne;
    bool draw_start, draw_end;
    if (std::fabs(dx) >= std::fabs(dy)) {
        const float dydx = dy / dx;
        if (y2diff == -0.5f && dy < 0.0f) y2diff = 0.5f;
        if (std::fabs(x1diff) + std::fabs(y1diff) < 0.5f)
            draw_start = true;
        else if (nonnegative(x1diff) == nonnegative(-dx))
            draw_start = false;
        else if (nonnegative(-y1diff) != nonnegative(dy))
            draw_start = true;
        else {
            const float yintersect = fraction(y1) + x1diff * dydx;
            draw_start = yintersect < 1.0f && yintersect > 0.0f;
        }
        if (std::fabs(x2diff) + std::fabs(y2diff) < 0.5f)
            draw_end = false;
        else if (nonnegative(x2diff) != nonnegative(-dx))
            draw_end = false;
        else if (nonnegative(-y2diff) == nonnegative(dy))
            draw_end = true;
        else {
            const float yintersect = fraction(y2) + x2diff * dydx;
            draw_end = yintersect < 1.0f && yintersect > 0.0f;
        }
        if (dx < 0.0f) {
            // The ends swapped, so that the quad runs right to left as llvmpipe's does.
            if ((x1diff <= 0.0f) != draw_start) {
                x_offset_end = -x1diff - 0.5f;
                y_offset_end = x_offset_end * dydx;
            }
            if ((x2diff > 0.0f) != draw_end) {
                x_offset = -x2diff - 0.5f;
                y_offset = x_offset * dydx;
            }
            std::swap(x1, x2);
            std::swap(y1, y2);
        } else {
            if ((x1diff > 0.0f) != draw_start) {
                x_offset = -x1diff + 0.5f;
                y_offset = x_offset * dydx;
            }
            if ((x2diff <= 0.0f) != draw_end) {
                x_offset_end = -x2diff + 0.5f;
                y_offset_end = x_offset_end * dydx;
            }
        }
        x[0] = x[3] = subpixel(x1 + x_offset - 0.5f);
        x[1] = x[2] = subpixel(x2 + x_offset_end - 0.5f);
        y[0] = subpixel(y1 + y_offset - 0.5f) - fixed_width / 2;
        y[1] = subpixel(y2 + y_offset_end - 0.5f) - fixed_width / 2;
        y[2] = subpixel(y2 + y_offset_end - 0.5f) + fixed_width / 2;
        y[3] = subpixel(y1 + y_offset - 0.5f) + fixed_width / 2;
        return;
    }
    const float dxdy = dx / dy;
    if (x2diff == -0.5f && dx < 0.0f) x2diff = 0.5f;
    if (std::fabs(x1diff) + std::fabs(y1diff) < 0.5f)
        draw_start = true;
    else if (nonnegative(-y1diff) == nonnegative(dy))
        draw_start = false;
    else if (nonnegative(x1diff) != nonnegative(-dx))
        draw_start = true;
    else {
        const float xintersect = fraction(x1) + y1diff * dxdy;
        draw_start = xintersect < 1.0f && xintersect > 0.0f;
    }
    if (std::fabs(x2diff) + std::fabs(y2diff) < 0.5f)
        draw_end = false;
    else if (nonnegative(-y2diff) != nonnegative(dy))
        draw_end = false;
    else if (nonnegative(x2diff) == nonnegative(-dx))
        draw_end = true;
    else {
        const float xintersect = fraction(x2) + y2diff * dxdy;
        draw_end = xintersect < 1.0f && xintersect >= 0.0f;
    }
    if (dy > 0.0f) {
        // The ends swapped, so that the quad runs from the top down.
        const bool will_draw_start = kBottomEdgeRule ? y1diff >= 0.0f : y1diff > 0.0f;
        const bool will_draw_end = kBottomEdgeRule ? y2diff < 0.0f : y2diff <= 0.0f;
        if (will_draw_start != draw_start) {
            y_offset_end = -y1diff + 0.5f;
            x_offset_end = y_offset_end * dxdy;
        }
        if (will_draw_end != draw_end) {
            y_offset = -y2diff + 0.5f;
            x_offset = y_offset * dxdy;
        }
        std::swap(x1, x2);
        std::swap(y1, y2);
    } else {
        const bool will_draw_start = kBottomEdgeRule ? y1diff < 0.0f : y1diff <= 0.0f;
        const bool will_draw_end = kBottomEdgeRule ? y2diff >= 0.0f : y2diff > 0.0f;
        if (will_draw_start != draw_start) {
            y_offset = -y1diff - 0.5f;
            x_offset = y_offset * dxdy;
        }
        if (will_draw_end != draw_end) {
            y_offset_end = -y2diff - 0.5f;
            x_offset_end = y_offset_end * dxdy;
        }
    }
    x[0] = subpixel(x1 + x_offset - 0.5f) - fixed_width / 2;
    x[1] = subpixel(x2 + x_offset_end - 0.5f) - fixed_width / 2;
    x[2] = subpixel(x2 + x_offset_end - 0.5f) + fixed_width / 2;
    x[3] = subpixel(x1 + x_offset - 0.5f) + fixed_width / 2;
    y[0] = y[3] = subpixel(y1 + y_offset - 0.5f);
    y[1] = y[2] = subpixel(y2 + y_offset_end - 0.5f);
}

// The segment's rectangle: the ends moved by half the width each way across the segment.
void rectangle_quad(float x1, float y1, float x2, float y2, float width, int x[4], int y[4]) {
    const float dx = x1 - x2, dy = y1 - y2;
    const float scale = width * 0.5f / std::sqrt(dx * dx + dy * dy);
    const int tx = subpixel(-dy * scale), ty = subpixel(dx * scale);
    const int ax = subpixel(x1 - 0.5f), ay = subpixel(y1 - 0.5f);
    const int bx = subpixel(x2 - 0.5f), by = subpixel(y2 - 0.5f);
    x[0] = ax - tx, x[1] = bx - tx, x[2] = bx + tx, x[3] = ax + tx;
    y[0] = ay - ty, y[1] = by - ty, y[2] = by + ty, y[3] = ay + ty;
}

}  // namespace

bool line_setup(const ScreenVertex& a, const VertexAttributes& attr_a, const ScreenVertex& b,
                const VertexAttributes& attr_b, const LineSetupParams& params, ScreenQuad& out) {
    // GL's window: y up, so that the end rules (which depend on the direction) are GL's.
    const auto h = static_cast<float>(params.height);
    const float x1 = a.x, y1 = h - a.y, x2 = b.x, y2 = h - b.y;
    const float dx = x1 - x2, dy = y1 - y2;
    if (dx * dx + dy * dy == 0.0f) return false;
    int x[4], y[4];
    if (params.rectangle)
        rectangle_quad(x1, y1, x2, y2, params.width, x, y);
    else
        diamond_quad(x1, y1, x2, y2, params.width, x, y);
    // Where along a -> b a point lies, as the attributes see it: aliased lines vary along the
    // major axis only (llvmpipe's "wide lines formula"), rectangles along the segment.
    const double ex = static_cast<double>(x2) - x1, ey = static_cast<double>(y2) - y1;
    const bool x_major = std::fabs(dx) >= std::fabs(dy);
    const bool affine = params.interpolation == Interpolation::Affine;
    const double qa = affine ? 1.0 : a.inv_w, qb = affine ? 1.0 : b.inv_w;
    const double one = static_cast<double>(kSubpixelOne);
    for (int i = 0; i < 4; ++i) {
        // GL window corner (pixel centres at +0.5) -> tessera's y-down screen, exact in float.
        const double gx = x[i] / one + 0.5, gy = y[i] / one + 0.5;
        const double t = params.rectangle ? ((gx - x1) * ex + (gy - y1) * ey) / (ex * ex + ey * ey)
                         : x_major        ? (gx - x1) / ex
                                          : (gy - y1) / ey;
        const double q = qa + t * (qb - qa);
        const auto mix = [&](float fa, float fb) {
            const double w = fa * qa + t * (fb * qb - fa * qa);
            return static_cast<float>(w / q);
        };
        ScreenVertex& v = out.v[i];
        v.x = static_cast<float>(gx);
        v.y = static_cast<float>(h - gy);
        v.z = static_cast<float>(a.z + t * (static_cast<double>(b.z) - a.z));
        v.inv_w = affine ? a.inv_w : static_cast<float>(q);
        VertexAttributes& r = out.attr[i];
        for (int k = 0; k < 4; ++k) r.colour[k] = mix(attr_a.colour[k], attr_b.colour[k]);
        for (int k = 0; k < 2; ++k) r.uv[k] = mix(attr_a.uv[k], attr_b.uv[k]);
        for (int k = 0; k < 3; ++k) {
            r.normal[k] = mix(attr_a.normal[k], attr_b.normal[k]);
            r.position[k] = mix(attr_a.position[k], attr_b.position[k]);
        }
    }
    return true;
}

std::uint32_t line_stipple_length(const ScreenVertex& a, const ScreenVertex& b) {
    const float length = std::max(std::fabs(a.x - b.x), std::fabs(a.y - b.y));
    if (!std::isfinite(length)) return 0;
    return static_cast<std::uint32_t>(std::min(std::ceil(length), 4.0e9f));
}

std::uint32_t StippleCount::before(std::uint32_t source, std::uint32_t length) {
    bool same_strip = last_ >= 0 && !continues_.empty();
    for (std::int64_t j = last_ + 1; same_strip && j <= source; ++j)
        same_strip = continues_[static_cast<std::size_t>(j)] != 0;
    if (!same_strip) count_ = 0;
    const std::uint32_t before = count_;
    count_ = length > UINT32_MAX - count_ ? UINT32_MAX : count_ + length;
    last_ = source;
    return before;
}

LineStippleStart line_stipple_start(const ScreenVertex& a, const ScreenVertex& b, bool rectangle) {
    // The same major axis as line_setup's (|dx| >= |dy|: x), in either frame.
    const bool x_major = std::fabs(a.x - b.x) >= std::fabs(a.y - b.y);
    LineStippleStart s = kNoStipple;
    s.axis = x_major ? 0 : 1;
    s.start = x_major ? a.x : a.y;
    s.minor = x_major ? a.y : a.x;
    s.dir = (x_major ? b.x >= a.x : b.y >= a.y) ? 1 : -1;
    s.rectangle = rectangle;
    const float along = x_major ? b.x - a.x : b.y - a.y, across = x_major ? b.y - a.y : b.x - a.x;
    s.slope = along != 0.0f ? std::clamp(across / along, -1.0f, 1.0f) : 0.0f;
    return s;
}

void append_quad(const ScreenQuad& quad, const glm::vec4& flat_colour, std::uint32_t source,
                 GeometryOutput& out) {
    const auto base = static_cast<std::uint32_t>(out.vertices.size());
    for (int i = 0; i < 4; ++i) {
        out.vertices.push_back(quad.v[i]);
        out.attributes.push_back(quad.attr[i]);
    }
    out.triangles.push_back({{base, base + 1, base + 2}});
    out.triangles.push_back({{base, base + 2, base + 3}});
    const bool flat = out.shading == Shading::Flat;
    for (int k = 0; k < 2; ++k) {
        if (flat) out.face_colours.push_back(flat_colour);
        if (out.record_sources) out.sources.push_back(source);
    }
}

}  // namespace tessera

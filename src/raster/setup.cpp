// Triangle setup: fixed-point edge functions with the top-left rule, and plane equations.
#include "raster/setup.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

namespace tessera {

namespace {

constexpr std::int64_t kHalf = kSubpixelOne / 2;

std::int64_t floor_div(std::int64_t a, std::int64_t b) {
    std::int64_t q = a / b;
    if ((a % b != 0) && ((a < 0) != (b < 0))) --q;
    return q;
}

// Edge a -> b of a triangle wound so that the interior lies where E > 0.
EdgeFunction make_edge(std::int64_t ax, std::int64_t ay, std::int64_t bx, std::int64_t by,
                       FillRule rule) {
    const std::int64_t dx = bx - ax;
    const std::int64_t dy = by - ay;
    EdgeFunction e;
    // E(X, Y) = dx (Y - ay) - dy (X - ax) at the pixel centre X = 256 px + 128, Y = 256 py + 128.
    e.dx = -dy * kSubpixelOne;
    e.dy = dx * kSubpixelOne;
    e.c = dx * (kHalf - ay) - dy * (kHalf - ax);
    // Top-left rule (y down): a top edge is horizontal with the interior below (dy == 0, dx > 0),
    // a left edge has the interior to its right (dy < 0). Pixel centres exactly on any other
    // edge belong to the neighbour, so two triangles sharing an edge never both cover a pixel.
    // The bottom-left rule takes horizontal edges with the interior above (dx < 0) instead.
    const bool horizontal_owned = rule == FillRule::TopLeft ? dx > 0 : dx < 0;
    const bool owned = (dy == 0 && horizontal_owned) || dy < 0;
    if (!owned) e.c -= 1;
    return e;
}

struct Point {
    double x, y;
};

// Planes f(px, py) affine in the snapped screen positions p, from the values f0, f1, f2 at them,
// anchored at the reference pixel (ox, oy). One plane at a time as setup asks for it: gathering
// the attributes first for one loop over them (which the compiler ran two planes at a time) was
// slower, most of all with two workers, where the loop's loads of what had just been stored
// held half of setup's time in a profile.
class PlaneMaker {
  public:
    PlaneMaker(const Point p[3], double det, int ox, int oy)
        : e1x_(p[1].x - p[0].x),
          e1y_(p[1].y - p[0].y),
          e2x_(p[2].x - p[0].x),
          e2y_(p[2].y - p[0].y),
          cx_(ox + 0.5 - p[0].x),
          cy_(oy + 0.5 - p[0].y),
          det_(det) {}

    PlaneEquation operator()(double f0, double f1, double f2) const {
        const double d1 = f1 - f0, d2 = f2 - f0;
        const double a = (d1 * e2y_ - d2 * e1y_) / det_;
        const double b = (d2 * e1x_ - d1 * e2x_) / det_;
        const double c = f0 + a * cx_ + b * cy_;
        return {static_cast<float>(a), static_cast<float>(b), static_cast<float>(c)};
    }

  private:
    double e1x_, e1y_, e2x_, e2y_, cx_, cy_, det_;
};

}  // namespace

SetupResult setup_triangle(const ScreenVertex v[3], const VertexAttributes attrs[3],
                           const glm::vec4* flat_colour, const glm::vec2* texture_size,
                           const SetupParams& params, Primitive& out, LitPlanes* lit) {
    const CullMode cull = params.cull;
    const int width = params.width, height = params.height;
    int order[3] = {0, 1, 2};
    // Clipping keeps every vertex within the guard band (limits.h), the range the fixed-point
    // budget is made for: a vertex outside it (or not a number) can only come from arithmetic
    // that overflowed upstream, and the triangle is dropped rather than snapped out of range.
    for (int i = 0; i < 3; ++i)
        if (!(std::abs(v[i].x) <= 2 * kGuardBand && std::abs(v[i].y) <= 2 * kGuardBand))
            return SetupResult::Offscreen;
    std::int64_t X[3], Y[3];
    for (int i = 0; i < 3; ++i) {
        X[i] = snap(v[i].x);
        Y[i] = snap(v[i].y);
    }
    const std::int64_t area2 = (X[1] - X[0]) * (Y[2] - Y[0]) - (X[2] - X[0]) * (Y[1] - Y[0]);
    if (area2 == 0) return SetupResult::Degenerate;
    // With y down, a triangle counter-clockwise as the viewer sees it has negative area2.
    const bool front = area2 < 0;
    if ((cull == CullMode::Back && !front) || (cull == CullMode::Front && front))
        return SetupResult::Culled;
    if (front) std::swap(order[1], order[2]);  // wind so that the interior is where E > 0

    std::int64_t xs[3], ys[3];
    for (int i = 0; i < 3; ++i) {
        xs[i] = X[order[i]];
        ys[i] = Y[order[i]];
    }
    const std::int64_t xmin = std::min({xs[0], xs[1], xs[2]});
    const std::int64_t xmax = std::max({xs[0], xs[1], xs[2]});
    const std::int64_t ymin = std::min({ys[0], ys[1], ys[2]});
    const std::int64_t ymax = std::max({ys[0], ys[1], ys[2]});
    // Pixels whose centre (256 p + 128) can lie in the box.
    // A pixel p is in the box when one of its samples, within `margin` of its centre
    // 256 p + 128, can lie in [min, max].
    const std::int64_t margin = params.sample_margin;
    const std::int64_t px0 = std::max<std::int64_t>(
        0, floor_div(xmin - kHalf - margin + kSubpixelOne - 1, kSubpixelOne));
    const std::int64_t px1 =
        std::min<std::int64_t>(width - 1, floor_div(xmax - kHalf + margin, kSubpixelOne));
    const std::int64_t py0 = std::max<std::int64_t>(
        0, floor_div(ymin - kHalf - margin + kSubpixelOne - 1, kSubpixelOne));
    const std::int64_t py1 =
        std::min<std::int64_t>(height - 1, floor_div(ymax - kHalf + margin, kSubpixelOne));
    if (px0 > px1 || py0 > py1) return SetupResult::Offscreen;

    out.xmin = static_cast<std::int32_t>(px0);
    out.xmax = static_cast<std::int32_t>(px1);
    out.ymin = static_cast<std::int32_t>(py0);
    out.ymax = static_cast<std::int32_t>(py1);
    out.ox = out.xmin;
    out.oy = out.ymin;
    out.small = xmax - xmin <= kSmallPrimitive * kSubpixelOne &&
                ymax - ymin <= kSmallPrimitive * kSubpixelOne;
    for (int i = 0; i < 3; ++i) {
        const int j = (i + 1) % 3;
        out.edge[i] = make_edge(xs[i], ys[i], xs[j], ys[j], params.fill_rule);
    }

    // Plane equations from the snapped positions, so that interpolation agrees with coverage.
    Point p[3];
    for (int i = 0; i < 3; ++i)
        p[i] = {static_cast<double>(xs[i]) / kSubpixelOne,
                static_cast<double>(ys[i]) / kSubpixelOne};
    const double det = static_cast<double>(std::abs(area2)) / (kSubpixelOne * kSubpixelOne);
    // Perspective-correct interpolation weights each attribute by 1/w and divides by the
    // interpolated 1/w; affine interpolation is the same with w = 1 everywhere.
    const bool affine = params.interpolation == Interpolation::Affine;
    // Three scalars, not an array: the compiler loaded an array's last two as one pair just after
    // storing them one by one, a load that waits for both stores (most of setup's time with two
    // workers, whose stacks put the pair across a cache line).
    const double q0 = affine ? 1.0 : v[order[0]].inv_w;
    const double q1 = affine ? 1.0 : v[order[1]].inv_w;
    const double q2 = affine ? 1.0 : v[order[2]].inv_w;
    const VertexAttributes& a0 = attrs[order[0]];
    const VertexAttributes& a1 = attrs[order[1]];
    const VertexAttributes& a2 = attrs[order[2]];
    const PlaneMaker plane(p, det, out.ox, out.oy);
    // Each attribute weighted by 1/w at its vertex.
    const auto weighted = [&](float x0, float x1, float x2) {
        return plane(static_cast<double>(x0) * q0, static_cast<double>(x1) * q1,
                     static_cast<double>(x2) * q2);
    };
    out.z = plane(v[order[0]].z, v[order[1]].z, v[order[2]].z);
    out.inv_w = plane(q0, q1, q2);
    out.flat = flat_colour != nullptr;
    if (!out.flat)
        for (int k = 0; k < 4; ++k)
            out.colour_w[k] = weighted(a0.colour[k], a1.colour[k], a2.colour[k]);
    if (lit) {
        for (int k = 0; k < 3; ++k) {
            lit->normal_w[k] = weighted(a0.normal[k], a1.normal[k], a2.normal[k]);
            lit->position_w[k] = weighted(a0.position[k], a1.position[k], a2.position[k]);
        }
    }
    out.textured = texture_size != nullptr;
    if (out.textured)
        for (int k = 0; k < 2; ++k) out.uv_w[k] = weighted(a0.uv[k], a1.uv[k], a2.uv[k]);
    out.transparent =
        out.flat ? flat_colour->a < 1.0f
                 : std::min({attrs[0].colour.a, attrs[1].colour.a, attrs[2].colour.a}) < 1.0f;
    if (out.flat) out.flat_colour = *flat_colour;
    out.lit = lit ? PixelLit::Phong : PixelLit::None;
    if (out.textured) {
        // The primitive rule of section 4.3.1: the ratio of the triangle's area in level-0
        // texels to its area in pixels.
        const glm::dvec2 t0(a0.uv), t1(a1.uv), t2(a2.uv);
        const double uv_area2 =
            std::abs((t1.x - t0.x) * (t2.y - t0.y) - (t2.x - t0.x) * (t1.y - t0.y));
        out.texel_area_ratio =
            static_cast<float>(uv_area2 * texture_size->x * texture_size->y / det);
    }
    return SetupResult::Ok;
}

SetupResult setup_primitive(const GeometryOutput& go, std::size_t index, std::uint32_t id,
                            const SetupParams& params, Primitive& out,
                            std::span<LitPlanes> lit_planes, std::span<FastPhongTerms> fast_terms) {
    const IndexTriangle& tri = go.triangles[index];
    const ScreenVertex v[3] = {go.vertices[tri.v[0]], go.vertices[tri.v[1]], go.vertices[tri.v[2]]};
    const VertexAttributes a[3] = {go.attributes[tri.v[0]], go.attributes[tri.v[1]],
                                   go.attributes[tri.v[2]]};
    const glm::vec4* flat = go.face_colours.empty() ? nullptr : &go.face_colours[index];
    const RasterMaterial& material = params.shading.materials[go.material];
    const bool per_pixel = go.shading == Shading::Phong || go.shading == Shading::FastPhong;
    LitPlanes* lit = per_pixel ? &lit_planes[id] : nullptr;
    const glm::vec2* texture_size = material.texture ? &material.texture_size : nullptr;
    SetupResult r;
    if (index >= go.quads_from && params.cull != CullMode::None) {
        SetupParams uncull = params;
        uncull.cull = CullMode::None;
        r = setup_triangle(v, a, flat, texture_size, uncull, out, lit);
    } else {
        r = setup_triangle(v, a, flat, texture_size, params, out, lit);
    }
    if (r != SetupResult::Ok) return r;
    out.material = go.material;
    if (go.shading == Shading::FastPhong &&
        fast_phong_setup(v, a, out, *lit, material.lighting, *params.shading.lighting,
                         fast_terms[id]))
        out.lit = PixelLit::FastPhong;
    return r;
}

}  // namespace tessera

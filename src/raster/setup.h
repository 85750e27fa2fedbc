// Triangle setup, the first half of active primitive determination (section 4.1): three screen
// vertices -> a Primitive. Snaps the vertices to the sub-pixel grid, culls by winding, drops
// zero-area triangles, and builds the edge functions and the plane equations that replace the
// thesis's edge walking (chapter 6's planar interpolation).
#pragma once

#include <cmath>
#include <cstddef>
#include <span>

#include "raster/pixel_lighting.h"
#include "raster/types.h"
#include "screen_geometry.h"
#include "tessera/options.h"

namespace tessera {

enum class SetupResult { Ok, Culled, Degenerate, Offscreen };

// Which triangle owns a pixel centre lying exactly on an edge, in the image's y-down frame: both
// rules give it to the triangle on the edge's right (left edges); of a horizontal edge, TopLeft
// gives it to the triangle below (the thesis profile), BottomLeft to the one above (Profile::GL:
// what llvmpipe does in GL's y-up window, docs/testing.md).
enum class FillRule { TopLeft, BottomLeft };

struct SetupParams {
    CullMode cull = CullMode::None;
    FillRule fill_rule = FillRule::TopLeft;
    Interpolation interpolation = Interpolation::Perspective;
    int width = 0, height = 0;  // viewport
    // How far (1/256 pixel) a sample may lie from its pixel centre: the bounding box takes every
    // pixel with a sample that may be inside (0 without anti-aliasing; 96 for the 4x4 grid).
    int sample_margin = 0;
    ShadingContext shading;  // the materials (textures) and, for Fast Phong, the lights
};

// `attrs` are the vertices' attributes; `flat_colour` is used instead of their colours when
// non-null; `texture_size` (level 0, texels) when the triangle is textured, else null; `lit`
// when it is lit per pixel: its normal and position planes are written there and `out.lit` is
// PixelLit::Phong (the caller may make it FastPhong).
SetupResult setup_triangle(const ScreenVertex v[3], const VertexAttributes attrs[3],
                           const glm::vec4* flat_colour, const glm::vec2* texture_size,
                           const SetupParams& params, Primitive& out, LitPlanes* lit = nullptr);

// Triangle `index` of object `go` (the geometry half's output) -> primitive `id`: its vertices
// and attributes assembled, setup_triangle, and under per-pixel shading the planes that lighting
// interpolates (lit_planes[id]); a Fast Phong object's primitive gets its Taylor polynomials
// (fast_terms[id]) and is lit by Fast Phong where they apply (pixel_lighting.h), else by Phong.
// `lit_planes` and `fast_terms` are indexed like the frame's primitives and may be empty in
// frames that have no per-pixel shading.
SetupResult setup_primitive(const GeometryOutput& go, std::size_t index, std::uint32_t id,
                            const SetupParams& params, Primitive& out,
                            std::span<LitPlanes> lit_planes, std::span<FastPhongTerms> fast_terms);

// Snapping to the sub-pixel grid (round to nearest).
inline std::int64_t snap(float coordinate) {
    return std::llrint(static_cast<double>(coordinate) * static_cast<double>(kSubpixelOne));
}

}  // namespace tessera

// Line setup, Tayra's traversal of lines (thesis section 1.13.3) brought to the triangle
// rasterizer: a screen-space segment -> the quadrilateral of pixels OpenGL draws for it, as two
// triangles whose edge functions, fill rule and plane equations are the triangles' own, so a line
// is binned, depth-checked and shaded lazily as any triangle is. Aliased lines follow OpenGL's
// diamond-exit rule as llvmpipe implements it (the ends moved by up to half a pixel so that the
// quad covers exactly the pixels whose diamond the segment leaves), widened along the minor axis;
// anti-aliased lines are the segment's rectangle, width wide, whose coverage the sample masks
// measure. Attributes vary along the line only, as llvmpipe interpolates them.
#pragma once

#include <cstdint>
#include <span>

#include "screen_geometry.h"
#include "tessera/options.h"

namespace tessera {

struct LineSetupParams {
    int height = 0;      // viewport, pixels: the diamond-exit rule is taken in GL's y-up window
    float width = 1.0f;  // pixels (a material's line_width)
    bool rectangle =
        false;  // anti-aliased: the exact rectangle, else the aliased diamond-exit quad
    Interpolation interpolation = Interpolation::Perspective;
};

// Four corners, in order around the quadrilateral, with their attributes: the triangles
// (0, 1, 2) and (0, 2, 3).
struct ScreenQuad {
    ScreenVertex v[4];
    VertexAttributes attr[4];
};

// The segment a -> b (screen vertices and attributes) -> its quad; false when it covers nothing
// (both ends at one point).
bool line_setup(const ScreenVertex& a, const VertexAttributes& attr_a, const ScreenVertex& b,
                const VertexAttributes& attr_b, const LineSetupParams& params, ScreenQuad& out);

// Where a stippled segment a -> b counts its fragments from (types.h's LineStippleStart): its
// major axis as line setup takes it, a's coordinates, the direction to b and the slope.
LineStippleStart line_stipple_start(const ScreenVertex& a, const ScreenVertex& b, bool rectangle);
// What the segment from a to b adds to its strip's stipple count: its length in pixels along the
// major axis, rounded up, as llvmpipe's stipple stage counts aliased lines after clipping (0 when
// not finite). Anti-aliased lines count the same way (llvmpipe's count their Euclidean length).
std::uint32_t line_stipple_length(const ScreenVertex& a, const ScreenVertex& b);

// A line stipple's count along an object's strips (Mesh::line_continues), its clipped segments
// asked in the mesh's order: the count runs on through a strip's segments (one clipped away
// adds nothing, as after llvmpipe's clipping) and starts at 0 with each strip.
class StippleCount {
  public:
    explicit StippleCount(std::span<const std::uint8_t> continues) : continues_(continues) {}
    // The count before segment `source` (its index in the mesh), which then adds `length`.
    std::uint32_t before(std::uint32_t source, std::uint32_t length);

  private:
    std::span<const std::uint8_t> continues_;
    std::int64_t last_ = -1;  // the segment asked before
    std::uint32_t count_ = 0;
};

// Appends the quad to the object: its corners to the vertices and attributes, its two triangles
// after the others; `flat_colour` is their face colour when the object is flat shaded, `source`
// their source when the object records sources.
void append_quad(const ScreenQuad& quad, const glm::vec4& flat_colour, std::uint32_t source,
                 GeometryOutput& out);

}  // namespace tessera

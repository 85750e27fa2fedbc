// Shading for the anti-aliased and transparent path: the colour of one primitive at one pixel
// (shading, section 4.4; texture level, 4.3; texture mapping, 4.7), and the passes over a chunk
// that colour what the resolve (blend.h) composites: the transparent fragments, the single
// surface of most pixels, and each opaque primitive at the samples of edge pixels. Only what
// survived the depth check is shaded, each (primitive, pixel) once.
#pragma once

#include <cstdint>
#include <span>

#include "raster/fragment.h"
#include "raster/pixel_lighting.h"
#include "raster/shade.h"
#include "raster/texture_sample.h"
#include "raster/types.h"

namespace tessera {

// `id` is p's index (for the per-pixel lighting data in `ctx`).
glm::vec4 surface_colour(const Primitive& p, std::uint32_t id, int px, int py,
                         const ShadingContext& ctx, SampleCounters& counters);

// surface_colour for pixels px0 .. px0 + n - 1 of row py (n <= 64), into out[0 .. n-1]: the same
// values, by the stages' run functions (vector code) where p is lit per vertex.
void surface_run(const Primitive& p, std::uint32_t id, int px0, int py, int n,
                 const ShadingContext& ctx, SampleCounters& counters, glm::vec4* out);

// A pixel's samples name more than one opaque primitive (or some none): it is an edge pixel.
inline constexpr std::uint32_t kMixedSurface = kNoPrimitive - 1;

// Colours every fragment of the pool not coloured yet. The pool holds them as the depth check
// made them, primitive by primitive and row by row from left to right, so consecutive fragments
// of one primitive on neighbouring pixels of a row are shaded together (surface_run).
void shade_fragments(FragmentPool& pool, const ChunkRect& rect,
                     std::span<const Primitive> primitives, const ShadingContext& ctx,
                     SampleCounters& samples, ShadeCounters& counters);

// The opaque surface of each pixel of `region`, from `surface` (per pixel of the chunk: the
// primitive all its samples name, kNoPrimitive, or kMixedSurface): `colour` gets the colour of
// the single primitive (runs of it along a row at once) or `background`; at a mixed pixel each
// distinct primitive among the samples is shaded once into `mixed`, the pixel's slot there
// (counted from 0 in each call) saying which sample shows which. `colour` is laid out as the
// chunk is.
void shade_surfaces(const DepthChunk& dc, const ChunkRect& region, const std::uint32_t* surface,
                    std::span<const Primitive> primitives, const ShadingContext& ctx,
                    const glm::vec4& background, glm::vec4* colour, const MixedColours& mixed,
                    SampleCounters& samples, ShadeCounters& counters);

// Colours fragments on demand for the depth check, when a pixel past its budget merges two
// fragments (fragment.h) and needs their colours before the resolve. Counts what it shades and
// the time it takes, so that both are booked to shading.
class FragmentShader {
  public:
    FragmentShader(std::span<const Primitive> primitives, const ShadingContext& ctx,
                   SampleCounters& samples)
        : primitives_(primitives), ctx_(ctx), samples_(samples) {}
    void operator()(const Fragment& f, glm::vec4& colour, int px, int py);
    const ShadeCounters& counters() const { return counters_; }
    double ms() const { return ms_; }

  private:
    std::span<const Primitive> primitives_;
    const ShadingContext& ctx_;
    SampleCounters& samples_;
    ShadeCounters counters_;
    double ms_ = 0;
};

}  // namespace tessera

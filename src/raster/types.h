// Value types of the rasterization half (thesis chapter 4): the primitives that triangle setup
// makes once per frame, and the per-chunk buffers a worker fills and drains.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>

#include <glm/glm.hpp>

#include "core/limits.h"
#include "lighting/reflectance.h"
#include "screen_geometry.h"
#include "tessera/environment.h"
#include "tessera/stencil.h"
#include "tessera/texture.h"

namespace tessera {

// An edge function in fixed point, evaluated at pixel centres: E(px, py) = c + px*dx + py*dy for
// integer pixel coordinates. The top-left fill rule is folded into c, so a pixel centre is inside
// the edge exactly when E >= 0. Exact integer arithmetic: the same value whatever order or chunk
// it is evaluated in (overflow budget in limits.h).
struct EdgeFunction {
    std::int64_t c, dx, dy;
    std::int64_t at(int px, int py) const { return c + px * dx + py * dy; }
    // The most E changes between a pixel centre and a point up to `margin` (1/256 pixel) from it
    // along x and along y: the gradient per 1/256 pixel (dx / 256, dy / 256) times the margin.
    std::int64_t reach(int margin) const {
        return ((dx < 0 ? -dx : dx) + (dy < 0 ? -dy : dy)) / kSubpixelOne * margin;
    }
};

// A plane equation for an attribute that is affine in screen space (depth, 1/w, attribute/w):
// f(px, py) = (c + b (py - oy)) + a (px - ox) at pixel centres, ox, oy the primitive's reference
// pixel. Evaluated directly, never by stepping, so every chunk size gives the same bits; the
// bracket is the row's base, which a loop along a row may compute once (same bits again).
struct PlaneEquation {
    float a, b, c;
    float row(float fy) const { return c + b * fy; }
    float at(float row_base, float fx) const { return row_base + a * fx; }
};

// How a primitive's pixels are lit: not at all (their colour is interpolated or flat), or per
// pixel by Phong or Fast Phong shading (raster/pixel_lighting.h).
enum class PixelLit : std::uint8_t { None, Phong, FastPhong };

// The planes per-pixel lighting interpolates. They are kept beside the primitives, in an array
// indexed like them, rather than in Primitive: a Gouraud primitive stays at its size.
struct LitPlanes {
    PlaneEquation normal_w[3];    // world-space normal / w (renormalized per pixel)
    PlaneEquation position_w[3];  // world-space position / w
};
static_assert(sizeof(LitPlanes) == 72,
              "docs/shading.md counts per-pixel lighting's planes at 72 bytes");

// A triangle after setup (section 4.1's "primitive"): everything the raster stages need, with no
// pointer back to the geometry.
struct Primitive {
    // What the depth check and binning read, first: the first two cache lines.
    EdgeFunction edge[3];
    std::int32_t xmin, ymin, xmax, ymax;  // pixel bounding box, inclusive, inside the viewport
    std::int32_t ox, oy;                  // reference pixel of the plane equations
    PlaneEquation z;                      // window depth
    bool transparent;                     // some alpha below 1: drawn as fragments (section 4.2)
    // At most kSmallPrimitive pixels across both ways: every edge value the raster kernels
    // evaluate for it (its box, a vector past its box, the samples around) fits in 31 bits.
    bool small;
    bool flat;
    bool textured;
    PixelLit lit;  // not None: LitPlanes beside it, same index
    std::uint32_t material;
    // What shading reads, for the primitives that won a pixel.
    PlaneEquation inv_w;        // 1/w; the constant 1 when interpolation is affine
    PlaneEquation colour_w[4];  // RGBA / w (perspective-correct Gouraud); lit per pixel: the
                                // unlit Od / w
    PlaneEquation uv_w[2];      // u/w, v/w, when `textured`
    glm::vec4 flat_colour;      // when `flat`
    float texel_area_ratio;     // level-0 texels per pixel of area, when `textured`

    float eval(const PlaneEquation& p, int px, int py) const {
        return p.at(p.row(static_cast<float>(py - oy)), static_cast<float>(px - ox));
    }
    // The perspective-correct colour (RGBA / w over 1 / w) at a pixel, not clamped: Gouraud's
    // colour, or per-pixel lighting's unlit Od.
    glm::vec4 colour_at(int px, int py) const {
        const float w = 1.0f / eval(inv_w, px, py);
        glm::vec4 c;
        for (int k = 0; k < 4; ++k) c[k] = eval(colour_w[k], px, py) * w;
        return c;
    }
};

// The widest and tallest a `small` primitive's vertices spread, in pixels. Edge values over its
// box are below 2 (64 + 17) * 64 * 256^2 < 2^30 in magnitude (an edge's gradient times the
// distance from its vertex, lanes past the box and sample offsets included).
inline constexpr int kSmallPrimitive = 64;

// A chunk's rectangle in pixels.
struct ChunkRect {
    int x0, y0, w, h;
};

// Inclusive pixel bounds; empty when x1 < x0 or y1 < y0.
struct PixelBox {
    int x0, y0, x1, y1;
};

// The part of `r` inside p's bounding box: the only pixels of r that p may cover.
inline PixelBox overlap(const Primitive& p, const ChunkRect& r) {
    return {std::max(r.x0, p.xmin), std::max(r.y0, p.ymin), std::min(r.x0 + r.w - 1, p.xmax),
            std::min(r.y0 + r.h - 1, p.ymax)};
}

// How a material's primitives meet the depth and stencil buffers in the pass that draws them
// (raster/stencil.h): what the depth check reads when the frame has stencil or passes.
struct DrawState {
    bool stencil_test = false;
    Stencil stencil;
    DepthFunc depth_func = DepthFunc::Less;
    bool depth_write = true;
    bool colour_write = true;  // lazily: the sample's ID is written, its colour comes later
    std::uint16_t pass = 0;    // index into the frame's passes (0 without passes)
    // Line stipple (the material's): 0 none; else glLineStipple's factor and pattern, applied to
    // the primitives that have a LineStippleStart.
    int stipple_factor = 0;
    std::uint16_t stipple_pattern = 0xffff;
};

// Fragment index of pixel (px, py) along the segment, 0 for the pixels before it. llvmpipe's
// stipple stage cuts an aliased line into pieces one pixel long along the major axis from its
// first vertex, and a pixel is drawn by the piece that leaves its diamond (diamond exit): the
// index is the number of whole pieces before that exit point. |u| + |e + k u| = 1/2 there, u the
// distance past the centre in the direction of travel, e the line's offset from the centre
// across, k its slope in that direction (|k| <= 1, so the left side grows with u: one root).
// A rectangle (anti-aliased line) has no diamond: its pixels count at their centres.
inline int stipple_index(const LineStippleStart& s, int px, int py) {
    const float fx = static_cast<float>(px) + 0.5f, fy = static_cast<float>(py) + 0.5f;
    const float major = s.axis == 0 ? fx : fy, across = s.axis == 0 ? fy : fx;
    const float dir = static_cast<float>(s.dir);
    float d;
    if (s.rectangle) {
        d = std::floor(dir * (major - s.start) + 0.5f);
    } else {
        const float e = s.minor + s.slope * (major - s.start) - across;
        const float k = s.slope * dir;
        float u = (0.5f - e) / (1.0f + k);
        if (e + k * u < 0.0f && k < 1.0f) u = (0.5f + e) / (1.0f - k);
        d = std::ceil(dir * (major - s.start) + u) - 1.0f;
    }
    return d > 0.0f ? static_cast<int>(std::min(d, 1.0e9f)) : 0;
}

inline bool stipple_draws(const LineStippleStart& s, int factor, std::uint16_t pattern, int px,
                          int py) {
    const int bit = static_cast<int>(
        ((static_cast<std::int64_t>(s.counter) + stipple_index(s, px, py)) / factor) % 16);
    return (pattern >> bit) & 1u;
}

// A material in the form the raster stages use, built once per frame from the scene's.
struct RasterMaterial {
    const Texture* texture = nullptr;  // set when the material is textured and its mode is not Off
    Sampler sampler;
    glm::vec2 texture_size{0.0f};  // level 0, texels
    LightingMaterial lighting;     // for per-pixel lighting (Phong, Fast Phong)
    float line_width = 1.0f;       // pixels, for line setup
    float point_size = 1.0f;       // pixels, for point setup
    bool point_smooth = false;     // round points (point_setup.h)
    DrawState state;
    // A reflective material's environment (raster/environment_map.h); none: not reflective.
    const EnvironmentMap* environment = nullptr;
};

// Where finished chunks go: the frame's RGBA8 colour and float depth images, row-major.
struct FrameTarget {
    std::uint8_t* rgba;  // width * height * 4
    float* depth;        // width * height
    int width, height;
};

// The depth chunk of section 4.2: per pixel the depth and the ID of the nearest opaque primitive.
// Storage is a worker's, sized for the largest chunk, reused chunk after chunk.
// With anti-aliasing each pixel holds one depth and one ID per sample (pixel-major:
// [pixel * samples + sample]); without, one sample at the pixel centre, the same layout.
struct DepthChunk {
    ChunkRect rect;
    // Both hold rect.w * rect.h * samples elements and then kMaxSimdLanes more: the vector
    // kernels' last vector along a row may reach past the buffer's end (core/limits.h).
    float* depth;
    std::uint32_t* id;  // kNoPrimitive where nothing was drawn
    int samples = 1;
};

// The opaque colours of a chunk's mixed pixels (whose samples show more than one surface), from
// shading (surface.h) to the resolve (blend.h). Mixed pixels take slots in the order shading
// meets them: slot[pixel] is a mixed pixel's, colour[slot * samples + e] the colour of the e-th
// surface its samples show (in the order of their first samples), entry[slot * samples + s] the
// surface sample s shows. Each surface's colour is stored once and each sample's byte set
// without a branch a sample (surface.cpp), where a colour a sample was stored by a loop over each
// surface's sample bits, whose trip counts mispredict at most mixed pixels.
struct MixedColours {
    std::uint16_t* slot;
    glm::vec4* colour;
    std::uint8_t* entry;

    // The colour sample s of mixed pixel `pixel` shows, with `samples` samples a pixel.
    const glm::vec4& at(int pixel, int samples, int s) const {
        const int base = slot[pixel] * samples;
        return colour[base + entry[base + s]];
    }
};

// Shaded (and textured) colours of a chunk, RGBA in [0,1], before the frame buffer quantizes them.
struct ColourChunk {
    ChunkRect rect;
    glm::vec4* colour;
};

// Output of texture level determination (section 4.3) for one visible pixel: where it samples
// and at which level of detail.
struct TexelFootprint {
    float u, v;            // texture coordinates at the pixel centre
    float lambda;          // level of detail, biased and clamped: log2 of texels per pixel
    float axis_u, axis_v;  // anisotropic filtering: the footprint's major axis, per pixel
    int taps;              // anisotropic probes along the axis (1 = isotropic)
};

// The footprints of consecutive pixels (a run's, or a chunk's in its pixel order), a field per
// array, so that the vector kernels of texture level determination and sampling store and load a
// field a vector at a time. A view of arrays held elsewhere (FootprintArray, a chunk's scratch).
struct Footprints {
    float* u;
    float* v;
    float* lambda;
    float* axis_u;
    float* axis_v;
    std::int32_t* taps;

    TexelFootprint operator[](std::size_t i) const {
        return {u[i], v[i], lambda[i], axis_u[i], axis_v[i], taps[i]};
    }
    void set(std::size_t i, const TexelFootprint& f) const {
        u[i] = f.u;
        v[i] = f.v;
        lambda[i] = f.lambda;
        axis_u[i] = f.axis_u;
        axis_v[i] = f.axis_v;
        taps[i] = f.taps;
    }
    // The footprints from pixel i on.
    Footprints from(std::size_t i) const {
        return {u + i, v + i, lambda + i, axis_u + i, axis_v + i, taps + i};
    }
    // Footprints over `n` pixels in `fields` (5 n floats) and `taps` (n).
    static Footprints in(float* fields, std::int32_t* taps, std::size_t n) {
        return {fields, fields + n, fields + 2 * n, fields + 3 * n, fields + 4 * n, taps};
    }
};

// Room for n footprints (a run's).
template <std::size_t N>
struct FootprintArray {
    float fields[5 * N];
    std::int32_t taps[N];
    Footprints view() { return Footprints::in(fields, taps, N); }
};

struct FootprintChunk {
    ChunkRect rect;
    Footprints footprint;  // valid where the pixel's primitive is textured
};

}  // namespace tessera

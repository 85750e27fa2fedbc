// Shading for the fragment path: one primitive's colour at one pixel (shade, then texture), and
// the passes that colour fragments and opaque surfaces before the resolve.
#include "raster/surface.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cstring>

#include "core/timer.h"
#include "raster/environment_map.h"
#include "raster/fog.h"
#include "raster/texture_level.h"
#include "raster/texture_map.h"

namespace tessera {

glm::vec4 surface_colour(const Primitive& p, std::uint32_t id, int px, int py,
                         const ShadingContext& ctx, SampleCounters& counters) {
    // Neither lit per pixel, textured nor fogged: shading's colour is all (reflection needs
    // per-pixel lighting), without the tests and calls below.
    if (p.lit == PixelLit::None && !p.textured && !ctx.fog) return shade_pixel(p, px, py);
    glm::vec4 c = p.lit != PixelLit::None ? lit_pixel(p, id, px, py, ctx) : shade_pixel(p, px, py);
    if (p.textured) {
        const RasterMaterial& m = ctx.materials[p.material];
        const TexelFootprint f = texel_footprint(p, px, py, m.sampler, m.texture_size);
        c = map_texel(m, f, c, counters);
    }
    environment_run(p, id, px, py, 1, ctx, counters, &c);
    if (ctx.fog) fog_run(p, px, py, 1, *ctx.fog, &c);
    return c;
}

void surface_run(const Primitive& p, std::uint32_t id, int px0, int py, int n,
                 const ShadingContext& ctx, SampleCounters& counters, glm::vec4* out) {
    if (p.lit != PixelLit::None) {
        for (int j = 0; j < n; ++j) out[j] = surface_colour(p, id, px0 + j, py, ctx, counters);
        return;
    }
    shade_run(p, px0, py, n, out);
    if (p.textured) {
        const RasterMaterial& m = ctx.materials[p.material];
        FootprintArray<64> footprints;
        footprint_run(p, px0, py, n, m.sampler, m.texture_size, footprints.view());
        sample_run(*m.texture, m.sampler, footprints.view(), n, m.sampler.mode, out, counters);
    }
    if (ctx.fog) fog_run(p, px0, py, n, *ctx.fog, out);
}

namespace {

// A primitive whose colour is its Gouraud planes' alone: not flat, lit per pixel, textured or
// fogged (nor reflective, which needs per-pixel lighting).
bool gouraud_alone(const Primitive& p, const ShadingContext& ctx) {
    return !p.flat && p.lit == PixelLit::None && !p.textured && !ctx.fog;
}

// The samples of sid[0 .. n) that name `id`, as bits: n is 8 or 16 (the A-buffer's counts, the
// only ones that make mixed pixels), each a loop of known length, which the compiler unrolls.
template <int N>
std::uint32_t samples_of(const std::uint32_t* sid, std::uint32_t id) {
    std::uint32_t bits = 0;
    for (int s = 0; s < N; ++s) bits |= static_cast<std::uint32_t>(sid[s] == id) << s;
    return bits;
}

std::uint32_t samples_of(const std::uint32_t* sid, int n, std::uint32_t id) {
    return n == 8 ? samples_of<8>(sid, id) : samples_of<16>(sid, id);
}

// Bit s of the index -> byte s of the word: eight samples' entries at once.
constexpr std::array<std::uint64_t, 256> kBytesOfBits = [] {
    std::array<std::uint64_t, 256> t{};
    for (int bits = 0; bits < 256; ++bits)
        for (int s = 0; s < 8; ++s)
            if (bits >> s & 1) t[bits] |= std::uint64_t{1} << (8 * s);
    return t;
}();

// entry[s] = e for the samples s in `its`, without a branch a sample (the loop over a mask's bits
// mispredicts at most mixed pixels): eight entries a word, n 8 or 16 as for samples_of. Entries
// start 0, so adding e * the samples' bytes sets them.
void set_entries(std::uint8_t* entry, int n, std::uint32_t its, std::uint8_t e) {
    for (int s = 0; s < n; s += 8) {
        std::uint64_t word;
        std::memcpy(&word, entry + s, 8);
        word += kBytesOfBits[its >> s & 0xff] * e;
        std::memcpy(entry + s, &word, 8);
    }
}

void count(const Primitive& p, std::uint64_t n, bool fragments, const ShadingContext& ctx,
           ShadeCounters& counters) {
    counters.shaded += n;
    counters.fragments_shaded += fragments ? n : 0u;
    counters.lit_per_pixel += p.lit != PixelLit::None ? n : 0u;
    counters.fast_phong += p.lit == PixelLit::FastPhong ? n : 0u;
    counters.fogged += ctx.fog ? n : 0u;
    counters.reflected += reflects(p, ctx) ? n : 0u;
}

}  // namespace

void shade_fragments(FragmentPool& pool, const ChunkRect& rect,
                     std::span<const Primitive> primitives, const ShadingContext& ctx,
                     SampleCounters& samples, ShadeCounters& counters) {
    for (int i = 0; i < pool.used();) {
        const Fragment& f = pool.at(static_cast<std::uint32_t>(i));
        if (f.prim == kNoPrimitive) {  // merged (coloured by the merge) or freed
            ++i;
            continue;
        }
        const Primitive& p = primitives[f.prim];
        if (gouraud_alone(p, ctx)) {
            // Gouraud alone: the primitive's next fragments, whatever their pixels, at once.
            int end = i + 1;
            while (end < pool.used() && pool.at(static_cast<std::uint32_t>(end)).prim == f.prim)
                ++end;
            shade_fragment_run(p, &f, end - i, rect, &pool.colour(static_cast<std::uint32_t>(i)));
            count(p, static_cast<std::uint64_t>(end - i), true, ctx, counters);
            i = end;
            continue;
        }
        // A run: the primitive's next fragments at the next pixels of the same row.
        const int row_end = (f.pixel / rect.w + 1) * rect.w;
        const int last = std::min({pool.used(), i + 64, i + (row_end - f.pixel)});
        int end = i + 1;
        while (end < last) {
            const Fragment& g = pool.at(static_cast<std::uint32_t>(end));
            if (g.prim != f.prim || g.pixel != f.pixel + (end - i)) break;
            ++end;
        }
        // The run's colours are consecutive in the pool: shaded in place.
        surface_run(p, f.prim, rect.x0 + f.pixel % rect.w, rect.y0 + f.pixel / rect.w, end - i, ctx,
                    samples, &pool.colour(static_cast<std::uint32_t>(i)));
        count(p, static_cast<std::uint64_t>(end - i), true, ctx, counters);
        i = end;
    }
}

void shade_surfaces(const DepthChunk& dc, const ChunkRect& region, const std::uint32_t* surface,
                    std::span<const Primitive> primitives, const ShadingContext& ctx,
                    const glm::vec4& background, glm::vec4* colour, const MixedColours& mixed,
                    SampleCounters& samples, ShadeCounters& counters) {
    const ChunkRect& r = dc.rect;
    const int n = dc.samples;
    int slots = 0;
    const int xa = region.x0 - r.x0, xb = xa + region.w;  // the region's columns in the chunk
    for (int y = region.y0 - r.y0; y < region.y0 - r.y0 + region.h; ++y) {
        const std::uint32_t* row = surface + y * r.w;
        for (int x = xa; x < xb;) {
            const std::uint32_t id = row[x];
            int end = x + 1;
            while (end < xb && end - x < 64 && row[end] == id) ++end;
            glm::vec4* out = colour + y * r.w;
            if (id == kNoPrimitive) {
                for (int k = x; k < end; ++k) out[k] = background;
            } else if (id != kMixedSurface) {
                const Primitive& p = primitives[id];
                surface_run(p, id, r.x0 + x, r.y0 + y, end - x, ctx, samples, out + x);
                count(p, static_cast<std::uint64_t>(end - x), false, ctx, counters);
            } else {
                for (int k = x; k < end; ++k) {
                    const int pixel = y * r.w + k;
                    const std::uint32_t* sid = dc.id + pixel * n;
                    const int slot = slots++;
                    mixed.slot[pixel] = static_cast<std::uint16_t>(slot);
                    glm::vec4* const shown_colour = mixed.colour + slot * n;
                    std::uint8_t* const entry = mixed.entry + slot * n;
                    std::fill_n(entry, n, std::uint8_t{0});
                    // Each surface the samples show, once: the samples naming it found by one
                    // comparison each (as bits), not by a search per sample.
                    std::uint32_t left = (std::uint32_t{1} << n) - 1;
                    for (std::uint8_t e = 0; left != 0; ++e) {
                        const std::uint32_t shown = sid[std::countr_zero(left)];
                        const std::uint32_t its = samples_of(sid, n, shown);
                        glm::vec4 c = background;
                        if (shown != kNoPrimitive) {
                            const Primitive& p = primitives[shown];
                            // Gouraud alone: shade_pixel's expression in place, whose call
                            // returned its colour through the stack.
                            c = gouraud_alone(p, ctx)
                                    ? glm::clamp(p.colour_at(r.x0 + k, r.y0 + y), 0.0f, 1.0f)
                                    : surface_colour(p, shown, r.x0 + k, r.y0 + y, ctx, samples);
                            count(p, 1, false, ctx, counters);
                        }
                        shown_colour[e] = c;
                        set_entries(entry, n, its, e);
                        left &= ~its;
                    }
                }
            }
            x = end;
        }
    }
}

void FragmentShader::operator()(const Fragment& f, glm::vec4& colour, int px, int py) {
    ScopedTimer t(ms_);
    const Primitive& p = primitives_[f.prim];
    colour = surface_colour(p, f.prim, px, py, ctx_, samples_);
    count(p, 1, true, ctx_, counters_);
}

}  // namespace tessera

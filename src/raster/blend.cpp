// Alpha blending (section 4.8): the per-sample, front-to-back resolve.
#include "raster/blend.h"

#include <algorithm>

#include "raster/surface.h"

namespace tessera {
namespace {

// Fragments meet at a sample in depth order; equal depths are ordered by colour, never by
// submission, so that the result does not depend on the order primitives arrive in.
bool before(float da, const glm::vec4& ca, float db, const glm::vec4& cb) {
    if (da != db) return da < db;
    for (int k = 0; k < 4; ++k)
        if (ca[k] != cb[k]) return ca[k] < cb[k];
    return false;
}

}  // namespace

void blend_chunk(const DepthChunk& dc, const ChunkRect& region, FragmentPool& pool, const SamplePattern& pattern,
                 std::span<const Primitive> primitives, const ShadingContext& shading,
                 const glm::vec4& background, ColourChunk& out, float* depth_out,
                 SampleCounters& samples, BlendCounters& counters) {
    const ChunkRect& r = dc.rect;
    const int n = dc.samples;
    glm::vec4 run_colours[64];
    // The transparent fragments first, in runs: the pool holds them as the depth check made them,
    // primitive by primitive and row by row from left to right, so consecutive fragments of one
    // primitive on neighbouring pixels of a row are shaded together (surface_run). Every fragment
    // here passed the depth test against the opaque surface; only one hidden behind nearer
    // fragments that are together opaque would have been left unshaded by the walk below.
    for (int i = 0; i < pool.used();) {
        const Fragment& f = pool.at(static_cast<std::uint32_t>(i));
        if (f.shaded || f.prim == kNoPrimitive) {
            ++i;
            continue;
        }
        int end = i + 1;
        while (end < pool.used() && end - i < 64) {
            const Fragment& g = pool.at(static_cast<std::uint32_t>(end));
            if (g.shaded || g.prim != f.prim || g.pixel != f.pixel + (end - i) ||
                g.pixel / r.w != f.pixel / r.w)
                break;
            ++end;
        }
        const Primitive& p = primitives[f.prim];
        surface_run(p, f.prim, r.x0 + f.pixel % r.w, r.y0 + f.pixel / r.w, end - i, shading, samples,
                    run_colours);
        const auto count = static_cast<std::uint64_t>(end - i);
        for (int k = i; k < end; ++k) {
            Fragment& g = pool.at(static_cast<std::uint32_t>(k));
            g.colour = run_colours[k - i];
            g.shaded = true;
        }
        counters.surfaces_shaded += count;
        counters.fragments_shaded += count;
        counters.lit_per_pixel += p.lit != PixelLit::None ? count : 0u;
        i = end;
    }
    const int xa = region.x0 - r.x0, xb = xa + region.w;  // the region's columns in the chunk
    // Per row: the primitive each pixel's samples all name (kMixed where they differ), and that
    // primitive's colour, shaded for runs of neighbours at once, fragments or not.
    constexpr std::uint32_t kMixed = kNoPrimitive - 1;
    std::uint32_t row_id[kMaxChunkSize];
    float row_nearest[kMaxChunkSize];
    glm::vec4 row_colour[kMaxChunkSize];
    for (int y = region.y0 - r.y0; y < region.y0 - r.y0 + region.h; ++y) {
        for (int x = xa; x < xb; ++x) {
            const int pixel = y * r.w + x;
            const std::uint32_t* sid = dc.id + pixel * n;
            const float* sdepth = dc.depth + pixel * n;
            std::uint32_t differ = 0;  // branch-free: any bit set where an ID differs from the first
            float nearest = sdepth[0];
            for (int s = 1; s < n; ++s) {
                differ |= sid[s] ^ sid[0];
                nearest = std::min(nearest, sdepth[s]);
            }
            row_id[x] = differ == 0 ? sid[0] : kMixed;
            row_nearest[x] = nearest;
        }
        bool done[kMaxChunkSize];  // resolved with the run: one primitive, no fragment
        for (int x = xa; x < xb;) {
            const std::uint32_t id = row_id[x];
            int end = x + 1;
            while (end < xb && end - x < 64 && row_id[end] == id) ++end;
            const int count = end - x;
            bool fragments = false;
            for (int k = x; k < end; ++k) fragments = fragments || pool.head(y * r.w + k) != kNoFragment;
            for (int k = x; k < end; ++k) done[k] = id != kMixed && !fragments;
            if (id == kNoPrimitive) {
                for (int k = x; k < end; ++k) row_colour[k] = background;
            } else if (id != kMixed) {
                const Primitive& p = primitives[id];
                surface_run(p, id, r.x0 + x, r.y0 + y, count, shading, samples, row_colour + x);
                counters.surfaces_shaded += static_cast<std::uint64_t>(count);
                counters.lit_per_pixel += p.lit != PixelLit::None ? static_cast<std::uint64_t>(count) : 0u;
            }
            if (done[x]) {  // most pixels: written here, in a loop the compiler vectorizes
                glm::vec4* o = out.colour + y * r.w;
                float* d = depth_out + y * r.w;
                if (id == kNoPrimitive)
                    for (int k = x; k < end; ++k) o[k] = background;
                else
                    for (int k = x; k < end; ++k)
                        o[k] = glm::clamp(glm::vec4(glm::vec3(row_colour[k]), 1.0f), 0.0f, 1.0f);
                for (int k = x; k < end; ++k) d[k] = row_nearest[k];
            }
            x = end;
        }
        for (int x = xa; x < xb; ++x) {
            if (done[x]) continue;
            const int pixel = y * r.w + x;
            const int px = r.x0 + x, py = r.y0 + y;
            // The opaque surface: each distinct primitive among the samples shaded once.
            std::uint32_t ids[16];
            glm::vec4 colours[16];
            int distinct = 0;
            glm::vec4 opaque[16];
            float nearest = 1.0f;
            for (int s = 0; s < n; ++s) {
                const std::uint32_t id = dc.id[pixel * n + s];
                nearest = std::min(nearest, dc.depth[pixel * n + s]);
                if (id == kNoPrimitive) {
                    opaque[s] = background;
                    continue;
                }
                if (row_id[x] == id) {  // shaded with its row's run above
                    opaque[s] = row_colour[x];
                    continue;
                }
                int k = 0;
                while (k < distinct && ids[k] != id) ++k;
                if (k == distinct) {
                    ids[k] = id;
                    colours[k] = surface_colour(primitives[id], id, px, py, shading, samples);
                    ++distinct;
                    ++counters.surfaces_shaded;
                    counters.lit_per_pixel += primitives[id].lit != PixelLit::None;
                }
                opaque[s] = colours[k];
            }
            depth_out[pixel] = nearest;

            // The transparent fragments, gathered (at most kMaxFragmentsPerPixel).
            std::uint32_t frag[kMaxFragmentsPerPixel];
            int nf = 0;
            for (std::uint32_t f = pool.head(pixel); f != kNoFragment; f = pool.at(f).next) frag[nf++] = f;
            auto colour_of = [&](Fragment& f) -> const glm::vec4& {
                if (!f.shaded) {
                    f.colour = surface_colour(primitives[f.prim], f.prim, px, py, shading, samples);
                    f.shaded = true;
                    ++counters.surfaces_shaded;
                    counters.lit_per_pixel += primitives[f.prim].lit != PixelLit::None;
                    ++counters.fragments_shaded;
                }
                return f.colour;
            };

            glm::vec4 sum(0.0f);
            glm::vec3 first(0.0f);
            bool uniform = true;  // every sample the same colour: the pixel is that colour, exactly
            for (int s = 0; s < n; ++s) {
                glm::vec3 c(0.0f);
                float a = 0.0f;
                if (nf > 0) {
                    // This sample's fragments by depth at the sample position.
                    float depth[kMaxFragmentsPerPixel];
                    std::uint32_t order[kMaxFragmentsPerPixel];
                    int m = 0;
                    for (int i = 0; i < nf; ++i) {
                        Fragment& f = pool.at(frag[i]);
                        if (!(f.mask & (1u << s))) continue;
                        float z = f.depth;
                        if (f.prim != kNoPrimitive) {
                            const Primitive& p = primitives[f.prim];
                            z = p.z.at(p.z.row(static_cast<float>(py - p.oy) + pattern.fy[s]),
                                       static_cast<float>(px - p.ox) + pattern.fx[s]);
                        }
                        int j = m++;
                        // Insertion by (depth, colour): colours only when depths tie.
                        while (j > 0 && (z < depth[j - 1] ||
                                         (z == depth[j - 1] &&
                                          before(z, colour_of(f), depth[j - 1], colour_of(pool.at(order[j - 1])))))) {
                            depth[j] = depth[j - 1];
                            order[j] = order[j - 1];
                            --j;
                        }
                        depth[j] = z;
                        order[j] = frag[i];
                    }
                    for (int i = 0; i < m && a < 1.0f; ++i) {
                        const glm::vec4& fc = colour_of(pool.at(order[i]));
                        c += (1.0f - a) * fc.a * glm::vec3(fc);
                        a += (1.0f - a) * fc.a;
                    }
                }
                c += (1.0f - a) * glm::vec3(opaque[s]);
                if (s == 0) first = c;
                uniform = uniform && c == first;
                sum += glm::vec4(c, 1.0f);
            }
            out.colour[pixel] =
                glm::clamp(uniform ? glm::vec4(first, 1.0f) : sum / static_cast<float>(n), 0.0f, 1.0f);
        }
    }
}

}  // namespace tessera

// The rasterization half for one chunk (chapter 4): the opaque path and the anti-aliased or
// transparent one (docs/architecture.md, docs/antialiasing.md).
#include "raster/chunk.h"

#include <algorithm>

#include "core/timer.h"
#include "raster/blend.h"
#include "raster/coverage.h"
#include "raster/depth_check.h"
#include "raster/framebuffer.h"
#include "raster/shade.h"
#include "raster/surface.h"
#include "raster/texture_level.h"
#include "raster/texture_map.h"

namespace tessera {
namespace {

void add_texture_counters(const SampleCounters& c, Stats& st) {
    st.texels_fetched += c.texels;
    st.texture_bytes_read += c.texels * 4;
    for (int l = 0; l < kMaxMipLevels; ++l) st.mip_level_reads[l] += c.level_reads[l];
}

// Chapter 4 for one chunk without anti-aliasing or transparency: depth check of every listed
// primitive, then for the survivors only (lazy): texture level determination, shading, texture
// mapping; then the frame buffer write.
void raster_chunk_opaque(const ChunkInputs& m, const Scene& scene, const ShadingContext& shading,
                         const ChunkRect& rect, int chunk, ChunkScratch& cs, FrameBuffer& fb,
                         Stats& st) {
    DepthChunk dc{rect, cs.depth.data(), cs.id.data(), 1};
    ColourChunk cc{rect, cs.colour.data()};
    FootprintChunk fc{rect, cs.footprint.data()};
    const bool depth_clip = scene.options.clip == ClipMode::Scissor;
    {
        ScopedTimer t(st.stage_ms.depth_check);
        clear_depth_chunk(dc);
        DepthCheckCounters counters;
        for (const SliceBins& slice : m.slices)
            for (std::uint32_t id : slice.chunk(chunk))
                depth_check(m.primitives[id], id, scene.options.depth_func, depth_clip, dc, counters);
        st.pixels_rasterized += counters.rasterized;
        st.pixels_depth_passed += counters.passed;
    }
    std::uint64_t textured = 0;
    if (m.any_texture) {
        ScopedTimer t(st.stage_ms.texture_level);
        textured = texture_level(dc, m.primitives, scene.materials, fc);
        st.pixels_textured += textured;
    }
    {
        ScopedTimer t(st.stage_ms.shade);
        const ShadeCounters counters =
            shade_chunk(dc, m.primitives, shading, glm::vec4(scene.background, 1.0f), cc);
        st.pixels_shaded += counters.shaded;
        st.pixels_lit_per_pixel += counters.lit_per_pixel;
    }
    if (textured) {
        ScopedTimer t(st.stage_ms.texture_map);
        SampleCounters counters;
        texture_map(dc, fc, m.primitives, scene.materials, cc, counters);
        add_texture_counters(counters, st);
    }
    {
        ScopedTimer t(st.stage_ms.framebuffer);
        write_chunk(cc, dc, fb);
    }
}

// The transparent primitives of a chunk over `region` of it, into fragments, then the resolve of
// the region. When the fragment pool runs out, the region's two halves are done one after the
// other, each with the whole pool: no fragment is lost, and the opaque depth chunk, already
// complete, is reused.
void resolve_region(const ChunkInputs& m, const Scene& scene, const ShadingContext& shading,
                    const DepthChunk& dc, const ChunkRect& region, int chunk, ChunkScratch& cs,
                    ColourChunk& cc, Stats& st) {
    const SamplePattern& pattern = sample_pattern(scene.options.antialias);
    const bool depth_clip = scene.options.clip == ClipMode::Scissor;
    const DepthFunc func = scene.options.depth_func;
    SampleCounters texture_counters;
    bool fits = true;
    {
        ScopedTimer t(st.stage_ms.depth_check);
        const int capacity = kFragmentPoolPerPixel * scene.options.chunk_size * scene.options.chunk_size;
        cs.pool.reset(dc.rect.w * dc.rect.h, capacity);
        DepthCheckCounters counters;
        FragmentCounters fragments;
        const auto shade = [&](Fragment& f, int x, int y) {
            f.colour = surface_colour(m.primitives[f.prim], f.prim, x, y, shading, texture_counters);
            f.shaded = true;
            ++st.pixels_shaded;       // a merge needs its colour now, so it counts as shaded
            ++st.fragments_shaded;
            st.pixels_lit_per_pixel += m.primitives[f.prim].lit != PixelLit::None;
        };
        for (const SliceBins& slice : m.slices) {
            for (std::uint32_t id : slice.chunk(chunk)) {
                if (!m.primitives[id].transparent) continue;
                fits = depth_check_transparent(m.primitives[id], id, func, depth_clip, pattern, dc, region,
                                               cs.pool, shade, counters, fragments);
                if (!fits) break;
            }
            if (!fits) break;
        }
        st.pixels_rasterized += counters.rasterized;
        st.pixels_depth_passed += counters.passed;
        st.fragments_made += fragments.made;
        st.fragments_merged += fragments.merged;
        st.fragments_discarded_early += fragments.discarded_early;
        st.peak_fragments_per_pixel = std::max(st.peak_fragments_per_pixel, fragments.peak_per_pixel);
        st.peak_fragments_per_chunk = std::max(st.peak_fragments_per_chunk, fragments.peak_per_chunk);
        st.fragment_pool_bytes = cs.pool.bytes();
    }
    if (!fits) {
        ++st.chunk_splits;
        ChunkRect a = region, b = region;
        if (region.w >= region.h) {
            a.w = region.w / 2;
            b.x0 = region.x0 + a.w;
            b.w = region.w - a.w;
        } else {
            a.h = region.h / 2;
            b.y0 = region.y0 + a.h;
            b.h = region.h - a.h;
        }
        add_texture_counters(texture_counters, st);
        resolve_region(m, scene, shading, dc, a, chunk, cs, cc, st);
        resolve_region(m, scene, shading, dc, b, chunk, cs, cc, st);
        return;
    }
    {
        ScopedTimer t(st.stage_ms.blend);
        BlendCounters counters;
        blend_chunk(dc, region, cs.pool, pattern, m.primitives, shading, glm::vec4(scene.background, 1.0f), cc,
                    cs.resolved_depth.data(), texture_counters, counters);
        st.pixels_shaded += counters.surfaces_shaded;
        st.fragments_shaded += counters.fragments_shaded;
        st.pixels_lit_per_pixel += counters.lit_per_pixel;
    }
    add_texture_counters(texture_counters, st);
}

// Chapter 4 for a chunk with anti-aliasing or transparent primitives: the opaque primitives into
// the per-sample depth chunk, then the transparent ones into fragments and the resolve
// (resolve_region), then the frame buffer.
void raster_chunk_fragments(const ChunkInputs& m, const Scene& scene, const ShadingContext& shading,
                            const ChunkRect& rect, int chunk, ChunkScratch& cs, FrameBuffer& fb,
                            Stats& st) {
    const SamplePattern& pattern = sample_pattern(scene.options.antialias);
    DepthChunk dc{rect, cs.sample_depth.data(), cs.sample_id.data(), pattern.count};
    {
        ScopedTimer t(st.stage_ms.depth_check);
        clear_depth_chunk(dc);
        DepthCheckCounters counters;
        const bool depth_clip = scene.options.clip == ClipMode::Scissor;
        // One sample a pixel (transparency without anti-aliasing) is the opaque path's depth
        // check: the same positions, the same bits.
        for (const SliceBins& slice : m.slices)
            for (std::uint32_t id : slice.chunk(chunk))
                if (!m.primitives[id].transparent) {
                    if (pattern.count == 1)
                        depth_check(m.primitives[id], id, scene.options.depth_func, depth_clip, dc, counters);
                    else
                        depth_check_samples(m.primitives[id], id, scene.options.depth_func, depth_clip,
                                            pattern, dc, counters);
                }
        st.pixels_rasterized += counters.rasterized;
        st.pixels_depth_passed += counters.passed;
    }
    ColourChunk cc{rect, cs.colour.data()};
    resolve_region(m, scene, shading, dc, rect, chunk, cs, cc, st);
    {
        ScopedTimer t(st.stage_ms.framebuffer);
        write_chunk(cc, DepthChunk{rect, cs.resolved_depth.data(), nullptr, 1}, fb);
    }
}

}  // namespace

void raster_chunk(const ChunkInputs& m, const Scene& scene, const ShadingContext& shading,
                  const ChunkGrid& grid, int chunk, ChunkScratch& cs, FrameBuffer& fb, Stats& st) {
    const ChunkRect rect = grid.rect(chunk);
    bool transparent = false, empty = true;
    for (const SliceBins& slice : m.slices) {
        empty = empty && slice.chunk(chunk).empty();
        for (std::uint32_t id : slice.chunk(chunk)) transparent |= m.primitives[id].transparent;
    }
    if (empty) {  // nothing to depth-test, shade or blend: the background, at frame-buffer speed
        ScopedTimer t(st.stage_ms.framebuffer);
        write_empty_chunk(rect, glm::vec4(scene.background, 1.0f), fb);
        return;
    }
    if (!transparent && scene.options.antialias == Antialias::None)
        return raster_chunk_opaque(m, scene, shading, rect, chunk, cs, fb, st);
    const std::size_t samples = static_cast<std::size_t>(sample_pattern(scene.options.antialias).count);
    const std::size_t need = static_cast<std::size_t>(grid.chunk_size) * grid.chunk_size * samples;
    if (cs.sample_depth.size() < need) {
        cs.sample_depth.resize(need);
        cs.sample_id.resize(need);
    }
    raster_chunk_fragments(m, scene, shading, rect, chunk, cs, fb, st);
}

}  // namespace tessera

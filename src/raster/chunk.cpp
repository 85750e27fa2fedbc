// The rasterization half for one chunk (chapter 4): the opaque path and the anti-aliased or
// transparent one (docs/architecture.md, docs/antialiasing.md).
#include "raster/chunk.h"

#include <algorithm>

#include "core/timer.h"
#include "golden/fixed_chunk.h"
#include "model/pixel_figures.h"
#include "model/texture_trace.h"
#include "model/work_counts.h"
#include "raster/blend.h"
#include "raster/coverage.h"
#include "raster/depth_check.h"
#include "raster/environment_map.h"
#include "raster/fog.h"
#include "raster/framebuffer.h"
#include "raster/shade.h"
#include "raster/stage_counters.h"
#include "raster/stencil.h"
#include "raster/surface.h"
#include "raster/texture_level.h"
#include "raster/texture_map.h"
#include "tessera/stats.h"

namespace tessera {
namespace {

// Calls fn(id) for the chunk's primitives in submission order.
template <typename Fn>
void for_each_listed(const BinnedFrame& frame, int chunk, Fn&& fn) {
    for (const SliceBins& slice : frame.slices)
        for (std::uint32_t id : slice.chunk(chunk)) fn(id);
}

// The depth check of a frame with stencil or passes: the chunk's opaque primitives in submission
// order (pass by pass) through the stencil stage, the stencil buffer cleared to 0 first and the
// depth cleared again where a pass asks (even a pass that draws nothing in this chunk).
void depth_check_stencil(const BinnedFrame& frame, const RasterParams& params, int chunk,
                         DepthChunk& dc, std::uint8_t* stencil, DepthCheckCounters& counters,
                         Stats& st) {
    const int n = dc.rect.w * dc.rect.h * dc.samples;
    std::fill_n(stencil, n, std::uint8_t{0});
    StencilCounters sc;
    int pass = 0;
    for_each_listed(frame, chunk, [&](std::uint32_t id) {
        const Primitive& p = frame.primitives[id];
        if (p.transparent) return;
        const DrawState& s = params.shading.materials[p.material].state;
        bool clear = false;
        for (; pass < s.pass; ++pass) clear = clear || params.pass_clears_depth[pass + 1u];
        if (clear) std::fill_n(dc.depth, n, 1.0f);
        const LineStippleStart* stipple =
            params.stipple_starts.empty() ? nullptr : &params.stipple_starts[id];
        depth_stencil_check(p, id, s, params.depth_clip, *params.pattern, dc, stencil, stipple,
                            counters, sc);
    });
    st.samples_stencil_tested += sc.tested;
    st.samples_stencil_failed += sc.failed;
}

// Chapter 4 for one chunk without anti-aliasing or transparency: depth check of every listed
// primitive, then for the survivors only (lazy): texture level determination, shading, texture
// mapping; then the frame buffer write.
void raster_chunk_opaque(const BinnedFrame& frame, const RasterParams& params,
                         const ChunkRect& rect, int chunk, ChunkScratch& cs, const FrameTarget& fb,
                         Stats& st) {
    DepthChunk dc{rect, cs.depth.data(), cs.id.data(), 1};
    ColourChunk cc{rect, cs.colour.data()};
    FootprintChunk footprints{rect, cs.footprints()};
    {
        ScopedTimer t(st.stage_ms.depth_check);
        clear_depth_chunk(dc);
        DepthCheckCounters counters;
        if (params.stencil)
            depth_check_stencil(frame, params, chunk, dc, cs.stencil.data(), counters, st);
        else
            for (const SliceBins& slice : frame.slices)
                depth_check_list(frame.primitives, slice.chunk(chunk), params.depth_func,
                                 params.depth_clip, dc, counters);
        add_depth_counters(counters, st);
    }
    if (params.count_work)
        count_depth_check_work(frame.primitives, frame.slices, chunk, rect, *params.pattern,
                               params.pixels, st.work);
    std::uint64_t textured = 0;
    if (params.any_texture) {
        ScopedTimer t(st.stage_ms.texture_level);
        textured = texture_level(dc, frame.primitives, params.shading.materials, footprints);
        st.pixels_textured += textured;
    }
    // Where shading is the last stage to touch the colours, its kernel writes the frame's RGBA8
    // itself (and the frame buffer's time is then the depths' alone).
    const bool shading_last = !textured && !params.shading.environment && !params.shading.fog;
    {
        ScopedTimer t(st.stage_ms.shade);
        add_shade_counters(
            shading_last
                ? shade_chunk_to_frame(dc, frame.primitives, params.shading, params.background, fb)
                : shade_chunk(dc, frame.primitives, params.shading, params.background, cc),
            st);
    }
    if (textured) {
        ScopedTimer t(st.stage_ms.texture_map);
        SampleCounters counters;
        texture_map(dc, footprints, frame.primitives, params.shading.materials, cc, counters);
        add_texture_counters(counters, st);
    }
    if (params.pixels)
        record_opaque_pixels(dc, footprints, frame.primitives, params.shading.materials,
                             *params.pixels);
    if (params.figures && (textured || params.shading.environment)) {
        cs.trace.texels.clear();
        trace_opaque_texels(dc, footprints, frame.primitives, params.shading.materials,
                            cs.trace.texels);
        if (params.shading.environment)
            trace_environment_texels(dc, frame.primitives, params.shading, cs.trace.texels);
        record_texture_work(params, chunk, cs.trace);
    }
    reflect_and_fog(dc, frame.primitives, params, cc, st);
    {
        ScopedTimer t(st.stage_ms.framebuffer);
        if (shading_last)
            write_chunk_depth(rect, dc.depth, fb);
        else
            write_chunk(cc, dc.depth, fb);
        if (params.outputs) write_chunk_outputs(dc, *params.outputs);
    }
}

// The transparent primitives of a chunk over `region` of it, into fragments, then the resolve of
// the region. When the fragment pool runs out, the region's two halves are done one after the
// other, each with the whole pool: no fragment is lost, and the opaque depth chunk, already
// complete, is reused.
void resolve_region(const BinnedFrame& frame, const RasterParams& params, const DepthChunk& dc,
                    const ChunkRect& region, int chunk, ChunkScratch& cs, ColourChunk& cc,
                    Stats& st) {
    const SamplePattern& pattern = *params.pattern;
    SampleCounters texture_counters;
    FragmentShader merge_shader(frame.primitives, params.shading, texture_counters);
    bool fits = true;
    {
        ScopedTimer t(st.stage_ms.depth_check);
        cs.pool.reset(dc.rect.w * dc.rect.h, params.fragment_capacity);
        DepthCheckCounters counters;
        FragmentCounters fragments;
        for (const SliceBins& slice : frame.slices) {
            for (std::uint32_t id : slice.chunk(chunk)) {
                if (!frame.primitives[id].transparent) continue;
                fits = depth_check_transparent(frame.primitives[id], id, params.depth_func,
                                               params.depth_clip, pattern, dc, region, cs.pool,
                                               merge_shader, counters, fragments);
                if (!fits) break;
            }
            if (!fits) break;
        }
        add_depth_counters(counters, st);
        st.fragments_made += fragments.made;
        st.fragments_merged += fragments.merged;
        st.fragments_discarded_early += fragments.discarded_early;
        st.peak_fragments_per_pixel =
            std::max<std::uint64_t>(st.peak_fragments_per_pixel, cs.pool.peak_per_pixel());
        st.peak_fragments_per_chunk =
            std::max<std::uint64_t>(st.peak_fragments_per_chunk, cs.pool.used());
        st.fragment_pool_bytes = cs.pool.bytes();
    }
    // Merges shaded fragments inside the depth check: their time and counts are shading's.
    st.stage_ms.depth_check -= merge_shader.ms();
    st.stage_ms.shade += merge_shader.ms();
    add_shade_counters(merge_shader.counters(), st);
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
        resolve_region(frame, params, dc, a, chunk, cs, cc, st);
        resolve_region(frame, params, dc, b, chunk, cs, cc, st);
        return;
    }
    {
        ScopedTimer t(st.stage_ms.shade);
        ShadeCounters counters;
        shade_fragments(cs.pool, dc.rect, frame.primitives, params.shading, texture_counters,
                        counters);
        add_shade_counters(counters, st);
    }
    {
        ScopedTimer t(st.stage_ms.blend);
        classify_pixels(dc, region, cs.surface.data(), cs.resolved_depth.data());
    }
    {
        ScopedTimer t(st.stage_ms.shade);
        ShadeCounters counters;
        shade_surfaces(dc, region, cs.surface.data(), frame.primitives, params.shading,
                       params.background, cc.colour, cs.mixed(), texture_counters, counters);
        add_shade_counters(counters, st);
    }
    {
        ScopedTimer t(st.stage_ms.blend);
        if (pattern.count > 1) cs.pool.order_by_pixel();  // what composite reads (blend.h)
        composite(dc, region, cs.pool, pattern, frame.primitives.data(), cs.surface.data(),
                  cc.colour, cs.mixed(), params.background, cc.colour);
    }
    if (params.count_work) count_blend_work(cs.pool, dc.rect.w * dc.rect.h, st.work);
    if (params.pixels)
        record_fragment_pixels(dc, region, cs.pool, cs.surface.data(), frame.primitives,
                               params.shading.materials, *params.pixels);
    if (params.figures && (params.any_texture || params.shading.environment))
        trace_fragment_texels(dc, region, cs.pool, cs.surface.data(), frame.primitives,
                              params.shading, cs.trace.texels);
    add_texture_counters(texture_counters, st);
}

// Chapter 4 for a chunk with anti-aliasing or transparent primitives: the opaque primitives into
// the per-sample depth chunk, then the transparent ones into fragments and the resolve
// (resolve_region), then the frame buffer.
void raster_chunk_fragments(const BinnedFrame& frame, const RasterParams& params,
                            const ChunkRect& rect, int chunk, ChunkScratch& cs,
                            const FrameTarget& fb, Stats& st) {
    const SamplePattern& pattern = *params.pattern;
    DepthChunk dc{rect, cs.sample_depth.data(), cs.sample_id.data(), pattern.count};
    {
        ScopedTimer t(st.stage_ms.depth_check);
        clear_depth_chunk(dc);
        DepthCheckCounters counters;
        // One sample a pixel (transparency without anti-aliasing) is the opaque path's depth
        // check: the same positions, the same bits.
        if (params.stencil)
            depth_check_stencil(frame, params, chunk, dc, cs.stencil.data(), counters, st);
        else
            for_each_listed(frame, chunk, [&](std::uint32_t id) {
                const Primitive& p = frame.primitives[id];
                if (p.transparent) return;
                if (pattern.count == 1)
                    depth_check(p, id, params.depth_func, params.depth_clip, dc, counters);
                else
                    depth_check_samples(p, id, params.depth_func, params.depth_clip, pattern, dc,
                                        counters);
            });
        add_depth_counters(counters, st);
    }
    if (params.count_work)
        count_depth_check_work(frame.primitives, frame.slices, chunk, rect, pattern, params.pixels,
                               st.work);
    ColourChunk cc{rect, cs.colour.data()};
    if (params.figures) cs.trace.texels.clear();
    resolve_region(frame, params, dc, rect, chunk, cs, cc, st);
    if (params.figures && !cs.trace.texels.empty()) record_texture_work(params, chunk, cs.trace);
    {
        ScopedTimer t(st.stage_ms.framebuffer);
        write_chunk(cc, cs.resolved_depth.data(), fb);
        if (params.outputs) write_chunk_outputs(dc, *params.outputs);
    }
}

// A depth-only frame's chunk (the shadow pass's maps): section 4.2's depth chunk alone, every
// listed primitive depth-tested and the depths written; no shading, texture or colour.
void raster_chunk_depth(const BinnedFrame& frame, const RasterParams& params, const ChunkRect& rect,
                        int chunk, ChunkScratch& cs, const FrameTarget& fb, Stats& st) {
    DepthChunk dc{rect, cs.depth.data(), cs.id.data(), 1};
    {
        ScopedTimer t(st.stage_ms.depth_check);
        clear_depth_chunk(dc);
        DepthCheckCounters counters;
        for (const SliceBins& slice : frame.slices)
            depth_check_list(frame.primitives, slice.chunk(chunk), params.depth_func,
                             params.depth_clip, dc, counters);
        add_depth_counters(counters, st);
    }
    ScopedTimer t(st.stage_ms.framebuffer);
    write_chunk_depth(rect, dc.depth, fb);
}

void raster_chunk_work(const BinnedFrame& frame, const RasterParams& params, int chunk,
                       ChunkScratch& cs, const FrameTarget& fb, Stats& st) {
    const ChunkRect rect = params.grid.rect(chunk);
    if (params.depth_only) return raster_chunk_depth(frame, params, rect, chunk, cs, fb, st);
    // The listed primitives' lines are asked for here, all at once, so that the stages after
    // find them in the cache: a frame's primitives outgrow it, and the depth check waiting on
    // each one's first load took a fifth of its time at a million triangles.
    bool transparent = false, empty = true;
    for (const SliceBins& slice : frame.slices) {
        empty = empty && slice.chunk(chunk).empty();
        for (std::uint32_t id : slice.chunk(chunk)) {
            const Primitive& p = frame.primitives[id];
            const char* bytes = reinterpret_cast<const char*>(&p);
            for (std::size_t line = 0; line < sizeof(Primitive); line += 64)
                __builtin_prefetch(bytes + line);
            transparent |= p.transparent;
        }
    }
    if (empty) {  // nothing to depth-test, shade or blend: the background, at frame-buffer speed
        ScopedTimer t(st.stage_ms.framebuffer);
        write_empty_chunk(rect, params.background, fb);
        if (params.outputs) write_empty_chunk_outputs(rect, *params.outputs);
        return;
    }
    const std::size_t samples = static_cast<std::size_t>(params.pattern->count);
    const std::size_t need =
        static_cast<std::size_t>(params.grid.chunk_size) * params.grid.chunk_size * samples;
    if (params.stencil && cs.stencil.size() < need) cs.stencil.resize(need);
    if (!transparent && !params.antialiased())
        return raster_chunk_opaque(frame, params, rect, chunk, cs, fb, st);
    if (cs.sample_depth.size() < need + kMaxSimdLanes) {
        cs.sample_depth.resize(need + kMaxSimdLanes);
        cs.sample_id.resize(need + kMaxSimdLanes);
        cs.mixed_colour.resize(need);
        cs.mixed_entry.resize(need);
    }
    raster_chunk_fragments(frame, params, rect, chunk, cs, fb, st);
}

}  // namespace

void reflect_and_fog(const DepthChunk& dc, std::span<const Primitive> primitives,
                     const RasterParams& params, ColourChunk& cc, Stats& st) {
    if (params.shading.environment) {
        ScopedTimer t(st.stage_ms.texture_map);
        SampleCounters counters;
        st.pixels_reflected += environment_chunk(dc, primitives, params.shading, cc, counters);
        add_texture_counters(counters, st);
    }
    if (params.shading.fog) {
        ScopedTimer t(st.stage_ms.fog);
        st.pixels_fogged += fog_chunk(dc, primitives.data(), *params.shading.fog, cc);
    }
}

void raster_chunk(const BinnedFrame& frame, const RasterParams& params, int chunk, ChunkScratch& cs,
                  const FrameTarget& fb, Stats& st) {
    if (params.fixed) return golden::raster_chunk_fixed(frame, params, chunk, fb);
    if (!params.figures) return raster_chunk_work(frame, params, chunk, cs, fb, st);
    Stats own;  // the chunk's alone, for its figures
    double ms = 0;
    {
        ScopedTimer t(ms);
        raster_chunk_work(frame, params, chunk, cs, fb, own);
    }
    record_chunk_figures(own, ms, params.figures[chunk]);
    st += own;
}

}  // namespace tessera

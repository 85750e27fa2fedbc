// Heresy's organisation (Chiueh; thesis 1.1, 1.4.1, 1.12.1, 1.13.1, 1.14.2, figures 1.2, 1.7):
// virtual image-space partitioning with one raster engine. The screen is processed in bands of
// scan lines (the chunk size tall, the screen wide); during traversal each primitive is
// bucket-sorted by its first band, joins the active list when its band comes and leaves it after
// its last band; one band-sized z-buffer holds per pixel the nearest depth and the primitive's ID
// (the "span ID" of figure 1.7), and only the winner is shaded (lazy shading).
#include <algorithm>
#include <iterator>

#include <tbb/parallel_for.h>

#include "core/timer.h"
#include "model/texture_trace.h"
#include "organisation/organisation.h"
#include "organisation/region_buffers.h"
#include "raster/chunk.h"
#include "raster/depth_check.h"
#include "raster/environment_map.h"
#include "raster/framebuffer.h"
#include "raster/shade.h"
#include "raster/stage_counters.h"
#include "raster/texture_level.h"
#include "raster/texture_map.h"

namespace tessera {
namespace {

// Each band's active list, in submission order: lists[offsets[b] .. offsets[b + 1]).
struct ActiveLists {
    std::vector<std::uint32_t> lists;
    std::vector<std::size_t> offsets{0};
    std::uint64_t bucket_entries = 0;
    std::span<const std::uint32_t> band(int b) const {
        return {lists.data() + offsets[b], offsets[b + 1] - offsets[b]};
    }
};

// Display traversal's bucket sort by first band, then the active list walked down the bands: a
// band's list is the previous one without the primitives whose last band is behind, merged with
// the band's bucket (both in submission order, so the merge keeps depth ties as tessera's bins
// resolve them).
ActiveLists active_lists(std::span<const Primitive> primitives, std::span<const std::uint32_t> ids,
                         int band_height, int bands) {
    std::vector<std::vector<std::uint32_t>> buckets(static_cast<std::size_t>(bands));
    for (std::uint32_t id : ids) buckets[primitives[id].ymin / band_height].push_back(id);
    ActiveLists a;
    a.bucket_entries = ids.size();
    std::vector<std::uint32_t> active, next;
    for (int b = 0; b < bands; ++b) {
        std::erase_if(active,
                      [&](std::uint32_t id) { return primitives[id].ymax / band_height < b; });
        next.clear();
        std::merge(active.begin(), active.end(), buckets[b].begin(), buckets[b].end(),
                   std::back_inserter(next));
        active.swap(next);
        a.lists.insert(a.lists.end(), active.begin(), active.end());
        a.offsets.push_back(a.lists.size());
    }
    return a;
}

// One band: the depth check of its active primitives, then for the winners only texture level
// determination, shading and texture mapping, then the frame buffer.
// With counters, the band's texel reads through a texture cache of its own into `unit`.
void raster_band(std::span<const Primitive> primitives, std::span<const std::uint32_t> active,
                 const RasterParams& params, const ChunkRect& rect, RegionBuffers& band,
                 TextureTrace& trace, const FrameTarget& fb, UnitWork& unit, Stats& st) {
    DepthChunk dc = band.depth_chunk(rect);
    ColourChunk cc = band.colour_chunk(rect);
    FootprintChunk footprints = band.footprint_chunk(rect);
    {
        ScopedTimer t(st.stage_ms.depth_check);
        clear_depth_chunk(dc);
        DepthCheckCounters counters;
        depth_check_list(primitives, active, params.depth_func, params.depth_clip, dc, counters);
        add_depth_counters(counters, st);
    }
    std::uint64_t textured = 0;
    if (params.any_texture) {
        ScopedTimer t(st.stage_ms.texture_level);
        textured = texture_level(dc, primitives, params.shading.materials, footprints);
        st.pixels_textured += textured;
    }
    {
        ScopedTimer t(st.stage_ms.shade);
        add_shade_counters(shade_chunk(dc, primitives, params.shading, params.background, cc), st);
    }
    if (textured) {
        ScopedTimer t(st.stage_ms.texture_map);
        SampleCounters counters;
        texture_map(dc, footprints, primitives, params.shading.materials, cc, counters);
        add_texture_counters(counters, st);
    }
    reflect_and_fog(dc, primitives, params, cc, st);
    if (params.count_work && textured) {
        ChunkFigures f;
        trace_texture_chunk(dc, footprints, primitives, params.shading.materials, params.cache_size,
                            params.cache_line, params.cache_ways, trace, f);
        unit.texture_lines = f.distinct_lines;
        unit.cache_misses = f.cache_misses;
    }
    {
        ScopedTimer t(st.stage_ms.framebuffer);
        write_chunk(cc, dc.depth, fb);
        if (params.outputs) write_chunk_outputs(dc, *params.outputs);
    }
}

}  // namespace

void raster_heresy(const BinnedFrame& frame, const RasterParams& params, const FrameTarget& fb,
                   ThreadStats& stats, OrganisationStats& org) {
    const std::vector<std::uint32_t> ids = submission_order(frame);
    require_opaque(frame.primitives, ids, Organisation::Heresy);
    const int band_height = params.grid.chunk_size;
    const int bands = (fb.height + band_height - 1) / band_height;
    ActiveLists active;
    {
        ScopedTimer t(stats.local().stage_ms.bin);
        active = active_lists(frame.primitives, ids, band_height, bands);
    }
    const auto band_pixels = static_cast<std::size_t>(fb.width) * std::min(band_height, fb.height);
    tbb::enumerable_thread_specific<RegionBuffers> buffers;
    tbb::enumerable_thread_specific<TextureTrace> traces;
    org.unit_work.assign(static_cast<std::size_t>(bands), {});
    // The one raster engine takes the bands top down; here workers take them in any order (each
    // band writes only its own rows), which changes no bit.
    tbb::parallel_for(0, bands, [&](int b) {
        RegionBuffers& band = buffers.local();
        band.ensure(band_pixels);
        const ChunkRect rect{0, b * band_height, fb.width,
                             std::min(band_height, fb.height - b * band_height)};
        Stats own;
        UnitWork& unit = org.unit_work[static_cast<std::size_t>(b)];
        raster_band(frame.primitives, active.band(b), params, rect, band, traces.local(), fb, unit,
                    own);
        unit.visits = active.band(b).size();
        unit.rasterized = own.pixels_rasterized;
        unit.shaded = own.pixels_shaded;
        unit.textures = textures_used(frame.primitives, active.band(b));
        stats.local() += own;
    });
    org.units = static_cast<std::uint64_t>(bands);
    org.unit_pixels = band_pixels;
    org.primitives = ids.size();
    org.visits = active.lists.size();
    org.bucket_entries = active.bucket_entries;
    for (const RegionBuffers& band : buffers)
        org.unit_buffer_bytes = std::max(org.unit_buffer_bytes, band.bytes());
}

}  // namespace tessera

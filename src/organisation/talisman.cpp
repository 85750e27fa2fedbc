// Talisman's organisation (Torborg and Kajiya; thesis 1.2, 1.12.2, 1.14.3, 1.15.5, 1.17.5,
// figure 1.8): 32x32 chunks, every primitive binned (tessera's bins), an on-chip depth buffer
// of one chunk. What differs from tessera's chunks: the rasterizer determines each pixel's colour
// as it generates it (1.15.5), so an opaque chunk's primitives are shaded and textured at every
// pixel that passes the depth test on arrival, not once per visible pixel. Chunks with
// anti-aliasing or transparent primitives go through tessera's fragment path, which is
// Talisman's per-chunk modified A-buffer (1.17.5, 1.18.2) already.
#include <algorithm>

#include <tbb/parallel_for.h>

#include "core/timer.h"
#include "organisation/immediate.h"
#include "organisation/organisation.h"
#include "raster/depth_check.h"
#include "raster/framebuffer.h"

namespace tessera {
namespace {

struct TalismanScratch {
    RegionBuffers chunk, box;
    ChunkScratch fragments;             // tessera's, for the fragment path
    std::vector<std::uint32_t> listed;  // the chunk's primitives, in submission order
};

// An opaque chunk: its listed primitives in submission order, each shaded as generated.
void raster_chunk_immediate(const BinnedFrame& frame, const RasterParams& params, int chunk,
                            TalismanScratch& s, const FrameTarget& fb, Stats& st) {
    const ChunkRect rect = params.grid.rect(chunk);
    DepthChunk dc = s.chunk.depth_chunk(rect);
    {
        ScopedTimer t(st.stage_ms.depth_check);
        clear_depth_chunk(dc);
        std::fill_n(s.chunk.colour.data(), static_cast<std::size_t>(rect.w) * rect.h,
                    params.background);
    }
    for (const SliceBins& slice : frame.slices)
        for (std::uint32_t id : slice.chunk(chunk))
            immediate_primitive(frame.primitives, id, params, dc, s.chunk.colour.data(), s.box, {},
                                st);
    {
        ScopedTimer t(st.stage_ms.framebuffer);
        write_chunk(s.chunk.colour_chunk(rect), dc.depth, fb);
        if (params.outputs) write_chunk_outputs(dc, *params.outputs);
    }
}

}  // namespace

void raster_talisman(const BinnedFrame& frame, const RasterParams& params, const FrameTarget& fb,
                     ThreadStats& stats, OrganisationStats& org) {
    const int chunks = params.grid.count();
    const auto chunk_pixels =
        static_cast<std::size_t>(params.grid.chunk_size) * params.grid.chunk_size;
    tbb::enumerable_thread_specific<TalismanScratch> scratch;
    org.unit_work.assign(static_cast<std::size_t>(chunks), {});
    tbb::parallel_for(0, chunks, [&](int c) {
        TalismanScratch& s = scratch.local();
        s.chunk.ensure(chunk_pixels);
        s.listed.clear();
        for (const SliceBins& slice : frame.slices)
            s.listed.insert(s.listed.end(), slice.chunk(c).begin(), slice.chunk(c).end());
        const bool transparent =
            std::any_of(s.listed.begin(), s.listed.end(),
                        [&](std::uint32_t id) { return frame.primitives[id].transparent; });
        Stats own;
        if (s.listed.empty() || transparent || params.antialiased())
            raster_chunk(frame, params, c, s.fragments, fb, own);
        else
            raster_chunk_immediate(frame, params, c, s, fb, own);
        org.unit_work[static_cast<std::size_t>(c)] = {s.listed.size(), own.pixels_rasterized,
                                                      own.pixels_shaded,
                                                      textures_used(frame.primitives, s.listed)};
        stats.local() += own;
    });
    org.units = static_cast<std::uint64_t>(chunks);
    org.unit_pixels = chunk_pixels;
    for (const SliceBins& slice : frame.slices) org.visits += slice.sorted.size();
    org.primitives = submission_order(frame).size();
    for (const TalismanScratch& s : scratch)
        org.unit_buffer_bytes = std::max(org.unit_buffer_bytes, s.chunk.bytes());
}

}  // namespace tessera

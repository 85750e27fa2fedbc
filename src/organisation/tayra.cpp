// Tayra's organisation (White; thesis 1.3, 1.12.3, figure 1.10): a conventional immediate-mode
// pipeline over the whole frame. Full-frame depth and colour buffers; each primitive, in
// submission order, scan converted, depth-tested and its passing pixels shaded and textured as
// it arrives (no binning, no lazy shading). One unit: the frame. Transparent primitives come
// after the opaque ones and blend in their submission order, as an OpenGL application draws
// them: the image is tessera's only where they arrive back to front (docs/three-machines.md).
#include <algorithm>

#include "core/timer.h"
#include "organisation/immediate.h"
#include "organisation/organisation.h"
#include "raster/depth_check.h"
#include "raster/framebuffer.h"

namespace tessera {

void raster_tayra(const BinnedFrame& frame, const RasterParams& params, const FrameTarget& fb,
                  ThreadStats& stats, OrganisationStats& org) {
    std::vector<std::uint32_t> ids = submission_order(frame);
    std::stable_partition(ids.begin(), ids.end(),
                          [&](std::uint32_t id) { return !frame.primitives[id].transparent; });
    Stats& st = stats.local();
    const ChunkRect rect{0, 0, fb.width, fb.height};
    const auto pixels = static_cast<std::size_t>(fb.width) * fb.height;
    RegionBuffers buffers, box;
    buffers.ensure(pixels);
    DepthChunk dc = buffers.depth_chunk(rect);
    {
        ScopedTimer t(st.stage_ms.framebuffer);
        clear_depth_chunk(dc);
        std::fill_n(buffers.colour.data(), pixels, params.background);
    }
    const Stats before = st;
    // The work by scan line, for the throughput model's Tayra: N units owning alternating scan
    // lines of the frame, every primitive sent to each unit its rows reach.
    org.unit_work.assign(static_cast<std::size_t>(fb.height), {});
    std::uint64_t blended = 0;  // transparent pixels that passed: colour read and written
    for (std::uint32_t id : ids) {
        const std::uint64_t passed_before = st.pixels_depth_passed;
        immediate_primitive(frame.primitives, id, params, dc, buffers.colour.data(), box,
                            org.unit_work, st);
        if (frame.primitives[id].transparent) blended += st.pixels_depth_passed - passed_before;
    }
    {
        ScopedTimer t(st.stage_ms.framebuffer);
        write_chunk(buffers.colour_chunk(rect), dc.depth, fb);
        if (params.outputs) write_chunk_outputs(dc, *params.outputs);
    }
    const std::uint64_t tested = st.pixels_rasterized - before.pixels_rasterized;
    const std::uint64_t passed = st.pixels_depth_passed - before.pixels_depth_passed;
    org.units = 1;
    org.unit_pixels = pixels;
    org.primitives = ids.size();
    org.visits = ids.size();
    org.unit_buffer_bytes = buffers.bytes();
    // One unit of memory (the frame) whose every scan line needs the frame's textures.
    const std::uint64_t textures = textures_used(frame.primitives, ids);
    for (UnitWork& w : org.unit_work)
        if (w.visits) w.textures = textures;
    // The frame's buffers are external memory: cleared once (4-byte depth, RGBA8), each depth
    // test reads a depth, each opaque pass writes a depth and a colour, each transparent one
    // reads and writes a colour.
    org.depth_bytes_read = 4 * tested;
    org.depth_bytes_written = 4 * (pixels + passed - blended);
    org.colour_bytes_written = 4 * (pixels + passed);
    org.colour_bytes_read = 4 * blended;
}

}  // namespace tessera

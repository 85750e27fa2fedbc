// Binning primitives into chunks (section 4.1.1), with an exact triangle/rectangle test.
#include "raster/bin.h"

#include <algorithm>

namespace tessera {

bool overlaps(const Primitive& p, const ChunkRect& r, int margin) {
    const int x1 = r.x0 + r.w - 1, y1 = r.y0 + r.h - 1;
    for (const EdgeFunction& e : p.edge) {
        // E is linear: its largest value over the rectangle is at the corner it grows towards,
        // and the samples around that corner's pixel reach farther by the margin.
        const int px = e.dx > 0 ? x1 : r.x0;
        const int py = e.dy > 0 ? y1 : r.y0;
        if (e.at(px, py) + e.reach(margin) < 0) return false;
    }
    return true;
}

int SliceBins::add(const Primitive& p, std::uint32_t id, const ChunkGrid& grid) {
    const int s = grid.chunk_size;
    const int cx0 = p.xmin / s, cx1 = p.xmax / s, cy0 = p.ymin / s, cy1 = p.ymax / s;
    if (cx0 == cx1 && cy0 == cy1) {  // the common case: inside one chunk's box already
        entry_chunk.push_back(static_cast<std::uint32_t>(cy0 * grid.columns + cx0));
        entry_prim.push_back(id);
        return 1;
    }
    int added = 0;
    for (int cy = cy0; cy <= cy1; ++cy) {
        for (int cx = cx0; cx <= cx1; ++cx) {
            const int c = cy * grid.columns + cx;
            // Only the part of the chunk inside the primitive's box matters.
            const PixelBox b = overlap(p, grid.rect(c));
            if (!overlaps(p, {b.x0, b.y0, b.x1 - b.x0 + 1, b.y1 - b.y0 + 1}, grid.sample_margin))
                continue;
            entry_chunk.push_back(static_cast<std::uint32_t>(c));
            entry_prim.push_back(id);
            ++added;
        }
    }
    return added;
}

void SliceBins::finish(const ChunkGrid& grid) {
    const std::size_t n = static_cast<std::size_t>(grid.count());
    offsets.assign(n + 1, 0);
    for (std::uint32_t c : entry_chunk) ++offsets[c + 1];
    for (std::size_t c = 0; c < n; ++c) offsets[c + 1] += offsets[c];
    sorted.resize(entry_prim.size());
    // Scatter with a running cursor per chunk; entries arrive in primitive order, so each
    // chunk's list stays in primitive order.
    FrameVector<std::uint32_t>& cursor = entry_chunk_cursor_;
    cursor.assign(offsets.begin(), offsets.end() - 1);
    for (std::size_t i = 0; i < entry_prim.size(); ++i)
        sorted[cursor[entry_chunk[i]]++] = entry_prim[i];
}

}  // namespace tessera

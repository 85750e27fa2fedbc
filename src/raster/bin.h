// Binning, the second half of active primitive determination (section 4.1): primitives -> one
// list per chunk. A primitive is listed in a chunk only when it overlaps the chunk's rectangle of
// pixel centres: the bounding box and the three edge functions together are the separating-axis
// test for a triangle against a rectangle, so the test is exact, not the bounding box alone.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "core/frame_heap.h"
#include "raster/types.h"

namespace tessera {

struct ChunkGrid {
    int chunk_size;
    int columns, rows;  // chunks across and down
    int width, height;  // viewport, pixels
    int sample_margin;  // 1/256 pixel: how far a sample lies from its pixel centre at most

    ChunkGrid() : ChunkGrid(32, 0, 0) {}
    ChunkGrid(int size, int w, int h, int margin = 0)
        : chunk_size(size),
          columns((w + size - 1) / size),
          rows((h + size - 1) / size),
          width(w),
          height(h),
          sample_margin(margin) {}
    int count() const { return columns * rows; }
    ChunkRect rect(int chunk) const {
        const int cx = chunk % columns, cy = chunk / columns;
        const int x0 = cx * chunk_size, y0 = cy * chunk_size;
        return {x0, y0, std::min(chunk_size, width - x0), std::min(chunk_size, height - y0)};
    }
};

// Whether the primitive's edges leave some point of the rectangle of pixel centres, grown by
// `margin` (1/256 pixel) on every side for the samples around them, inside.
bool overlaps(const Primitive& p, const ChunkRect& r, int margin = 0);

// The bins of one slice of the frame's primitives, built by one worker. Entries keep the
// primitives' submission order within each chunk, so depth ties resolve the same way for every
// thread count and chunk size.
struct SliceBins {
    explicit SliceBins(FrameHeap* heap = nullptr)
        : entry_chunk(FrameAllocator<std::uint32_t>(heap)),
          entry_prim(FrameAllocator<std::uint32_t>(heap)),
          offsets(FrameAllocator<std::uint32_t>(heap)),
          sorted(FrameAllocator<std::uint32_t>(heap)),
          entry_chunk_cursor_(FrameAllocator<std::uint32_t>(heap)) {}

    FrameVector<std::uint32_t> entry_chunk;  // unsorted entries: chunk, primitive
    FrameVector<std::uint32_t> entry_prim;
    FrameVector<std::uint32_t> offsets;  // per chunk, into `sorted`; count() + 1 of them
    FrameVector<std::uint32_t> sorted;   // primitive IDs grouped by chunk

    void clear() {
        entry_chunk.clear();
        entry_prim.clear();
    }
    // Adds `p` (ID `id`) to every chunk it overlaps; returns how many.
    int add(const Primitive& p, std::uint32_t id, const ChunkGrid& grid);
    // Groups the entries by chunk (a stable counting sort).
    void finish(const ChunkGrid& grid);
    std::span<const std::uint32_t> chunk(int c) const {
        return {sorted.data() + offsets[c], offsets[c + 1] - offsets[c]};
    }

  private:
    FrameVector<std::uint32_t> entry_chunk_cursor_;  // scratch of finish(), kept for reuse
};

}  // namespace tessera

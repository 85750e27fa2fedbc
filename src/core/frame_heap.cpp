// The frame heap: a bump allocator over huge-page blocks.
#include "core/frame_heap.h"

#include "core/frame_array.h"

namespace tessera {
namespace {

// 32 MiB blocks: 16 huge pages; a piece of more than a quarter of that gets a block of its own,
// so that little of any block is left unused.
constexpr std::size_t kBlock = std::size_t{32} << 20;
constexpr std::size_t kAlign = 64;

}  // namespace

FrameHeap::~FrameHeap() {
    for (const Block& b : blocks_) unmap_frame_memory(b.start, b.bytes);
}

void* FrameHeap::allocate(std::size_t bytes) {
    bytes = (bytes + kAlign - 1) / kAlign * kAlign;
    if (bytes == 0) bytes = kAlign;
    std::lock_guard lock(mutex_);
    if (bytes > kBlock / 4) {
        const std::size_t size = frame_memory_size(bytes);
        void* p = map_frame_memory(size);
        if (!p) throw std::bad_alloc();
        blocks_.push_back({p, size});
        return p;
    }
    if (static_cast<std::size_t>(end_ - next_) < bytes) {
        void* p = map_frame_memory(kBlock);
        if (!p) throw std::bad_alloc();
        blocks_.push_back({p, kBlock});
        next_ = static_cast<char*>(p);
        end_ = next_ + kBlock;
    }
    void* p = next_;
    next_ += bytes;
    return p;
}

std::size_t FrameHeap::mapped() const {
    std::lock_guard lock(mutex_);
    std::size_t total = 0;
    for (const Block& b : blocks_) total += b.bytes;
    return total;
}

}  // namespace tessera

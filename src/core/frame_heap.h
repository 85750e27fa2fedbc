// The frame's memory for its many middle-sized arrays (each object's screen vertices and
// triangles, the geometry scratch, the bins, the chunk buffers): one heap per Renderer that hands
// out pieces of large blocks mapped with huge pages (core/frame_array.h), so that a first frame
// takes a page fault per 2 MiB rather than per 4 KiB, and elements are left uninitialized by
// resize() where the stages write them anyway. Pieces are never given back one by one: the
// containers that use it keep their capacity from frame to frame, and everything is returned
// when the heap goes. Thread-safe: the geometry half allocates from every worker.
#pragma once

#include <cstddef>
#include <memory>
#include <mutex>
#include <new>
#include <type_traits>
#include <utility>
#include <vector>

namespace tessera {

class FrameHeap {
  public:
    FrameHeap() = default;
    FrameHeap(const FrameHeap&) = delete;
    FrameHeap& operator=(const FrameHeap&) = delete;
    ~FrameHeap();

    // `bytes` aligned to 64 (a cache line, so that two workers' pieces never share one).
    // Throws std::bad_alloc when the system has no memory for it.
    void* allocate(std::size_t bytes);
    // Bytes mapped so far.
    std::size_t mapped() const;

  private:
    struct Block {
        void* start;
        std::size_t bytes;
    };
    mutable std::mutex mutex_;
    std::vector<Block> blocks_;
    char* next_ = nullptr;  // free space of the newest block
    char* end_ = nullptr;
};

// A std allocator over a FrameHeap. Deallocation does nothing (the heap frees at its end), and
// value-less construction default-initializes, so resize() of plain values writes nothing.
// Without a heap (default-constructed, as in tests) it allocates and frees as std::allocator.
template <typename T>
class FrameAllocator {
  public:
    using value_type = T;
    FrameAllocator() = default;
    explicit FrameAllocator(FrameHeap* heap) : heap_(heap) {}
    template <typename U>
    FrameAllocator(const FrameAllocator<U>& other) : heap_(other.heap()) {}

    T* allocate(std::size_t n) {
        if (!heap_) return std::allocator<T>().allocate(n);
        static_assert(alignof(T) <= 64, "the frame heap aligns to 64 bytes");
        return static_cast<T*>(heap_->allocate(n * sizeof(T)));
    }
    void deallocate(T* p, std::size_t n) {
        if (!heap_) std::allocator<T>().deallocate(p, n);
    }
    template <typename U, typename... Args>
    void construct(U* p, Args&&... args) {
        if constexpr (sizeof...(Args) == 0)
            ::new (static_cast<void*>(p)) U;
        else
            ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
    }
    FrameHeap* heap() const { return heap_; }
    template <typename U>
    bool operator==(const FrameAllocator<U>& o) const {
        return heap_ == o.heap();
    }

  private:
    FrameHeap* heap_ = nullptr;
};

template <typename T>
using FrameVector = std::vector<T, FrameAllocator<T>>;

}  // namespace tessera

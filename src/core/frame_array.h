// Storage for the frame's big per-primitive arrays (primitives, per-pixel lighting planes): a
// grow-only array whose elements are not initialized, so that pages are touched only where a
// stage writes (a frame of a million triangles whose back halves are culled writes half of its
// primitive array), mapped in 2 MiB-aligned blocks that the kernel may back with huge pages (one
// page fault where 4 KiB pages take 512). Kept from frame to frame; growing it discards the
// contents, which are the frame's own.
#pragma once

#include <cstddef>
#include <new>
#include <span>
#include <type_traits>

namespace tessera {

// Anonymous memory of at least `bytes`, huge pages requested when it is large enough; null when
// the system has none to give.
void* map_frame_memory(std::size_t bytes);
void unmap_frame_memory(void* p, std::size_t bytes);
// The size map_frame_memory rounds `bytes` up to.
std::size_t frame_memory_size(std::size_t bytes);

template <typename T>
class FrameArray {
    static_assert(std::is_trivially_default_constructible_v<T> &&
                      std::is_trivially_destructible_v<T>,
                  "FrameArray holds plain values: it neither constructs nor destroys them");

  public:
    FrameArray() = default;
    FrameArray(const FrameArray&) = delete;
    FrameArray& operator=(const FrameArray&) = delete;
    ~FrameArray() { release(); }

    // At least `n` elements, their values unspecified. Throws std::bad_alloc when there is no
    // memory for them.
    void ensure(std::size_t n) {
        if (n <= capacity_) return;
        release();
        const std::size_t bytes = frame_memory_size(n * sizeof(T));
        void* p = map_frame_memory(bytes);
        if (!p) throw std::bad_alloc();
        data_ = static_cast<T*>(p);
        bytes_ = bytes;
        capacity_ = bytes / sizeof(T);
    }
    std::size_t capacity() const { return capacity_; }
    T* data() { return data_; }
    const T* data() const { return data_; }
    T& operator[](std::size_t i) { return data_[i]; }
    const T& operator[](std::size_t i) const { return data_[i]; }
    std::span<T> span() { return {data_, capacity_}; }
    std::span<const T> span() const { return {data_, capacity_}; }

  private:
    void release() {
        if (data_) unmap_frame_memory(data_, bytes_);
        data_ = nullptr;
        bytes_ = capacity_ = 0;
    }
    T* data_ = nullptr;
    std::size_t bytes_ = 0, capacity_ = 0;
};

}  // namespace tessera

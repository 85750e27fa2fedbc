// Memory for frame-sized images: an allocator that maps large images straight from the system in
// 2 MiB-aligned blocks (huge pages where the kernel gives them: a 4K frame's 66 MiB take 33 page
// faults, not 17,000) and leaves elements uninitialized on resize, since the renderer writes
// every pixel. Small images come from the ordinary heap.
#pragma once

#include <algorithm>
#include <cstddef>
#include <memory>
#include <new>
#include <utility>
#include <vector>

namespace tessera {

// Large anonymous mappings (2 MiB-aligned, huge pages requested); null when there is no memory.
void* map_image_memory(std::size_t bytes);
void unmap_image_memory(void* p, std::size_t bytes);
inline constexpr std::size_t kImageMappingThreshold = std::size_t{1} << 21;

template <typename T>
struct ImageAllocator {
    using value_type = T;
    ImageAllocator() = default;
    template <typename U>
    ImageAllocator(const ImageAllocator<U>&) {}

    T* allocate(std::size_t n) {
        if (n * sizeof(T) < kImageMappingThreshold) return std::allocator<T>().allocate(n);
        void* p = map_image_memory(n * sizeof(T));
        if (!p) throw std::bad_alloc();
        return static_cast<T*>(p);
    }
    void deallocate(T* p, std::size_t n) {
        if (n * sizeof(T) < kImageMappingThreshold)
            std::allocator<T>().deallocate(p, n);
        else
            unmap_image_memory(p, n * sizeof(T));
    }
    template <typename U, typename... Args>
    void construct(U* p, Args&&... args) {
        if constexpr (sizeof...(Args) == 0)
            ::new (static_cast<void*>(p)) U;
        else
            ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
    }
    template <typename U>
    bool operator==(const ImageAllocator<U>&) const {
        return true;
    }
};

// An image's pixels: a std::vector with that allocator.
template <typename T>
using ImageVector = std::vector<T, ImageAllocator<T>>;

// An image compared with a plain vector of the same values (found by argument-dependent lookup:
// the allocator is tessera's).
template <typename T>
bool operator==(const ImageVector<T>& a, const std::vector<T>& b) {
    return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin());
}
template <typename T>
bool operator==(const std::vector<T>& a, const ImageVector<T>& b) {
    return b == a;
}

}  // namespace tessera

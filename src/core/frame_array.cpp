// Anonymous mappings for the frame's big arrays, with transparent huge pages where the kernel
// offers them (madvise mode: only regions that ask get them).
#include "core/frame_array.h"

#include "tessera/image_memory.h"

#include <sys/mman.h>

#include <cstdint>

namespace tessera {
namespace {

constexpr std::size_t kHugePage = std::size_t{2} << 20;

}  // namespace

std::size_t frame_memory_size(std::size_t bytes) {
    const std::size_t unit = bytes >= kHugePage ? kHugePage : 4096;
    return (bytes + unit - 1) / unit * unit;
}

void* map_frame_memory(std::size_t bytes) {
    if (bytes == 0) bytes = 4096;
    if (bytes < kHugePage) {
        void* p = mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
        return p == MAP_FAILED ? nullptr : p;
    }
    // Map one huge page more and trim, so that the block starts on a huge-page boundary (the
    // kernel backs only aligned 2 MiB ranges with huge pages).
    const std::size_t span = bytes + kHugePage;
    void* raw = mmap(nullptr, span, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (raw == MAP_FAILED) return nullptr;
    const auto start = reinterpret_cast<std::uintptr_t>(raw);
    const std::uintptr_t aligned = (start + kHugePage - 1) / kHugePage * kHugePage;
    if (aligned > start) munmap(raw, aligned - start);
    const std::uintptr_t end = start + span, used_end = aligned + bytes;
    if (end > used_end) munmap(reinterpret_cast<void*>(used_end), end - used_end);
    void* p = reinterpret_cast<void*>(aligned);
#ifdef MADV_HUGEPAGE
    madvise(p, bytes, MADV_HUGEPAGE);  // advice only: without it the pages are 4 KiB
#endif
    return p;
}

void unmap_frame_memory(void* p, std::size_t bytes) {
    if (p) munmap(p, bytes == 0 ? 4096 : bytes);
}

void* map_image_memory(std::size_t bytes) { return map_frame_memory(frame_memory_size(bytes)); }
void unmap_image_memory(void* p, std::size_t bytes) {
    unmap_frame_memory(p, frame_memory_size(bytes));
}

}  // namespace tessera

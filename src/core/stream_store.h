// Stores that bypass the caches, for arrays one worker writes and others read. A cache line
// another core has read is slow to write again (its copy must be invalidated first): on this
// project's 2-core machine 9 ns a line against 1, so setup's primitive writes, on lines the
// other worker's raster read in the frame before, cost setup half its time. Streamed stores
// skip the wait; the readers then fetch the lines from memory instead of the other core.
#pragma once

#include <cstdint>
#include <cstring>
#include <type_traits>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace tessera {

// Copies `value` to `*dst` with streaming stores where the machine has them and `dst` is
// 16-byte aligned, else with ordinary ones. The copy is visible to other threads only after
// stream_fence() in the writing thread (streamed stores are not ordered by locks or atomics).
template <typename T>
void stream_store(T* dst, const T& value) {
    static_assert(std::is_trivially_copyable_v<T>);
#if defined(__SSE2__)
    if constexpr (sizeof(T) % 16 == 0) {
        if (reinterpret_cast<std::uintptr_t>(dst) % 16 == 0) {
            const auto* from = reinterpret_cast<const char*>(&value);
            auto* to = reinterpret_cast<__m128i*>(dst);
            for (std::size_t i = 0; i < sizeof(T) / 16; ++i)
                _mm_stream_si128(to + i,
                                 _mm_loadu_si128(reinterpret_cast<const __m128i*>(from) + i));
            return;
        }
    }
#endif
    std::memcpy(static_cast<void*>(dst), &value, sizeof(T));
}

// Orders this thread's streamed stores before its later stores (a task's end included).
inline void stream_fence() {
#if defined(__SSE2__)
    _mm_sfence();
#endif
}

}  // namespace tessera

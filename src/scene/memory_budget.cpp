// Scene input: the memory estimate of a scene against the caller's limit (memory_budget.h).
#include "scene/memory_budget.h"

#include <fmt/format.h>
#include <unistd.h>

#include "tessera/error.h"
#include "tessera/loaders.h"

namespace tessera {

namespace memory {

std::uint64_t default_limit() {
    const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGESIZE);
    if (pages <= 0 || page <= 0) return 4ull << 30;  // unknown: a size most machines have
    return static_cast<std::uint64_t>(pages) * static_cast<std::uint64_t>(page) / 2;
}

std::string format_bytes(std::uint64_t bytes) {
    if (bytes >= (1ull << 30))
        return fmt::format("{:.1f} GiB", static_cast<double>(bytes) / (1ull << 30));
    if (bytes >= (1ull << 20))
        return fmt::format("{:.1f} MiB", static_cast<double>(bytes) / (1ull << 20));
    return fmt::format("{} bytes", bytes);
}

void Budget::charge(std::uint64_t bytes, const std::function<std::string()>& where) {
    const std::uint64_t total = used_ + bytes;
    if (total < used_ || total > limit_)
        throw Error(fmt::format(
            "{}: the scene would need about {} of memory, more than the limit "
            "of {} (--max-memory)",
            where(), format_bytes(total < used_ ? UINT64_MAX : total), format_bytes(limit_)));
    used_ = total;
}

}  // namespace memory

std::uint64_t default_max_memory() { return memory::default_limit(); }

}  // namespace tessera

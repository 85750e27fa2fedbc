// What a fresh page costs the first time it is written (docs/benchmarks.md, cold frames): a
// mapping of anonymous memory touched a byte a page, once asking for transparent huge pages
// (MADV_HUGEPAGE: one fault and the kernel's zeroing of 2 MiB) and once not (a fault a 4 KiB
// page). Prints each pass's total and its slowest fault; every pass maps fresh memory.
// Usage: page_faults [megabytes (32)] [passes (3)]
#include <sys/mman.h>

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

namespace {

using Clock = std::chrono::steady_clock;
constexpr std::size_t kHuge = std::size_t{2} << 20;

double ms(Clock::duration d) { return std::chrono::duration<double, std::milli>(d).count(); }

void pass(std::size_t bytes, bool huge) {
    void* raw =
        mmap(nullptr, bytes + kHuge, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (raw == MAP_FAILED) {
        std::perror("page_faults: mmap");
        std::exit(2);
    }
    // 2 MiB-aligned, as the kernel backs only aligned ranges with huge pages.
    auto* p = reinterpret_cast<volatile unsigned char*>(
        (reinterpret_cast<std::uintptr_t>(raw) + kHuge - 1) / kHuge * kHuge);
    if (huge) madvise(const_cast<unsigned char*>(p), bytes, MADV_HUGEPAGE);
    Clock::duration slowest{};
    const auto start = Clock::now();
    for (std::size_t i = 0; i < bytes; i += 4096) {
        const auto t = Clock::now();
        p[i] = 1;
        const auto d = Clock::now() - t;
        if (d > slowest) slowest = d;
    }
    const double total = ms(Clock::now() - start);
    std::printf("%-9s %zu MiB: %8.2f ms, %7.2f us a 4 KiB page, slowest fault %.3f ms\n",
                huge ? "huge" : "4 KiB", bytes >> 20, total,
                total * 1000.0 / static_cast<double>(bytes / 4096), ms(slowest));
    munmap(raw, bytes + kHuge);
}

}  // namespace

int main(int argc, char** argv) {
    const long mb = argc > 1 ? std::strtol(argv[1], nullptr, 10) : 32;
    const long passes = argc > 2 ? std::strtol(argv[2], nullptr, 10) : 3;
    if (mb < 2 || mb > 4096 || passes < 1 || passes > 100) {
        std::fprintf(stderr, "usage: page_faults [megabytes 2..4096 (32)] [passes 1..100 (3)]\n");
        return 2;
    }
    for (long i = 0; i < passes; ++i) {
        pass(static_cast<std::size_t>(mb) << 20, true);
        pass(static_cast<std::size_t>(mb) << 20, false);
    }
    return 0;
}

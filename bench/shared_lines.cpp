// What writing a cache line costs once another core has read it (docs/benchmarks.md, why setup
// streams its primitives): one thread writes a buffer, a store in every 64-byte line, with plain
// or streaming stores, while a second thread reads the buffer between the passes or leaves it
// alone. Prints the mean time of a writing pass.
// Usage: shared_lines [megabytes (12)] [passes (20)]
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <thread>
#include <vector>

#include "core/stream_store.h"

namespace {

struct Line {  // a cache line's worth, written whole by one stream_store
    long long words[8];
};

double write_passes(std::size_t bytes, int passes, bool other_reads, bool streamed) {
    std::vector<Line> buffer(bytes / sizeof(Line));
    std::atomic<int> turn{0};
    volatile long long sink = 0;
    std::thread reader([&] {
        for (int p = 0; p < passes; ++p) {
            while (turn.load() != 2 * p + 1) {
            }
            if (other_reads) {
                long long sum = 0;
                for (const Line& l : buffer) sum += l.words[0];
                sink = sum;
            }
            turn.store(2 * p + 2);
        }
    });
    double total = 0;
    int timed = 0;
    for (int p = 0; p < passes; ++p) {
        while (turn.load() != 2 * p) {
        }
        const Line value{{p, p, p, p, p, p, p, p}};
        const auto start = std::chrono::steady_clock::now();
        for (Line& l : buffer) {
            if (streamed)
                tessera::stream_store(&l, value);
            else
                l = value;
        }
        tessera::stream_fence();
        const auto end = std::chrono::steady_clock::now();
        if (p >= 3) {  // the first passes fault the pages in
            total += std::chrono::duration<double, std::milli>(end - start).count();
            ++timed;
        }
        turn.store(2 * p + 1);
    }
    reader.join();
    return total / timed;
}

}  // namespace

int main(int argc, char** argv) {
    const std::size_t mb = argc > 1 ? std::strtoul(argv[1], nullptr, 10) : 12;
    const int passes = argc > 2 ? std::atoi(argv[2]) : 20;
    if (mb < 1 || passes < 4) {
        std::fprintf(stderr, "shared_lines: megabytes >= 1 and passes >= 4\n");
        return 2;
    }
    std::printf(
        "%zu MB, mean of %d passes (ms): plain stores %.3f alone, %.3f after the other "
        "core read it; streamed %.3f alone, %.3f after\n",
        mb, passes - 3, write_passes(mb << 20, passes, false, false),
        write_passes(mb << 20, passes, true, false), write_passes(mb << 20, passes, false, true),
        write_passes(mb << 20, passes, true, true));
}

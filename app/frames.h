// tessera render --frames A:B [--shard I/N]: the frames of a scene file's animation, each written
// under a name made from the -o pattern, skipping frames already written (docs/frames.md).
#pragma once

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <utility>

#include "commands.h"
#include "tessera/output_files.h"

namespace tessera::cli {

// "I/N" with 0 <= I < N (--shard); throws tessera::Error.
std::pair<int, int> parse_shard(const std::string& text);

// A progress line on a terminal, redrawn in place: items done, rate, time left; nothing when
// stderr is not a terminal.
class Progress {
  public:
    Progress(std::size_t total, const char* noun)
        : total_(total), noun_(noun), on_(isatty(STDERR_FILENO) == 1) {}
    void step(std::size_t done, std::size_t rendered) {
        if (!on_) return;
        const double s = seconds();
        const double rate = rendered > 0 && s > 0 ? static_cast<double>(rendered) / s : 0;
        const double left = rate > 0 ? static_cast<double>(total_ - done) / rate : 0;
        constexpr int kBar = 30;
        const int filled = static_cast<int>(kBar * done / std::max<std::size_t>(total_, 1));
        std::fprintf(stderr, "\r[%s%s] %zu/%zu %s, %.2f %s/s, %d:%02d left ",
                     std::string(filled, '#').c_str(), std::string(kBar - filled, '.').c_str(),
                     done, total_, noun_, rate, noun_, static_cast<int>(left) / 60,
                     static_cast<int>(left) % 60);
        if (done == total_) std::fputc('\n', stderr);
        std::fflush(stderr);
    }

  private:
    double seconds() const {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    }
    std::size_t total_;
    const char* noun_;
    bool on_;
    std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

// Renders and writes the frames; throws tessera::Error for bad arguments or input.
void render_frames(const RenderArgs& a, const OutputList& outputs);

}  // namespace tessera::cli

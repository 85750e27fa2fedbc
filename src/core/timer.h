// Wall-clock timing of stages: a scope adds its duration, in milliseconds, to a counter.
#pragma once

#include <chrono>

namespace tessera {

class ScopedTimer {
  public:
    explicit ScopedTimer(double& total_ms) : total_(total_ms), start_(Clock::now()) {}
    ~ScopedTimer() {
        total_ += std::chrono::duration<double, std::milli>(Clock::now() - start_).count();
    }
    ScopedTimer(const ScopedTimer&) = delete;
    ScopedTimer& operator=(const ScopedTimer&) = delete;

  private:
    using Clock = std::chrono::steady_clock;
    double& total_;
    Clock::time_point start_;
};

}  // namespace tessera

// The fragment pool (section 4.2.2, done in O(n log n) per pixel instead of the thesis's
// O(primitives^2) sorted insertion: lists are ordered once, at the resolve).
#include "raster/fragment.h"

#include <algorithm>
#include <bit>

namespace tessera {

void FragmentPool::reset(int pixels, int capacity) {
    // Padded for the vector depth check (FragmentRows).
    const auto records = static_cast<std::size_t>(capacity + kMaxSimdLanes);
    if (frags_.size() < records) {
        frags_.resize(records);
        colours_.resize(records);
    }
    head_.assign(static_cast<std::size_t>(pixels + kMaxSimdLanes), kNoFragment);
    count_.assign(static_cast<std::size_t>(pixels + kMaxSimdLanes), 0);
    pixels_ = pixels;
    free_ = kNoFragment;
    used_ = 0;
    capacity_ = capacity;
}

int FragmentPool::peak_per_pixel() const {
    if (used_ == 0) return 0;  // the anti-aliased opaque chunks: no scan
    int peak = 0;
    for (int i = 0; i < pixels_; ++i) peak = std::max<int>(peak, count_[i]);
    return peak;
}

void FragmentPool::order_by_pixel() {
    if (used_ == 0) return;  // no run to lay out (of_pixel is only asked of pixels with some)
    // A counting sort by pixel, in the order fragments arrived.
    const auto pixels = static_cast<std::size_t>(pixels_);
    first_.resize(pixels + 1);
    std::uint32_t sum = 0;
    for (std::size_t i = 0; i < pixels; ++i) {
        first_[i] = sum;
        sum += count_[i];
    }
    first_[pixels] = sum;
    by_pixel_.resize(sum);
    std::vector<std::uint32_t>& next = cursor_;
    next.assign(first_.begin(), first_.end() - 1);
    for (int i = 0; i < used_; ++i) {
        const Fragment& f = frags_[static_cast<std::size_t>(i)];
        if (f.mask) by_pixel_[next[f.pixel]++] = static_cast<std::uint32_t>(i);
    }
}

glm::vec4 merge_colours(const glm::vec4& front, CoverageMask front_mask, const glm::vec4& back,
                        CoverageMask back_mask) {
    const int both = std::popcount(static_cast<unsigned>(front_mask & back_mask));
    const int front_only = std::popcount(static_cast<unsigned>(front_mask & ~back_mask));
    const int back_only = std::popcount(static_cast<unsigned>(back_mask & ~front_mask));
    const glm::vec4 f(glm::vec3(front) * front.a, front.a);  // premultiplied
    const glm::vec4 b(glm::vec3(back) * back.a, back.a);
    const glm::vec4 over = f + (1.0f - front.a) * b;
    const float total = static_cast<float>(both + front_only + back_only);
    const glm::vec4 sum = (static_cast<float>(both) * over + static_cast<float>(front_only) * f +
                           static_cast<float>(back_only) * b) /
                          total;
    return sum.a > 0.0f ? glm::vec4(glm::vec3(sum) / sum.a, sum.a) : glm::vec4(0.0f);
}

}  // namespace tessera

// The fragment pool (section 4.2.2, done in O(n log n) per pixel instead of the thesis's
// O(primitives^2) sorted insertion: lists are ordered once, at the resolve).
#include "raster/fragment.h"

#include <bit>

namespace tessera {

void FragmentPool::reset(int pixels, int capacity) {
    if (static_cast<int>(frags_.size()) < capacity)
        frags_.resize(static_cast<std::size_t>(capacity));
    head_.assign(static_cast<std::size_t>(pixels), kNoFragment);
    count_.assign(static_cast<std::size_t>(pixels), 0);
    free_ = kNoFragment;
    used_ = 0;
    capacity_ = capacity;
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

// A set-associative LRU cache of texel lines.
#include "model/texture_cache.h"

#include <algorithm>
#include <bit>

namespace tessera {
namespace {
constexpr std::uint64_t kEmpty = ~std::uint64_t{0};
}

TextureCacheModel::TextureCacheModel(int size, int line, int ways)
    : line_shift_(std::countr_zero(static_cast<unsigned>(line))),
      ways_(ways),
      sets_(static_cast<std::uint64_t>(size) / static_cast<std::uint64_t>(line * ways)),
      lines_(static_cast<std::size_t>(size / line), kEmpty) {}

bool TextureCacheModel::access(std::uint64_t address) {
    const std::uint64_t line = address >> line_shift_;
    std::uint64_t* set = lines_.data() + (line % sets_) * static_cast<std::uint64_t>(ways_);
    std::uint64_t* end = set + ways_;
    std::uint64_t* found = std::find(set, end, line);
    const bool hit = found != end;
    if (!hit) found = end - 1;           // the least recently used way is evicted
    std::rotate(set, found, found + 1);  // to the front: most recently used
    *set = line;
    ++(hit ? hits_ : misses_);
    return hit;
}

void TextureCacheModel::clear() {
    std::fill(lines_.begin(), lines_.end(), kEmpty);
    hits_ = misses_ = 0;
}

}  // namespace tessera

// The instrumented model's texture cache (docs/architecture-model.md): a set-associative cache
// with least-recently-used replacement, fed the texel addresses a chunk's texture mapping reads.
// One per chunk and cold at its start: the chunk's own hardware unit, as the thesis's chunks are
// independent.
#pragma once

#include <cstdint>
#include <vector>

namespace tessera {

class TextureCacheModel {
  public:
    // Sizes in bytes, powers of two, line * ways <= size (Options validates them).
    TextureCacheModel(int size, int line, int ways);
    // Reads the byte at `address`; true when its line was in the cache.
    bool access(std::uint64_t address);
    void clear();
    std::uint64_t hits() const { return hits_; }
    std::uint64_t misses() const { return misses_; }

  private:
    int line_shift_ = 0, ways_ = 1;
    std::uint64_t sets_ = 1;
    // Per set, its `ways_` lines, most recently used first; kEmpty where none.
    std::vector<std::uint64_t> lines_;
    std::uint64_t hits_ = 0, misses_ = 0;
};

}  // namespace tessera

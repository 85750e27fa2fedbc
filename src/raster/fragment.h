// Fragments (sections 4.2 and 4.6): what the depth check makes of transparent primitives. A
// fragment is one primitive's share of one pixel: its coverage mask, its depth, and (lazily,
// only when it is needed) its colour. Fragments live in a per-chunk pool of fixed size, each
// pixel's in a list; a pixel that would hold more than kMaxFragmentsPerPixel merges its two
// farthest fragments into one, so nothing is dropped silently.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "core/limits.h"
#include "raster/coverage.h"

namespace tessera {

inline constexpr std::uint32_t kNoFragment = 0xffffffffu;

// A fragment's record; its colour (straight, not premultiplied, RGBA) is kept beside the records
// (FragmentPool::colour), so that the depth check writes 16 bytes a fragment and shading writes a
// run of colours in place. The colour is valid once a merge made it (prim is then kNoPrimitive)
// or shading has run.
struct Fragment {
    std::uint32_t prim;   // primitive ID; kNoPrimitive for a merged fragment, whose colour is set
    std::uint32_t next;   // the pixel's next fragment, kNoFragment at the end
    float depth;          // at the pixel centre (merged: the nearer one's)
    CoverageMask mask;    // samples it covers that were not hidden by the opaque surface
    std::uint16_t pixel;  // its pixel's index in the chunk, y * width + x (at most 128 x 128)
};
// limits.h budgets the pool at this size (kFragmentPoolPerPixel): a record and a colour.
static_assert(sizeof(Fragment) + sizeof(glm::vec4) == 32,
              "the fragment pool's budget assumes 32 bytes a fragment");

// The pool's arrays as the vector depth check appends a row of fragments to them
// (depth_check_transparent-inl.h), making the records, heads and counts add_row would. Each array
// is padded by kMaxSimdLanes elements past `capacity` records and the chunk's pixels, so that a
// vector may be loaded and stored whole past a row's end (what lies there is written back
// unchanged, or is a record past `used`, which nothing reads).
struct FragmentRows {
    Fragment* frags;
    std::uint32_t* head;
    std::uint16_t* count;
    int used, capacity;
};

struct FragmentCounters {
    std::uint64_t made = 0, merged = 0, discarded_early = 0;
};

class FragmentPool {
  public:
    // Prepares for a chunk of `pixels` pixels with a pool of `capacity` fragments.
    void reset(int pixels, int capacity);
    // Adds a fragment to pixel i. Returns false when the pool is exhausted (the chunk must be
    // rendered in parts). `shade(fragment, colour)` fills in a fragment's colour when a merge
    // needs it.
    template <typename Shade>
    bool add(int pixel, std::uint32_t prim, float depth, CoverageMask mask, Shade&& shade,
             FragmentCounters& counters);
    // add() for pixels[0 .. n) in turn, all of primitive `prim` with one mask, depths[i] each:
    // the same fragments, merges and counts as n calls. Returns how many were added, n unless the
    // pool ran out first. The pool's arrays stay in registers across the row, where the calls'
    // stores through them would have them loaded again each time.
    template <typename Shade>
    int add_row(const int* pixels, const float* depths, int n, std::uint32_t prim,
                CoverageMask mask, Shade&& shade, FragmentCounters& counters);
    // For the vector depth check: the arrays, valid while no merge has freed a slot (the slot a
    // merge frees is taken by the add that made it, so between adds there is none); `commit`
    // takes back how many records it used.
    FragmentRows rows() { return {frags_.data(), head_.data(), count_.data(), used_, capacity_}; }
    void commit(const FragmentRows& rows) { used_ = rows.used; }
    std::uint32_t head(int pixel) const { return head_[pixel]; }
    // Every pixel's head and count, padded as FragmentRows says, for the vector resolve.
    const std::uint32_t* heads() const { return head_.data(); }
    const std::uint16_t* counts() const { return count_.data(); }
    int count(int pixel) const { return count_[pixel]; }
    // The most fragments any pixel holds now; a pixel's count only falls in a merge that an add
    // follows at once, so after the depth check this is the peak over the whole pass.
    int peak_per_pixel() const;
    // Lays each pixel's fragments out as one contiguous run of indices, in the order they came,
    // for the anti-aliased resolve (composite_pixel); the one-sample resolve follows the lists,
    // which measured faster with 16-byte records. Valid until the next add or merge; of_pixel
    // only for a pixel with fragments.
    void order_by_pixel();
    const std::uint32_t* of_pixel(int pixel) const { return by_pixel_.data() + first_[pixel]; }
    Fragment& at(std::uint32_t i) { return frags_[i]; }
    const Fragment& at(std::uint32_t i) const { return frags_[i]; }
    // Fragment i's colour (valid once merged or shaded); consecutive fragments' colours are
    // consecutive.
    glm::vec4& colour(std::uint32_t i) { return colours_[i]; }
    const glm::vec4& colour(std::uint32_t i) const { return colours_[i]; }
    int used() const { return used_; }
    int capacity() const { return capacity_; }
    std::size_t bytes() const {
        return static_cast<std::size_t>(capacity_) * (sizeof(Fragment) + sizeof(glm::vec4));
    }

  private:
    template <typename Shade>
    void merge_farthest_pair(int pixel, Shade&& shade);

    std::vector<Fragment> frags_;
    std::vector<glm::vec4> colours_;  // indexed as frags_
    std::vector<std::uint32_t> head_;
    // Not a char type: stores through a char may alias anything, which would make the compiler
    // reload every pointer of the pool after each add.
    std::vector<std::uint16_t> count_;
    std::vector<std::uint32_t> first_, by_pixel_, cursor_;  // order_by_pixel's runs
    std::uint32_t free_ = kNoFragment;                      // fragments freed by merges
    int pixels_ = 0, used_ = 0, capacity_ = 0;
};

// Front-over-back composition of two fragments where both cover a sample, weighted by how many
// samples each covers alone where they do not: the merged fragment's colour.
glm::vec4 merge_colours(const glm::vec4& front, CoverageMask front_mask, const glm::vec4& back,
                        CoverageMask back_mask);

template <typename Shade>
bool FragmentPool::add(int pixel, std::uint32_t prim, float depth, CoverageMask mask, Shade&& shade,
                       FragmentCounters& counters) {
    if (count_[pixel] >= kMaxFragmentsPerPixel) {
        merge_farthest_pair(pixel, shade);
        ++counters.merged;
    }
    std::uint32_t slot;
    if (free_ != kNoFragment) {
        slot = free_;
        free_ = frags_[slot].next;
    } else {
        if (used_ == capacity_) return false;
        slot = static_cast<std::uint32_t>(used_++);
    }
    frags_[slot] = {prim, head_[pixel], depth, mask, static_cast<std::uint16_t>(pixel)};
    head_[pixel] = slot;
    ++count_[pixel];
    ++counters.made;
    return true;
}

template <typename Shade>
int FragmentPool::add_row(const int* pixels, const float* depths, int n, std::uint32_t prim,
                          CoverageMask mask, Shade&& shade, FragmentCounters& counters) {
    Fragment* const frags = frags_.data();
    std::uint32_t* const head = head_.data();
    std::uint16_t* const count = count_.data();
    int used = used_;
    std::uint64_t made = 0;
    int i = 0;
    for (; i < n; ++i) {
        const int pixel = pixels[i];
        // A merge: add() itself, rarely. (The slot a merge frees is taken by the add that made
        // it, so the free list is empty between adds.)
        if (count[pixel] >= kMaxFragmentsPerPixel) {
            used_ = used;
            if (!add(pixel, prim, depths[i], mask, shade, counters)) break;
            used = used_;
            continue;
        }
        if (used == capacity_) break;
        const auto slot = static_cast<std::uint32_t>(used++);
        frags[slot] = {prim, head[pixel], depths[i], mask, static_cast<std::uint16_t>(pixel)};
        head[pixel] = slot;
        ++count[pixel];
        ++made;
    }
    used_ = used;
    counters.made += made;
    return i;
}

template <typename Shade>
void FragmentPool::merge_farthest_pair(int pixel, Shade&& shade) {
    // The list is short (kMaxFragmentsPerPixel): order it by depth and merge an adjacent pair,
    // the farther into the nearer.
    std::uint32_t order[kMaxFragmentsPerPixel] = {};
    int n = 0;
    for (std::uint32_t f = head_[pixel]; f != kNoFragment; f = frags_[f].next) order[n++] = f;
    for (int i = 1; i < n; ++i)
        for (int j = i; j > 0 && frags_[order[j]].depth < frags_[order[j - 1]].depth; --j)
            std::swap(order[j], order[j - 1]);
    // Merge the farthest adjacent pair: whatever lies in front attenuates the error a merge
    // makes (a merged pair stands for a depth range that later fragments may fall inside), so
    // the back is where merging costs least.
    const int best = n - 2;
    Fragment& front = frags_[order[best]];
    Fragment& back = frags_[order[best + 1]];
    // A merged fragment (no primitive) has its colour already.
    if (front.prim != kNoPrimitive) shade(front, colours_[order[best]]);
    if (back.prim != kNoPrimitive) shade(back, colours_[order[best + 1]]);
    colours_[order[best]] =
        merge_colours(colours_[order[best]], front.mask, colours_[order[best + 1]], back.mask);
    front.mask = static_cast<CoverageMask>(front.mask | back.mask);
    front.prim = kNoPrimitive;
    // Unlink `back` and put it on the free list.
    const std::uint32_t gone = order[best + 1];
    if (head_[pixel] == gone) {
        head_[pixel] = frags_[gone].next;
    } else {
        std::uint32_t f = head_[pixel];
        while (frags_[f].next != gone) f = frags_[f].next;
        frags_[f].next = frags_[gone].next;
    }
    frags_[gone].next = free_;
    frags_[gone].prim = kNoPrimitive;  // free: nothing to shade
    frags_[gone].mask = 0;             // and in no pixel's run (order_by_pixel)
    free_ = gone;
    --count_[pixel];
}

}  // namespace tessera

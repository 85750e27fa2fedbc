// The instrumented model of the raster organisations (docs/three-machines.md): the bytes one unit
// holds as a formula of the screen and chunk size, the external traffic of a frame from the
// organisation's own counts, and a throughput model of N raster units taking alternating units.
#pragma once

#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include "tessera/options.h"
#include "tessera/stats.h"

namespace tessera {

// The pixels of one unit: a chunk (tessera, Talisman), a band of `chunk` scan lines the screen
// wide (Heresy), the frame (Tayra).
std::uint64_t unit_pixels(Organisation o, int width, int height, int chunk);

// One unit's depth, ID and colour buffers in tessera's types: pixels x (samples x (4-byte depth +
// 4-byte ID) + 16-byte RGBA float colour). The same formula the organisations' allocations are
// checked against (tests/organisation_test.cpp).
std::uint64_t unit_buffer_bytes(Organisation o, int width, int height, int chunk, int samples);

// Bytes a frame moves to and from memory outside the raster unit, by what moves.
struct OrganisationTraffic {
    std::uint64_t primitives = 0;    // primitive records read, once per unit visit
    std::uint64_t bins = 0;          // bin or bucket entries written and read
    std::uint64_t texels = 0;        // texture memory read (Stats::texture_bytes_read)
    std::uint64_t frame_buffer = 0;  // colour and depth written (and Tayra's depth reads)
    std::uint64_t total() const { return primitives + bins + texels + frame_buffer; }
};
OrganisationTraffic organisation_traffic(Organisation o, const Stats& s, int width, int height);

// The throughput model: a unit costs kVisitCost cycles for each primitive it reads (setting the
// primitive up again in the unit: the thesis's "Initial Evaluation" at chunk borders), one per
// pixel depth-tested and one per pixel or fragment shaded. N raster units take units
// round-robin in index order (the thesis's "alternating chunks"); a frame takes as long as the
// busiest unit. Speed-up = cycles(1) / cycles(N); balance = mean / busiest.
inline constexpr std::uint64_t kVisitCost = 16;
std::uint64_t unit_cycles(const UnitWork& u);
struct ParallelFigure {
    int units;  // N
    double speedup, balance;
    std::uint64_t cycles;  // the busiest unit's: the frame's time in the model
};
ParallelFigure parallel_figure(std::span<const UnitWork> work, int n);

}  // namespace tessera

// The instrumented model's operation counts (docs/architecture-model.md): per stage, the
// arithmetic tessera's code does and, beside it, the thesis's own "Complexity" formulas
// (chapters 3-4) evaluated on the same frame's quantities. Counted only with
// Options::counters; counting changes no bit of the image.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "tessera/image_memory.h"

namespace tessera {

struct Stats;

// Scalar operations. Vector code is counted per lane, as a scalar version would do them.
struct Ops {
    std::uint64_t add = 0;             // additions and subtractions
    std::uint64_t mul = 0;             // multiplications
    std::uint64_t div = 0;             // divisions (also reciprocals)
    std::uint64_t sqrt = 0;            // square roots
    std::uint64_t cmp = 0;             // comparisons (min, max, clamp bounds, tests)
    std::uint64_t lookup = 0;          // table and memory look-ups (texels, specular table)
    std::uint64_t transcendental = 0;  // pow, exp, log2, cos

    constexpr Ops& operator+=(const Ops& o) {
        add += o.add;
        mul += o.mul;
        div += o.div;
        sqrt += o.sqrt;
        cmp += o.cmp;
        lookup += o.lookup;
        transcendental += o.transcendental;
        return *this;
    }
    friend constexpr Ops operator+(Ops a, const Ops& b) { return a += b; }
    friend constexpr Ops operator*(const Ops& o, std::uint64_t n) {
        return {o.add * n, o.mul * n,    o.div * n,           o.sqrt * n,
                o.cmp * n, o.lookup * n, o.transcendental * n};
    }
    std::uint64_t total() const { return add + mul + div + sqrt + cmp + lookup + transcendental; }
    friend bool operator==(const Ops&, const Ops&) = default;
};

// The stages the thesis gives complexity figures for, in its order.
enum class OpStage : int {
    Modeling,       // 3.1.2
    TrivialReject,  // 3.2.1
    Lighting,       // 3.3.3
    Viewing,        // 3.4.3
    Clip,           // 3.5.3
    Viewport,       // 3.6.3
    Binning,        // 4.1.2 (setup and binning: active primitive determination)
    DepthCheck,     // 4.2.2
    TextureLevel,   // 4.3.2
    Shade,          // 4.4.2 (Gouraud), 4.5.2 (Phong, Fast Phong: lighting at pixels)
    AntiAlias,      // 4.6.2
    TextureMap,     // 4.7.2
    Blend,          // 4.8.2
    FrameBuffer,    // 4.9 (no figure in the thesis)
    Compositor,     // 1.2.1, Talisman's image layers (no figure in the thesis)
    Count
};
constexpr int kOpStages = static_cast<int>(OpStage::Count);
std::string_view to_string(OpStage);

// Trip counts of the loops that the always-on Stats do not already count, gathered only with
// Options::counters. Each is the number of times one loop body ran (docs/architecture-model.md).
struct WorkUnits {
    std::uint64_t normals_transformed = 0;      // modeling: normals through the inverse transpose
    std::uint64_t vertices_viewed = 0;          // viewing and viewport: vertices of kept triangles
    std::uint64_t light_evaluations = 0;        // lighting: (vertex or face) x light
    std::uint64_t pixel_light_evaluations = 0;  // Phong at pixels and fragments: pixel x light
    std::uint64_t fast_phong_light_evaluations = 0;  // Fast Phong's: pixel x light
    std::uint64_t fast_phong_primitives = 0;         // binned primitives lit by Fast Phong
    std::uint64_t fast_phong_entries = 0;            // chunk-list entries of those
    std::uint64_t fast_phong_scan_lines = 0;         // scan_lines of those
    std::uint64_t primitives_set_up = 0;             // setup: triangles that became primitives
    std::uint64_t planes_set_up = 0;                 // setup: plane equations made (z, 1/w, ...)
    std::uint64_t chunks_tested = 0;                 // binning: chunks of a box of several chunks
    std::uint64_t chunk_rows_crossed = 0;            // binning: rows of chunks each primitive spans
    std::uint64_t chunk_entries = 0;         // depth check: primitives listed, summed over chunks
    std::uint64_t scan_lines = 0;            // depth check: rows of each primitive's box
                                             // inside each chunk it is listed in
    std::uint64_t box_pixels = 0;            // depth check: pixels of those boxes (tested)
    std::uint64_t textured_entries = 0;      // chunk-list entries of textured primitives
    std::uint64_t textured_scan_lines = 0;   // scan_lines of those
    std::uint64_t samples_tested = 0;        // anti-aliasing: sample positions tested at box pixels
    std::uint64_t partial_pixels = 0;        // anti-aliasing: (primitive, pixel) pairs whose mask
                                             // has some samples covered, not all (edge pixels)
    std::uint64_t partial_subpixels = 0;     // the sub-pixels (samples) of those pixels
    std::uint64_t fragments_composited = 0;  // blending: fragments composited at their samples
    std::uint64_t frame_pixels = 0;          // frame buffer: pixels written
    std::uint64_t vertex_bytes = 0;          // scene data read: positions, normals, colours, uv

    WorkUnits& operator+=(const WorkUnits& o);
};

// One chunk's figures, for the maps and the texture working set (only with Options::counters).
struct ChunkFigures {
    std::uint64_t entries = 0;         // chunk-list entries: primitives listed in the chunk
    std::uint64_t box_pixels = 0;      // pixels the depth check tested (the boxes')
    std::uint64_t rasterized = 0;      // pixel centres (or pixels with samples) inside primitives
    std::uint64_t shaded = 0;          // pixels and fragments shaded
    std::uint64_t fragments = 0;       // fragments made
    std::uint64_t peak_fragments = 0;  // the pool's peak use
    // Texture mapping on the opaque path: texel reads as the filters define them, the distinct
    // texels and lines among them, the chunk's cache's hits and misses, and the lines also read
    // by the chunk to the left and the one above (the thesis's "textures within a chunk being
    // similar", chapter 5).
    std::uint64_t texels = 0, distinct_texels = 0, distinct_lines = 0;
    std::uint64_t cache_hits = 0, cache_misses = 0;
    std::uint64_t lines_shared_left = 0, lines_shared_up = 0;
    // The same reads through one cache that persists from chunk to chunk in chunk order (row by
    // row), instead of one cold at each chunk: its hits and misses during this chunk.
    std::uint64_t shared_cache_hits = 0, shared_cache_misses = 0;
    // Texture memory the chunk's texture mapping read (Stats::texture_bytes_read of the chunk):
    // 4 bytes a texel of an RGBA8 texture, a compressed texture's block (BC) or tile (TREC) bytes
    // at each miss of its decoded-block cache.
    std::uint64_t texture_bytes = 0;
    double ms = 0;  // wall time on its worker
};

// Per pixel of the frame, row-major (only with Options::counters), for the per-pixel maps
// (docs/architecture-model.md). Kept in the FrameBuffer, like the other images, so that a
// renderer's next frame reuses its memory.
struct PixelFigures {
    int width = 0, height = 0;
    ImageVector<std::uint32_t> tested;     // listed primitives whose box holds it: depth-tested
    ImageVector<std::uint32_t> covered;    // primitives covering its centre or one of its
                                           // samples (depth complexity)
    ImageVector<std::uint32_t> shaded;     // colours computed at it: visible surfaces, fragments
    ImageVector<std::uint32_t> fragments;  // fragments in its list at the resolve
    // Level of detail (log2 of texels per pixel) of its visible textured surface, else of its
    // nearest textured fragment; NaN where nothing textured is seen.
    ImageVector<float> lambda;

    void reset(int w, int h);
    std::size_t index(int x, int y) const {
        return static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
               static_cast<std::size_t>(x);
    }
};

// Bytes a hardware unit holds for one unit of work, and bytes each stage moves in the frame.
struct MemoryFigure {
    std::string_view unit;
    std::uint64_t bytes;
    std::string_view how;
};
struct TrafficFigure {
    std::string_view stage;
    std::uint64_t read, written;
    std::string_view what;
};
struct Options;
std::vector<MemoryFigure> memory_per_unit(const Stats&, const Options&);
std::vector<TrafficFigure> traffic_per_frame(const Stats&, const Options&);

// One stage's row of the table: ours beside the thesis's formula, and why they differ.
struct StageOps {
    OpStage stage;
    Ops ours;
    Ops thesis;
    std::string_view ours_how;    // which trip counts times which per-iteration cost
    std::string_view thesis_how;  // the thesis's formula, with its section
    std::string_view why;         // why the two differ
};

using OperationTable = std::array<StageOps, kOpStages>;

// Evaluates both sides on the frame's figures (stats must come from a frame rendered with
// Options::counters).
OperationTable operation_table(const Stats& stats);

std::string format_operations_text(const OperationTable&);
std::string format_work_json(const WorkUnits&);
// The table as a JSON array (docs/architecture-model.md gives its schema).
std::string format_operations_json(const OperationTable&);

}  // namespace tessera

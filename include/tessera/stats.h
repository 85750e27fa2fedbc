// Per-stage figures of one frame, named after the thesis's stages. Always on: each worker counts
// into its own copy and the copies are summed when the frame ends.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "tessera/operation_counts.h"
#include "tessera/options.h"
#include "tessera/texture.h"

namespace tessera {

struct StageTimes {
    // Summed over worker threads: the cost of each stage, not the wall time it took.
    double modeling = 0, trivial_reject = 0, lighting = 0, viewing = 0, clip = 0, viewport = 0;
    double setup = 0, bin = 0, depth_check = 0, texture_level = 0, shade = 0, texture_map = 0,
           fog = 0, blend = 0, framebuffer = 0;
};

// One unit of a raster organisation's work (a chunk, a band, the frame), as its code counted it:
// what the throughput model of docs/three-machines.md spreads over N raster units.
struct UnitWork {
    std::uint64_t visits = 0;      // primitives the unit read (bin or active-list entries)
    std::uint64_t rasterized = 0;  // pixel centres (or pixels with samples) depth-tested
    std::uint64_t shaded = 0;      // pixels and fragments shaded
    std::uint64_t textures = 0;    // distinct textured materials among the primitives read
    // With counters, on the lazy organisations (tessera, Heresy): the unit's texel reads traced
    // through a cold texture cache of its own (docs/architecture-model.md).
    std::uint64_t texture_lines = 0;  // distinct cache lines read
    std::uint64_t cache_misses = 0;
};

// What the organisation that rasterized the frame did (Options::organisation), counted by its
// own code. Tessera's chunks fill it only with counters (from its chunk figures); the others
// always.
struct OrganisationStats {
    std::uint64_t units = 0;        // chunks, bands or frames rasterized
    std::uint64_t unit_pixels = 0;  // pixels of the largest unit (its buffers' size)
    std::uint64_t primitives = 0;   // distinct primitives handed to the raster half
    std::uint64_t visits = 0;       // (primitive, unit) pairs read: bin entries, active-list
                                    // entries (a primitive once per band it spans), or primitives
    // Bytes of one unit's depth, ID and colour buffers as the organisation allocated them (the
    // largest unit's, one worker's), beside the formula's figure (model/organisation_model.h).
    std::uint64_t unit_buffer_bytes = 0;
    std::uint64_t bucket_entries = 0;  // Heresy: primitive IDs bucket-sorted by first band
    // Tayra's depth and colour buffers are the frame's, in external memory: every depth test
    // reads it, every opaque pass writes both, every transparent pass reads and writes colour.
    std::uint64_t depth_bytes_read = 0, depth_bytes_written = 0, colour_bytes_written = 0;
    std::uint64_t colour_bytes_read = 0;
    std::vector<UnitWork> unit_work;  // by unit index (row-major chunks, bands top down)
};

// One image layer's figures in a frame with layers (docs/architecture-model.md, the compositor),
// in the scene's order of layers.
struct LayerFigures {
    std::string name;
    int priority = 0;
    bool depth = false;     // composited by depth
    bool rendered = false;  // rendered in this frame; else its last rendering re-used warped
    std::uint64_t pixels_shaded = 0;     // by its rendering in this frame (0 when re-used)
    std::uint64_t fragments_shaded = 0;  // likewise
    std::uint64_t samples = 0;           // output pixels the compositor sampled it at
    std::uint64_t covered = 0;           // of those, not transparent: pixels composited
    std::uint64_t taps = 0;              // bilinear samples
    std::uint64_t texels_read = 0;       // its texels the taps read, 4 bytes each
    std::uint64_t depth_reads = 0;       // its depths read to sort a run of depth layers, 4 bytes
    std::uint64_t image_bytes = 0;       // its kept rendering: RGBA8 and float depth a pixel
    std::uint64_t footprint_bytes = 0;   // RGBA8 texels one output chunk samples from it
};

struct Stats {
    // geometry half
    std::uint64_t objects = 0;
    std::uint64_t vertices_in = 0;           // vertices of all meshes
    std::uint64_t vertices_transformed = 0;  // by the modeling transformation
    std::uint64_t vertices_lit = 0;          // by lighting (only those of accepted triangles)
    std::uint64_t triangles_in = 0;
    std::uint64_t triangles_rejected = 0;  // trivially rejected (all vertices outside one plane)
    std::uint64_t triangles_accepted = 0;  // trivially accepted (wholly inside)
    std::uint64_t triangles_clipped = 0;   // needed clipping
    std::uint64_t triangles_clipped_away = 0;   // clipped to nothing
    std::uint64_t triangles_from_clipping = 0;  // fan triangles clipping made
    // rasterization half
    std::uint64_t triangles_culled = 0;      // back/front faces dropped
    std::uint64_t triangles_degenerate = 0;  // zero area after snapping to the sub-pixel grid
    std::uint64_t triangles_offscreen = 0;   // covered no chunk
    std::uint64_t triangles_binned = 0;      // primitives with at least one chunk entry
    std::uint64_t bin_entries = 0;           // chunk-list entries made
    std::uint64_t chunks = 0;                // chunks in the frame
    std::uint64_t pixels_rasterized = 0;     // pixel centres inside a primitive: depth-tested
    std::uint64_t pixels_depth_passed = 0;   // of those, passed the depth test
    std::uint64_t pixels_shaded = 0;         // visible pixels shaded (lazy shading)
    std::uint64_t pixels_lit_per_pixel = 0;  // lighting evaluations at pixels and fragments
                                             // (Phong, Fast Phong): visible ones only
    std::uint64_t pixels_fast_phong = 0;     // of those, by Fast Phong
    std::uint64_t pixels_textured = 0;       // visible pixels of textured primitives
    std::uint64_t texels_fetched = 0;        // texel reads by every filter probe
    std::uint64_t pixels_fogged = 0;         // visible pixels and fragments blended with fog
    std::uint64_t pixels_reflected = 0;      // visible pixels and fragments environment-mapped
    // Bytes read from texture memory: 4 a texel fetched from an RGBA8 texture (read in place, no
    // cache); for a compressed texture the block bytes (8 or 16) of each decoded-block cache miss,
    // for TREC the missed tile's scan data and its 4-byte offset.
    std::uint64_t texture_bytes_read = 0;
    // Compressed: cache misses, each one block decoded (BC) or one 8x8 tile (TREC).
    std::uint64_t texture_blocks_decoded = 0;
    std::uint64_t texture_block_hits = 0;  // compressed: block lookups the cache answered
    std::uint64_t mip_level_reads[kMaxMipLevels] = {};  // texel reads per mip level (histogram)
    // anti-aliasing and transparency (fragments, section 4.2; resolve, section 4.8)
    std::uint64_t fragments_made = 0;
    std::uint64_t fragments_merged = 0;           // merges of a pixel's two nearest fragments
    std::uint64_t fragments_discarded_early = 0;  // hidden by the opaque surface at every sample
    std::uint64_t fragments_shaded = 0;           // reached by the resolve and shaded
    std::uint64_t peak_fragments_per_pixel = 0;   // the frame's maximum (not a sum)
    std::uint64_t peak_fragments_per_chunk = 0;   // the frame's maximum (not a sum)
    std::uint64_t fragment_pool_bytes = 0;        // one chunk's pool (not a sum)
    std::uint64_t chunk_splits = 0;               // chunks rendered in halves: pool exhausted
    // the stencil buffer and passes (docs/stencil.md)
    std::uint64_t samples_stencil_tested = 0;
    std::uint64_t samples_stencil_failed = 0;
    std::uint64_t passes = 0;  // passes over the scene: 1 without passes (not summed over chunks)
    // image layers (docs/layers.md): zero in a frame without layers
    std::uint64_t layers = 0;           // layers composited
    std::uint64_t layers_rendered = 0;  // rendered in this frame; the others re-used warped
    std::uint64_t compositor_taps = 0;  // bilinear samples the compositor took
    // the compositor's work and memory (docs/architecture-model.md): zero without layers
    std::uint64_t layers_reused = 0;              // their last rendering warped, not rendered
    std::uint64_t compositor_pixels = 0;          // output pixels written, 4 bytes each
    std::uint64_t compositor_samples = 0;         // (output pixel, layer) pairs sampled
    std::uint64_t compositor_layer_pixels = 0;    // of those, not transparent: pixels composited
    std::uint64_t compositor_texels_read = 0;     // layer texels the taps read, 4 bytes each
    std::uint64_t compositor_depth_lookups = 0;   // depth samples of runs of depth layers
    std::uint64_t compositor_depth_reads = 0;     // of those, inside the layer: 4 bytes read
    std::uint64_t compositor_texels_scanned = 0;  // read by the occupancy pass, 4 bytes each
    std::uint64_t layer_image_bytes = 0;  // the layers' kept renderings (not a sum: the frame's)
    std::vector<LayerFigures> layer_figures;  // by the scene's layers, whole frame only
    // the shadow pass (docs/shadows.md): the maps' depth-only frames, and the shading stage's
    // lookups into them (lookups and texel reads only with Options::counters)
    std::uint64_t shadow_maps = 0;                 // depth maps rendered (a cube light's six)
    std::uint64_t shadow_pixels_rasterized = 0;    // texel centres depth-tested in the maps
    std::uint64_t shadow_pixels_depth_passed = 0;  // of those, passed
    std::uint64_t shadow_map_bytes = 0;            // of the maps' depths, 4 a texel
    std::uint64_t shadow_lookups = 0;              // lit fractions taken inside a map
    std::uint64_t shadow_texel_reads = 0;          // depth texels compared by them
    double shadow_ms = 0;                          // wall time of the shadow pass, in frame_ms
    // wall time, milliseconds
    double geometry_ms = 0, bin_ms = 0, raster_ms = 0, frame_ms = 0;
    double compositor_ms = 0;  // image layers: the reuse test and the compositor
    StageTimes stage_ms;       // per stage, summed over threads
    int threads = 0;
    // The instrumented model's trip counts (operation_counts.h), only with Options::counters.
    bool counters = false;
    WorkUnits work;
    std::vector<ChunkFigures> chunk_figures;  // by chunk index (row-major), whole frame only
    Options options;  // the frame's, for the model's memory and traffic (not summed by +=)
    OrganisationStats organisation;  // whole frame only: not summed by +=

    Stats& operator+=(const Stats&);
};

std::string format_stats_text(const Stats&);
std::string format_stats_json(const Stats&);

}  // namespace tessera

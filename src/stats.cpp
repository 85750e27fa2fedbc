// Per-stage statistics: summing the workers' copies, and printing them as text or JSON.
#include "tessera/stats.h"

#include "tessera/simd.h"

#include <algorithm>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

namespace tessera {

// Fields listed once, so that +=, the text and the JSON can never disagree.
// clang-format off
#define TESSERA_STATS_COUNTERS(X)                                                          \
    X(objects) X(vertices_in) X(vertices_transformed) X(vertices_lit)                      \
    X(triangles_in) X(triangles_rejected) X(triangles_accepted)                            \
    X(triangles_clipped) X(triangles_clipped_away) X(triangles_from_clipping)              \
    X(triangles_culled) X(triangles_degenerate) X(triangles_offscreen) X(triangles_binned) \
    X(bin_entries) X(chunks) X(pixels_rasterized) X(pixels_depth_passed)                   \
    X(pixels_shaded) X(pixels_lit_per_pixel) X(pixels_fast_phong) X(pixels_textured)     \
    X(texels_fetched) X(pixels_fogged)                                                     \
    X(texture_bytes_read) X(texture_blocks_decoded) X(texture_block_hits)                  \
    X(fragments_made) X(fragments_merged)                                                  \
    X(fragments_discarded_early) X(fragments_shaded) X(chunk_splits)                       \
    X(samples_stencil_tested) X(samples_stencil_failed)                                    \
    X(layers) X(layers_rendered) X(compositor_taps) X(pixels_reflected)                    \
    TESSERA_SHADOW_COUNTERS(X)                                                             \
    TESSERA_COMPOSITOR_COUNTERS(X)
#define TESSERA_COMPOSITOR_COUNTERS(X)                                                     \
    X(layers_reused) X(compositor_pixels) X(compositor_samples) X(compositor_layer_pixels) \
    X(compositor_texels_read) X(compositor_depth_lookups) X(compositor_depth_reads)        \
    X(compositor_texels_scanned)
#define TESSERA_SHADOW_COUNTERS(X)                                                         \
    X(shadow_maps) X(shadow_pixels_rasterized) X(shadow_pixels_depth_passed)               \
    X(shadow_map_bytes) X(shadow_lookups) X(shadow_texel_reads)
// Maxima, combined by max rather than summed.
#define TESSERA_STATS_PEAKS(X)                                                     \
    X(peak_fragments_per_pixel) X(peak_fragments_per_chunk) X(fragment_pool_bytes) \
    X(passes)                                                                      \
    X(layer_image_bytes)
#define TESSERA_STATS_TIMES(X) \
    X(geometry_ms) X(bin_ms) X(raster_ms) X(frame_ms) X(compositor_ms) X(shadow_ms)
#define TESSERA_STAGE_TIMES(X)                                                          \
    X(modeling) X(trivial_reject) X(lighting) X(viewing) X(clip) X(viewport) X(setup) \
    X(bin) X(depth_check) X(texture_level) X(shade) X(texture_map) X(fog) X(blend)   \
    X(framebuffer)
// clang-format on

Stats& Stats::operator+=(const Stats& o) {
#define ADD(f) f += o.f;
#define ADD_STAGE(f) stage_ms.f += o.stage_ms.f;
    TESSERA_STATS_COUNTERS(ADD)
    TESSERA_STATS_TIMES(ADD)
    TESSERA_STAGE_TIMES(ADD_STAGE)
#define MAX(f) f = std::max(f, o.f);
    TESSERA_STATS_PEAKS(MAX)
#undef MAX
#undef ADD
#undef ADD_STAGE
    for (std::size_t i = 0; i < std::size(mip_level_reads); ++i)
        mip_level_reads[i] += o.mip_level_reads[i];
    work += o.work;
    counters = counters || o.counters;
    return *this;
}

std::string format_stats_text(const Stats& s) {
    std::string out;
    auto line = [&](const char* stage, const std::string& text) {
        out += fmt::format("{:<28} {}\n", stage, text);
    };
    line("objects", fmt::format("{}", s.objects));
    line("modeling transformation", fmt::format("{} vertices transformed", s.vertices_transformed));
    line("trivial accept/reject",
         fmt::format("{} triangles in: {} rejected, {} accepted, {} to clip", s.triangles_in,
                     s.triangles_rejected, s.triangles_accepted, s.triangles_clipped));
    line("lighting", fmt::format("{} vertices lit", s.vertices_lit));
    line("clipping", fmt::format("{} triangles made by clipping, {} clipped away",
                                 s.triangles_from_clipping, s.triangles_clipped_away));
    line("setup", fmt::format("{} culled, {} degenerate, {} off screen", s.triangles_culled,
                              s.triangles_degenerate, s.triangles_offscreen));
    line("active primitive determ.",
         fmt::format("{} triangles binned, {} chunk-list entries, {} chunks", s.triangles_binned,
                     s.bin_entries, s.chunks));
    line("depth check", fmt::format("{} pixels depth-tested, {} passed", s.pixels_rasterized,
                                    s.pixels_depth_passed));
    const double saved = s.pixels_rasterized
                             ? 100.0 * (1.0 - double(s.pixels_shaded) / double(s.pixels_rasterized))
                             : 0.0;
    line("shading (lazy)",
         fmt::format("{} pixels shaded ({:.1f}% fewer than rasterized)", s.pixels_shaded, saved));
    if (s.pixels_lit_per_pixel)
        line("lighting at pixels", fmt::format("{} pixels and fragments lit (Phong, Fast Phong)",
                                               s.pixels_lit_per_pixel));
    if (s.pixels_textured) {
        std::string levels;
        for (std::size_t i = 0; i < std::size(s.mip_level_reads); ++i)
            if (s.mip_level_reads[i]) levels += fmt::format(" L{}:{}", i, s.mip_level_reads[i]);
        line("texture level/mapping",
             fmt::format("{} pixels textured, {} texels fetched ({} bytes), reads per level:{}",
                         s.pixels_textured, s.texels_fetched, s.texture_bytes_read, levels));
        if (s.texture_blocks_decoded)
            line("compressed texels",
                 fmt::format("{} blocks decoded, {} decoded-block cache hits ({:.1f}%)",
                             s.texture_blocks_decoded, s.texture_block_hits,
                             100.0 * double(s.texture_block_hits) /
                                 double(s.texture_block_hits + s.texture_blocks_decoded)));
    }
    if (s.pixels_reflected)
        line("environment", fmt::format("{} pixels reflected", s.pixels_reflected));
    if (s.pixels_fogged) line("fog", fmt::format("{} pixels fogged", s.pixels_fogged));
    if (s.samples_stencil_tested || s.passes > 1)
        line("stencil test",
             fmt::format("{} samples tested, {} failed; {} passes", s.samples_stencil_tested,
                         s.samples_stencil_failed, s.passes));
    if (s.shadow_maps)
        line("shadow pass",
             fmt::format("{} maps of {} bytes, {} texels depth-tested ({} passed), {:.3f} ms; "
                         "{} lookups read {} texels",
                         s.shadow_maps, s.shadow_map_bytes, s.shadow_pixels_rasterized,
                         s.shadow_pixels_depth_passed, s.shadow_ms, s.shadow_lookups,
                         s.shadow_texel_reads));
    if (s.fragments_made || s.fragments_discarded_early) {
        line("fragments",
             fmt::format(
                 "{} made, {} merged, {} discarded early, {} shaded; peak {} per pixel, {} per "
                 "chunk; pool {} bytes per chunk; {} chunk splits",
                 s.fragments_made, s.fragments_merged, s.fragments_discarded_early,
                 s.fragments_shaded, s.peak_fragments_per_pixel, s.peak_fragments_per_chunk,
                 s.fragment_pool_bytes, s.chunk_splits));
    }
    if (s.layers)
        line("compositor",
             fmt::format("{} layers, {} rendered (the rest re-used warped), {} "
                         "bilinear taps, {:.3f} ms",
                         s.layers, s.layers_rendered, s.compositor_taps, s.compositor_ms));
    if (s.layers)
        line("compositor work",
             fmt::format("{} pixels written from {} layer samples ({} composited), {} layer "
                         "texels read, {} depths; layer images {} bytes",
                         s.compositor_pixels, s.compositor_samples, s.compositor_layer_pixels,
                         s.compositor_texels_read, s.compositor_depth_reads, s.layer_image_bytes));
    if (s.organisation.units)
        line("organisation", fmt::format("{} units of {} pixels, {} primitives read {} times",
                                         s.organisation.units, s.organisation.unit_pixels,
                                         s.organisation.primitives, s.organisation.visits));
    out += fmt::format(
        "time (ms, wall): frame {:.3f} = geometry {:.3f} + binning {:.3f} + raster {:.3f}, {} "
        "threads\n",
        s.frame_ms, s.geometry_ms, s.bin_ms, s.raster_ms, s.threads);
    const StageTimes& t = s.stage_ms;
    out += fmt::format(
        "time (ms, summed over threads): modeling {:.3f}, trivial reject {:.3f}, lighting {:.3f}, "
        "viewing {:.3f}, clipping {:.3f}, viewport {:.3f}, setup {:.3f}, binning {:.3f}, depth "
        "check "
        "{:.3f}, texture level {:.3f}, shading {:.3f}, texture mapping {:.3f}, fog {:.3f}, "
        "blending {:.3f}, frame buffer {:.3f}\n",
        t.modeling, t.trivial_reject, t.lighting, t.viewing, t.clip, t.viewport, t.setup, t.bin,
        t.depth_check, t.texture_level, t.shade, t.texture_map, t.fog, t.blend, t.framebuffer);
    if (s.counters) out += format_operations_text(operation_table(s));
    return out;
}

std::string format_stats_json(const Stats& s) {
    nlohmann::ordered_json j;
#define PUT(f) j[#f] = s.f;
#define PUT_STAGE(f) j["stage_ms"][#f] = s.stage_ms.f;
    TESSERA_STATS_COUNTERS(PUT)
    TESSERA_STATS_TIMES(PUT)
    TESSERA_STATS_PEAKS(PUT)
    TESSERA_STAGE_TIMES(PUT_STAGE)
#undef PUT
#undef PUT_STAGE
    j["threads"] = s.threads;
    j["simd_target"] = simd_target();
    j["mip_level_reads"] = s.mip_level_reads;
    if (!s.layer_figures.empty()) {
        auto& layers = j["layer_figures"];
        for (const LayerFigures& l : s.layer_figures)
            layers.push_back({{"name", l.name},
                              {"priority", l.priority},
                              {"depth", l.depth},
                              {"rendered", l.rendered},
                              {"pixels_shaded", l.pixels_shaded},
                              {"fragments_shaded", l.fragments_shaded},
                              {"samples", l.samples},
                              {"covered", l.covered},
                              {"taps", l.taps},
                              {"texels_read", l.texels_read},
                              {"depth_reads", l.depth_reads},
                              {"image_bytes", l.image_bytes},
                              {"footprint_bytes", l.footprint_bytes}});
    }
    const OrganisationStats& o = s.organisation;
    auto& org = j["organisation"];
    org["units"] = o.units;
    org["unit_pixels"] = o.unit_pixels;
    org["primitives"] = o.primitives;
    org["visits"] = o.visits;
    org["unit_buffer_bytes"] = o.unit_buffer_bytes;
    org["bucket_entries"] = o.bucket_entries;
    org["depth_bytes_read"] = o.depth_bytes_read;
    org["depth_bytes_written"] = o.depth_bytes_written;
    org["colour_bytes_written"] = o.colour_bytes_written;
    org["colour_bytes_read"] = o.colour_bytes_read;
    auto& units = org["unit_work"];
    units = nlohmann::ordered_json::array();
    for (const UnitWork& u : o.unit_work)
        units.push_back(
            {u.visits, u.rasterized, u.shaded, u.textures, u.texture_lines, u.cache_misses});
    if (s.counters) {
        j["work"] = nlohmann::ordered_json::parse(format_work_json(s.work));
        j["operations"] = nlohmann::ordered_json::parse(format_operations_json(operation_table(s)));
        auto& memory = j["memory_per_unit"];
        memory = nlohmann::ordered_json::array();
        for (const MemoryFigure& m : memory_per_unit(s, s.options))
            memory.push_back({{"unit", m.unit}, {"bytes", m.bytes}, {"how", m.how}});
        auto& traffic = j["traffic_per_frame"];
        traffic = nlohmann::ordered_json::array();
        for (const TrafficFigure& t : traffic_per_frame(s, s.options))
            traffic.push_back(
                {{"stage", t.stage}, {"read", t.read}, {"written", t.written}, {"what", t.what}});
    }
    return j.dump(2);
}

}  // namespace tessera

// The instrumented model's memory per unit and traffic per stage (docs/architecture-model.md):
// buffer sizes from the frame's parameters and the layouts of tessera's types, bytes moved from
// the frame's counts.
#include <algorithm>

#include "core/limits.h"
#include "raster/fragment.h"
#include "raster/types.h"
#include "tessera/operation_counts.h"
#include "tessera/options.h"
#include "tessera/stats.h"

namespace tessera {

std::vector<MemoryFigure> memory_per_unit(const Stats& s, const Options& o) {
    const auto pixels = static_cast<std::uint64_t>(o.chunk_size) * o.chunk_size;
    const std::uint64_t samples = o.antialias == Antialias::ABuffer16  ? 16
                                  : o.antialias == Antialias::ABuffer8 ? 8
                                                                       : 1;
    std::uint64_t max_entries = 0;
    for (const ChunkFigures& c : s.chunk_figures) max_entries = std::max(max_entries, c.entries);
    std::vector<MemoryFigure> out = {
        {"depth chunk", pixels * samples * (sizeof(float) + sizeof(std::uint32_t)),
         "chunk pixels x samples x (4-byte depth + 4-byte primitive ID)"},
        {"colour chunk", pixels * sizeof(glm::vec4), "chunk pixels x RGBA as 4 floats"},
        {"fragment pool", std::uint64_t{kFragmentPoolPerPixel} * pixels * sizeof(Fragment),
         "kFragmentPoolPerPixel x chunk pixels x 32-byte fragments (limits.h)"},
        {"fragment pool, peak use", s.peak_fragments_per_chunk * sizeof(Fragment),
         "the frame's fullest chunk's fragments"},
        {"coverage masks", pixels * sizeof(CoverageMask), "one 16-bit mask per chunk pixel"},
        {"chunk list, longest", max_entries * sizeof(std::uint32_t),
         "4-byte primitive IDs of the chunk listing most primitives"},
        {"bins (frame)", s.bin_entries * 3 * sizeof(std::uint32_t) + (s.chunks + 1) * 4,
         "entries x (chunk, ID, sorted ID) + offsets per chunk"},
        {"primitives (frame)", s.triangles_binned * sizeof(Primitive),
         "binned primitives x sizeof(Primitive)"},
        {"texture cache", static_cast<std::uint64_t>(o.cache_size),
         "the model's cache (cache_size)"},
    };
    if (s.shadow_maps)
        out.push_back({"shadow maps (frame)", s.shadow_map_bytes,
                       "every shadowing light's maps, a float depth a texel (docs/shadows.md)"});
    if (s.layers) {
        std::uint64_t footprint = 0;
        for (const LayerFigures& l : s.layer_figures)
            footprint = std::max(footprint, l.footprint_bytes);
        out.push_back({"layer images (frame)", s.layer_image_bytes,
                       "each layer's kept rendering: RGBA8 and a float depth a pixel"});
        out.push_back({"compositor accumulator", pixels * 4,
                       "chunk pixels x RGBA8, as a hardware compositor streaming the layers "
                       "holds it (docs/layers.md)"});
        out.push_back({"compositor layer footprint, largest", footprint,
                       "RGBA8 texels one chunk samples from a layer: (chunk (|j00| + |j01|) + 2) x "
                       "(chunk (|j10| + |j11|) + 2) for the inverse warp's J"});
    }
    return out;
}

std::vector<TrafficFigure> traffic_per_frame(const Stats& s, const Options& o) {
    const WorkUnits& w = s.work;
    std::uint64_t misses = 0;
    for (const ChunkFigures& c : s.chunk_figures) misses += c.cache_misses;
    std::vector<TrafficFigure> out = {
        {"geometry", w.vertex_bytes, 0, "meshes' positions, normals, colours, uv and indices"},
        {"binning", 0, s.bin_entries * 2 * sizeof(std::uint32_t) + s.bin_entries * 4,
         "each entry's chunk and ID, then sorted by chunk"},
        {"depth check, chunk lists", w.chunk_entries * sizeof(std::uint32_t), 0,
         "each chunk reads its list"},
        {"depth check, primitives", w.chunk_entries * sizeof(Primitive), 0,
         "each listed primitive's edges and planes, once per chunk"},
        {"texture mapping, texels", s.texels_fetched * 4, 0, "every texel read, 4 bytes"},
        {"texture mapping, cache misses", misses * static_cast<std::uint64_t>(o.cache_line), 0,
         "the model cache's misses x its line (cold at each chunk)"},
        {"frame buffer", 0, w.frame_pixels * (4 + sizeof(float)), "RGBA8 and float depth"},
    };
    if (s.shadow_maps)
        out.push_back({"shadow pass, maps", s.shadow_texel_reads * sizeof(float),
                       s.shadow_map_bytes,
                       "the maps' depths written by the shadow pass; their texels read by the "
                       "shading stage's percentage-closer filter"});
    if (s.layers) {
        out.push_back({"compositor, layer texels",
                       (s.compositor_texels_read + s.compositor_depth_reads) * 4, 0,
                       "the taps' RGBA8 texels and the depth layers' float depths read"});
        out.push_back({"compositor, occupancy scan", s.compositor_texels_scanned * 4, 0,
                       "every layer's image read once to find its empty tiles"});
        out.push_back({"compositor, frame", 0, s.compositor_pixels * 4,
                       "the output image, RGBA8 (the frame buffer row is the layers' images)"});
    }
    return out;
}

}  // namespace tessera

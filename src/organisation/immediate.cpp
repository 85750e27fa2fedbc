// Shading as generated, for one primitive (organisation/immediate.h): tessera's stages on the
// primitive's box, then the pixels that passed copied into the unit.
#include "organisation/immediate.h"

#include <algorithm>

#include "core/timer.h"
#include "raster/chunk.h"
#include "raster/depth_check.h"
#include "raster/environment_map.h"
#include "raster/shade.h"
#include "raster/stage_counters.h"
#include "raster/texture_level.h"
#include "raster/texture_map.h"
#include "tessera/stats.h"

namespace tessera {

void immediate_primitive(std::span<const Primitive> primitives, std::uint32_t id,
                         const RasterParams& params, DepthChunk& unit, glm::vec4* colour,
                         RegionBuffers& box, std::span<UnitWork> rows, Stats& st) {
    const Primitive& p = primitives[id];
    const ChunkRect& u = unit.rect;
    const PixelBox b = overlap(p, u);
    if (b.x1 < b.x0 || b.y1 < b.y0) return;
    const ChunkRect r{b.x0, b.y0, b.x1 - b.x0 + 1, b.y1 - b.y0 + 1};
    box.ensure(static_cast<std::size_t>(r.w) * r.h);
    DepthChunk dc = box.depth_chunk(r);
    const auto unit_index = [&](int x, int y) {
        return static_cast<std::size_t>(y - u.y0) * u.w + (x - u.x0);
    };
    // The box sees the unit's depths; its IDs start empty, so that afterwards exactly the pixels
    // this primitive won name it.
    for (int y = 0; y < r.h; ++y) {
        std::copy_n(unit.depth + unit_index(r.x0, r.y0 + y), r.w, dc.depth + y * r.w);
        std::fill_n(dc.id + y * r.w, r.w, kNoPrimitive);
    }
    {
        ScopedTimer t(st.stage_ms.depth_check);
        DepthCheckCounters counters;
        if (rows.empty()) {
            depth_check(p, id, params.depth_func, params.depth_clip, dc, counters);
        } else {
            // Row by row, for each row's count: every pixel is tested alone, so the same bits.
            for (int y = 0; y < r.h; ++y) {
                DepthChunk row{{r.x0, r.y0 + y, r.w, 1}, dc.depth + y * r.w, dc.id + y * r.w, 1};
                const std::uint64_t before = counters.rasterized;
                depth_check(p, id, params.depth_func, params.depth_clip, row, counters);
                UnitWork& w = rows[static_cast<std::size_t>(r.y0 + y - u.y0)];
                ++w.visits;
                w.rasterized += counters.rasterized - before;
            }
        }
        add_depth_counters(counters, st);
    }
    FootprintChunk footprints = box.footprint_chunk(r);
    ColourChunk cc = box.colour_chunk(r);
    if (p.textured) {
        ScopedTimer t(st.stage_ms.texture_level);
        st.pixels_textured += texture_level(dc, primitives, params.shading.materials, footprints);
    }
    {
        ScopedTimer t(st.stage_ms.shade);
        add_shade_counters(shade_chunk(dc, primitives, params.shading, params.background, cc), st);
    }
    if (p.textured) {
        ScopedTimer t(st.stage_ms.texture_map);
        SampleCounters counters;
        texture_map(dc, footprints, primitives, params.shading.materials, cc, counters);
        add_texture_counters(counters, st);
    }
    reflect_and_fog(dc, primitives, params, cc, st);
    for (int y = 0; y < r.h; ++y) {
        for (int x = 0; x < r.w; ++x) {
            const int i = y * r.w + x;
            if (dc.id[i] != id) continue;
            const std::size_t j = unit_index(r.x0 + x, r.y0 + y);
            if (!rows.empty()) ++rows[static_cast<std::size_t>(r.y0 + y - u.y0)].shaded;
            if (p.transparent) {
                // The frame stays opaque: only colour is blended (the alpha written is 1).
                const glm::vec4& src = cc.colour[i];
                colour[j] =
                    glm::vec4(glm::vec3(src) * src.a + glm::vec3(colour[j]) * (1.0f - src.a), 1.0f);
                continue;
            }
            unit.depth[j] = dc.depth[i];
            unit.id[j] = id;
            colour[j] = cc.colour[i];
        }
    }
}

}  // namespace tessera

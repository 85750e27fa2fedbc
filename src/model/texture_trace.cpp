// The texel addresses of a chunk's texture mapping, for the model's working set and cache.
#include "model/texture_trace.h"

#include "raster/environment_map.h"

#include <algorithm>
#include <bit>
#include <cmath>

#include "model/pixel_figures.h"
#include "model/texture_cache.h"
#include "raster/raster_params.h"
#include "raster/texture_level.h"
#include "raster/texture_sample.h"

namespace tessera {
namespace {

// The sampler's index arithmetic (texture_sample.cpp): floor with the same clamp (the wraps are
// texture_sample.h's).
int split(float x) {
    constexpr float kMaxCoord = 1073741824.0f;
    if (!(x > -kMaxCoord)) x = -kMaxCoord;
    if (x > kMaxCoord) x = kMaxCoord;
    const int i = static_cast<int>(x);
    return x < static_cast<float>(i) ? i - 1 : i;
}

struct Reader {
    const Texture& t;
    const Sampler& s;
    std::uint64_t texture;  // its index among the frame's materials, for the address
    std::vector<std::uint64_t>& out;

    // Tessera's layout: each level a row-major grid of 4x4-texel tiles of 64 bytes.
    void read(int l, int x, int y) {
        const auto tiles_x = static_cast<std::uint64_t>((t.level_width(l) + 3) / 4);
        const std::uint64_t offset =
            ((static_cast<std::uint64_t>(y >> 2) * tiles_x + static_cast<std::uint64_t>(x >> 2)) *
                 16 +
             static_cast<std::uint64_t>((y & 3) * 4 + (x & 3))) *
            4;
        out.push_back(texture << 48 | static_cast<std::uint64_t>(l) << 40 | offset);
    }
    void nearest(int l, float u, float v) {
        const int w = t.level_width(l), h = t.level_height(l);
        read(l, wrap(s.wrap_s, split(u * static_cast<float>(w)), w),
             wrap(s.wrap_t, split(v * static_cast<float>(h)), h));
    }
    void linear(int l, float u, float v) {
        const int w = t.level_width(l), h = t.level_height(l);
        const int i0 = split(u * static_cast<float>(w) - 0.5f);
        const int j0 = split(v * static_cast<float>(h) - 0.5f);
        for (const int j : {j0, j0 + 1})
            for (const int i : {i0, i0 + 1}) read(l, wrap(s.wrap_s, i, w), wrap(s.wrap_t, j, h));
    }
    void trilinear(float u, float v, float lambda) {
        const int last = t.levels() - 1;
        if (!(lambda > 0.0f)) return linear(0, u, v);
        if (lambda >= static_cast<float>(last)) return linear(last, u, v);
        const int d = split(lambda);
        linear(d, u, v);
        if (lambda - static_cast<float>(d) != 0.0f) linear(d + 1, u, v);
    }
    void footprint(const TexelFootprint& f) {
        if (f.taps > 1) {
            const int taps = std::min(f.taps, 16);
            const float step = 1.0f / static_cast<float>(taps);
            for (int k = 0; k < taps; ++k) {
                const float q = (static_cast<float>(k) + 0.5f) * step - 0.5f;
                trilinear(f.u + f.axis_u * q, f.v + f.axis_v * q, f.lambda);
            }
            return;
        }
        if (s.filter == TextureFilter::Trilinear || s.filter == TextureFilter::Anisotropic)
            return trilinear(f.u, f.v, f.lambda);
        int d = 0;
        if (f.lambda > 0.0f) {
            const int last = t.levels() - 1;
            const float l = std::min(f.lambda, static_cast<float>(last));
            d = std::min(-split(-(l + 0.5f)) - 1, last);
        }
        if (s.filter == TextureFilter::Nearest) return nearest(d, f.u, f.v);
        linear(d, f.u, f.v);
    }
};

}  // namespace

void trace_opaque_texels(const DepthChunk& dc, const FootprintChunk& footprints,
                         std::span<const Primitive> primitives,
                         std::span<const RasterMaterial> materials,
                         std::vector<std::uint64_t>& texels) {
    const int n = dc.rect.w * dc.rect.h;
    for (int i = 0; i < n; ++i) {
        const std::uint32_t id = dc.id[i];
        if (id == kNoPrimitive || !primitives[id].textured) continue;
        const RasterMaterial& m = materials[primitives[id].material];
        Reader{*m.texture, m.sampler, primitives[id].material, texels}.footprint(
            footprints.footprint[i]);
    }
}

namespace {

// Primitive id's environment lookup at (x, y), if it reflects. An environment face's address
// tag follows the materials' (their textures' tags), six a material.
void trace_environment(std::span<const Primitive> primitives, std::uint32_t id, int x, int y,
                       const ShadingContext& ctx, std::vector<std::uint64_t>& texels) {
    const Primitive& p = primitives[id];
    if (!reflects(p, ctx)) return;
    const EnvironmentMap& map = *ctx.materials[p.material].environment;
    const EnvironmentLookup l =
        environment_lookup(map, p, ctx.planes[id], x, y, *ctx.lighting, *ctx.environment);
    const std::uint64_t tag =
        ctx.materials.size() + std::uint64_t{p.material} * 6 + static_cast<std::uint64_t>(l.face);
    Reader{*map.faces[static_cast<std::size_t>(l.face)], map.sampler, tag, texels}.footprint(l.at);
}

}  // namespace

void trace_environment_texels(const DepthChunk& dc, std::span<const Primitive> primitives,
                              const ShadingContext& ctx, std::vector<std::uint64_t>& texels) {
    for (int y = 0; y < dc.rect.h; ++y)
        for (int x = 0; x < dc.rect.w; ++x) {
            const std::uint32_t id = dc.id[y * dc.rect.w + x];
            if (id != kNoPrimitive)
                trace_environment(primitives, id, dc.rect.x0 + x, dc.rect.y0 + y, ctx, texels);
        }
}

void trace_fragment_texels(const DepthChunk& dc, const ChunkRect& region, const FragmentPool& pool,
                           const std::uint32_t* surface, std::span<const Primitive> primitives,
                           const ShadingContext& ctx, std::vector<std::uint64_t>& texels) {
    for_each_shaded(dc, region, pool, surface,
                    [&](std::uint32_t id, int x, int y, const Fragment*) {
                        const Primitive& p = primitives[id];
                        if (p.textured) {
                            const RasterMaterial& m = ctx.materials[p.material];
                            Reader{*m.texture, m.sampler, p.material, texels}.footprint(
                                texel_footprint(p, x, y, m.sampler, m.texture_size));
                        }
                        trace_environment(primitives, id, x, y, ctx, texels);
                    });
}

void summarize_texture_chunk(int cache_size, int cache_line, int cache_ways, TextureTrace& trace,
                             ChunkFigures& out) {
    TextureCacheModel cache(cache_size, cache_line, cache_ways);
    for (const std::uint64_t a : trace.texels) cache.access(a);
    out.texels = trace.texels.size();
    out.cache_hits = cache.hits();
    out.cache_misses = cache.misses();
    std::vector<std::uint64_t>& v = trace.texels;
    std::sort(v.begin(), v.end());
    v.erase(std::unique(v.begin(), v.end()), v.end());
    out.distinct_texels = v.size();
    // 64-byte lines, tessera's tiles, whatever the modelled cache's line.
    trace.lines.clear();
    for (const std::uint64_t a : v)
        if (trace.lines.empty() || trace.lines.back() != a >> 6) trace.lines.push_back(a >> 6);
    out.distinct_lines = trace.lines.size();
}

void trace_texture_chunk(const DepthChunk& dc, const FootprintChunk& footprints,
                         std::span<const Primitive> primitives,
                         std::span<const RasterMaterial> materials, int cache_size, int cache_line,
                         int cache_ways, TextureTrace& trace, ChunkFigures& out) {
    trace.texels.clear();
    trace_opaque_texels(dc, footprints, primitives, materials, trace.texels);
    summarize_texture_chunk(cache_size, cache_line, cache_ways, trace, out);
}

void record_texture_work(const RasterParams& params, int chunk, TextureTrace& trace) {
    const auto c = static_cast<std::size_t>(chunk);
    std::vector<std::uint64_t>& reads = params.chunk_reads[c];
    reads.clear();
    const int shift = std::countr_zero(static_cast<unsigned>(params.cache_line));
    std::uint64_t repeats = 0;
    for (const std::uint64_t a : trace.texels) {
        const std::uint64_t line = a >> shift << shift;
        if (!reads.empty() && reads.back() == line)
            ++repeats;
        else
            reads.push_back(line);
    }
    ChunkFigures& f = params.figures[c];
    f.shared_cache_hits = repeats;
    summarize_texture_chunk(params.cache_size, params.cache_line, params.cache_ways, trace, f);
    params.chunk_lines[c].assign(trace.lines.begin(), trace.lines.end());
}

void share_texture_cache(int cache_size, int cache_line, int cache_ways,
                         std::span<const std::vector<std::uint64_t>> chunk_reads,
                         std::span<ChunkFigures> figures) {
    TextureCacheModel cache(cache_size, cache_line, cache_ways);
    for (std::size_t c = 0; c < chunk_reads.size(); ++c) {
        const std::uint64_t hits = cache.hits(), misses = cache.misses();
        for (const std::uint64_t a : chunk_reads[c]) cache.access(a);
        figures[c].shared_cache_hits += cache.hits() - hits;
        figures[c].shared_cache_misses = cache.misses() - misses;
    }
}

std::uint64_t shared_lines(std::span<const std::uint64_t> a, std::span<const std::uint64_t> b) {
    std::uint64_t n = 0;
    for (std::size_t i = 0, j = 0; i < a.size() && j < b.size();) {
        if (a[i] < b[j]) {
            ++i;
        } else if (b[j] < a[i]) {
            ++j;
        } else {
            ++n;
            ++i;
            ++j;
        }
    }
    return n;
}

}  // namespace tessera

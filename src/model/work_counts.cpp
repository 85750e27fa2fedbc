// Trip counts of the raster half's loops, for the instrumented model.
#include "model/work_counts.h"

#include <algorithm>
#include <bit>

#include "model/texture_trace.h"
#include "raster/edge_span.h"
#include "tessera/stats.h"

namespace tessera {

void count_geometry_work(const Mesh& mesh, std::span<const std::uint8_t> used,
                         std::span<const TriangleClass> classes, bool flat, bool per_vertex,
                         std::size_t lights, WorkUnits& w) {
    w.normals_transformed += mesh.normals.size();
    w.vertex_bytes += mesh.positions.size() * sizeof(mesh.positions[0]) +
                      mesh.normals.size() * sizeof(glm::vec3) +
                      mesh.colours.size() * sizeof(mesh.colours[0]) +
                      mesh.texcoords.size() * sizeof(mesh.texcoords[0]) +
                      mesh.triangles.size() * sizeof(mesh.triangles[0]);
    const auto kept = static_cast<std::uint64_t>(std::count(used.begin(), used.end(), 1));
    w.vertices_viewed += kept;
    const auto faces = static_cast<std::uint64_t>(
        std::count_if(classes.begin(), classes.end(),
                      [](TriangleClass c) { return c != TriangleClass::Reject; }));
    // A vertex without a normal is lit by the ambient term alone (light_vertices).
    const bool lit = per_vertex && !mesh.normals.empty();
    w.light_evaluations += (flat ? faces : lit ? kept : 0) * lights;
}

void count_binning_work(const Primitive& p, const ChunkGrid& grid, WorkUnits& w) {
    // setup_triangle's planes: depth and 1/w always, RGBA unless flat, normal and position
    // when lit per pixel, u and v when textured.
    w.planes_set_up +=
        2 + (p.flat ? 0 : 4) + (p.lit != PixelLit::None ? 6 : 0) + (p.textured ? 2 : 0);
    const int s = grid.chunk_size;
    const int columns = p.xmax / s - p.xmin / s + 1, rows = p.ymax / s - p.ymin / s + 1;
    w.chunk_rows_crossed += static_cast<std::uint64_t>(rows);
    if (p.lit == PixelLit::FastPhong) ++w.fast_phong_primitives;
    // SliceBins::add lists a primitive inside one chunk's box without testing it.
    if (columns * rows > 1) w.chunks_tested += static_cast<std::uint64_t>(columns * rows);
}

void count_depth_check_work(std::span<const Primitive> primitives,
                            std::span<const SliceBins> slices, int chunk, const ChunkRect& rect,
                            const SamplePattern& pattern, PixelFigures* pixels, WorkUnits& w) {
    const int samples = pattern.count;
    const CoverageMask all = pattern.all();
    for (const SliceBins& slice : slices) {
        for (const std::uint32_t id : slice.chunk(chunk)) {
            const Primitive& p = primitives[id];
            const PixelBox b = overlap(p, rect);
            if (b.x1 < b.x0 || b.y1 < b.y0) continue;
            const auto lines = static_cast<std::uint64_t>(b.y1 - b.y0 + 1);
            const auto pixels_in_box = lines * static_cast<std::uint64_t>(b.x1 - b.x0 + 1);
            ++w.chunk_entries;
            w.scan_lines += lines;
            w.box_pixels += pixels_in_box;
            if (samples > 1)
                w.samples_tested += pixels_in_box * static_cast<std::uint64_t>(samples);
            if (p.textured) {
                ++w.textured_entries;
                w.textured_scan_lines += lines;
            }
            if (p.lit == PixelLit::FastPhong) {
                ++w.fast_phong_entries;
                w.fast_phong_scan_lines += lines;
            }
            if (pixels)
                for (int y = b.y0; y <= b.y1; ++y)
                    for (int x = b.x0; x <= b.x1; ++x) ++pixels->tested[pixels->index(x, y)];
            if (samples == 1 && !pixels) continue;
            // The pixels the depth check's walk visits: one sample covered at least.
            for_each_covered(
                p, pattern, b, [](int) {},
                [&](int x, int y, CoverageMask mask) {
                    if (mask != all) {
                        ++w.partial_pixels;
                        w.partial_subpixels += static_cast<std::uint64_t>(samples);
                    }
                    if (pixels) ++pixels->covered[pixels->index(x, y)];
                    return true;
                });
        }
    }
}

void record_chunk_figures(const Stats& c, double ms, ChunkFigures& out) {
    out.entries = c.work.chunk_entries;
    out.box_pixels = c.work.box_pixels;
    out.rasterized = c.pixels_rasterized;
    out.shaded = c.pixels_shaded;
    out.fragments = c.fragments_made;
    out.peak_fragments = c.peak_fragments_per_chunk;
    out.texture_bytes = c.texture_bytes_read;
    out.ms = ms;
}

void share_chunk_lines(const ChunkGrid& grid, std::span<const std::vector<std::uint64_t>> lines,
                       std::span<ChunkFigures> figures) {
    for (int c = 0; c < grid.count(); ++c) {
        const auto i = static_cast<std::size_t>(c);
        if (c % grid.columns > 0)
            figures[i].lines_shared_left = shared_lines(lines[i], lines[i - 1]);
        if (c >= grid.columns)
            figures[i].lines_shared_up =
                shared_lines(lines[i], lines[i - static_cast<std::size_t>(grid.columns)]);
    }
}

void count_blend_work(const FragmentPool& pool, int pixels, WorkUnits& w) {
    for (int i = 0; i < pixels; ++i)
        for (std::uint32_t f = pool.head(i); f != kNoFragment; f = pool.at(f).next)
            w.fragments_composited += static_cast<std::uint64_t>(std::popcount(pool.at(f).mask));
}

}  // namespace tessera

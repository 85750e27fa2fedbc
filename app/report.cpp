// tessera report: renders the scene with counters, writes the image, the per-chunk maps, the
// chunk-size sweep, report.json (schema: docs/architecture-model.md) and index.html.
#include "report.h"

#include "compare.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "tessera/tessera.h"

namespace tessera::cli {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;

void write_text(const fs::path& path, const std::string& text) {
    const fs::path tmp = path.string() + ".tmp";
    {
        std::ofstream f(tmp, std::ios::binary);
        f << text;
        if (!f.flush()) throw Error(fmt::format("{}: cannot write", tmp.string()));
    }
    fs::rename(tmp, path);
}

// The per-chunk figures the maps show: name, title, value of a chunk.
struct MapSpec {
    const char* name;
    const char* title;
    double (*value)(const ChunkFigures&, double chunk_pixels);
};
const MapSpec kMaps[] = {
    {"pixels_tested", "pixels tested by the depth check, per chunk pixel",
     [](const ChunkFigures& c, double n) { return double(c.box_pixels) / n; }},
    {"depth_complexity", "depth complexity: pixel centres inside primitives, per chunk pixel",
     [](const ChunkFigures& c, double n) { return double(c.rasterized) / n; }},
    {"shaded", "pixels and fragments shaded, per chunk pixel",
     [](const ChunkFigures& c, double n) { return double(c.shaded) / n; }},
    {"lazy_savings", "lazy shading's savings: share of rasterized pixels not shaded",
     [](const ChunkFigures& c, double) {
         return c.rasterized ? 1.0 - double(c.shaded) / double(c.rasterized) : 0.0;
     }},
    {"fragments", "fragments made, per chunk pixel",
     [](const ChunkFigures& c, double n) { return double(c.fragments) / n; }},
    {"primitives", "primitives listed in the chunk",
     [](const ChunkFigures& c, double) { return double(c.entries); }},
    {"texture_lines", "distinct 64-byte texture lines read",
     [](const ChunkFigures& c, double) { return double(c.distinct_lines); }},
    {"cache_hit_rate", "texture cache hit rate",
     [](const ChunkFigures& c, double) {
         const double n = double(c.cache_hits + c.cache_misses);
         return n > 0 ? double(c.cache_hits) / n : 0.0;
     }},
    {"shared_cache_hit_rate", "texture cache hit rate, one cache kept from chunk to chunk",
     [](const ChunkFigures& c, double) {
         const double n = double(c.shared_cache_hits + c.shared_cache_misses);
         return n > 0 ? double(c.shared_cache_hits) / n : 0.0;
     }},
    {"chunk_ms", "chunk time, milliseconds (loaded machine: indicative)",
     [](const ChunkFigures& c, double) { return c.ms; }},
};

// The per-pixel figures the maps show: name, title, value of a pixel (NaN: not on the scale).
struct PixelMapSpec {
    const char* name;
    const char* title;
    double (*value)(const PixelFigures&, std::size_t pixel);
};
const PixelMapSpec kPixelMaps[] = {
    {"px_tested", "primitives whose box the depth check tested the pixel in (overdraw of boxes)",
     [](const PixelFigures& f, std::size_t i) { return double(f.tested[i]); }},
    {"px_depth_complexity", "depth complexity: primitives covering the pixel",
     [](const PixelFigures& f, std::size_t i) { return double(f.covered[i]); }},
    {"px_shaded", "colours shaded at the pixel: its visible surfaces and fragments",
     [](const PixelFigures& f, std::size_t i) { return double(f.shaded[i]); }},
    {"px_fragments", "fragments in the pixel's list at the resolve",
     [](const PixelFigures& f, std::size_t i) { return double(f.fragments[i]); }},
    {"px_mip_level", "mip level read (level of detail, lambda); grey: nothing textured",
     [](const PixelFigures& f, std::size_t i) { return double(f.lambda[i]); }},
    {"px_lazy_savings", "lazy shading's savings: primitives covering the pixel, not shaded",
     [](const PixelFigures& f, std::size_t i) { return double(f.covered[i]) - f.shaded[i]; }},
};

// The map as a PNG the image's size, each pixel its own value's colour; grey where it has none.
ReportMap write_pixel_map(const PixelMapSpec& spec, const PixelFigures& f, const fs::path& dir) {
    ReportMap m{spec.name, spec.title, fmt::format("map_{}.png", spec.name), 0, 0, "pixel"};
    const std::size_t n = std::size_t(f.width) * f.height;
    std::vector<double> v(n);
    bool any = false;
    for (std::size_t i = 0; i < n; ++i) {
        v[i] = spec.value(f, i);
        if (std::isnan(v[i])) continue;
        m.min = any ? std::min(m.min, v[i]) : v[i];
        m.max = any ? std::max(m.max, v[i]) : v[i];
        any = true;
    }
    FrameBuffer fb;
    fb.width = f.width;
    fb.height = f.height;
    fb.rgba.resize(n * 4);
    for (std::size_t i = 0; i < n; ++i) {
        unsigned char* p = &fb.rgba[i * 4];
        if (std::isnan(v[i]))
            p[0] = p[1] = p[2] = 128;
        else
            heat_colour(m.max > m.min ? (v[i] - m.min) / (m.max - m.min) : 0.0, p);
        p[3] = 255;
    }
    write_png(fb, (dir / m.file).string());
    return m;
}

// The map as a PNG the image's size, each pixel its chunk's colour.
ReportMap write_map(const MapSpec& spec, const Stats& st, const Scene& s, const fs::path& dir) {
    const int cs = s.options.chunk_size;
    const int columns = (s.width + cs - 1) / cs;
    const double n = double(cs) * cs;
    ReportMap m{spec.name, spec.title, fmt::format("map_{}.png", spec.name), 0, 0, "chunk"};
    std::vector<double> v(st.chunk_figures.size());
    for (std::size_t c = 0; c < v.size(); ++c) v[c] = spec.value(st.chunk_figures[c], n);
    if (!v.empty()) {
        m.min = *std::min_element(v.begin(), v.end());
        m.max = *std::max_element(v.begin(), v.end());
    }
    FrameBuffer fb;
    fb.width = s.width;
    fb.height = s.height;
    fb.rgba.resize(std::size_t(s.width) * s.height * 4);
    for (int y = 0; y < s.height; ++y)
        for (int x = 0; x < s.width; ++x) {
            const std::size_t c = std::size_t(y / cs) * columns + std::size_t(x / cs);
            const double t = m.max > m.min ? (v[c] - m.min) / (m.max - m.min) : 0.0;
            unsigned char* p = &fb.rgba[(std::size_t(y) * s.width + x) * 4];
            heat_colour(t, p);
            // A thin grid line at chunk borders, so that chunks read as units.
            if ((x % cs == 0 || y % cs == 0) && cs >= 16)
                for (int k = 0; k < 3; ++k) p[k] = static_cast<unsigned char>(p[k] * 0.8);
            p[3] = 255;
        }
    write_png(fb, (dir / m.file).string());
    return m;
}

json chunk_summary(const Stats& st) {
    std::uint64_t texels = 0, distinct = 0, lines = 0, hits = 0, misses = 0, left = 0, up = 0,
                  left_base = 0, textured = 0, shared_hits = 0, shared_misses = 0;
    for (const ChunkFigures& c : st.chunk_figures) {
        shared_hits += c.shared_cache_hits;
        shared_misses += c.shared_cache_misses;
        texels += c.texels;
        distinct += c.distinct_texels;
        lines += c.distinct_lines;
        hits += c.cache_hits;
        misses += c.cache_misses;
        left += c.lines_shared_left;
        up += c.lines_shared_up;
        if (c.distinct_lines) {
            ++textured;
            left_base += c.distinct_lines;
        }
    }
    const auto ratio = [](double a, double b) { return b > 0 ? a / b : 0.0; };
    return {
        {"textured_chunks", textured},
        {"texel_reads", texels},
        {"distinct_texels", distinct},
        {"distinct_lines", lines},
        {"mean_lines_per_textured_chunk", ratio(double(lines), double(textured))},
        {"cache_hits", hits},
        {"cache_misses", misses},
        {"cache_hit_rate", ratio(double(hits), double(hits + misses))},
        {"shared_cache_hits", shared_hits},
        {"shared_cache_misses", shared_misses},
        {"shared_cache_hit_rate", ratio(double(shared_hits), double(shared_hits + shared_misses))},
        {"reuse_within_chunk", ratio(double(texels), double(distinct))},
        {"lines_shared_with_left_neighbour", ratio(double(left), double(left_base))},
        {"lines_shared_with_upper_neighbour", ratio(double(up), double(left_base))}};
}

json frame_json(const Stats& st, const Scene& s) {
    json j;
    j["stats"] = json::parse(format_stats_json(st));
    // The statistics carry the model's tables; the report keeps them beside the statistics.
    for (const char* k : {"operations", "memory_per_unit", "traffic_per_frame"}) {
        j[k] = j["stats"][k];
        j["stats"].erase(k);
    }
    j["texture_working_set"] = chunk_summary(st);
    j["organisation"] = organisation_json(st, s);
    return j;
}

// The same scene at each chunk size: the trade-off of chapter 5, measured.
json sweep(Scene s) {
    json rows = json::array();
    Renderer r;
    FrameBuffer fb;
    for (const int size : {8, 16, 32, 64, 128}) {
        s.options.chunk_size = size;
        r.render(s, fb);   // warm: the frame memory is sized
        r.reset_layers();  // image layers: every layer rendered, none re-used from the warm frame
        const Stats st = r.render(s, fb);
        std::uint64_t total = 0;
        for (const StageOps& o : operation_table(st)) total += o.ours.total();
        std::uint64_t traffic = 0;
        for (const TrafficFigure& t : traffic_per_frame(st, s.options))
            traffic += t.read + t.written;
        json memory;
        for (const MemoryFigure& m : memory_per_unit(st, s.options)) memory[m.unit] = m.bytes;
        rows.push_back(
            {{"chunk_size", size},
             {"chunks", st.chunks},
             {"bin_entries", st.bin_entries},
             {"entries_per_primitive",
              st.triangles_binned ? double(st.bin_entries) / double(st.triangles_binned) : 0.0},
             {"box_pixels", st.work.box_pixels},
             {"operations", total},
             {"traffic_bytes", traffic},
             {"frame_ms", st.frame_ms},
             {"memory_per_unit", memory}});
    }
    return rows;
}

int report_or_throw(const ReportArgs& a) {
    if (a.output.empty()) throw Error("-o: the report's folder is empty");
    Scene s = load_render_input(a.input, a.overrides);
    s.options.counters = true;
    const fs::path dir(a.output);
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) throw Error(fmt::format("{}: cannot create folder: {}", dir.string(), ec.message()));
    Renderer r;
    FrameBuffer fb;
    RenderOutputs per_pixel;
    per_pixel.pixel_figures = true;
    r.render(s, fb, per_pixel);  // warm, so that the timed frame allocates nothing
    r.reset_layers();            // image layers: every layer rendered, none re-used
    const Stats st = r.render(s, fb, per_pixel);
    write_png(fb, (dir / "image.png").string());
    std::vector<ReportMap> maps;
    // The chunk maps need the frame's chunks (layers rendered with a margin have others).
    const std::size_t chunks =
        std::size_t((s.width + s.options.chunk_size - 1) / s.options.chunk_size) *
        std::size_t((s.height + s.options.chunk_size - 1) / s.options.chunk_size);
    if (st.chunk_figures.size() == chunks)
        for (const MapSpec& m : kMaps) maps.push_back(write_map(m, st, s, dir));
    if (fb.pixel_figures.width)
        for (const PixelMapSpec& m : kPixelMaps)
            maps.push_back(write_pixel_map(m, fb.pixel_figures, dir));

    json j;
    j["schema"] = "tessera-report/1";
    j["input"] = a.input;
    j["scene"] = {{"width", s.width},
                  {"height", s.height},
                  {"objects", s.objects.size()},
                  {"chunk_size", s.options.chunk_size},
                  {"shading", to_string(s.options.shading)},
                  {"antialias", to_string(s.options.antialias)},
                  {"cache",
                   {{"size", s.options.cache_size},
                    {"line", s.options.cache_line},
                    {"ways", s.options.cache_ways}}}};
    j["frame"] = frame_json(st, s);
    j["maps"] = json::array();
    for (const ReportMap& m : maps)
        j["maps"].push_back({{"name", m.name},
                             {"per", m.per},
                             {"title", m.title},
                             {"file", m.file},
                             {"min", m.min},
                             {"max", m.max}});
    j["chunks"] = json::array();
    for (const ChunkFigures& c : st.chunk_figures)
        j["chunks"].push_back({c.entries, c.box_pixels, c.rasterized, c.shaded, c.fragments,
                               c.distinct_lines, c.cache_hits, c.cache_misses, c.shared_cache_hits,
                               c.shared_cache_misses, c.ms, c.texture_bytes});
    j["chunk_fields"] = {"entries",           "box_pixels",          "rasterized", "shaded",
                         "fragments",         "distinct_lines",      "cache_hits", "cache_misses",
                         "shared_cache_hits", "shared_cache_misses", "ms",         "texture_bytes"};
    if (a.sweep) j["sweep"] = sweep(s);
    write_text(dir / "report.json", j.dump(1) + "\n");
    write_text(dir / "index.html", report_html(j, dir.string(), maps));
    fmt::print("{}: report.json, index.html, image.png and {} maps\n", dir.string(), maps.size());
    return 0;
}

}  // namespace

int report(const ReportArgs& a) {
    try {
        if (a.input != "gallery") return report_or_throw(a);
        // Every gallery scene, each into its own folder.
        for (const GalleryScene& g : gallery(640, 480)) {
            ReportArgs one = a;
            one.input = "gallery:" + g.name;
            one.output = (fs::path(a.output) / g.name).string();
            report_or_throw(one);
        }
        return 0;
    } catch (const Error& e) {
        fmt::print(stderr, "tessera: error: {}\n", e.what());
        return 2;
    } catch (const std::filesystem::filesystem_error& e) {
        fmt::print(stderr, "tessera: error: {}\n", e.what());
        return 2;
    }
}

}  // namespace tessera::cli

// tessera compare (compare.h): the scene rendered once per organisation with counters, each
// image checked against tessera's, the figures tabled and plotted as inline SVG.
#include "compare.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "tessera/organisation_model.h"
#include "tessera/tessera.h"

namespace tessera::cli {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;

constexpr Organisation kAll[] = {Organisation::Tessera, Organisation::Heresy,
                                 Organisation::Talisman, Organisation::Tayra};
constexpr const char* kColours[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd"};
constexpr int kUnits[] = {1, 2, 4, 8, 16, 32, 64};
// The screens of the memory-growth table: VGA to the 16384-pixel limit of tessera's chunk grid.
constexpr int kScreens[][2] = {{640, 480},   {1024, 768},  {1920, 1080},
                               {4096, 2160}, {8192, 8192}, {16384, 16384}};

int samples_of(Antialias a) {
    return a == Antialias::ABuffer16 ? 16 : a == Antialias::ABuffer8 ? 8 : 1;
}

void write_text(const fs::path& path, const std::string& text) {
    std::ofstream f(path, std::ios::binary);
    f << text;
    if (!f.flush()) throw Error(fmt::format("{}: cannot write", path.string()));
}

// A line chart of series over shared x values, log-scaled axes where asked.
std::string line_chart(const std::string& title, const std::vector<double>& xs,
                       const std::vector<std::pair<std::string, std::vector<double>>>& series,
                       bool log_y, const std::string& x_label, const std::string& y_label) {
    const double W = 580, H = 300, L = 90, R = 130, T = 30, B = 40;
    double lo = 1e300, hi = -1e300;
    for (const auto& [name, ys] : series)
        for (double y : ys)
            if (!log_y || y > 0) lo = std::min(lo, y), hi = std::max(hi, y);
    if (lo > hi) lo = 0, hi = 1;
    if (log_y) lo = std::log10(lo), hi = std::log10(hi);
    if (hi - lo < 1e-9) hi = lo + 1;
    const auto px = [&](std::size_t i) {
        return L + (W - L - R) * (xs.size() > 1 ? double(i) / double(xs.size() - 1) : 0.5);
    };
    const auto py = [&](double y) {
        const double v = log_y ? std::log10(std::max(y, 1e-300)) : y;
        return T + (H - T - B) * (1 - (v - lo) / (hi - lo));
    };
    std::string s = fmt::format(
        "<svg viewBox=\"0 0 {} {}\" width=\"{}\" role=\"img\"><text x=\"{}\" y=\"18\" "
        "font-weight=\"bold\">{}</text>",
        W, H, W, L, title);
    s += fmt::format("<line x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\" stroke=\"#999\"/>", L, H - B,
                     W - R, H - B);
    s += fmt::format("<line x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\" stroke=\"#999\"/>", L, T, L,
                     H - B);
    for (std::size_t i = 0; i < xs.size(); ++i)
        s += fmt::format("<text x=\"{:.1f}\" y=\"{}\" text-anchor=\"middle\">{}</text>", px(i),
                         H - B + 16, xs[i]);
    for (int k = 0; k <= 4; ++k) {
        const double v = lo + (hi - lo) * k / 4;
        const double shown = log_y ? std::pow(10.0, v) : v;
        s += fmt::format("<text x=\"{}\" y=\"{:.1f}\" text-anchor=\"end\">{:.3g}</text>", L - 4,
                         T + (H - T - B) * (1 - double(k) / 4) + 4, shown);
    }
    s += fmt::format("<text x=\"{}\" y=\"{}\" text-anchor=\"middle\">{}</text>", (L + W - R) / 2,
                     H - 6, x_label);
    s += fmt::format(
        "<text x=\"12\" y=\"{}\" transform=\"rotate(-90 12 {})\" "
        "text-anchor=\"middle\">{}</text>",
        (T + H - B) / 2, (T + H - B) / 2, y_label);
    for (std::size_t k = 0; k < series.size(); ++k) {
        const auto& [name, ys] = series[k];
        std::string pts;
        for (std::size_t i = 0; i < ys.size(); ++i)
            pts += fmt::format("{:.1f},{:.1f} ", px(i), py(ys[i]));
        s += fmt::format(
            "<polyline fill=\"none\" stroke=\"{}\" stroke-width=\"2\" points=\"{}\"/>"
            "<text x=\"{}\" y=\"{}\" fill=\"{}\">{}</text>",
            kColours[k % 4], pts, W - R + 8, T + 16 * double(k + 1), kColours[k % 4], name);
    }
    return s + "</svg>";
}

}  // namespace

json organisation_json(const Stats& st, const Scene& s) {
    const Organisation o = s.options.organisation;
    const OrganisationStats& g = st.organisation;
    const int samples = samples_of(s.options.antialias);
    const OrganisationTraffic t = organisation_traffic(o, st, s.width, s.height);
    json j;
    j["organisation"] = to_string(o);
    j["units"] = g.units;
    j["unit_pixels"] = g.unit_pixels;
    j["unit_bytes_formula"] =
        unit_buffer_bytes(o, s.width, s.height, s.options.chunk_size, samples);
    // Tessera's chunk buffers are sized once for the largest chunk (128 x 128): not the unit's.
    if (o == Organisation::Tessera)
        j["unit_bytes_allocated"] = nullptr;
    else
        j["unit_bytes_allocated"] = g.unit_buffer_bytes;
    // One chunk's fragment pool as allocated (tessera, Talisman: only in frames with
    // anti-aliasing or transparency); Heresy and Tayra keep no fragments.
    j["fragment_storage_bytes"] = st.fragment_pool_bytes;
    j["primitives"] = g.primitives;
    j["visits"] = g.visits;
    j["visits_per_primitive"] = g.primitives ? double(g.visits) / double(g.primitives) : 0.0;
    j["pixels_depth_tested"] = st.pixels_rasterized;
    j["pixels_depth_passed"] = st.pixels_depth_passed;
    j["pixels_shaded"] = st.pixels_shaded;
    j["fragments_made"] = st.fragments_made;
    j["texture_bytes_read"] = st.texture_bytes_read;
    std::uint64_t busy = 0, textures = 0, textures_max = 0, lines = 0, misses = 0;
    for (const UnitWork& u : g.unit_work) {
        busy += u.visits > 0;
        lines += u.texture_lines;
        misses += u.cache_misses;
        textures += u.textures;
        textures_max = std::max(textures_max, u.textures);
    }
    // Traced only where shading is lazy (each visible pixel reads its texels once, in the
    // unit's pixel order); shading as generated reads more, counted in texture_bytes_read.
    if (o == Organisation::Tessera || o == Organisation::Heresy) {
        j["texture_lines_per_unit"] = busy ? double(lines) / double(busy) : 0.0;
        j["texture_cache_miss_bytes"] = misses * static_cast<std::uint64_t>(s.options.cache_line);
    }
    if (o != Organisation::Tessera) {  // tessera's chunks are Talisman's: see its row
        j["textures_per_unit"] = busy ? double(textures) / double(busy) : 0.0;
        j["textures_per_unit_max"] = textures_max;
    }
    j["traffic"] = {{"primitives", t.primitives},
                    {"bins", t.bins},
                    {"texels", t.texels},
                    {"frame_buffer", t.frame_buffer},
                    {"total", t.total()}};
    j["memory_growth"] = json::array();
    for (const auto& [w, h] : kScreens)
        j["memory_growth"].push_back(
            {{"width", w},
             {"height", h},
             {"unit_bytes", unit_buffer_bytes(o, w, h, s.options.chunk_size, samples)}});
    j["parallel"] = json::array();
    for (const int n : kUnits) {
        const ParallelFigure p = parallel_figure(g.unit_work, n);
        j["parallel"].push_back(
            {{"n", n}, {"speedup", p.speedup}, {"balance", p.balance}, {"cycles", p.cycles}});
    }
    j["frame_ms"] = st.frame_ms;
    return j;
}

namespace {

std::string cell(const json& row, const char* key) {
    if (!row.contains(key) || row[key].is_null()) return "&ndash;";
    const json& v = row[key];
    if (v.is_number_float()) return fmt::format("{:.3g}", v.get<double>());
    return v.dump();
}

std::string page(const std::string& input, const json& rows) {
    std::string h = fmt::format(
        "<!doctype html><html><head><meta charset=\"utf-8\"><title>tessera compare: {}</title>"
        "<style>body{{font:14px system-ui,sans-serif;margin:24px;color:#222}}"
        "table{{border-collapse:collapse}}td,th{{border:1px solid #ccc;padding:3px 8px;"
        "text-align:right}}th{{background:#eef}}svg text{{font:12px system-ui}}</style></head>"
        "<body><h1>Four raster organisations on {}</h1><p>docs/three-machines.md explains "
        "each figure.</p><table><tr><th>figure</th>",
        input, input);
    for (const json& r : rows)
        h += fmt::format("<th>{}</th>", r["organisation"].get<std::string>());
    h += "</tr>";
    // Each figure with what it counts and in which unit (docs/three-machines.md).
    const std::pair<const char*, const char*> figures[] = {
        {"same_image", "same image as tessera's"},
        {"units", "units (chunks, bands or the frame)"},
        {"unit_pixels", "pixels a unit"},
        {"unit_bytes_formula", "unit buffers, bytes (formula)"},
        {"unit_bytes_allocated", "unit buffers, bytes (as allocated)"},
        {"fragment_storage_bytes", "fragment storage, bytes"},
        {"visits", "primitive visits (bins or active lists)"},
        {"visits_per_primitive", "visits a primitive"},
        {"pixels_depth_tested", "pixels depth-tested"},
        {"pixels_shaded", "pixels shaded"},
        {"fragments_made", "fragments made"},
        {"texture_bytes_read", "texel bytes read"},
        {"textures_per_unit", "textures a unit (mean)"},
        {"textures_per_unit_max", "textures a unit (most)"},
        {"texture_lines_per_unit", "64-byte texel lines a unit"},
        {"texture_cache_miss_bytes", "texel bytes missed, a cold 16 KiB cache a unit"},
        {"frame_ms", "frame, ms (warm, counters on: tessera and Heresy also trace texels)"}};
    for (const auto& [k, label] : figures) {
        h += fmt::format("<tr><th>{}</th>", label);
        for (const json& r : rows) h += "<td>" + cell(r, k) + "</td>";
        h += "</tr>";
    }
    for (const char* k : {"primitives", "bins", "texels", "frame_buffer", "total"}) {
        h += fmt::format("<tr><th>external traffic, bytes: {}</th>", k);
        for (const json& r : rows)
            h += "<td>" + (r.contains("traffic") ? cell(r["traffic"], k) : "&ndash;") + "</td>";
        h += "</tr>";
    }
    if (std::any_of(rows.begin(), rows.end(), [](const json& r) { return r.contains("error"); })) {
        h += "<tr><th>refused</th>";
        for (const json& r : rows)
            h += "<td>" + (r.contains("error") ? r["error"].get<std::string>() : "") + "</td>";
        h += "</tr>";
    }
    h += "</table>";
    std::vector<std::pair<std::string, std::vector<double>>> memory, speed;
    std::vector<double> screens, units;
    for (const auto& sz : kScreens) screens.push_back(double(sz[0]));
    for (const int n : kUnits) units.push_back(n);
    for (const json& r : rows) {
        if (!r.contains("parallel")) continue;
        std::vector<double> m, p;
        for (const json& g : r["memory_growth"]) m.push_back(g["unit_bytes"].get<double>());
        for (const json& g : r["parallel"]) p.push_back(g["speedup"].get<double>());
        memory.emplace_back(r["organisation"].get<std::string>(), m);
        speed.emplace_back(r["organisation"].get<std::string>(), p);
    }
    h += "<h2>On-chip memory of one unit against the screen size</h2>";
    h += line_chart("unit buffers, bytes (log)", screens, memory, true,
                    "screen width (640x480 .. 16384x16384)", "bytes");
    h += "<p>tessera's and Talisman's units are the same chunks: their lines coincide.</p>";
    h += "<h2>Modelled speed-up of N raster units on alternating units</h2>";
    h += line_chart("speed-up (log)", units, speed, true, "raster units N", "speed-up");
    return h + "</body></html>\n";
}

json compare_one(const std::string& input, const Scene& base, const fs::path& dir) {
    fs::create_directories(dir);
    json rows = json::array();
    FrameBuffer ref;
    for (const Organisation o : kAll) {
        Scene s = base;
        s.options.organisation = o;
        s.options.counters = true;
        Renderer r;
        FrameBuffer fb;
        try {
            r.render(s, fb);  // the first frame allocates; the second is the one timed
            const Stats st = r.render(s, fb);
            json row = organisation_json(st, s);
            if (o == Organisation::Tessera) ref = fb;
            row["same_image"] = fb.rgba == ref.rgba && fb.depth == ref.depth;
            write_png(fb, (dir / fmt::format("{}.png", to_string(o))).string());
            rows.push_back(row);
        } catch (const Error& e) {
            rows.push_back({{"organisation", to_string(o)}, {"error", e.what()}});
        }
    }
    write_text(dir / "compare.json", json{{"input", input}, {"organisations", rows}}.dump(1));
    write_text(dir / "index.html", page(input, rows));
    fmt::print("{}: compare.json, index.html and an image per organisation\n", dir.string());
    return rows;
}

}  // namespace

int compare(const CompareArgs& a) {
    try {
        if (a.output.empty()) throw Error("-o: the comparison's folder is empty");
        fs::create_directories(a.output);
        if (a.input != "gallery") {
            compare_one(a.input, load_render_input(a.input, a.overrides), a.output);
            return 0;
        }
        for (const GalleryScene& g : gallery(1, 1)) {
            const std::string input = "gallery:" + g.name;
            compare_one(input, load_render_input(input, a.overrides), fs::path(a.output) / g.name);
        }
        return 0;
    } catch (const Error& e) {
        fmt::print(stderr, "tessera: error: {}\n", e.what());
        return 2;
    } catch (const fs::filesystem_error& e) {
        fmt::print(stderr, "tessera: error: {}\n", e.what());
        return 2;
    }
}

}  // namespace tessera::cli

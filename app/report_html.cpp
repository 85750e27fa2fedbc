// tessera report's page: one self-contained HTML file (inline CSS, inline SVG charts, the image
// and maps embedded as PNG data), readable without a network.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <sstream>

#include "report.h"
#include "tessera/error.h"

namespace tessera::cli {
namespace {

using json = nlohmann::ordered_json;

std::string base64_file(const std::string& path) {
    std::ifstream f(path, std::ios::binary);
    if (!f) throw Error(fmt::format("{}: cannot read", path));
    const std::string in((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
    static const char* k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    out.reserve((in.size() + 2) / 3 * 4);
    for (std::size_t i = 0; i < in.size(); i += 3) {
        const std::size_t n = std::min<std::size_t>(3, in.size() - i);
        std::uint32_t v = 0;
        for (std::size_t j = 0; j < 3; ++j)
            v = v << 8 | (j < n ? static_cast<unsigned char>(in[i + j]) : 0u);
        for (std::size_t j = 0; j < 4; ++j) out += j <= n ? k[(v >> (18 - 6 * j)) & 63] : '=';
    }
    return out;
}

std::string escape(std::string_view s) {
    std::string out;
    for (const char c : s) {
        if (c == '<')
            out += "&lt;";
        else if (c == '>')
            out += "&gt;";
        else if (c == '&')
            out += "&amp;";
        else if (c == '"')
            out += "&quot;";
        else
            out += c;
    }
    return out;
}

// 1234567 -> "1.23 M"
std::string human(double v, const char* unit = "") {
    const char* prefixes[] = {"", " k", " M", " G", " T"};
    int p = 0;
    while (std::abs(v) >= 1000 && p < 4) {
        v /= 1000;
        ++p;
    }
    return p == 0 && v == std::floor(v) ? fmt::format("{:.0f}{}{}", v, unit[0] ? " " : "", unit)
                                        : fmt::format("{:.3g}{}{}", v, prefixes[p], unit);
}

std::string css_gradient() {
    std::string stops;
    for (int i = 0; i <= 8; ++i) {
        unsigned char c[3];
        heat_colour(i / 8.0, c);
        stops += fmt::format("{}rgb({},{},{}) {}%", i ? "," : "", c[0], c[1], c[2], i * 100 / 8);
    }
    return "linear-gradient(90deg," + stops + ")";
}

const char* kStyle = R"(
body{font:15px/1.5 system-ui,-apple-system,"Segoe UI",sans-serif;color:#1d2430;background:#f4f5f7;margin:0}
main{max-width:1180px;margin:0 auto;padding:24px 28px 60px}
h1{font-size:26px;margin:8px 0 2px}h2{font-size:19px;margin:34px 0 10px;border-bottom:2px solid #dde1e7;padding-bottom:4px}
.sub{color:#5b6573;margin:0 0 18px}
.cards{display:grid;grid-template-columns:repeat(auto-fill,minmax(165px,1fr));gap:10px}
.card{background:#fff;border-radius:8px;padding:10px 14px;box-shadow:0 1px 2px #0001}
.card b{display:block;font-size:21px}.card span{color:#5b6573;font-size:13px}
.maps{display:grid;grid-template-columns:repeat(auto-fill,minmax(260px,1fr));gap:14px}
figure{margin:0;background:#fff;border-radius:8px;padding:8px;box-shadow:0 1px 2px #0001}
figure img{width:100%;image-rendering:pixelated;display:block;border-radius:4px}
figcaption{font-size:13px;color:#333;margin-top:6px}
.scale{height:8px;border-radius:4px;margin-top:4px}
.scale-labels{display:flex;justify-content:space-between;font-size:11px;color:#5b6573}
table{border-collapse:collapse;width:100%;background:#fff;border-radius:8px;overflow:hidden;box-shadow:0 1px 2px #0001}
th,td{padding:6px 9px;text-align:left;vertical-align:top;border-bottom:1px solid #eceef2;font-size:13.5px}
th{background:#e9ecf1;font-weight:600}td.n{text-align:right;font-variant-numeric:tabular-nums;white-space:nowrap}
td.why{color:#46505e;font-size:12.5px;max-width:470px}
.why i{color:#1d2430;font-style:normal;font-weight:600}
.ours{fill:#3b6fd6}.thesis{fill:#e08a2c}.legend span{display:inline-block;width:11px;height:11px;border-radius:2px;margin:0 4px 0 12px;vertical-align:-1px}
svg text{font:12px system-ui,sans-serif;fill:#333}
.note{color:#5b6573;font-size:13px}
)";

// Horizontal bars: label, value(s); two series (ours, thesis) or one.
std::string bar_chart(const std::vector<std::string>& labels, const std::vector<double>& a,
                      const std::vector<double>& b, const char* unit, bool log_scale) {
    const int label_w = 230, bar_w = 560, row = b.empty() ? 22 : 30;
    const int h = static_cast<int>(labels.size()) * row + 10;
    double max = 1;
    for (double v : a) max = std::max(max, v);
    for (double v : b) max = std::max(max, v);
    const auto len = [&](double v) {
        if (v <= 0) return 0.0;
        return log_scale ? bar_w * std::log10(1 + v) / std::log10(1 + max) : bar_w * v / max;
    };
    std::string s =
        fmt::format("<svg class=\"chart\" viewBox=\"0 0 {} {}\" width=\"100%\" role=\"img\">",
                    label_w + bar_w + 110, h);
    for (std::size_t i = 0; i < labels.size(); ++i) {
        const int y = static_cast<int>(i) * row + 4;
        s += fmt::format("<text x=\"{}\" y=\"{}\" text-anchor=\"end\">{}</text>", label_w - 8,
                         y + 13, escape(labels[i]));
        const double la = len(a[i]);
        s += fmt::format(
            "<rect class=\"ours\" x=\"{}\" y=\"{}\" width=\"{:.1f}\" height=\"{}\" rx=\"2\">"
            "<title>{}</title></rect><text x=\"{:.1f}\" y=\"{}\">{}</text>",
            label_w, y, la, b.empty() ? 15 : 11, human(a[i], unit), label_w + la + 5,
            y + (b.empty() ? 12 : 10), human(a[i], unit));
        if (!b.empty()) {
            const double lb = len(b[i]);
            s += fmt::format(
                "<rect class=\"thesis\" x=\"{}\" y=\"{}\" width=\"{:.1f}\" height=\"11\" "
                "rx=\"2\"><title>{}</title></rect><text x=\"{:.1f}\" y=\"{}\">{}</text>",
                label_w, y + 13, lb, human(b[i], unit), label_w + lb + 5, y + 23,
                human(b[i], unit));
        }
    }
    return s + "</svg>";
}

// A line chart of y against the chunk sizes.
std::string line_chart(const json& sweep, const char* field, const char* title) {
    const int w = 360, h = 200, l = 58, r = 12, t = 26, bot = 34;
    double max = 0;
    for (const json& row : sweep) max = std::max(max, row[field].get<double>());
    if (max <= 0) max = 1;
    std::string s = fmt::format(
        "<svg class=\"chart\" viewBox=\"0 0 {} {}\" width=\"{}\"><text x=\"{}\" y=\"16\" "
        "font-weight=\"600\">{}</text>",
        w, h, w, l, escape(title));
    std::string points;
    const std::size_t n = sweep.size();
    for (std::size_t i = 0; i < n; ++i) {
        const double x = l + (w - l - r) * (n > 1 ? double(i) / double(n - 1) : 0.5);
        const double y = t + (h - t - bot) * (1 - sweep[i][field].get<double>() / max);
        points += fmt::format("{:.1f},{:.1f} ", x, y);
        s += fmt::format(
            "<circle cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"3.5\" class=\"ours\"><title>{}</title>"
            "</circle><text x=\"{:.1f}\" y=\"{}\" text-anchor=\"middle\">{}</text>",
            x, y, human(sweep[i][field].get<double>()), x, h - 14,
            sweep[i]["chunk_size"].get<int>());
    }
    s += fmt::format(
        "<polyline points=\"{}\" fill=\"none\" stroke=\"#3b6fd6\" stroke-width=\"2\"/>"
        "<line x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\" stroke=\"#999\"/>"
        "<text x=\"{}\" y=\"{}\" text-anchor=\"end\">{}</text><text x=\"{}\" y=\"{}\" "
        "text-anchor=\"end\">0</text><text x=\"{}\" y=\"{}\" text-anchor=\"middle\" "
        "fill=\"#5b6573\">chunk size (pixels)</text>",
        points, l, h - bot, w - r, h - bot, l - 6, t + 4, human(max), l - 6, h - bot, (l + w) / 2,
        h - 1);
    return s + "</svg>";
}

// Image layers: the compositor's totals and one row a layer (docs/architecture-model.md).
std::string compositor_section(const json& st) {
    const auto n = [&](const char* k) { return st[k].get<double>(); };
    std::string h = fmt::format(
        "<h2>Compositor (image layers)</h2><p>{} layers: {} rendered in this frame, {} re-used "
        "warped. The compositor wrote {} output pixels from {} layer samples, {} of them not "
        "transparent (pixels composited), taking {} bilinear taps that read {} layer texels and "
        "{} depths ({} read, {} written); the layers' images hold {}.</p>",
        st["layers"].get<std::uint64_t>(), st["layers_rendered"].get<std::uint64_t>(),
        st["layers_reused"].get<std::uint64_t>(), human(n("compositor_pixels")),
        human(n("compositor_samples")), human(n("compositor_layer_pixels")),
        human(n("compositor_taps")), human(n("compositor_texels_read")),
        human(n("compositor_depth_reads")),
        human(4 * (n("compositor_texels_read") + n("compositor_depth_reads")), "B"),
        human(4 * n("compositor_pixels"), "B"), human(n("layer_image_bytes"), "B"));
    h += "<table><tr><th>layer</th><th>priority</th><th>this frame</th><th>pixels shaded</th>"
         "<th>samples</th><th>composited</th><th>taps</th><th>texels read</th><th>image</th>"
         "<th>chunk footprint</th></tr>";
    for (const json& l : st["layer_figures"])
        h += fmt::format(
            "<tr><td>{}</td><td class=\"n\">{}{}</td><td>{}</td><td class=\"n\">{}</td>"
            "<td class=\"n\">{}</td><td class=\"n\">{}</td><td class=\"n\">{}</td>"
            "<td class=\"n\">{}</td><td class=\"n\">{}</td><td class=\"n\">{}</td></tr>",
            escape(l["name"].get<std::string>()), l["priority"].get<int>(),
            l["depth"].get<bool>() ? " (depth)" : "",
            l["rendered"].get<bool>() ? "rendered" : "re-used",
            human(l["pixels_shaded"].get<double>()), human(l["samples"].get<double>()),
            human(l["covered"].get<double>()), human(l["taps"].get<double>()),
            human(l["texels_read"].get<double>()), human(l["image_bytes"].get<double>(), "B"),
            human(l["footprint_bytes"].get<double>(), "B"));
    return h + "</table>";
}

}  // namespace

void heat_colour(double t, unsigned char rgb[3]) {
    // Viridis at nine stops, linearly interpolated.
    static const double k[9][3] = {{68, 1, 84},    {71, 44, 122},  {59, 81, 139},
                                   {44, 113, 142}, {33, 144, 141}, {39, 173, 129},
                                   {92, 200, 99},  {170, 220, 50}, {253, 231, 37}};
    t = std::clamp(std::isfinite(t) ? t : 0.0, 0.0, 1.0) * 8;
    const int i = std::min(7, static_cast<int>(t));
    const double f = t - i;
    for (int c = 0; c < 3; ++c)
        rgb[c] = static_cast<unsigned char>(std::lround(k[i][c] + (k[i + 1][c] - k[i][c]) * f));
}

std::string report_html(const json& j, const std::string& dir, const std::vector<ReportMap>& maps) {
    const json& st = j["frame"]["stats"];
    std::string h = "<!DOCTYPE html><html lang=\"en\"><head><meta charset=\"utf-8\">";
    h += fmt::format("<title>tessera report: {}</title><style>{}</style></head><body><main>",
                     escape(j["input"].get<std::string>()), kStyle);
    const json& sc = j["scene"];
    h += fmt::format(
        "<h1>tessera report</h1><p class=\"sub\">{} &middot; {}x{} pixels, {} objects, "
        "{}x{} chunks, {} shading, anti-aliasing {}</p>",
        escape(j["input"].get<std::string>()), sc["width"].get<int>(), sc["height"].get<int>(),
        sc["objects"].get<std::size_t>(), sc["chunk_size"].get<int>(), sc["chunk_size"].get<int>(),
        escape(sc["shading"].get<std::string>()), escape(sc["antialias"].get<std::string>()));
    const json& tw = j["frame"]["texture_working_set"];
    const auto card = [&](const std::string& v, const char* what) {
        h += fmt::format("<div class=\"card\"><b>{}</b><span>{}</span></div>", v, what);
    };
    h += "<div class=\"cards\">";
    card(human(st["triangles_in"].get<double>()), "triangles in");
    card(human(st["triangles_binned"].get<double>()), "primitives binned");
    card(human(st["chunks"].get<double>()), "chunks");
    card(human(st["bin_entries"].get<double>()), "chunk-list entries");
    card(human(st["pixels_rasterized"].get<double>()), "pixels rasterized");
    card(human(st["pixels_shaded"].get<double>()), "pixels shaded (lazy)");
    card(fmt::format("{:.1f} ms", st["frame_ms"].get<double>()), "frame (loaded machine)");
    card(tw["texel_reads"].get<std::uint64_t>()
             ? fmt::format("{:.1f}% / {:.1f}%", 100 * tw["cache_hit_rate"].get<double>(),
                           100 * tw["shared_cache_hit_rate"].get<double>())
             : std::string("&ndash;"),
         "texture cache hits: cold per chunk / kept across chunks");
    h += "</div>";

    const auto map_figure = [&](const ReportMap& m) {
        h += fmt::format(
            "<figure><img alt=\"{}\" src=\"data:image/png;base64,{}\"><figcaption>{}"
            "<div class=\"scale\" style=\"background:{}\"></div><div class=\"scale-labels\">"
            "<span>{}</span><span>{}</span></div></figcaption></figure>",
            escape(m.name), base64_file(dir + "/" + m.file), escape(m.title), css_gradient(),
            human(m.min), human(m.max));
    };
    h += "<h2>Image and maps</h2><p class=\"note\">Each map colours every chunk by one of its "
         "figures, from the lowest chunk (dark) to the highest (yellow).</p><div class=\"maps\">";
    h += fmt::format(
        "<figure><img alt=\"image\" src=\"data:image/png;base64,{}\"><figcaption>the frame"
        "</figcaption></figure>",
        base64_file(dir + "/image.png"));
    for (const ReportMap& m : maps)
        if (m.per == "chunk") map_figure(m);
    h += "</div>";
    if (std::any_of(maps.begin(), maps.end(),
                    [](const ReportMap& m) { return m.per == "pixel"; })) {
        h += "<h2>Per-pixel maps</h2><p class=\"note\">Each map colours every pixel by one of its "
             "figures, from the frame's lowest pixel (dark) to its highest (yellow).</p>"
             "<div class=\"maps\">";
        for (const ReportMap& m : maps)
            if (m.per == "pixel") map_figure(m);
        h += "</div>";
    }

    h += "<h2>Operations per stage: tessera beside the thesis</h2><p class=\"note legend\">"
         "<span style=\"background:#3b6fd6\"></span>tessera, counted (trip counts x the "
         "operations of one iteration)<span style=\"background:#e08a2c\"></span>the thesis's "
         "complexity formula on the same frame's quantities. Log scale.</p>";
    std::vector<std::string> labels;
    std::vector<double> ours, thesis;
    for (const json& r : j["frame"]["operations"]) {
        labels.push_back(r["stage"].get<std::string>());
        ours.push_back(r["ours"]["total"].get<double>());
        thesis.push_back(r["thesis"]["total"].get<double>());
    }
    h += bar_chart(labels, ours, thesis, "", true);
    h += "<table><tr><th>stage</th><th>tessera</th><th>thesis</th><th>ratio</th><th>how each is "
         "counted, and why they differ</th></tr>";
    for (const json& r : j["frame"]["operations"]) {
        const double o = r["ours"]["total"].get<double>(), t = r["thesis"]["total"].get<double>();
        const json& k = r["ours"];
        h += fmt::format(
            "<tr><td>{}</td><td class=\"n\" title=\"{} add, {} mul, {} div, {} sqrt, {} cmp, {} "
            "look-ups, {} transcendental\">{}</td><td class=\"n\">{}</td><td class=\"n\">{}</td>"
            "<td class=\"why\"><i>tessera:</i> {}<br><i>thesis:</i> {}<br><i>why:</i> {}</td>"
            "</tr>",
            escape(r["stage"].get<std::string>()), k["add"].get<double>(), k["mul"].get<double>(),
            k["div"].get<double>(), k["sqrt"].get<double>(), k["cmp"].get<double>(),
            k["lookup"].get<double>(), k["transcendental"].get<double>(), human(o), human(t),
            t > 0 ? fmt::format("{:.2f}", o / t) : "&ndash;",
            escape(r["ours_how"].get<std::string>()), escape(r["thesis_how"].get<std::string>()),
            escape(r["why"].get<std::string>()));
    }
    h += "</table>";

    h += "<h2>Memory traffic per frame</h2>";
    labels.clear();
    ours.clear();
    for (const json& t : j["frame"]["traffic_per_frame"]) {
        labels.push_back(t["stage"].get<std::string>());
        ours.push_back(t["read"].get<double>() + t["written"].get<double>());
    }
    h += bar_chart(labels, ours, {}, "B", false);
    h += "<h2>Memory a unit holds</h2><table><tr><th>unit</th><th>bytes</th><th>how</th></tr>";
    for (const json& m : j["frame"]["memory_per_unit"])
        h += fmt::format("<tr><td>{}</td><td class=\"n\">{}</td><td class=\"why\">{}</td></tr>",
                         escape(m["unit"].get<std::string>()), human(m["bytes"].get<double>(), "B"),
                         escape(m["how"].get<std::string>()));
    h += "</table>";
    if (st["layers"].get<std::uint64_t>() > 0) h += compositor_section(st);
    h += fmt::format(
        "<h2>Texture working set</h2><p>Over {} textured chunks: {} texel reads, {} distinct "
        "texels ({:.1f} reads each), {:.0f} distinct 64-byte lines a chunk on average. Of a "
        "chunk's lines, {:.1f}% were also read by the chunk to its left and {:.1f}% by the one "
        "above (the thesis's claim that textures within a chunk, and between neighbours, are "
        "similar). The modelled cache ({} bytes, {}-byte lines, {} ways, LRU) hits {:.1f}% of "
        "the reads when it is cold at each chunk, {:.1f}% when it is kept from chunk to chunk "
        "in chunk order.</p>",
        tw["textured_chunks"].get<std::uint64_t>(), human(tw["texel_reads"].get<double>()),
        human(tw["distinct_texels"].get<double>()), tw["reuse_within_chunk"].get<double>(),
        tw["mean_lines_per_textured_chunk"].get<double>(),
        100 * tw["lines_shared_with_left_neighbour"].get<double>(),
        100 * tw["lines_shared_with_upper_neighbour"].get<double>(), sc["cache"]["size"].get<int>(),
        sc["cache"]["line"].get<int>(), sc["cache"]["ways"].get<int>(),
        100 * tw["cache_hit_rate"].get<double>(), 100 * tw["shared_cache_hit_rate"].get<double>());

    if (j.contains("sweep")) {
        const json& sw = j["sweep"];
        h += "<h2>Chunk size sweep</h2><p class=\"note\">The same scene at each chunk size: "
             "smaller chunks hold less memory but list a primitive in more chunks.</p><div>";
        h += line_chart(sw, "bin_entries", "chunk-list entries");
        h += line_chart(sw, "box_pixels", "pixels tested (depth check)");
        h += line_chart(sw, "operations", "operations (tessera)");
        h += line_chart(sw, "traffic_bytes", "traffic, bytes");
        h += line_chart(sw, "frame_ms", "frame time, ms (loaded machine)");
        h += "</div><table><tr><th>chunk size</th><th>chunks</th><th>entries</th><th>entries / "
             "primitive</th><th>depth chunk</th><th>fragment pool</th><th>operations</th>"
             "<th>traffic</th><th>frame ms</th></tr>";
        for (const json& r : sw)
            h += fmt::format(
                "<tr><td>{}</td><td class=\"n\">{}</td><td class=\"n\">{}</td><td "
                "class=\"n\">{:.2f}</td><td class=\"n\">{}</td><td class=\"n\">{}</td><td "
                "class=\"n\">{}</td><td class=\"n\">{}</td><td class=\"n\">{:.1f}</td></tr>",
                r["chunk_size"].get<int>(), r["chunks"].get<std::uint64_t>(),
                human(r["bin_entries"].get<double>()), r["entries_per_primitive"].get<double>(),
                human(r["memory_per_unit"]["depth chunk"].get<double>(), "B"),
                human(r["memory_per_unit"]["fragment pool"].get<double>(), "B"),
                human(r["operations"].get<double>()), human(r["traffic_bytes"].get<double>(), "B"),
                r["frame_ms"].get<double>());
        h += "</table>";
    }
    h += "<p class=\"note\">Written by <code>tessera report</code>; every figure is in report.json "
         "beside this page; docs/architecture-model.md says how each is counted.</p>";
    return h + "</main></body></html>\n";
}

}  // namespace tessera::cli

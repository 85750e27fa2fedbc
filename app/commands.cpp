// tessera render and tessera bench.
#include "commands.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <functional>
#include <vector>

#include "frames.h"
#include "tessera/output_files.h"
#include "tessera/simd.h"
#include "tessera/tessera.h"
#include "tessera/vectors.h"

namespace tessera::cli {
namespace {

namespace fs = std::filesystem;

// "--max-memory 4G": bytes, or a number with K, M, G or T (powers of 1024, "GiB" and "GB" alike).
std::uint64_t parse_size(const std::string& text) {
    const auto bad = [&] {
        return Error(
            fmt::format("--max-memory: {} is not a size (bytes, or a number with K, M, "
                        "G or T)",
                        text.empty() ? "''" : "'" + text + "'"));
    };
    std::size_t used = 0;
    double value = 0;
    try {
        value = std::stod(text, &used);
    } catch (const std::exception&) {
        throw bad();
    }
    std::string unit = text.substr(used);
    for (char& c : unit) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    if (unit.size() > 1 && unit.back() == 'B') unit.pop_back();
    if (unit.size() > 1 && unit.back() == 'I') unit.pop_back();
    double scale = 1;
    if (unit == "K")
        scale = 0x1p10;
    else if (unit == "M")
        scale = 0x1p20;
    else if (unit == "G")
        scale = 0x1p30;
    else if (unit == "T")
        scale = 0x1p40;
    else if (!unit.empty() && unit != "B")
        throw bad();
    const double bytes = value * scale;
    if (!(bytes >= 1 && bytes < 0x1p63)) throw bad();
    return static_cast<std::uint64_t>(bytes);
}

std::uint64_t max_memory(const Overrides& o) {
    return o.max_memory ? parse_size(*o.max_memory) : 0;
}

// --layer-reuse: "off", or the threshold in pixels, a number 0 or more.
void apply_layer_reuse(const Overrides& o, Scene& s) {
    if (o.layer_reuse) {
        const std::string& t = *o.layer_reuse;
        if (t == "off") {
            s.layer_reuse.enabled = false;
        } else {
            std::size_t used = 0;
            float px = -1.0f;
            try {
                px = std::stof(t, &used);
            } catch (const std::exception&) {
            }
            if (used != t.size() || !(px >= 0.0f) || !std::isfinite(px))
                throw Error(fmt::format(
                    "--layer-reuse: '{}' is not a threshold (pixels, 0 or more, or off)", t));
            s.layer_reuse.enabled = true;
            s.layer_reuse.threshold = px;
        }
    }
    if (o.layer_budget) s.layer_reuse.budget = *o.layer_budget;
    if (o.layer_margin) s.layer_reuse.margin = *o.layer_margin;
}

void apply(const Overrides& o, Scene& s) {
    apply_layer_reuse(o, s);
    if (o.chunk_size) s.options.chunk_size = *o.chunk_size;
    if (o.threads) s.options.threads = *o.threads;
    if (o.count) s.options.counters = true;
    if (o.cache_size) s.options.cache_size = *o.cache_size;
    if (o.cache_line) s.options.cache_line = *o.cache_line;
    if (o.cache_ways) s.options.cache_ways = *o.cache_ways;
    if (o.clip) s.options.clip = *o.clip;
    if (o.shading) {
        // The flag is for the whole scene: it replaces the materials' own choices too.
        s.options.shading = *o.shading;
        for (Material& m : s.materials) m.shading.reset();
    }
    if (o.depth_func) s.options.depth_func = *o.depth_func;
    if (o.cull) s.options.cull = *o.cull;
    if (o.profile) s.options.profile = *o.profile;
    if (o.arithmetic) s.options.arithmetic = *o.arithmetic;
    if (o.interpolation) s.options.interpolation = *o.interpolation;
    if (o.antialias) s.options.antialias = *o.antialias;
    if (o.organisation) s.options.organisation = *o.organisation;
    for (Material& m : s.materials) {
        if (o.filter) m.sampler.filter = *o.filter;
        if (o.lod) m.sampler.lod = *o.lod;
    }
}

// "gallery:NAME": one scene of the built-in gallery, at --width x --height (default 640x480).
Scene gallery_scene(const std::string& input, const Overrides& o) {
    const std::string name = input.substr(input.find(':') + 1);
    std::string names;
    for (GalleryScene& g : gallery(o.width.value_or(640), o.height.value_or(480))) {
        if (g.name == name) return std::move(g.scene);
        names += (names.empty() ? "" : ", ") + g.name;
    }
    throw Error(
        fmt::format("{}: no gallery scene of that name (expected one of: {})", input, names));
}

// --simd: restricts the kernels to one target, for benchmarks and comparisons.
void choose_simd(const Overrides& o) {
    if (!o.simd || use_simd_target(*o.simd)) return;
    std::string names;
    for (const std::string& t : simd_targets()) names += (names.empty() ? "" : ", ") + t;
    throw Error(
        fmt::format("--simd {}: not a SIMD target of this build and machine (expected one of: {})",
                    *o.simd, names));
}

Scene load_input(const std::string& input, const Overrides& o,
                 const std::function<void(int, int)>& on_viewport = {}) {
    choose_simd(o);
    Scene s;
    if (input.rfind("gallery:", 0) == 0) {
        s = gallery_scene(input, o);
    } else if (is_model_file(input)) {
        ModelSceneOptions mo;
        mo.width = o.width.value_or(800);
        mo.height = o.height.value_or(600);
        mo.max_memory = max_memory(o);
        mo.view = o.view.value_or(ModelView::ThreeQuarter);
        mo.up = o.up.value_or(UpAxis::Y);
        mo.camera = o.camera;
        s = load_model_scene(input, mo);
    } else {
        if (o.view || o.up || o.camera)
            throw Error(
                fmt::format("{}: --view, --up and --camera apply to model files "
                            "(.obj, .gltf, .glb), not scene files",
                            input));
        LoadOptions lo;
        lo.width = o.width;
        lo.height = o.height;
        lo.max_memory = max_memory(o);
        lo.on_viewport = on_viewport;
        s = load_scene(input, lo);
    }
    apply(o, s);
    validate(s, input);
    return s;
}

void print_stats(const Stats& st, StatsFormat f) {
    if (f == StatsFormat::Text) fmt::print("{}", format_stats_text(st));
    if (f == StatsFormat::Json) fmt::print("{}\n", format_stats_json(st));
}

int render_gallery(const RenderArgs& a, const OutputList& outputs) {
    const fs::path dir = a.output ? fs::path(*a.output) : fs::path(".");
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) throw Error(fmt::format("{}: cannot create folder: {}", dir.string(), ec.message()));
    Renderer renderer;
    FrameBuffer fb;
    for (GalleryScene& g :
         gallery(a.overrides.width.value_or(640), a.overrides.height.value_or(480))) {
        apply(a.overrides, g.scene);
        const Stats& st = renderer.render(g.scene, fb, outputs.extra);
        const std::string path = (dir / (g.name + ".png")).string();
        for (const std::string& p : write_outputs(fb, g.scene, outputs, path))
            if (a.stats != StatsFormat::Json) fmt::print("wrote {} ({})\n", p, g.title);
        print_stats(st, a.stats);
    }
    return 0;
}

}  // namespace

int reported(const std::string& input, const std::function<void()>& command) {
    try {
        command();
        return 0;
    } catch (const Error& e) {
        fmt::print(stderr, "tessera: error: {}\n", e.what());
        return 2;
    } catch (const std::bad_alloc&) {
        fmt::print(stderr, "tessera: error: {}: out of memory\n", input);
        return 2;
    }
}

void finish_stdout() {
    if (std::fflush(stdout) != 0 || std::ferror(stdout))
        throw Error(fmt::format("standard output: cannot write: {}", std::strerror(errno)));
}

Scene load_render_input(const std::string& input, const Overrides& o) {
    return load_input(input, o);
}

int render(const RenderArgs& a) {
    return reported(a.input.empty() ? "gallery" : a.input, [&] {
        max_memory(a.overrides);  // a bad size is an error for the gallery too
        if (a.output && a.output->empty())
            throw Error("-o: the output path is empty (leave -o out for out.png)");
        const OutputList outputs = parse_outputs(a.outputs);
        remove_partial_output_on_signals();
        if (a.input.empty()) {
            render_gallery(a, outputs);
            finish_stdout();
            return;
        }
        if (a.frames || a.shard || a.turntable) {
            render_frames(a, outputs);
            finish_stdout();
            return;
        }
        // The renderer first: its workers start, and the frame's memory is made ready, while
        // the scene loads.
        Renderer renderer;
        Scene scene =
            load_input(a.input, a.overrides, [&](int w, int h) { renderer.prepare(w, h); });
        FrameBuffer fb;
        const Stats& st = renderer.render(scene, fb, outputs.extra);
        const std::string out = a.output.value_or("out.png");
        for (const std::string& path : write_outputs(fb, scene, outputs, out))
            if (a.stats != StatsFormat::Json) fmt::print("wrote {}\n", path);
        print_stats(st, a.stats);
        finish_stdout();
    });
}

int vectors(const VectorsArgs& a) {
    if (!a.check.empty()) {
        VectorCheck c;
        const int status = reported(a.check, [&] { c = check_vectors(a.check); });
        if (status != 0) return status;
        if (!c.mismatch.empty()) {
            fmt::print(stderr, "tessera: vectors: mismatch: {}\n", c.mismatch);
            return 1;
        }
        fmt::print("{}: {} vector lines, every output matches\n", a.check, c.lines);
        return 0;
    }
    return reported(a.input, [&] {
        if (a.input.empty() || a.output.empty())
            throw Error("vectors: give a scene and -o DIR, or --check DIR");
        std::vector<std::array<int, 2>> chunks;
        for (const std::string& c : a.chunks) {
            int x = 0, y = 0;
            char comma = 0, rest = 0;
            if (std::sscanf(c.c_str(), "%d%c%d%c", &x, &comma, &y, &rest) != 3 || comma != ',')
                throw Error(fmt::format("--chunk {}: expected a chunk's column and row, X,Y", c));
            chunks.push_back({x, y});
        }
        Scene scene = load_input(a.input, a.overrides);
        const int n = write_vectors(scene, a.output, chunks);
        fmt::print("wrote {} chunk folders of vectors into {}\n", n, a.output);
        finish_stdout();
    });
}

int bench(const BenchArgs& a) {
    return reported(a.input, [&] {
        if (a.frames < 1 || a.warmup < 0)
            throw Error("bench: --frames must be >= 1 and --warmup >= 0");
        Scene scene = load_input(a.input, a.overrides);
        Renderer renderer;
        FrameBuffer fb;
        for (int i = 0; i < a.warmup; ++i) renderer.render(scene, fb);
        std::vector<Stats> runs;
        for (int i = 0; i < a.frames; ++i) runs.push_back(renderer.render(scene, fb));
        std::sort(runs.begin(), runs.end(),
                  [](const Stats& x, const Stats& y) { return x.frame_ms < y.frame_ms; });
        const Stats& median = runs[runs.size() / 2];
        if (a.json) {
            fmt::print("{}\n", format_stats_json(median));
        } else {
            fmt::print("{}: {}x{}, {} triangles, {} frames after {} warm-up, {} threads, SIMD {}\n",
                       a.input, scene.width, scene.height, median.triangles_in, a.frames, a.warmup,
                       median.threads, simd_target());
            fmt::print(
                "median frame {:.3f} ms (min {:.3f}, max {:.3f}); the median frame's split:\n",
                median.frame_ms, runs.front().frame_ms, runs.back().frame_ms);
            fmt::print("{}", format_stats_text(median));
        }
        finish_stdout();
    });
}

}  // namespace tessera::cli

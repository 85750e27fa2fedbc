// tessera_reference: draws a tessera scene with Mesa's llvmpipe (OSMesa) through the
// fixed-function GL state of reference.cpp. Writes the image, compares it with tessera's, or
// times it (bench/compare_llvmpipe.sh). Scenes are files, or gallery:NAME for the built-in gallery.
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <optional>
#include <string>

#include "reference.h"
#include "tessera/tessera.h"

namespace {

using namespace tessera;

Scene load(const std::string& input, std::optional<int> width, std::optional<int> height) {
    const std::string prefix = "gallery:";
    if (input.rfind(prefix, 0) == 0) {
        const std::string name = input.substr(prefix.size());
        std::string names;
        for (GalleryScene& g : gallery(width.value_or(640), height.value_or(480))) {
            if (g.name == name) return std::move(g.scene);
            names += (names.empty() ? "" : ", ") + g.name;
        }
        throw Error(
            fmt::format("{}: no gallery scene of that name (expected one of: {})", input, names));
    }
    LoadOptions lo;
    lo.width = width;
    lo.height = height;
    return load_scene(input, lo);
}

// The scene with every triangle coloured by its index in the frame (24 bits in R, G, B), unlit:
// the two renderers' images then say which triangle owns each pixel.
Scene id_scene(const Scene& in) {
    Scene s = reference::unlit_triangles(in, [](std::uint32_t id) {
        return glm::vec4(float(id & 255) / 255.0f, float((id >> 8) & 255) / 255.0f,
                         float((id >> 16) & 255) / 255.0f, 1.0f);
    });
    s.background = glm::vec3(1.0f);  // 0xffffff: no triangle
    // An ID must not be averaged: the triangle at the centre.
    s.options.antialias = Antialias::None;
    return s;
}

std::string triangle_name(const Scene& s, const FrameBuffer& ids, std::size_t pixel) {
    const std::uint32_t id =
        ids.rgba[pixel * 4] | ids.rgba[pixel * 4 + 1] << 8 | ids.rgba[pixel * 4 + 2] << 16;
    if (id == 0xffffffu) return "background";
    std::uint32_t first = 0;
    for (std::size_t i = 0; i < s.objects.size(); ++i) {
        const Object& o = s.objects[i];
        const auto n = static_cast<std::uint32_t>(o.mesh->triangles.size());
        if (id < first + n)
            return fmt::format("objects[{}] ({}) triangle {}", i, o.name, id - first);
        first += n;
    }
    return fmt::format("id {}?", id);
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{
        "tessera_reference: a tessera scene drawn by Mesa's llvmpipe (OSMesa), "
        "for comparison with tessera"};
    std::string input, output, tessera_output, diff_output;
    std::optional<int> width, height;
    std::optional<std::string> profile, antialias;
    int bench_frames = 0, warmup = 2, threads = 0, tolerance = 2, msaa = 0;
    std::string transparency = "layers";
    // The benchmark's default is the source llvmpipe draws fastest from (docs/benchmarks.md);
    // images are the same from each.
    std::optional<std::string> vertices;
    bool compare = false;
    int explain = 0;
    app.add_option("input", input, "scene file (.json) or gallery:NAME")->required();
    app.add_option("-o,--output", output, "PNG of llvmpipe's image");
    app.add_option("--width", width, "viewport width")->check(CLI::Range(1, tessera::kMaxViewport));
    app.add_option("--height", height, "viewport height")
        ->check(CLI::Range(1, tessera::kMaxViewport));
    app.add_option("--profile", profile, "override the scene's profile: thesis | gl")
        ->check(CLI::IsMember({"thesis", "gl"}));
    app.add_option("--antialias", antialias,
                   "override the scene's anti-aliasing: none | abuffer8 | abuffer16 (llvmpipe "
                   "then draws 4x4 supersampled at tessera's sample positions, or --msaa)")
        ->check(CLI::IsMember({"none", "abuffer8", "abuffer16"}));
    app.add_option("--transparency", transparency,
                   "layers: each transparent triangle drawn alone and composited by depth (exact, "
                   "the default); submission: blended by GL in the order given (the benchmark)")
        ->check(CLI::IsMember({"layers", "submission"}));
    app.add_option("--vertices", vertices,
                   "where llvmpipe reads vertices from: client (arrays in memory, every frame), "
                   "vbo (buffer objects made once), list (display lists made once); default "
                   "client, and vbo with --bench; with --bench, all: the three frame by frame in "
                   "turn")
        ->check(CLI::IsMember({"client", "vbo", "list", "all"}));
    app.add_option("--msaa", msaa,
                   "llvmpipe's own multisampling with N samples (instead of supersampling "
                   "tessera's sample positions when the scene is anti-aliased)")
        ->check(CLI::Range(0, 16));
    app.add_flag("--compare", compare,
                 "render with tessera too and print PSNR and pixels over tolerance");
    app.add_option("--tolerance", tolerance,
                   "per-channel difference allowed by --compare (default 2)");
    app.add_option("--tessera-output", tessera_output, "with --compare: PNG of tessera's image");
    app.add_option("--diff", diff_output, "with --compare: PNG of the difference");
    app.add_option("--explain", explain,
                   "with --compare: for the first N pixels over tolerance, the triangle each "
                   "renderer drew there");
    app.add_option("--threads", threads, "tessera's threads with --compare (0 = all)");
    app.add_option("--bench", bench_frames, "time N frames of llvmpipe and print the median")
        ->check(CLI::Range(1, 100000));
    app.add_option("--warmup", warmup, "untimed frames before --bench (default 2)")
        ->check(CLI::Range(0, 1000));
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        const int code = app.exit(e);
        return code == 0 ? 0 : 2;
    }

    try {
        Scene scene = load(input, width, height);
        if (profile) scene.options.profile = *parse_profile(*profile);
        if (antialias) scene.options.antialias = *parse_antialias(*antialias);
        scene.options.threads = threads;
        reference::ReferenceRenderer gl;
        reference::ReferenceOptions ro;
        ro.transparency = transparency == "submission" ? reference::Transparency::Submission
                                                       : reference::Transparency::Layers;
        ro.msaa = msaa;
        const std::string from = vertices.value_or(bench_frames > 0 ? "vbo" : "client");
        const auto source = [](const std::string& name) {
            return name == "vbo"    ? reference::VertexSource::BufferObjects
                   : name == "list" ? reference::VertexSource::DisplayLists
                                    : reference::VertexSource::ClientArrays;
        };
        // "all": the three sources frame by frame in turn, in one process (bench_sources).
        const std::vector<std::string> names =
            from == "all" ? std::vector<std::string>{"client", "vbo", "list"}
                          : std::vector<std::string>{from};
        if (from == "all" && bench_frames == 0)
            throw Error("--vertices all: only with --bench (an image comes from one source)");
        ro.vertices = source(names.front());
        if (bench_frames > 0) {
            std::vector<reference::VertexSource> sources;
            for (const std::string& n : names) sources.push_back(source(n));
            std::vector<std::vector<double>> ms =
                gl.bench_sources(scene, bench_frames, warmup, ro, sources);
            std::size_t triangles = 0;
            for (const Object& o : scene.objects) triangles += o.mesh->triangles.size();
            fmt::print(
                "{}: {}x{}, {} triangles, {} frames after {} warm-up, vertices from {}, {}\n",
                input, scene.width, scene.height, triangles, bench_frames, warmup,
                fmt::join(names, " / "), gl.renderer_name());
            for (std::size_t i = 0; i < ms.size(); ++i) {
                std::sort(ms[i].begin(), ms[i].end());
                fmt::print("median frame {:.3f} ms (min {:.3f}, max {:.3f}){}\n",
                           ms[i][ms[i].size() / 2], ms[i].front(), ms[i].back(),
                           names.size() > 1 ? " from " + names[i] : "");
            }
            return 0;
        }
        FrameBuffer ref;
        gl.render(scene, ref, ro);
        if (!output.empty()) write_png(ref, output);
        if (compare) {
            Renderer renderer;
            FrameBuffer ours;
            renderer.render(scene, ours);
            const reference::Comparison c = reference::compare(ours, ref, tolerance);
            fmt::print(
                "{}: {}x{} profile {}: PSNR {:.2f} dB, {} of {} pixels ({:.4f}%) differ by "
                "more than {}/255, largest difference {}\n",
                input, scene.width, scene.height, to_string(scene.options.profile), c.psnr, c.over,
                c.pixels, 100.0 * c.over_fraction(), tolerance, c.max_difference);
            if (!tessera_output.empty()) write_png(ours, tessera_output);
            if (!diff_output.empty())
                write_png(reference::difference_image(ours, ref, tolerance), diff_output);
            if (explain > 0 && c.over > 0) {
                const Scene ids = id_scene(scene);
                FrameBuffer ours_ids, ref_ids;
                renderer.render(ids, ours_ids);
                gl.render(ids, ref_ids, ro);
                int shown = 0;
                for (std::size_t i = 0; i < c.pixels && shown < explain; ++i) {
                    int worst = 0;
                    for (int k = 0; k < 3; ++k)
                        worst = std::max(
                            worst, std::abs(int(ours.rgba[i * 4 + k]) - int(ref.rgba[i * 4 + k])));
                    if (worst <= tolerance) continue;
                    ++shown;
                    fmt::print(
                        "  pixel ({}, {}): tessera ({}, {}, {}) {}; llvmpipe ({}, {}, {}) {}\n",
                        i % scene.width, i / scene.width, ours.rgba[i * 4], ours.rgba[i * 4 + 1],
                        ours.rgba[i * 4 + 2], triangle_name(scene, ours_ids, i), ref.rgba[i * 4],
                        ref.rgba[i * 4 + 1], ref.rgba[i * 4 + 2], triangle_name(scene, ref_ids, i));
                }
            }
        }
        return 0;
    } catch (const Error& e) {
        fmt::print(stderr, "tessera_reference: error: {}\n", e.what());
        return 2;
    }
}

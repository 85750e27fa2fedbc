// tessera's command line: argument parsing only; the commands live in commands.cpp and use
// nothing but the library's public API. Every error, CLI11's included, is one line on stderr
// starting "tessera: error:", with exit status 2.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <string>
#include <vector>

#include "batch.h"
#include "commands.h"
#include "compare.h"
#include "report.h"

namespace {

using namespace tessera;

// An enum-valued flag: the names as the scene format spells them, shown in --help as
// "clip | scissor", and an unknown name refused in one line listing them.
template <typename E>
void add_enum(CLI::App& cmd, const std::string& flag, std::optional<E>& field,
              std::initializer_list<E> values, const std::string& what) {
    std::vector<std::string> names;
    for (E v : values) names.emplace_back(to_string(v));
    std::string shown;
    for (const std::string& n : names) shown += (shown.empty() ? "" : " | ") + n;
    std::vector<E> all(values);
    cmd.add_option_function<std::string>(
           flag,
           [&field, all](const std::string& s) {
               for (E v : all)
                   if (to_string(v) == s) field = v;
           },
           what.empty() ? shown : shown + " (" + what + ")")
        ->type_name("")
        ->check(CLI::Validator(
            [names, shown](std::string& s) -> std::string {
                for (const std::string& n : names)
                    if (n == s) return "";
                return "unknown value '" + s + "' (expected " + shown + ")";
            },
            ""));
}

void add_overrides(CLI::App& cmd, cli::Overrides& o) {
    cmd.add_option("--width", o.width, "viewport width in pixels")
        ->check(CLI::Range(1, tessera::kMaxViewport));
    cmd.add_option("--height", o.height, "viewport height in pixels")
        ->check(CLI::Range(1, tessera::kMaxViewport));
    cmd.add_option("--chunk-size", o.chunk_size, "chunk side in pixels: 8 | 16 | 32 | 64 | 128")
        ->check(CLI::IsMember({8, 16, 32, 64, 128}));
    cmd.add_option("--threads", o.threads, "worker threads (0 = every core)")
        ->check(CLI::Range(0, 1024));
    cmd.add_flag("--count", o.count,
                 "count each stage's operations (the instrumented model); --stats then prints "
                 "them beside the thesis's formulas");
    cmd.add_option("--cache-size", o.cache_size, "the model's texture cache: bytes (power of two)")
        ->check(CLI::Range(64, 1 << 26));
    cmd.add_option("--cache-line", o.cache_line, "the model's texture cache: bytes a line")
        ->check(CLI::Range(4, 4096));
    cmd.add_option("--cache-ways", o.cache_ways, "the model's texture cache: ways")
        ->check(CLI::Range(1, 64));
    cmd.add_option("--max-memory", o.max_memory,
                   "memory the scene may need, checked before allocating: bytes or with K, M, G "
                   "(default: half the physical memory)");
    add_enum(cmd, "--clip", o.clip, {ClipMode::Clip, ClipMode::Scissor}, "");
    add_enum(cmd, "--shading", o.shading,
             {Shading::Flat, Shading::Gouraud, Shading::Phong, Shading::FastPhong},
             "for every material, overriding theirs");
    add_enum(cmd, "--depth-func", o.depth_func,
             {DepthFunc::Never, DepthFunc::Less, DepthFunc::Equal, DepthFunc::LessEqual,
              DepthFunc::Greater, DepthFunc::NotEqual, DepthFunc::GreaterEqual, DepthFunc::Always},
             "");
    add_enum(cmd, "--cull", o.cull, {CullMode::None, CullMode::Back, CullMode::Front}, "");
    add_enum(cmd, "--antialias", o.antialias,
             {Antialias::None, Antialias::ABuffer8, Antialias::ABuffer16}, "");
    add_enum(
        cmd, "--organisation", o.organisation,
        {Organisation::Tessera, Organisation::Heresy, Organisation::Talisman, Organisation::Tayra},
        "the raster organisation (docs/three-machines.md)");
    add_enum(cmd, "--interpolation", o.interpolation,
             {Interpolation::Perspective, Interpolation::Affine}, "");
    add_enum(cmd, "--filter", o.filter,
             {TextureFilter::Nearest, TextureFilter::Bilinear, TextureFilter::Trilinear,
              TextureFilter::Anisotropic},
             "every texture's filter");
    add_enum(cmd, "--lod", o.lod, {LodRule::Pixel, LodRule::Primitive},
             "every texture's level-of-detail rule");
    add_enum(cmd, "--profile", o.profile, {Profile::Thesis, Profile::GL},
             "OpenGL's lighting and fill rule");
    add_enum(cmd, "--arithmetic", o.arithmetic, {Arithmetic::Float, Arithmetic::Fixed},
             "the raster half's: fixed = the golden model, docs/fixed-point.md");
    add_enum(cmd, "--view", o.view,
             {ModelView::ThreeQuarter, ModelView::Front, ModelView::Back, ModelView::Left,
              ModelView::Right, ModelView::Top, ModelView::Bottom, ModelView::Iso},
             "how a bare model is framed; default three-quarter");
    cmd.add_option_function<std::string>(
           "--up", [&o](const std::string& s) { o.up = s == "z" ? UpAxis::Z : UpAxis::Y; },
           "a bare model's up axis: y (default, glTF's) | z (CAD files)")
        ->type_name("")
        ->check(CLI::IsMember({"y", "z"}));
    cmd.add_option("--camera", o.camera,
                   "a camera of the model file (glTF), by index or name, instead of the framing");
    cmd.add_option("--layer-reuse", o.layer_reuse,
                   "image layers: re-use a layer warped while its warp error is within PIXELS "
                   "(docs/layers.md) | off");
    cmd.add_option("--layer-budget", o.layer_budget,
                   "image layers: at most K layers rendered again a frame (0 = no limit)")
        ->check(CLI::Range(0, 1 << 20));
    cmd.add_option("--layer-margin", o.layer_margin,
                   "image layers: pixels rendered beyond each edge, for re-used warps to bring in")
        ->check(CLI::Range(0, 4096));
    cmd.add_option("--simd", o.simd,
                   "SIMD target of the vector kernels (default: the best this machine runs)");
}

// CLI11's messages may span lines ("...\nRun with --help for more information."): one line.
std::string one_line(const std::string& s) {
    std::string out;
    for (const char c : s) out += c == '\n' || c == '\r' ? ' ' : c;
    while (!out.empty() && out.back() == ' ') out.pop_back();
    return out;
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"tessera: a chunked 3D raster pipeline (Brown 1999), scene files in, PNGs out"};
    app.require_subcommand(1);
    app.set_version_flag("--version", "tessera 0.1.0");

    cli::RenderArgs r;
    std::string stats;
    CLI::App* render = app.add_subcommand(
        "render",
        "render a scene (.json), a model (.obj, .gltf, .glb) or, with no input, the built-in "
        "gallery");
    render->add_option(
        "input", r.input,
        "scene file (.json), model (.obj, .gltf, .glb) or gallery:NAME; none = the whole gallery");
    render->add_option("-o,--output", r.output,
                       "PNG to write (default out.png); for the gallery, the folder (default .)");
    render->add_option("--stats", stats, "print per-stage figures: text (default) | json")
        ->expected(0, 1)
        ->default_str("text")
        ->check(CLI::IsMember({"", "text", "json"}));
    render->add_option("--outputs", r.outputs,
                       "comma-separated: rgb | depth | object_id | primitive_id | normal | "
                       "coverage (default rgb; written beside -o as NAME.depth.npy ..., "
                       "docs/outputs.md)");
    render->add_option("--frames", r.frames,
                       "A:B: render the scene file's animation frames A to B; -o is a pattern "
                       "such as out/frame_{:04d}.png");
    render->add_option("--shard", r.shard,
                       "I/N: of those frames only every N-th, from the I-th (0-based)");
    render->add_option("--turntable", r.turntable,
                       "N: a model file turned once round its up axis in N frames, camera and "
                       "lights fixed (all N frames, or those --frames picks; -o a pattern)");
    add_overrides(*render, r.overrides);

    cli::BenchArgs b;
    CLI::App* bench =
        app.add_subcommand("bench", "render a scene repeatedly and print the median frame time");
    bench
        ->add_option("input", b.input,
                     "scene file (.json), model (.obj, .gltf, .glb) or gallery:NAME")
        ->required();
    bench->add_option("--frames", b.frames, "frames to time (default 10)")
        ->check(CLI::Range(1, 100000));
    bench->add_option("--warmup", b.warmup, "frames rendered first and not timed (default 2)")
        ->check(CLI::Range(0, 1000));
    bench->add_flag("--json", b.json, "print the median frame's stats as JSON");
    add_overrides(*bench, b.overrides);

    cli::BatchArgs batch_args;
    CLI::App* batch = app.add_subcommand(
        "batch",
        "render the jobs of a batch manifest (JSON Lines: scene, output, seed, randomization; "
        "docs/batch.md), skipping jobs already written");
    batch->add_option("manifest", batch_args.manifest, "the manifest (.jsonl)")->required();
    batch->add_option("--shard", batch_args.shard,
                      "I/N: of the jobs only every N-th, from the I-th (0-based)");
    batch->add_option("--threads", batch_args.threads, "worker threads (0 = every core)")
        ->check(CLI::Range(0, 1024));

    cli::ReportArgs rep;
    CLI::App* report = app.add_subcommand(
        "report",
        "render a scene with the instrumented model's counters and write report.json and a "
        "self-contained index.html (docs/architecture-model.md)");
    report
        ->add_option("input", rep.input,
                     "scene file (.json), model, gallery:NAME, or gallery: every gallery scene, "
                     "each into a folder of its name")
        ->required();
    report->add_option("-o,--output", rep.output, "folder to write the report into")->required();
    report->add_flag("!--no-sweep", rep.sweep, "leave out the chunk-size sweep (8..128)");
    add_overrides(*report, rep.overrides);

    cli::VectorsArgs vec;
    CLI::App* vectors = app.add_subcommand(
        "vectors",
        "write the golden model's per-stage test vectors of a scene (fixed arithmetic; "
        "docs/fixed-point.md), or check a folder of them by replaying every line");
    vectors->add_option("input", vec.input, "scene file (.json), model or gallery:NAME");
    vectors->add_option("-o,--output", vec.output, "folder to write the vectors into");
    vectors->add_option("--chunk", vec.chunks,
                        "X,Y: only this chunk (grid column, row); repeatable (default: every "
                        "chunk with a primitive)");
    vectors->add_option("--check", vec.check,
                        "replay the vectors in this folder; exit 1 naming the first mismatch");
    add_overrides(*vectors, vec.overrides);
    cli::CompareArgs cmp;
    CLI::App* compare = app.add_subcommand(
        "compare",
        "render a scene with each raster organisation (tessera, heresy, talisman, tayra) and "
        "write compare.json and index.html: memory, traffic, work, speed-up "
        "(docs/three-machines.md)");
    compare
        ->add_option("input", cmp.input,
                     "scene file (.json), model, gallery:NAME, or gallery: every gallery scene, "
                     "each into a folder of its name")
        ->required();
    compare->add_option("-o,--output", cmp.output, "folder to write the comparison into")
        ->required();
    add_overrides(*compare, cmp.overrides);

    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForVersion& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        std::fprintf(stderr, "tessera: error: %s (see tessera --help)\n",
                     one_line(e.what()).c_str());
        return 2;
    }
    if (*render) {
        if (render->count("--stats"))
            r.stats = stats == "json" ? cli::StatsFormat::Json : cli::StatsFormat::Text;
        return cli::render(r);
    }
    if (*batch) return cli::batch(batch_args);

    if (*report) return cli::report(rep);
    if (*vectors) return cli::vectors(vec);
    if (*compare) return cli::compare(cmp);
    return cli::bench(b);
}

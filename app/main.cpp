// tessera's command line: argument parsing only; the commands live in commands.cpp and use
// nothing but the library's public API.
#include <map>

#include <CLI/CLI.hpp>

#include "commands.h"

namespace {

using namespace tessera;

template <typename E>
std::map<std::string, E> names(std::initializer_list<E> values) {
    std::map<std::string, E> m;
    for (E v : values) m.emplace(std::string(to_string(v)), v);
    return m;
}

void add_overrides(CLI::App& cmd, cli::Overrides& o) {
    cmd.add_option("--width", o.width, "viewport width in pixels")->check(CLI::Range(1, 8192));
    cmd.add_option("--height", o.height, "viewport height in pixels")->check(CLI::Range(1, 8192));
    cmd.add_option("--chunk-size", o.chunk_size, "chunk side in pixels")
        ->check(CLI::IsMember({8, 16, 32, 64, 128}));
    cmd.add_option("--threads", o.threads, "worker threads (0 = every core)")->check(CLI::Range(0, 1024));
    cmd.add_option("--clip", o.clip, "clip | scissor")
        ->transform(CLI::CheckedTransformer(names({ClipMode::Clip, ClipMode::Scissor})));
    cmd.add_option("--shading", o.shading,
                   "flat | gouraud | phong | fast_phong (for every material, overriding theirs)")
        ->transform(CLI::CheckedTransformer(
            names({Shading::Flat, Shading::Gouraud, Shading::Phong, Shading::FastPhong})));
    cmd.add_option("--depth-func", o.depth_func,
                   "never | less | equal | lequal | greater | notequal | gequal | always")
        ->transform(CLI::CheckedTransformer(names(
            {DepthFunc::Never, DepthFunc::Less, DepthFunc::Equal, DepthFunc::LessEqual,
             DepthFunc::Greater, DepthFunc::NotEqual, DepthFunc::GreaterEqual, DepthFunc::Always})));
    cmd.add_option("--cull", o.cull, "none | back | front")
        ->transform(CLI::CheckedTransformer(names({CullMode::None, CullMode::Back, CullMode::Front})));
    cmd.add_option("--antialias", o.antialias, "none | abuffer8 | abuffer16")
        ->transform(CLI::CheckedTransformer(names({Antialias::None, Antialias::ABuffer8, Antialias::ABuffer16})));
    cmd.add_option("--interpolation", o.interpolation, "perspective | affine")
        ->transform(CLI::CheckedTransformer(names({Interpolation::Perspective, Interpolation::Affine})));
    cmd.add_option("--filter", o.filter, "every texture's filter: nearest | bilinear | trilinear | anisotropic")
        ->transform(CLI::CheckedTransformer(names({TextureFilter::Nearest, TextureFilter::Bilinear,
                                                   TextureFilter::Trilinear, TextureFilter::Anisotropic})));
    cmd.add_option("--lod", o.lod, "every texture's level-of-detail rule: pixel | primitive")
        ->transform(CLI::CheckedTransformer(names({LodRule::Pixel, LodRule::Primitive})));
    cmd.add_option("--profile", o.profile, "thesis | gl (OpenGL's lighting and fill rule)")
        ->transform(CLI::CheckedTransformer(names({Profile::Thesis, Profile::GL})));
    cmd.add_option("--simd", o.simd, "SIMD target of the vector kernels (default: the best this machine runs)");
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"tessera: a chunked 3D raster pipeline (Brown 1999), scene files in, PNGs out"};
    app.require_subcommand(1);
    app.set_version_flag("--version", "tessera 0.1.0");

    cli::RenderArgs r;
    std::string stats;
    CLI::App* render = app.add_subcommand(
        "render", "render a scene (.json), a model (.obj) or, with no input, the built-in gallery");
    render->add_option("input", r.input,
                       "scene file (.json), model (.obj) or gallery:NAME; none = the whole gallery");
    render->add_option("-o,--output", r.output,
                       "PNG to write (default out.png); for the gallery, the folder (default .)");
    render->add_option("--stats", stats, "print per-stage figures: text (default) or json")
        ->expected(0, 1)
        ->default_str("text")
        ->check(CLI::IsMember({"", "text", "json"}));
    add_overrides(*render, r.overrides);

    cli::BenchArgs b;
    CLI::App* bench = app.add_subcommand("bench", "render a scene repeatedly and print the median frame time");
    bench->add_option("input", b.input, "scene file (.json), model (.obj) or gallery:NAME")->required();
    bench->add_option("--frames", b.frames, "frames to time (default 10)")->check(CLI::Range(1, 100000));
    bench->add_option("--warmup", b.warmup, "frames rendered first and not timed (default 2)")
        ->check(CLI::Range(0, 1000));
    bench->add_flag("--json", b.json, "print the median frame's stats as JSON");
    add_overrides(*bench, b.overrides);

    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        const int code = app.exit(e);
        return code == 0 ? 0 : 2;
    }
    if (*render) {
        if (render->count("--stats")) r.stats = stats == "json" ? cli::StatsFormat::Json : cli::StatsFormat::Text;
        return cli::render(r);
    }
    return cli::bench(b);
}

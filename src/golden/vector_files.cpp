// tessera vectors: the golden model's vectors written to a folder, and read back and replayed
// (docs/fixed-point.md gives the file format).
#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "golden/vectors.h"
#include "pipeline.h"
#include "raster/bin.h"
#include "tessera/error.h"
#include "tessera/vectors.h"

namespace tessera {
namespace {

namespace fs = std::filesystem;
using namespace golden;

// What each stage file's lines hold, for its header.
constexpr std::array<const char*, kStages> kFields = {
    "id, the float primitive (edges c dx dy x3, box xmin ymin xmax ymax ox oy, planes a b c "
    "of z 1/w r/w g/w b/w a/w u/w v/w as float bits, flat rgba as float bits, transparent flat "
    "textured material, texture width height levels filter wrap_s wrap_t mode lod_rule "
    "max_anisotropy, texel_area_ratio lod_bias min_lod max_lod as float bits, fast_phong, then "
    "Fast Phong's cx cy (float bits) lights constant_od, od rgba ambient rgb, 4 x (diffuse rgb "
    "specular rgb, c0 cu cv cuu cuv cvv of n_dot_l and spec_cos), specular_exponent, as float "
    "bits) | the fixed primitive (edges, box, planes a b c of z q r g b a u v, flat rgba, flat "
    "textured transparent saturated primitive_lambda, texture width height levels filter wrap_s "
    "wrap_t mode lod_rule max_anisotropy lod_bias min_lod max_lod, Fast Phong's on lights "
    "constant_od cx cy, od rgba, ambient rgb, 4 x (diffuse rgb, specular rgb, n_dot_l and "
    "spec_cos c0 cu cv cuu cuv cvv), exponent as float bits)",
    "id px py | mask",
    "id px py sample stored_z | z pass",
    "id px py | r g b a",
    "id px py | u v lambda taps axis_u axis_v",
    "id u v lambda taps axis_u axis_v probe | count, level x0 x1 y0 y1 for levels 0 and 1, wx wy "
    "for 0 and 1, level_weight",
    "id, n, n x (the texel address as texel_address's output, texels [level][x0y0 x1y0 x0y1 x1y1] "
    "(RGBA8, R low)), shaded r g b a | r g b a",
    "opaque r g b, n, n x (z r g b a) | r g b",
    "n, n x (r g b) | r8 g8 b8",
};

std::string hex_line(const VectorLine& l) {
    std::string s;
    for (std::int64_t v : l.in) s += fmt::format("{:x} ", v);
    s += "|";
    for (std::int64_t v : l.out) s += fmt::format(" {:x}", v);
    return s;
}

void write_file(const fs::path& path, const std::string& text) {
    std::ofstream f(path);
    f << text;
    if (!f) throw Error(fmt::format("{}: cannot write", path.string()));
}

std::string chunk_name(int column, int row) { return fmt::format("chunk_{}_{}", column, row); }

}  // namespace

int write_vectors(const Scene& input, const std::string& dir,
                  const std::vector<std::array<int, 2>>& chunks) {
    Scene scene = input;
    scene.options.arithmetic = Arithmetic::Fixed;
    validate(scene, "scene");
    const ChunkGrid grid(scene.options.chunk_size, scene.width, scene.height);
    VectorRecorder rec;
    rec.frame = {scene.options.antialias, scene.options.depth_func,
                 scene.options.clip == ClipMode::Scissor};
    rec.chunks.resize(static_cast<std::size_t>(grid.count()));
    for (const auto& c : chunks) {
        if (c[0] < 0 || c[0] >= grid.columns || c[1] < 0 || c[1] >= grid.rows)
            throw Error(fmt::format("chunk {},{}: outside the {} x {} chunks of the frame", c[0],
                                    c[1], grid.columns, grid.rows));
        rec.chunks[static_cast<std::size_t>(c[1] * grid.columns + c[0])].wanted = true;
    }
    if (chunks.empty())
        for (ChunkVectors& c : rec.chunks) c.wanted = true;
    FrameMemoryPtr memory = make_frame_memory();
    FrameBuffer fb;
    render_frame(scene, RenderOutputs{}, *memory, fb, &rec);

    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) throw Error(fmt::format("{}: cannot create folder: {}", dir, ec.message()));
    write_file(
        fs::path(dir) / "params.txt",
        fmt::format("antialias {}\ndepth_func {}\ndepth_clip {}\n", to_string(rec.frame.antialias),
                    to_string(rec.frame.depth_func), rec.frame.depth_clip ? 1 : 0));
    int written = 0;
    for (int i = 0; i < grid.count(); ++i) {
        const ChunkVectors& c = rec.chunks[static_cast<std::size_t>(i)];
        // Every chunk asked for by name; of all, those with a primitive.
        if (!c.wanted || (chunks.empty() && c.lines[0].empty())) continue;
        const fs::path folder = fs::path(dir) / chunk_name(i % grid.columns, i / grid.columns);
        fs::create_directories(folder, ec);
        if (ec)
            throw Error(fmt::format("{}: cannot create folder: {}", folder.string(), ec.message()));
        for (int s = 0; s < kStages; ++s) {
            std::string text = fmt::format(
                "# tessera golden-model vectors, stage {} (docs/fixed-point.md)\n# {}\n# integers "
                "in hexadecimal, '-' before a negative one\n",
                kStageNames[s], kFields[s]);
            for (const VectorLine& l : c.lines[s]) text += hex_line(l) + "\n";
            write_file(folder / (std::string(kStageNames[s]) + ".txt"), text);
        }
        ++written;
    }
    return written;
}

namespace {

struct Replay {
    VectorFrame frame;
    const SamplePattern* pattern = nullptr;
    std::map<std::int64_t, FixedPrimitive> prims;  // a chunk's, from setup's recorded outputs
};

// A stage's outputs for a line's inputs; throws Error (`where`) for inputs of the wrong shape.
std::vector<std::int64_t> replay(Stage stage, std::span<const std::int64_t> in,
                                 std::span<const std::int64_t> recorded, Replay& r,
                                 const std::string& where) {
    const auto need = [&](bool ok) {
        if (!ok)
            throw Error(fmt::format("{}: not a {} vector line", where,
                                    kStageNames[static_cast<int>(stage)]));
    };
    const auto prim = [&]() -> const FixedPrimitive& {
        need(!in.empty());
        const auto it = r.prims.find(in[0]);
        if (it == r.prims.end())
            throw Error(fmt::format("{}: primitive {:x} has no setup line", where, in[0]));
        return it->second;
    };
    const auto xy = [&](std::size_t n) {
        need(in.size() == n);
        return std::array<int, 2>{static_cast<int>(in[1]), static_cast<int>(in[2])};
    };
    const auto colour = [](const FixedColour& c, int channels) {
        return std::vector<std::int64_t>(c.c, c.c + channels);
    };
    switch (stage) {
        case Stage::Setup: {
            bool ok = false;
            need(!in.empty());
            const SetupInput s = decode_setup(in.subspan(1), ok);
            need(ok);
            bool ok_out = false;
            r.prims[in[0]] = decode_primitive(recorded, ok_out);
            need(ok_out);
            return encode_primitive(fixed_setup(s));
        }
        case Stage::Coverage: {
            const auto [px, py] = xy(3);
            return {fixed_coverage(prim(), *r.pattern, px, py)};
        }
        case Stage::DepthCheck: {
            const auto [px, py] = xy(5);
            need(in[3] >= 0 && in[3] < r.pattern->count);
            const DepthResult d =
                fixed_depth_check(prim(), *r.pattern, r.frame.depth_func, r.frame.depth_clip, px,
                                  py, static_cast<int>(in[3]), in[4]);
            return {d.z, d.pass};
        }
        case Stage::Shade: {
            const auto [px, py] = xy(3);
            return colour(fixed_shade(prim(), px, py), 4);
        }
        case Stage::TextureLevel: {
            const auto [px, py] = xy(3);
            const FixedFootprint f = fixed_texture_level(prim(), px, py);
            return {f.u, f.v, f.lambda, f.taps, f.axis_u, f.axis_v};
        }
        case Stage::TexelAddress: {
            need(in.size() == 8 && in[4] >= 1 && in[4] <= kMaxProbes && in[7] >= 0 &&
                 in[7] < in[4]);
            const FixedFootprint f{in[1], in[2], in[3], static_cast<std::int32_t>(in[4]),
                                   in[5], in[6]};
            return encode_address(fixed_texel_address(prim().texture, f, static_cast<int>(in[7])));
        }
        case Stage::TextureFilter: {
            constexpr std::size_t kProbe = 16 + 8;  // an address and its texels
            need(in.size() >= 2 && in[1] >= 1 && in[1] <= kMaxProbes &&
                 in.size() == 2 + kProbe * static_cast<std::size_t>(in[1]) + 4);
            std::vector<TexelProbe> probes(static_cast<std::size_t>(in[1]));
            for (std::size_t p = 0; p < probes.size(); ++p) {
                const std::span<const std::int64_t> v = in.subspan(2 + kProbe * p, kProbe);
                bool ok = false;
                probes[p].address = decode_address(v.first(16), ok);
                need(ok && (probes[p].address.count == 1 || probes[p].address.count == 2));
                for (int i = 0; i < 8; ++i)
                    probes[p].texels[i / 4][i % 4] = static_cast<std::uint32_t>(v[16 + i]);
            }
            FixedColour shaded;
            for (int k = 0; k < 4; ++k) shaded.c[k] = in[in.size() - 4 + k];
            return colour(fixed_texture_filter(prim().texture, probes, shaded), 4);
        }
        case Stage::Blend: {
            need(in.size() >= 4 && in[3] >= 0 &&
                 in.size() == 4 + 5 * static_cast<std::size_t>(in[3]));
            FixedColour opaque;
            for (int k = 0; k < 3; ++k) opaque.c[k] = in[k];
            std::vector<BlendFragment> f(static_cast<std::size_t>(in[3]));
            for (std::size_t i = 0; i < f.size(); ++i) {
                f[i].z = in[4 + 5 * i];
                for (int k = 0; k < 4; ++k) f[i].colour.c[k] = in[5 + 5 * i + k];
            }
            return colour(fixed_blend(opaque, f), 3);
        }
        case Stage::Resolve: {
            need(!in.empty() && in[0] >= 1 && in[0] <= 16 &&
                 in.size() == 1 + 3 * static_cast<std::size_t>(in[0]));
            std::vector<FixedColour> s(static_cast<std::size_t>(in[0]));
            for (std::size_t i = 0; i < s.size(); ++i)
                for (int k = 0; k < 3; ++k) s[i].c[k] = in[1 + 3 * i + k];
            const Rgb8 c = fixed_resolve(s);
            return {c.r, c.g, c.b};
        }
    }
    return {};
}

std::vector<std::int64_t> parse_numbers(const std::string& text, const std::string& where) {
    std::vector<std::int64_t> v;
    std::istringstream ss(text);
    std::string tok;
    while (ss >> tok) {
        std::size_t used = 0;
        try {
            v.push_back(std::stoll(tok, &used, 16));
        } catch (const std::exception&) {
            used = 0;
        }
        if (used != tok.size())
            throw Error(fmt::format("{}: '{}' is not a hexadecimal integer", where, tok));
    }
    return v;
}

VectorFrame read_params(const fs::path& path) {
    std::ifstream f(path);
    if (!f) throw Error(fmt::format("{}: cannot read (not a vectors folder?)", path.string()));
    VectorFrame frame;
    std::string key, value;
    while (f >> key >> value) {
        const auto bad = [&] {
            return Error(
                fmt::format("{}: {} {} is not a setting of vectors", path.string(), key, value));
        };
        if (key == "antialias") {
            const auto a = parse_antialias(value);
            if (!a) throw bad();
            frame.antialias = *a;
        } else if (key == "depth_func") {
            const auto d = parse_depth_func(value);
            if (!d) throw bad();
            frame.depth_func = *d;
        } else if (key == "depth_clip") {
            frame.depth_clip = value == "1";
        } else {
            throw bad();
        }
    }
    return frame;
}

}  // namespace

VectorCheck check_vectors(const std::string& dir) {
    Replay r;
    r.frame = read_params(fs::path(dir) / "params.txt");
    r.pattern = &sample_pattern(r.frame.antialias);
    std::vector<fs::path> folders;
    std::error_code ec;
    for (const fs::directory_entry& e : fs::directory_iterator(dir, ec))
        if (e.is_directory() && e.path().filename().string().rfind("chunk_", 0) == 0)
            folders.push_back(e.path());
    if (ec) throw Error(fmt::format("{}: cannot read folder: {}", dir, ec.message()));
    if (folders.empty()) throw Error(fmt::format("{}: no chunk_X_Y folders of vectors", dir));
    std::sort(folders.begin(), folders.end());
    VectorCheck result;
    for (const fs::path& folder : folders) {
        r.prims.clear();
        for (int s = 0; s < kStages; ++s) {
            const fs::path path = folder / (std::string(kStageNames[s]) + ".txt");
            std::ifstream f(path);
            if (!f) throw Error(fmt::format("{}: cannot read", path.string()));
            std::string line;
            for (int n = 1; std::getline(f, line); ++n) {
                if (line.empty() || line[0] == '#') continue;
                const std::string where = fmt::format("{}:{}", path.string(), n);
                const std::size_t bar = line.find('|');
                if (bar == std::string::npos)
                    throw Error(fmt::format("{}: no '|' between inputs and outputs", where));
                const auto in = parse_numbers(line.substr(0, bar), where);
                const auto out = parse_numbers(line.substr(bar + 1), where);
                const auto got = replay(static_cast<Stage>(s), in, out, r, where);
                ++result.lines;
                if (got == out) continue;
                std::size_t i = 0;
                while (i < got.size() && i < out.size() && got[i] == out[i]) ++i;
                result.mismatch =
                    i < got.size() && i < out.size()
                        ? fmt::format("{}: {} output {} is {:x}, the stage gives {:x}", where,
                                      kStageNames[s], i, out[i], got[i])
                        : fmt::format("{}: {} has {} outputs, the stage gives {}", where,
                                      kStageNames[s], out.size(), got.size());
                return result;
            }
        }
    }
    return result;
}

}  // namespace tessera

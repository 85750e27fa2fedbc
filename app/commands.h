// The CLI's commands, apart from argument parsing: render (a scene, a model, or the gallery) and
// bench. Each returns the process exit status; bad input is reported as one line on stderr.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "tessera/loaders.h"
#include "tessera/options.h"
#include "tessera/scene.h"
#include "tessera/texture.h"

namespace tessera::cli {

// Command-line overrides of the scene's viewport and pipeline options.
struct Overrides {
    std::optional<int> width, height;
    std::optional<int> chunk_size, threads;
    bool count = false;                                     // --count: Options::counters
    std::optional<int> cache_size, cache_line, cache_ways;  // the model's texture cache
    std::optional<std::string> max_memory;                  // "4G", "512M", "1000000"
    std::optional<ClipMode> clip;
    std::optional<Shading> shading;
    std::optional<DepthFunc> depth_func;
    std::optional<CullMode> cull;
    std::optional<Profile> profile;
    std::optional<Arithmetic> arithmetic;
    std::optional<Interpolation> interpolation;
    std::optional<Antialias> antialias;
    std::optional<Organisation> organisation;
    std::optional<TextureFilter> filter;  // every textured material's
    std::optional<LodRule> lod;           // every textured material's
    std::optional<std::string> simd;      // the SIMD target the kernels run on (tessera/simd.h)
    // Bare models only (tessera/loaders.h, ModelSceneOptions).
    std::optional<ModelView> view;
    std::optional<UpAxis> up;
    std::optional<std::string> camera;  // a camera of the file, by index or name
    // Image layers' reuse across frames (docs/layers.md): --layer-reuse PIXELS | off (the
    // scene's "layer_reuse" otherwise), --layer-budget K.
    std::optional<std::string> layer_reuse;
    std::optional<int> layer_budget, layer_margin;
};

enum class StatsFormat { None, Text, Json };

struct RenderArgs {
    std::string input;  // scene .json, model .obj/.gltf/.glb, or empty for the gallery
    std::optional<std::string> output;  // PNG path, or the gallery's folder; given empty: an error
    StatsFormat stats = StatsFormat::None;
    std::string outputs;  // --outputs: "rgb,depth,..." (outputs.h); empty = the PNG only
    std::optional<std::string> frames;  // --frames A:B (frames.h): -o is then a name pattern
    std::optional<std::string> shard;   // --shard I/N: every N-th of those frames from the I-th
    std::optional<int> turntable;       // --turntable N: a model turned once round in N frames
    Overrides overrides;
};

struct BenchArgs {
    std::string input;
    int frames = 10;
    int warmup = 2;
    bool json = false;
    Overrides overrides;
};

// tessera vectors: the golden model's test vectors of a scene (`output`, chunks "X,Y"), or with
// `check` their replay: 0 when every line matches, 1 naming the first that does not.
struct VectorsArgs {
    std::string input;
    std::string output;
    std::vector<std::string> chunks;
    std::string check;
    Overrides overrides;
};

int render(const RenderArgs&);
int vectors(const VectorsArgs&);

// A scene file, model or gallery:NAME with the overrides applied and validated, as render loads it.
Scene load_render_input(const std::string& input, const Overrides& o);
int bench(const BenchArgs&);

// Runs a command: 0 when it returns, 2 with one line on stderr when it throws tessera::Error or
// runs out of memory (`input` names what was being worked on).
int reported(const std::string& input, const std::function<void()>& command);

// What was printed must have reached standard output: a full disk or a closed pipe is an error
// (tessera::Error), not a silent success.
void finish_stdout();

}  // namespace tessera::cli

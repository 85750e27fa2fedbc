// Many frames from the command line: which frames (--frames, --shard), their names (-o as a
// pattern), resuming (a frame whose files all exist is skipped), and progress on a terminal.
#include "frames.h"

#include <fmt/format.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "tessera/animation.h"
#include "tessera/error.h"

namespace tessera::cli {
namespace {

namespace fs = std::filesystem;

// "A:B", both inclusive, or "A" alone.
std::pair<int, int> parse_range(const std::string& text) {
    const auto bad = [&] {
        return Error(
            fmt::format("--frames: '{}' is not a range of frames (expected A:B, such "
                        "as 0:239)",
                        text));
    };
    const std::size_t colon = text.find(':');
    const auto number = [&](const std::string& s) {
        if (s.empty() || s.find_first_not_of("0123456789") != std::string::npos || s.size() > 9)
            throw bad();
        return std::stoi(s);
    };
    if (colon == std::string::npos) {
        const int f = number(text);
        return {f, f};
    }
    const int a = number(text.substr(0, colon)), b = number(text.substr(colon + 1));
    if (b < a) throw bad();
    return {a, b};
}

std::string frame_path(const std::string& pattern, int frame) {
    try {
        return fmt::format(fmt::runtime(pattern), frame);
    } catch (const fmt::format_error& e) {
        throw Error(
            fmt::format("-o: '{}' is not a frame name pattern ({}; expected one such "
                        "as out/frame_{{:04d}}.png)",
                        pattern, e.what()));
    }
}

}  // namespace

// "I/N" with 0 <= I < N.
std::pair<int, int> parse_shard(const std::string& text) {
    const std::size_t slash = text.find('/');
    const std::string i = text.substr(0, slash),
                      n = slash == std::string::npos ? "" : text.substr(slash + 1);
    const auto digits = [](const std::string& s) {
        return !s.empty() && s.size() <= 9 &&
               s.find_first_not_of("0123456789") == std::string::npos;
    };
    if (!digits(i) || !digits(n) || std::stoi(n) < 1 || std::stoi(i) >= std::stoi(n))
        throw Error(fmt::format(
            "--shard: '{}' is not a shard (expected I/N with 0 <= I < N, such as 3/8)", text));
    return {std::stoi(i), std::stoi(n)};
}

void render_frames(const RenderArgs& a, const OutputList& outputs) {
    if (!a.frames && !a.turntable) throw Error("--shard needs --frames (the frames to share out)");
    if (a.turntable && *a.turntable < 1)
        throw Error(
            fmt::format("--turntable: {} is not a number of frames (at least 1)", *a.turntable));
    const auto [first, last] =
        a.frames ? parse_range(*a.frames) : std::pair{0, a.turntable.value_or(1) - 1};
    const auto [shard, shards] = a.shard ? parse_shard(*a.shard) : std::pair{0, 1};
    if (!a.output || a.output->find('{') == std::string::npos)
        throw Error(
            "--frames: -o must be a frame name pattern with a {} for the frame number, such as "
            "out/frame_{:04d}.png");
    if (a.input.empty() || a.input.rfind("gallery:", 0) == 0)
        throw Error("--frames: needs a scene file (its \"animation\" key says the frames)");
    if (a.turntable && !is_model_file(a.input))
        throw Error(
            fmt::format("--turntable: {} is a scene file, whose \"animation\" key says "
                        "how it moves; --turntable turns a model file (.obj, .gltf, .glb)",
                        a.input));
    const Scene scene = load_render_input(a.input, a.overrides);
    // Models (.obj, .gltf, .glb) have no animation key: still, or on a turntable.
    const glm::vec3 up = a.overrides.up == UpAxis::Z ? glm::vec3(0, 0, 1) : glm::vec3(0, 1, 0);
    const Animation animation = a.turntable              ? model_turntable(scene, *a.turntable, up)
                                : is_model_file(a.input) ? Animation{}
                                                         : load_animation(a.input);
    if (last >= animation.frames)
        throw Error(fmt::format("--frames {}: {} has frames 0..{}", *a.frames, a.input,
                                animation.frames - 1));
    std::vector<int> frames;
    for (int f = first + shard; f <= last; f += shards) frames.push_back(f);

    // Image layers re-used across frames (docs/layers.md) make a frame depend on the frames
    // before it in this process's sequence: a frame already written is still rendered (not
    // written) while a later one is to be made, so that a resumed run gives the same bits.
    const bool chained = !scene.layers.empty() && scene.layer_reuse.enabled;
    std::vector<char> written(frames.size());
    std::size_t last_needed = 0;
    for (std::size_t k = 0; k < frames.size(); ++k) {
        bool done = true;
        for (const std::string& p : output_paths(scene, outputs, frame_path(*a.output, frames[k])))
            done &= fs::exists(p);
        written[k] = done;
        if (!done) last_needed = k + 1;
    }

    Renderer renderer;
    FrameBuffer fb;
    Progress progress(frames.size(), "frames");
    std::size_t rendered = 0, skipped = 0;
    for (std::size_t k = 0; k < frames.size(); ++k) {
        const std::string path = frame_path(*a.output, frames[k]);
        if (written[k]) {
            ++skipped;
            if (chained && k < last_needed)
                renderer.render(scene_at_frame(scene, animation, frames[k]), fb, outputs.extra);
        } else {
            if (const fs::path dir = fs::path(path).parent_path(); !dir.empty()) {
                std::error_code ec;
                fs::create_directories(dir, ec);
                if (ec)
                    throw Error(
                        fmt::format("{}: cannot create folder: {}", dir.string(), ec.message()));
            }
            const Scene at = scene_at_frame(scene, animation, frames[k]);
            renderer.render(at, fb, outputs.extra);
            write_outputs(fb, at, outputs, path);
            ++rendered;
        }
        progress.step(k + 1, rendered);
    }
    if (a.stats != StatsFormat::Json)
        fmt::print(
            "rendered {} frames, skipped {} already written ({} frames {}..{}, shard {}/{})\n",
            rendered, skipped, frames.size(), first, last, shard, shards);
}

}  // namespace tessera::cli

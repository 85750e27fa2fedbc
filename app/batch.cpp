// tessera batch: a manifest's jobs, in manifest order (or a shard of them), each to its files.
#include "batch.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <filesystem>
#include <vector>

#include "commands.h"
#include "frames.h"
#include "tessera/animation.h"
#include "tessera/batch.h"
#include "tessera/error.h"
#include "tessera/output_files.h"
#include "tessera/tessera.h"

namespace tessera::cli {
namespace {

namespace fs = std::filesystem;

std::string json_string(const std::string& text) {
    std::string out = "\"";
    for (const char c : text) {
        if (c == '"' || c == '\\')
            out += {'\\', c};
        else if (static_cast<unsigned char>(c) < 0x20)
            out += fmt::format("\\u{:04x}", static_cast<int>(c));
        else
            out += c;
    }
    return out + "\"";
}

std::string json_vec(glm::vec3 v) { return fmt::format("[{}, {}, {}]", v.x, v.y, v.z); }

// What the job drew and the camera it rendered with, for training labels and for checking a
// dataset against its manifest.
std::string label_json(const BatchJob& job, const Drawn& d, const Scene& s) {
    std::vector<std::string> dirs, diffuse;
    for (glm::vec3 v : d.light_directions) dirs.push_back(json_vec(v));
    for (glm::vec3 v : d.diffuse) diffuse.push_back(json_vec(v));
    const Camera& c = s.camera;
    return fmt::format(
        "{{\"line\": {}, \"seed\": {}, \"scene\": {}, \"frame\": {},\n"
        " \"width\": {}, \"height\": {},\n"
        " \"camera\": {{\"eye\": {}, \"vrp\": {}, \"vpn\": {}, \"vup\": {}, \"prp\": {},\n"
        "            \"window\": [{}, {}, {}, {}], \"front\": {}, \"back\": {}}},\n"
        " \"light_scales\": [{}], \"light_directions\": [{}], \"diffuse\": [{}]}}\n",
        job.line, job.seed, json_string(job.scene), job.frame ? std::to_string(*job.frame) : "null",
        s.width, s.height, json_vec(eye_position(c)), json_vec(c.vrp), json_vec(c.vpn),
        json_vec(c.vup), json_vec(c.prp), c.umin, c.umax, c.vmin, c.vmax, c.front, c.back,
        fmt::join(d.light_scales, ", "), fmt::join(dirs, ", "), fmt::join(diffuse, ", "));
}

Scene job_scene(const BatchJob& job, std::optional<int> threads, Drawn& drawn) {
    Overrides o;
    o.width = job.width;
    o.height = job.height;
    o.threads = threads;
    Scene scene = load_render_input(job.scene, o);
    if (job.frame) {
        // Models have no animation key; only scene files animate.
        const Animation animation =
            is_model_file(job.scene) ? Animation{} : load_animation(job.scene);
        if (*job.frame >= animation.frames)
            throw Error(fmt::format("{}: frame: {} has frames 0..{}", job.where, job.scene,
                                    animation.frames - 1));
        scene = scene_at_frame(scene, animation, *job.frame);
    }
    apply_job_options(job, scene);
    if (threads) scene.options.threads = *threads;
    return randomized(scene, job.randomize, job.seed, &drawn);
}

}  // namespace

int batch(const BatchArgs& a) {
    return reported(a.manifest, [&] {
        const std::vector<BatchJob> all = load_manifest(a.manifest);
        const auto [shard, shards] = a.shard ? parse_shard(*a.shard) : std::pair{0, 1};
        std::vector<const BatchJob*> jobs;
        std::vector<OutputList> outputs;
        for (std::size_t i = shard; i < all.size(); i += shards) jobs.push_back(&all[i]);
        for (const BatchJob* j : jobs)
            outputs.push_back(parse_outputs(j->outputs, j->where + ": outputs"));
        remove_partial_output_on_signals();
        Renderer renderer;
        FrameBuffer fb;
        Progress progress(jobs.size(), "jobs");
        std::size_t rendered = 0, skipped = 0;
        for (std::size_t k = 0; k < jobs.size(); ++k) {
            const BatchJob& job = *jobs[k];
            Drawn drawn;
            const Scene scene = job_scene(job, a.threads, drawn);
            const std::string label = output_path(job.output, "params", ".json");
            std::vector<std::string> paths = output_paths(scene, outputs[k], job.output);
            paths.push_back(label);
            bool done = true;
            for (const std::string& p : paths) done &= fs::exists(p);
            if (done) {
                ++skipped;
            } else {
                if (const fs::path dir = fs::path(job.output).parent_path(); !dir.empty()) {
                    std::error_code ec;
                    fs::create_directories(dir, ec);
                    if (ec)
                        throw Error(fmt::format("{}: cannot create folder: {}", dir.string(),
                                                ec.message()));
                }
                renderer.render(scene, fb, outputs[k].extra);
                write_outputs(fb, scene, outputs[k], job.output);
                write_text_file(label, label_json(job, drawn, scene));
                ++rendered;
            }
            progress.step(k + 1, rendered);
        }
        fmt::print("rendered {} jobs, skipped {} already written ({} jobs, shard {}/{})\n",
                   rendered, skipped, jobs.size(), shard, shards);
        finish_stdout();
    });
}

}  // namespace tessera::cli

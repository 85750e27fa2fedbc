// Batch manifests for dataset generation (docs/batch.md): a JSON Lines file, one render job a
// line (a scene or model, what to override, where to write), each with a seed from which the
// camera, the lights and the materials are drawn at random within stated ranges, so that a job
// renders the same bits whenever, wherever and in whatever company it is run.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

#include "tessera/scene.h"

namespace tessera {

using Range = std::pair<float, float>;  // [lo, hi], lo <= hi

// Where the camera may be: on a sphere section about `target`, looking at it. Azimuth turns
// about `up` from the `front` direction counter-clockwise looking down `up`; elevation is the
// angle above the plane normal to `up`.
struct CameraDraw {
    glm::vec3 target{0.0f};
    glm::vec3 up{0.0f, 1.0f, 0.0f};
    glm::vec3 front{0.0f, 0.0f, 1.0f};  // azimuth 0 (made perpendicular to up)
    Range distance{5.0f, 5.0f};
    Range azimuth{0.0f, 360.0f};    // degrees
    Range elevation{10.0f, 60.0f};  // degrees, within [-90, 90]
    float fovy = 45.0f;             // degrees
};

struct Randomization {
    std::optional<CameraDraw> camera;
    std::optional<Range> light_scale;  // each light's colours times one factor drawn per light
    float light_jitter = 0.0f;         // degrees: directional lights turned by up to this much
    std::optional<Range> diffuse;      // each material's diffuse colour, every component drawn
};

// What was drawn for one job, for its label file.
struct Drawn {
    std::uint64_t seed = 0;
    std::optional<glm::vec3> eye, target;
    std::vector<float> light_scales;
    std::vector<glm::vec3> light_directions;  // directional lights' after the jitter
    std::vector<glm::vec3> diffuse;           // per material, when drawn
};

// `scene` with the randomization drawn from `seed`: the same seed gives the same scene on every
// machine and compiler (the generator is std::mt19937_64, whose sequence the standard fixes, and
// the draws are made by tessera, not by the library's distributions). The draws come in a fixed
// order: camera (distance, azimuth, elevation), then per light (scale, jitter), then per material.
Scene randomized(const Scene& scene, const Randomization& r, std::uint64_t seed,
                 Drawn* drawn = nullptr);

struct BatchJob {
    std::string where;         // "manifest.jsonl:3", for messages
    int line = 0;              // 1-based line in the manifest
    std::string scene;         // the scene or model file, resolved against the manifest's folder
    std::string output;        // the PNG path, {seed} and {line} replaced, resolved likewise
    std::string outputs;       // "rgb,depth,..." as the CLI's --outputs; "" for the PNG alone
    std::optional<int> frame;  // a frame of the scene's animation
    std::optional<int> width, height;
    std::string options_json;  // the line's "options", applied over the scene's
    std::uint64_t seed = 0;
    Randomization randomize;
};

// Every job of the manifest at `path`, checked (keys, types, ranges) before any is run. Throws
// tessera::Error "PATH:LINE: KEY: what is wrong" for the first bad line.
std::vector<BatchJob> load_manifest(const std::string& path);

// Applies a job's options over the scene's and validates the result.
void apply_job_options(const BatchJob& job, Scene& scene);

}  // namespace tessera

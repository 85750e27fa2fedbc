// Batch manifests (include/tessera/batch.h, docs/batch.md): JSON Lines, one job a line, every
// line checked before any job runs, so that a dataset run never stops half-way on a typo.
#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "core/limits.h"
#include "scene/json_read.h"
#include "scene/options_read.h"
#include "scene/scene_keys.h"
#include "scene/unit_vector.h"
#include "tessera/batch.h"
#include "tessera/error.h"

namespace tessera {
namespace {

namespace fs = std::filesystem;
using scene_json::Value;
using namespace std::string_view_literals;

constexpr std::array kJob{"scene"sv, "output"sv,   "outputs"sv, "frame"sv,
                          "seed"sv,  "viewport"sv, "options"sv, "randomize"sv};
constexpr std::array kJobViewport{"width"sv, "height"sv};
constexpr std::array kRandomize{"camera"sv, "lights"sv, "materials"sv};
constexpr std::array kCameraDraw{"target"sv,  "up"sv,        "front"sv, "distance"sv,
                                 "azimuth"sv, "elevation"sv, "fovy"sv};
constexpr std::array kLightDraw{"scale"sv, "jitter"sv};
constexpr std::array kMaterialDraw{"diffuse"sv};
// Seeds are integers a double holds exactly, so that a manifest written by any JSON tool (most
// read numbers as doubles) names the seed it means.
constexpr double kMaxSeed = 9007199254740991.0;  // 2^53 - 1

// [lo, hi] with lo <= hi, each within [min, max].
Range read_range(const Value& v, float min, float max) {
    if (v.array_size() != 2) v.fail("expected [lo, hi]");
    const float lo = v.at(0).number(), hi = v.at(1).number();
    if (!(lo <= hi)) v.fail(fmt::format("lo {} is above hi {}", lo, hi));
    if (lo < min || hi > max) v.fail(fmt::format("must lie within [{}, {}]", min, max));
    return {lo, hi};
}

CameraDraw read_camera_draw(const Value& v) {
    v.expect_object(kCameraDraw);
    CameraDraw c;
    if (const auto t = v.find("target")) c.target = t->vec3();
    for (const auto& [key, field] : {std::pair{"up"sv, &c.up}, std::pair{"front"sv, &c.front}})
        if (const auto d = v.find(key)) {
            *field = d->vec3();
            if (is_zero(*field)) d->fail("must not be zero");
        }
    if (parallel(glm::dvec3(c.up), glm::dvec3(c.front), 1e-6))
        (v.has("front") ? v["front"] : v).fail("front must not be parallel to up");
    c.distance = read_range(v["distance"], 0.0f, 3.0e38f);
    if (!(c.distance.first > 0.0f)) v["distance"].fail("must be above 0");
    if (const auto a = v.find("azimuth")) c.azimuth = read_range(*a, -3.0e38f, 3.0e38f);
    if (const auto e = v.find("elevation")) c.elevation = read_range(*e, -90.0f, 90.0f);
    if (const auto f = v.find("fovy")) {
        c.fovy = f->number();
        if (!(c.fovy > 0.0f && c.fovy < 180.0f)) f->fail("must lie between 0 and 180 degrees");
    }
    return c;
}

Randomization read_randomization(const Value& v) {
    v.expect_object(kRandomize);
    Randomization r;
    if (const auto c = v.find("camera")) r.camera = read_camera_draw(*c);
    if (const auto l = v.find("lights")) {
        l->expect_object(kLightDraw);
        if (const auto s = l->find("scale")) r.light_scale = read_range(*s, 0.0f, 3.0e38f);
        if (const auto j = l->find("jitter")) {
            r.light_jitter = j->number();
            if (!(r.light_jitter >= 0.0f && r.light_jitter <= 180.0f))
                j->fail("must lie within [0, 180] degrees");
        }
    }
    if (const auto m = v.find("materials")) {
        m->expect_object(kMaterialDraw);
        if (const auto d = m->find("diffuse")) r.diffuse = read_range(*d, 0.0f, 1.0f);
    }
    return r;
}

std::string resolve(const fs::path& base, const std::string& p) {
    const fs::path path(p);
    return (path.is_absolute() || base.empty() ? path : base / path).string();
}

BatchJob read_job(const Value& v, const fs::path& base, int line) {
    v.expect_object(kJob);
    BatchJob job;
    job.where = v.file();
    job.line = line;
    job.seed = static_cast<std::uint64_t>(line);
    if (const auto s = v.find("seed")) {
        if (!s->json().is_number_integer() || s->json().is_number_float())
            s->fail("expected an integer");
        const double d = s->json().get<double>();
        if (!(d >= 0.0 && d <= kMaxSeed)) s->fail("must lie within [0, 2^53 - 1]");
        job.seed = s->json().get<std::uint64_t>();
    }
    job.scene = resolve(base, v["scene"].string());
    if (v["scene"].string().empty()) v["scene"].fail("must not be empty");
    const Value out = v["output"];
    try {
        job.output = resolve(base, fmt::format(fmt::runtime(out.string()),
                                               fmt::arg("seed", job.seed), fmt::arg("line", line)));
    } catch (const fmt::format_error& e) {
        out.fail(
            fmt::format("not a name pattern ({}; {{seed}} and {{line}} may be used)", e.what()));
    }
    if (job.output.empty() || out.string().empty()) out.fail("must not be empty");
    if (const auto o = v.find("outputs")) job.outputs = o->string();
    if (const auto f = v.find("frame")) job.frame = f->integer(0, scene_keys::kMaxFrames - 1);
    if (const auto vp = v.find("viewport")) {
        vp->expect_object(kJobViewport);
        if (const auto w = vp->find("width")) job.width = w->integer(1, kMaxViewport);
        if (const auto h = vp->find("height")) job.height = h->integer(1, kMaxViewport);
    }
    if (const auto o = v.find("options")) {
        Options check;
        read_options(*o, check);
        job.options_json = o->json().dump();
    }
    if (const auto r = v.find("randomize")) job.randomize = read_randomization(*r);
    return job;
}

}  // namespace

std::vector<BatchJob> load_manifest(const std::string& path) {
    const std::string text = scene_json::read_file(path, scene_keys::kMaxSceneFileBytes);
    const fs::path base = fs::path(path).parent_path();
    std::vector<BatchJob> jobs;
    std::size_t start = 0;
    for (int line = 1; start < text.size(); ++line) {
        std::size_t end = text.find('\n', start);
        if (end == std::string::npos) end = text.size();
        std::string one = text.substr(start, end - start);
        start = end + 1;
        if (!one.empty() && one.back() == '\r') one.pop_back();
        if (one.find_first_not_of(" \t") == std::string::npos) continue;  // blank lines
        const std::string where = fmt::format("{}:{}", path, line);
        scene_json::Json json;
        try {
            json = scene_json::parse(one, path);
        } catch (const Error& e) {
            // parse() counts lines within the text it is given: this line is line 1 there.
            const std::string what = e.what(), first = path + ":1:";
            throw Error(what.rfind(first, 0) == 0
                            ? fmt::format("{}:{}", where, what.substr(first.size()))
                            : fmt::format("{}: {}", where, what.substr(path.size() + 2)));
        }
        const Value root(json, "", where);
        if (!root.is_object())
            root.fail(fmt::format("expected a job object, got {}", scene_json::type_name(json)));
        jobs.push_back(read_job(root, base, line));
    }
    if (jobs.empty()) throw Error(fmt::format("{}: the manifest has no jobs", path));
    return jobs;
}

void apply_job_options(const BatchJob& job, Scene& scene) {
    if (!job.options_json.empty()) {
        const scene_json::Json json = scene_json::Json::parse(job.options_json);
        read_options(Value(json, "options", job.where), scene.options);
    }
    validate(scene, job.where);
}

}  // namespace tessera

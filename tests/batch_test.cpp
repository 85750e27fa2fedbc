// Batch manifests (tessera/batch.h, docs/batch.md): the drawn camera, lights and colours against
// their stated ranges and the geometry of a look-at camera, one seed one scene, a job rendering
// the same bits alone as among others and in any shard, and one-line errors naming the line.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "tessera/batch.h"
#include "tessera/tessera.h"
#include "test_util.h"

namespace tessera {
namespace {

namespace fs = std::filesystem;

const char* kScene = R"({
  "viewport": {"width": 48, "height": 32},
  "lights": [{"type": "ambient", "colour": [0.2, 0.2, 0.2]},
             {"type": "directional", "direction": [0, 0, -1], "colour": [1, 1, 1]}],
  "materials": [{"name": "a", "od": [1, 0, 0]}],
  "objects": [{"mesh": {"generator": "sphere"}, "material": "a"},
              {"mesh": {"generator": "cube"}, "transforms": [{"translate": [1.5, 0, 0]}]}]
})";

struct CliRun {
    int status;
    std::string out, err;
};

std::string slurp(const fs::path& p) {
    std::ifstream f(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(f), {});
}

CliRun run(const std::string& args) {
    const std::string dir = make_temp_dir();
    const int raw = std::system(
        (std::string(TESSERA_CLI) + " " + args + " >" + dir + "/out 2>" + dir + "/err").c_str());
    return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, slurp(dir + "/out"), slurp(dir + "/err")};
}

double degrees(double radians) { return radians * 180.0 / M_PI; }

TEST(Batch, TheCameraIsDrawnWithinItsRangesAndLooksAtTheTarget) {
    const Scene scene = load_scene(write_temp_file("s.json", kScene));
    Randomization r;
    CameraDraw c;
    c.target = {0.5f, 0.0f, 0.0f};
    c.distance = {6.0f, 9.0f};
    c.elevation = {10.0f, 50.0f};
    r.camera = c;
    double az_min = 360, az_max = -360, d_min = 1e9, d_max = 0;
    for (std::uint64_t seed = 0; seed < 300; ++seed) {
        Drawn drawn;
        const Scene s = randomized(scene, r, seed, &drawn);
        const glm::dvec3 eye(eye_position(s.camera)), rel = eye - glm::dvec3(c.target);
        const double d = glm::length(rel);
        d_min = std::min(d_min, d);
        d_max = std::max(d_max, d);
        EXPECT_GE(d, 6.0 - 1e-4);
        EXPECT_LE(d, 9.0 + 1e-4);
        const double el = degrees(std::asin(rel.y / d));
        EXPECT_GE(el, 10.0 - 1e-3) << seed;
        EXPECT_LE(el, 50.0 + 1e-3) << seed;
        // Azimuth from +z towards +x (counter-clockwise looking down +y).
        double az = degrees(std::atan2(rel.x, rel.z));
        if (az < 0) az += 360;
        az_min = std::min(az_min, az);
        az_max = std::max(az_max, az);
        // A look-at camera: the view plane normal points from the target to the eye.
        EXPECT_NEAR(glm::distance(glm::normalize(glm::dvec3(s.camera.vpn)), rel / d), 0.0, 1e-5);
        EXPECT_NEAR(glm::distance(glm::dvec3(*drawn.eye), eye), 0.0, 1e-4);
        // The same seed gives the same camera, bit for bit.
        const Scene again = randomized(scene, r, seed);
        EXPECT_EQ(again.camera.vrp, s.camera.vrp);
        EXPECT_EQ(again.camera.vpn, s.camera.vpn);
    }
    // 300 uniform draws leave no gap wider than a few percent at either end of a range.
    EXPECT_LT(az_min, 20.0);
    EXPECT_GT(az_max, 340.0);
    EXPECT_LT(d_min, 6.2);
    EXPECT_GT(d_max, 8.8);
}

TEST(Batch, LightsAndColoursAreDrawnWithinTheirRanges) {
    const Scene scene = load_scene(write_temp_file("s.json", kScene));
    Randomization r;
    r.light_scale = Range{0.5f, 1.5f};
    r.light_jitter = 20.0f;
    r.diffuse = Range{0.1f, 0.9f};
    bool differs = false;
    for (std::uint64_t seed = 0; seed < 100; ++seed) {
        const Scene s = randomized(scene, r, seed);
        for (std::size_t i = 0; i < s.lights.size(); ++i) {
            const float k = s.lights[i].colour.x / scene.lights[i].colour.x;
            EXPECT_GE(k, 0.5f - 1e-6f);
            EXPECT_LE(k, 1.5f + 1e-6f);
            EXPECT_FLOAT_EQ(s.lights[i].colour.y / scene.lights[i].colour.y, k);
        }
        const glm::dvec3 d0 = glm::normalize(glm::dvec3(scene.lights[1].direction));
        const glm::dvec3 d1 = glm::normalize(glm::dvec3(s.lights[1].direction));
        EXPECT_LE(degrees(std::acos(std::min(1.0, glm::dot(d0, d1)))), 20.0 + 1e-3) << seed;
        for (const Material& m : s.materials)
            for (int i = 0; i < 3; ++i) {
                EXPECT_GE(m.od[i], 0.1f);
                EXPECT_LE(m.od[i], 0.9f);
            }
        differs |= s.materials[1].od != randomized(scene, r, seed + 1).materials[1].od;
    }
    EXPECT_TRUE(differs);
}

const char* kJob =
    R"({"scene": "s.json", "output": "out/j_{seed}.png", "seed": SEED, "outputs": "rgb,object_id",)"
    R"( "randomize": {"camera": {"distance": [4, 6]}, "materials": {"diffuse": [0, 1]}}})";

std::string job(int seed) {
    std::string j = kJob;
    j.replace(j.find("SEED"), 4, std::to_string(seed));
    return j;
}

TEST(Batch, AJobRendersTheSameAloneAsInItsManifestAndInAnyShard) {
    const fs::path whole = make_temp_dir(), alone = make_temp_dir(), shards = make_temp_dir();
    for (const fs::path& d : {whole, alone, shards}) {
        std::ofstream(d / "s.json") << kScene;
        std::ofstream(d / "m.jsonl")
            << (d == alone ? job(7) + "\n" : job(3) + "\n\n" + job(7) + "\r\n" + job(9));
    }
    ASSERT_EQ(run("batch " + (whole / "m.jsonl").string()).status, 0);
    ASSERT_EQ(run("batch " + (alone / "m.jsonl").string()).status, 0);
    for (const char* s : {"0/2", "1/2"})
        ASSERT_EQ(run("batch " + (shards / "m.jsonl").string() + " --shard " + s).status, 0);
    // Label files differ in the line and the scene's folder only.
    const auto drawn = [](const fs::path& p) {
        const std::string s = slurp(p);
        return s.substr(s.find("\"width\""));
    };
    for (const char* f : {"j_7.png", "j_7.object_id.npy"})
        EXPECT_EQ(slurp(whole / "out" / f), slurp(alone / "out" / f)) << f;
    EXPECT_EQ(drawn(whole / "out/j_7.params.json"), drawn(alone / "out/j_7.params.json"));
    for (const char* f : {"j_3.png", "j_7.png", "j_9.png", "j_9.object_id.npy"})
        EXPECT_EQ(slurp(whole / "out" / f), slurp(shards / "out" / f)) << f;
    EXPECT_EQ(drawn(whole / "out/j_9.params.json"), drawn(shards / "out/j_9.params.json"));
    EXPECT_NE(slurp(whole / "out/j_3.png"), slurp(whole / "out/j_7.png"));
    const CliRun again = run("batch " + (whole / "m.jsonl").string());
    EXPECT_NE(again.out.find("rendered 0 jobs, skipped 3"), std::string::npos) << again.out;
    // The label file names the seed and the camera the image was rendered with.
    const std::string label = slurp(whole / "out/j_9.params.json");
    EXPECT_NE(label.find("\"seed\": 9,"), std::string::npos) << label;
    EXPECT_NE(label.find("\"line\": 4,"), std::string::npos) << label;
}

TEST(Batch, BadManifestsAreOneLineNamingTheLineAndWriteNothing) {
    const std::string good = job(1);
    const auto with = [&](const std::string& from, const std::string& to) {
        std::string j = good;
        j.replace(j.find(from), from.size(), to);
        return j;
    };
    const std::pair<std::string, std::string> cases[] = {
        {good + "\n{\"scene\": ", "m.jsonl:2:11: parse error"},
        {good + "\n" + with("\"seed\"", "\"sed\""), "m.jsonl:2: top level: unknown key 'sed'"},
        {with("[4, 6]", "[6, 4]"), "m.jsonl:1: randomize.camera.distance: lo 6 is above hi 4"},
        {with("\"distance\"", "\"elevation\": [0, 100], \"distance\""),
         "randomize.camera.elevation: must lie within [-90, 90]"},
        {with("\"seed\": 1", "\"seed\": -1"), "m.jsonl:1: seed"},
        {with("\"seed\": 1", "\"seed\": 1.5"), "seed: expected an integer"},
        {with("rgb,object_id", "rgb,bogus"), "m.jsonl:1: outputs:"},
        {with("\"outputs\"", "\"options\": {\"antialias\": \"x\"}, \"outputs\""),
         "m.jsonl:1: options.antialias: unknown value"},
        {with("j_{seed}", "j_{sed}"), "output: not a name pattern"},
        {"\n  \n", "the manifest has no jobs"},
        {"[1, 2]", "m.jsonl:1: top level: expected a job object, got an array"},
    };
    for (const auto& [text, what] : cases) {
        const fs::path dir = make_temp_dir();
        std::ofstream(dir / "s.json") << kScene;
        std::ofstream(dir / "m.jsonl") << text;
        const CliRun r = run("batch " + (dir / "m.jsonl").string());
        EXPECT_EQ(r.status, 2) << text;
        EXPECT_EQ(r.err.rfind("tessera: error: ", 0), 0u) << r.err;
        EXPECT_NE(r.err.find(what), std::string::npos) << text << "\n" << r.err;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
        EXPECT_FALSE(fs::exists(dir / "out")) << text;
    }
}

}  // namespace
}  // namespace tessera

// Animation and many frames: the turntable camera at frame k against the rotation worked out by
// hand, the scene file's "animation" key checked like the others, and tessera render --frames:
// shards that together make the whole range bit for bit, resuming, and one-line errors.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "tessera/animation.h"
#include "tessera/tessera.h"
#include "test_util.h"

namespace tessera {
namespace {

namespace fs = std::filesystem;

const char* kScene = R"({
  "viewport": {"width": 32, "height": 24},
  "camera": {"look_at": {"eye": [0, 0, 5], "target": [0, 0, 0], "up": [0, 1, 0], "fovy": 45}},
  "lights": [{"type": "ambient", "colour": [0.3, 0.3, 0.3]},
             {"type": "directional", "direction": [-1, -1, -1], "colour": [1, 1, 1]}],
  "objects": [{"mesh": {"generator": "cube"}, "transforms": [{"rotate_y": 20}]}],
  "animation": {"frames": {"count": 4, "fps": 30}, "orbit": {"degrees": 360}}
})";

struct CliRun {
    int status;
    std::string out, err;
};

CliRun run(const std::string& args) {
    const std::string dir = make_temp_dir();
    const int raw = std::system(
        (std::string(TESSERA_CLI) + " " + args + " >" + dir + "/out 2>" + dir + "/err").c_str());
    const auto slurp = [](const std::string& p) {
        std::ifstream f(p);
        return std::string(std::istreambuf_iterator<char>(f), {});
    };
    return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, slurp(dir + "/out"), slurp(dir + "/err")};
}

std::string slurp_binary(const fs::path& p) {
    std::ifstream f(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(f), {});
}

std::vector<std::string> names_in(const fs::path& dir) {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename());
    std::sort(names.begin(), names.end());
    return names;
}

TEST(Animation, TheTurntableTurnsTheEyeAboutTheAxis) {
    const std::string path = write_temp_file("turn.json", kScene);
    const Scene scene = load_scene(path);
    const Animation a = load_animation(path);
    ASSERT_EQ(a.frames, 4);
    EXPECT_EQ(a.fps, 30.0f);
    ASSERT_TRUE(a.orbit.has_value());
    // A quarter turn a frame about +y, counter-clockwise seen from above: +z goes to +x.
    const glm::vec3 expected[4] = {{0, 0, 5}, {5, 0, 0}, {0, 0, -5}, {-5, 0, 0}};
    for (int k = 0; k < 4; ++k) {
        const Scene s = scene_at_frame(scene, a, k);
        const glm::vec3 eye = eye_position(s.camera);
        EXPECT_NEAR(glm::distance(eye, expected[k]), 0.0f, 1e-5f) << k;
        // Still looking at the centre.
        EXPECT_NEAR(glm::distance(glm::normalize(s.camera.vpn), glm::normalize(eye)), 0.0f, 1e-5f);
    }
    EXPECT_NE(error_message([&] { scene_at_frame(scene, a, 4); }).find("0..3"), std::string::npos);
}

TEST(Animation, AFileWithoutAnimationHasOneStillFrame) {
    const std::string path = source_path("scenes/examples/look_at.json");
    const Animation a = load_animation(path);
    EXPECT_EQ(a.frames, 1);
    EXPECT_FALSE(a.orbit.has_value());
}

TEST(Animation, BadAnimationKeysAreRefusedWithTheScene) {
    std::string text = kScene;
    text.replace(text.find("\"degrees\""), 9, "\"spin\"");
    const std::string path = write_temp_file("bad.json", text);
    const std::string msg = error_message([&] { load_scene(path); });
    EXPECT_NE(msg.find("bad.json"), std::string::npos) << msg;
    EXPECT_NE(msg.find("spin"), std::string::npos) << msg;
    std::string zero = kScene;
    zero.replace(zero.find("\"count\": 4"), 10, "\"count\": 0");
    EXPECT_NE(error_message([&] { load_scene(write_temp_file("zero.json", zero)); }).find("count"),
              std::string::npos);
}

TEST(Frames, ShardsTogetherAreTheWholeRangeBitForBitAndResume) {
    const std::string scene = write_temp_file("turn.json", kScene);
    const fs::path whole = make_temp_dir(), parts = make_temp_dir();
    const std::string outputs = " --outputs rgb,object_id ";
    ASSERT_EQ(run("render " + scene + " --frames 0:3" + outputs + "-o " + whole.string() +
                  "/f_{:03d}.png")
                  .status,
              0);
    for (const char* shard : {"0/2", "1/2"})
        ASSERT_EQ(run("render " + scene + " --frames 0:3 --shard " + shard + outputs + "-o " +
                      parts.string() + "/f_{:03d}.png")
                      .status,
                  0);
    const std::vector<std::string> names = names_in(whole);
    EXPECT_EQ(names,
              (std::vector<std::string>{
                  "f_000.object_id.npy", "f_000.object_id.png", "f_000.png", "f_001.object_id.npy",
                  "f_001.object_id.png", "f_001.png", "f_002.object_id.npy", "f_002.object_id.png",
                  "f_002.png", "f_003.object_id.npy", "f_003.object_id.png", "f_003.png"}));
    EXPECT_EQ(names_in(parts), names);
    for (const std::string& n : names)
        EXPECT_EQ(slurp_binary(whole / n), slurp_binary(parts / n)) << n;
    // Frame 0 is the scene as it is; the turned frames differ from it.
    const fs::path still = make_temp_dir() + "/still.png";
    ASSERT_EQ(run("render " + scene + " -o " + still.string()).status, 0);
    EXPECT_EQ(slurp_binary(still), slurp_binary(whole / "f_000.png"));
    EXPECT_NE(slurp_binary(whole / "f_000.png"), slurp_binary(whole / "f_001.png"));
    // Run again: nothing left to render. Remove one frame's file: only that frame is rendered.
    const CliRun again = run("render " + scene + " --frames 0:3" + outputs + "-o " +
                             whole.string() + "/f_{:03d}.png");
    EXPECT_NE(again.out.find("rendered 0 frames, skipped 4"), std::string::npos) << again.out;
    fs::remove(whole / "f_002.object_id.npy");
    const CliRun resumed = run("render " + scene + " --frames 0:3" + outputs + "-o " +
                               whole.string() + "/f_{:03d}.png");
    EXPECT_NE(resumed.out.find("rendered 1 frames, skipped 3"), std::string::npos) << resumed.out;
    EXPECT_EQ(slurp_binary(whole / "f_002.object_id.npy"),
              slurp_binary(parts / "f_002.object_id.npy"));
}

TEST(Frames, BadArgumentsAreOneLineWithExitTwo) {
    const std::string scene = write_temp_file("turn.json", kScene);
    const fs::path dir = make_temp_dir();
    const std::string o = " -o " + dir.string() + "/f_{:03d}.png";
    const std::pair<std::string, std::string> cases[] = {
        {"--frames 0:4" + o, "has frames 0..3"},
        {"--frames 3:1" + o, "not a range"},
        {"--frames 0:3 --shard 2/2" + o, "not a shard"},
        {"--frames 0:3 --shard x" + o, "not a shard"},
        {"--frames 0:3 -o " + dir.string() + "/plain.png", "frame name pattern"},
        {"--frames 0:3 -o " + dir.string() + "/f_{:q}.png", "not a frame name pattern"},
        {"--shard 0/2" + o, "needs --frames"},
    };
    for (const auto& [args, what] : cases) {
        const CliRun r = run("render " + scene + " " + args);
        EXPECT_EQ(r.status, 2) << args;
        EXPECT_EQ(r.err.rfind("tessera: error: ", 0), 0u) << r.err;
        EXPECT_NE(r.err.find(what), std::string::npos) << args << ": " << r.err;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    }
    EXPECT_TRUE(fs::is_empty(dir));
}

}  // namespace
}  // namespace tessera

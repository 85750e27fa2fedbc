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

#include <glm/gtc/quaternion.hpp>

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

// A scene whose animation is given as JSON text.
std::string with_animation(const std::string& animation) {
    std::string text = kScene;
    const std::size_t at = text.find("\"animation\"");
    return text.substr(0, at) + "\"animation\": " + animation + "\n}";
}

TEST(Animation, CameraKeysPlaceTheEyeOnTheLineBetweenThemAndHoldAfterTheLast) {
    const std::string path =
        write_temp_file("keys.json", with_animation(R"({"frames": {"count": 8}, "camera": [
            {"frame": 0, "eye": [0, 0, 5], "target": [0, 0, 0]},
            {"frame": 4, "eye": [4, 0, 5], "target": [4, 0, 0], "up": [0, 1, 0]}]})"));
    const Scene scene = load_scene(path);
    const Animation a = load_animation(path);
    for (int k : {0, 1, 2, 4, 6, 7}) {
        const Scene s = scene_at_frame(scene, a, k);
        const float x = static_cast<float>(std::min(k, 4));
        EXPECT_NEAR(glm::distance(eye_position(s.camera), glm::vec3(x, 0, 5)), 0.0f, 1e-5f) << k;
        // Looking down -z: the view plane normal points back at the eye, up stays up.
        EXPECT_NEAR(glm::distance(glm::normalize(s.camera.vpn), glm::vec3(0, 0, 1)), 0.0f, 1e-6f);
        // The window and projection stay as the scene's look-at camera made them.
        EXPECT_EQ(s.camera.prp, scene.camera.prp);
        EXPECT_EQ(s.camera.umax, scene.camera.umax);
    }
}

TEST(Animation, SmoothKeysFollowAQuadraticPathExactly) {
    // Catmull-Rom reproduces a quadratic between interior keys spaced evenly: eye.x = frame^2 / 4
    // at frames 0, 2, 4, 6 gives exactly 9 / 4 at frame 3 (straight lines would give 10 / 4).
    const std::string path = write_temp_file(
        "smooth.json", with_animation(R"({"frames": {"count": 7}, "interpolation": "smooth",
            "camera": [{"frame": 0, "eye": [0, 0, 5], "target": [0, 0, 0]},
                       {"frame": 2, "eye": [1, 0, 5], "target": [1, 0, 0]},
                       {"frame": 4, "eye": [4, 0, 5], "target": [4, 0, 0]},
                       {"frame": 6, "eye": [9, 0, 5], "target": [9, 0, 0]}]})"));
    const Scene scene = load_scene(path);
    const Animation a = load_animation(path);
    EXPECT_NEAR(eye_position(scene_at_frame(scene, a, 3).camera).x, 9.0f / 4.0f, 1e-5f);
    // And it passes through the keys.
    EXPECT_NEAR(eye_position(scene_at_frame(scene, a, 4).camera).x, 4.0f, 1e-5f);
    // Motion at a constant rate stays constant however unevenly the keys are spaced.
    const std::string even = write_temp_file(
        "even.json", with_animation(R"({"frames": {"count": 9}, "interpolation": "smooth",
            "camera": [{"frame": 0, "eye": [0, 0, 5], "target": [0, 0, 0]},
                       {"frame": 1, "eye": [1, 0, 5], "target": [1, 0, 0]},
                       {"frame": 8, "eye": [8, 0, 5], "target": [8, 0, 0]}]})"));
    const Animation b = load_animation(even);
    for (int k = 0; k <= 8; ++k)
        EXPECT_NEAR(eye_position(scene_at_frame(scene, b, k).camera).x, float(k), 1e-5f) << k;
}

TEST(Animation, ObjectTracksScaleRotateThenTranslateInWorldSpace) {
    Scene scene = load_scene(write_temp_file("plain.json", kScene));
    scene.objects.resize(1);
    scene.objects[0].transform = glm::mat4(1.0f);
    scene.objects[0].transform[3] = glm::vec4(0, 1, 0, 1);  // its own transform: up by 1
    for (const char* name : {"m/part0", "m/part1", "mo", "m"}) {
        Object o = scene.objects[0];
        o.name = name;
        scene.objects.push_back(o);
    }
    scene.objects.erase(scene.objects.begin());
    Animation a;
    a.frames = 11;
    a.objects.push_back(
        {"m",
         {{0, glm::vec3(0), glm::quat(1, 0, 0, 0), glm::vec3(1)},
          {10, glm::vec3(2, 0, 0), glm::angleAxis(glm::radians(90.0f), glm::vec3(0, 0, 1)),
           glm::vec3(3)}}});
    const Scene s = scene_at_frame(scene, a, 5);
    // Halfway: scale 2, 45 degrees about z, then 1 along x; the point (1, 0, 0) of the object
    // is first raised to (1, 1, 0) by its own transform.
    const float c = std::cos(glm::radians(45.0f));
    const glm::vec3 expected = glm::vec3(2 * c - 2 * c, 2 * c + 2 * c, 0) + glm::vec3(1, 0, 0);
    for (const Object& o : s.objects) {
        const glm::vec3 p = glm::vec3(o.transform * glm::vec4(1, 0, 0, 1));
        if (o.name == "mo")
            EXPECT_EQ(p, glm::vec3(1, 1, 0));  // a name that only begins the same: not moved
        else
            EXPECT_NEAR(glm::distance(p, expected), 0.0f, 1e-5f) << o.name;
    }
    a.objects[0].object = "nothing";
    EXPECT_NE(error_message([&] { scene_at_frame(scene, a, 0); }).find("nothing"),
              std::string::npos);
}

TEST(Animation, AnObjectMovedOutOfViewLeavesTheBackground) {
    const std::string path =
        write_temp_file("move.json", with_animation(R"({"frames": {"count": 2}, "objects": {"box": [
            {"frame": 0}, {"frame": 1, "translate": [100, 0, 0]}]}})"));
    std::string text = slurp_binary(path);
    text.replace(text.find("{\"mesh\""), 1, "{\"name\": \"box\", ");
    const std::string named = write_temp_file("named.json", text);
    const Scene scene = load_scene(named);
    const Animation a = load_animation(named);
    Renderer r;
    FrameBuffer first, second;
    r.render(scene_at_frame(scene, a, 0), first);
    r.render(scene_at_frame(scene, a, 1), second);
    const std::size_t centre = (12 * 32 + 16) * 4;
    EXPECT_NE(first.rgba[centre], 0);  // the lit cube fills the middle
    EXPECT_TRUE(std::all_of(second.rgba.begin(), second.rgba.end(),
                            [&](std::uint8_t v) { return v == 0 || v == 255; }));
    for (std::size_t i = 0; i < second.rgba.size(); i += 4) EXPECT_EQ(second.rgba[i], 0) << i;
}

TEST(Animation, BadKeysAreOneLineNamingTheKey) {
    const std::pair<std::string, std::string> cases[] = {
        {R"({"frames": {"count": 4}, "camera": [{"frame": 2, "eye": [0, 0, 5], "target": [0, 0, 0]},
             {"frame": 1, "eye": [0, 0, 4], "target": [0, 0, 0]}]})",
         "animation.camera[1].frame: must be after the previous key's frame 2"},
        {R"({"frames": {"count": 4}, "camera": [{"frame": 4, "eye": [0, 0, 5], "target": [0, 0, 0]}]})",
         "animation.camera[0].frame"},
        {R"({"camera": [{"frame": 0, "eye": [0, 5, 0], "target": [0, 0, 0]}]})",
         "vertical: give \"up\""},
        {R"({"camera": [{"frame": 0, "eye": [0, 0, 5], "target": [0, 0, 5]}]})",
         "animation.camera[0].target: must differ"},
        {R"({"orbit": {}, "camera": [{"frame": 0, "eye": [0, 0, 5], "target": [0, 0, 0]}]})",
         "cannot be combined with \"orbit\""},
        {R"({"interpolation": "cubic"})", "unknown interpolation"},
        {R"({"objects": {"ghost": [{"frame": 0}]}})",
         "animation.objects.ghost: the scene has no object of that name"},
        {R"({"objects": {"object0": [{"frame": 0, "scale": [1, 0, 1]}]}})", "zero component"},
        {R"({"objects": {"object0": [{"frame": 0, "rotate": {"axis": [0, 0, 0], "degrees": 9}}]}})",
         "axis: must not be zero"},
        {R"({"objects": {"object0": []}})", "needs at least one key"},
    };
    for (const auto& [animation, what] : cases) {
        const std::string text = with_animation(animation);  // clang 14 captures no bindings
        const std::string msg = error_message([&] { load_scene(write_temp_file("k.json", text)); });
        EXPECT_NE(msg.find("k.json"), std::string::npos) << msg;
        EXPECT_NE(msg.find(what), std::string::npos) << animation << "\n" << msg;
        EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
    }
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
        {"--turntable 8" + o, "is a scene file"},
        {"--turntable 0" + o, "not a number of frames"},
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

// A box twice as tall as it is wide, away from the origin: a turntable must turn it about its own
// centre, and a quarter turn about its vertical axis maps it onto itself.
constexpr const char* kBox = R"(v 2.5 0 -2.5
v 3.5 0 -2.5
v 3.5 2 -2.5
v 2.5 2 -2.5
v 2.5 0 -1.5
v 3.5 0 -1.5
v 3.5 2 -1.5
v 2.5 2 -1.5
f 1 4 3 2
f 5 6 7 8
f 1 2 6 5
f 4 8 7 3
f 1 5 8 4
f 2 3 7 6
)";

TEST(Frames, AModelTurntableTurnsItAboutItsCentreAndKeepsTheCamera) {
    const std::string path = write_temp_file("box.obj", kBox);
    const Scene scene = load_model_scene(path, 48, 48);
    const Animation a = model_turntable(scene, 8, glm::vec3(0, 1, 0));
    ASSERT_EQ(a.frames, 8);
    const glm::dvec3 c(3.0, 1.0, -2.0);  // the box's centre
    for (int k = 0; k < 8; ++k) {
        const Scene s = scene_at_frame(scene, a, k);
        EXPECT_EQ(eye_position(s.camera), eye_position(scene.camera)) << k;
        // Counter-clockwise seen from above (+z towards +x), by 45 degrees a frame, about the
        // vertical line through the centre.
        const double t = glm::radians(45.0 * k), cs = std::cos(t), sn = std::sin(t);
        for (const glm::vec3& p : scene.objects[0].mesh->positions) {
            const glm::dvec3 d = glm::dvec3(scene.objects[0].transform * glm::vec4(p, 1)) - c;
            const glm::dvec3 expected =
                c + glm::dvec3(d.x * cs + d.z * sn, d.y, -d.x * sn + d.z * cs);
            const glm::vec3 got(s.objects[0].transform * glm::vec4(p, 1));
            EXPECT_NEAR(glm::distance(glm::dvec3(got), expected), 0.0, 1e-5) << k;
        }
    }
}

TEST(Frames, TheTurntableOfAModelFileWritesEveryFrame) {
    const std::string path = write_temp_file("box.obj", kBox);
    const fs::path dir = make_temp_dir();
    ASSERT_EQ(
        run("render " + path + " --turntable 4 --width 48 --height 48 --outputs rgb,object_id -o " +
            dir.string() + "/t_{}.png")
            .status,
        0);
    EXPECT_EQ(names_in(dir).size(), 12u);  // 4 frames: PNG, object_id .npy and .png
    // Frame 0 is the model as `render` frames it; a quarter turn maps the box onto itself, so
    // frame 1 covers the same pixels (but for pixels the turned corners' rounding moves).
    const fs::path still = dir / "still.png";
    ASSERT_EQ(run("render " + path + " --width 48 --height 48 -o " + still.string()).status, 0);
    EXPECT_EQ(slurp_binary(still), slurp_binary(dir / "t_0.png"));
    const std::string id0 = slurp_binary(dir / "t_0.object_id.npy"),
                      id1 = slurp_binary(dir / "t_1.object_id.npy");
    ASSERT_EQ(id0.size(), id1.size());
    std::size_t covered = 0, differ = 0;
    for (std::size_t i = id0.size() - 48 * 48 * 4; i < id0.size(); i += 4) {
        covered += id0[i] != 0;
        differ += id0[i] != id1[i];
    }
    EXPECT_GT(covered, 200u);
    EXPECT_LE(differ, covered / 50) << differ << " of " << covered;
}

}  // namespace
}  // namespace tessera

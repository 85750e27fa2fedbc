// Scene files at the edges of single precision: valid finite input whose squared lengths or
// products overflow float is accepted and means what it says, and input that is truly unusable
// is refused with the true reason and its JSON path.
#include <gtest/gtest.h>

#include <string>

#include "tessera/error.h"
#include "tessera/loaders.h"
#include "tessera/renderer.h"
#include "test_util.h"

namespace tessera {
namespace {

Scene parse(const std::string& json) { return parse_scene(json, "s.json", make_temp_dir()); }

std::string error_of(const std::string& json) {
    return error_message([&] { parse(json); });
}

const std::string kCube = R"({"mesh": {"generator": "cube"}})";

TEST(SceneNumbersTest, HugeDirectionsAreNormalisedNotRefused) {
    const Scene normals = parse(R"({"objects": [{"mesh": {
        "positions": [[0, 0, 0], [1, 0, 0], [0, 1, 0]], "triangles": [[0, 1, 2]],
        "normals": [[0, 0, 1e20], [0, 3e38, 0], [-2e-30, 0, 0]]}}]})");
    const Mesh& m = *normals.objects[0].mesh;
    EXPECT_EQ(m.normals[0], glm::vec3(0, 0, 1));
    EXPECT_EQ(m.normals[1], glm::vec3(0, 1, 0));
    EXPECT_EQ(m.normals[2], glm::vec3(-1, 0, 0));

    const Scene light = parse(R"({"objects": [], "lights": [
        {"type": "directional", "colour": [1, 1, 1], "direction": [1e20, 0, 0]},
        {"type": "directional", "colour": [1, 1, 1], "direction": [3e38, 3e38, 0]}]})");
    EXPECT_EQ(light.lights[0].direction, glm::vec3(1, 0, 0));
    EXPECT_NEAR(light.lights[1].direction.x, std::sqrt(0.5), 1e-7);
    EXPECT_NEAR(light.lights[1].direction.y, std::sqrt(0.5), 1e-7);
}

TEST(SceneNumbersTest, FarAwayEyesAndHugeUpVectorsMakeCameras) {
    const auto vpn_of = [](const std::string& look_at) {
        const Scene s = parse(R"({"objects": [], "camera": {"look_at": )" + look_at + "}}");
        return s.camera.vpn;
    };
    EXPECT_EQ(vpn_of(R"({"eye": [0, 0, 2e19], "target": [0, 0, 0], "far": 1e20})"),
              glm::vec3(0, 0, 1));
    EXPECT_EQ(vpn_of(R"({"eye": [0, 0, 1e38], "target": [0, 0, -1e38], "far": 3e38})"),
              glm::vec3(0, 0, 1));
    EXPECT_EQ(vpn_of(R"({"eye": [0, 0, 5], "target": [0, 0, 0], "up": [0, 1e20, 0]})"),
              glm::vec3(0, 0, 1));
    // The same in the VRC form.
    const Scene vrc =
        parse(R"({"objects": [], "camera": {"vpn": [0, 0, 1e20], "vup": [0, 3e38, 0]}})");
    EXPECT_EQ(vrc.camera.vpn, glm::vec3(0, 0, 1e20f));
    // A tiny near plane, down to the documented limit, still makes a camera.
    const Scene tiny = parse(R"({"objects": [], "camera": {"look_at":
        {"eye": [0, 0, 1], "target": [0, 0, 0], "near": 1e-6}}})");
    EXPECT_LT(tiny.camera.front, tiny.camera.prp.z);
}

TEST(SceneNumbersTest, ScalesOfAnyMagnitudeAreInvertible) {
    for (const char* scale : {"1e20", "1e-20", "[1e6, 1e-6, 1]"}) {
        SCOPED_TRACE(scale);
        const Scene s = parse(R"({"objects": [{"mesh": {"generator": "cube"},
            "transforms": [{"scale": )" +
                              std::string(scale) + "}]}]}");
        EXPECT_EQ(s.objects.size(), 1u);
    }
}

TEST(SceneNumbersTest, UnusableValuesGiveTheTrueReasonAndPath) {
    const std::pair<std::string, std::string> cases[] = {
        {R"({"objects": [)" + kCube.substr(0, kCube.size() - 1) +
             R"(, "transforms": [{"scale": 1e20}, {"scale": 1e20}]}]})",
         "s.json: objects[0].transforms[1]: the composite transform up to here exceeds "
         "single-precision range"},
        {R"({"objects": [)" + kCube.substr(0, kCube.size() - 1) +
             R"(, "transforms": [{"scale": [1, 1, 1e-20]}, {"scale": [1, 1, 1e-20]}]}]})",
         "s.json: objects[0].transforms: the composite transform is singular"},
        {R"({"objects": [], "camera": {"look_at": {"eye": [0, 0, 1], "target": [0, 0, 0],
            "near": 1e-8}}})",
         "s.json: camera.look_at.near: must be at least 1e-06"},
        {R"({"objects": [], "camera": {"look_at": {"eye": [0, 0, 1], "target": [0, 0, 0],
            "near": 1e-6, "far": 1.01e-6}}})",
         "s.json: camera.look_at.far: far (1.01e-06) and near (1e-06) are the same plane"},
        {R"({"objects": [], "camera": {"vpn": [0, 0, 1], "vup": [0, 0, -2]}})",
         "s.json: camera.vup: must not be zero or parallel to vpn"},
        {R"({"objects": [], "camera": {"vpn": [0, 0, 0]}})",
         "s.json: camera.vpn: must not be the zero vector"},
        {R"({"objects": [], "camera": {"prp": [0, 0, 0.25], "front": 0.5}})",
         "s.json: camera.prp: prp.n (0.25) must lie in front of the front plane (0.5)"},
        {R"({"objects": [], "camera": {"prp": [0, 0, 0], "projection": "parallel"}})",
         "s.json: camera.prp: prp.n must not be 0"},
        {R"({"objects": [], "camera": {"look_at": {"eye": [0, 0, 1], "target": [0, 0, 1]}}})",
         "s.json: camera.look_at.target: must differ from eye"},
        {R"({"objects": [], "lights": [{"type": "directional", "colour": [1, 1, 1],
            "direction": [0, 0, 0]}]})",
         "s.json: lights[0].direction: must not be the zero vector"},
    };
    for (const auto& [json, expected] : cases) {
        SCOPED_TRACE(json);
        const std::string message = error_of(json);
        EXPECT_EQ(message.rfind(expected, 0), 0u) << message;
    }
}

// The same scene lit by a light travelling along [1e20, 0, 0] and along [1, 0, 0]: one direction,
// one image, bit for bit.
TEST(SceneNumbersTest, AHugeLightDirectionLightsAsItsUnitVector) {
    const auto image = [](const char* direction) {
        Scene s = parse(std::string(R"({"viewport": {"width": 64, "height": 48},
            "lights": [{"type": "directional", "colour": [1, 1, 1], "direction": )") +
                        direction + R"(}], "objects": [{"mesh": {"generator": "sphere"}}]})");
        Renderer r;
        FrameBuffer fb;
        r.render(s, fb);
        return fb.rgba;
    };
    const auto unit = image("[-1, 0, 0]");
    EXPECT_EQ(image("[-1e20, 0, 0]"), unit);
    EXPECT_NE(image("[1, 0, 0]"), unit);  // the comparison sees a different light
}

}  // namespace
}  // namespace tessera

namespace tessera {
namespace {

// A scene built in code meets the same rule as a scene file's transforms: a singular modeling
// matrix has no inverse transpose for the normals, and is refused (the raster fuzzer found one,
// all entries -1, drawn scissored, overflowing setup).
TEST(SceneNumbersTest, ASingularTransformBuiltInCodeIsRefused) {
    Scene s;
    auto mesh = std::make_shared<Mesh>();
    mesh->positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    mesh->triangles = {Triangle{{0, 1, 2}}};
    glm::mat4 flat(1.0f);
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r) flat[c][r] = -1.0f;
    s.objects.push_back({"flat", mesh, flat, 0});
    Renderer r;
    FrameBuffer fb;
    EXPECT_EQ(error_message([&] { r.render(s, fb); }),
              "scene: objects[0] (flat): transform is singular (it flattens space)");
    s.objects[0].transform = glm::mat4(1e-20f);  // tiny but invertible
    s.objects[0].transform[3][3] = 1.0f;
    EXPECT_NO_THROW(r.render(s, fb));
}

}  // namespace
}  // namespace tessera

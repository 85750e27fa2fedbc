// Scene files: every key lands in the Scene field it names, transforms compose in list order,
// overrides reach the camera, and each kind of bad input is one tessera::Error naming the file
// and the key path.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "tessera/error.h"
#include "tessera/loaders.h"
#include "test_util.h"

namespace tessera {
namespace {

namespace fs = std::filesystem;

glm::vec3 apply(const glm::mat4& m, glm::vec3 p) { return glm::vec3(m * glm::vec4(p, 1.0f)); }

void expect_vec_near(glm::vec3 a, glm::vec3 b, float tol = 1e-5f) {
    EXPECT_NEAR(a.x, b.x, tol);
    EXPECT_NEAR(a.y, b.y, tol);
    EXPECT_NEAR(a.z, b.z, tol);
}

Scene parse(const std::string& json, const LoadOptions& o = {}) {
    return parse_scene(json, "test.json", ".", o);
}

const char* kBoxObj = R"(mtllib box.mtl
v -1 -1 -1
v 1 -1 -1
v 1 1 -1
v -1 1 -1
v -1 -1 1
v 1 -1 1
v 1 1 1
v -1 1 1
usemtl side
f 5 6 7 8
f 2 1 4 3
f 6 2 3 7
f 1 5 8 4
usemtl end
f 8 7 3 4
f 1 2 6 5
)";
const char* kBoxMtl = "newmtl side\nKd 1 0 0\nnewmtl end\nKd 0 1 0\nd 0.5\n";

const char* kEveryKey = R"({
  "viewport": {"width": 320, "height": 200, "background": [0.1, 0.2, 0.3]},
  "camera": {"vrp": [1, 2, 3], "vpn": [0, 0, 2], "vup": [0, 1, 0], "prp": [0.5, 0.25, 4],
             "window": [-2, 2, -1, 1.5], "front": 1, "back": -50, "projection": "parallel"},
  "lights": [
    {"type": "ambient", "colour": [0.1, 0.2, 0.3]},
    {"type": "point", "position": [1, 2, 3], "colour": [0.5, 0.6, 0.7], "specular": [0.9, 0.8, 0.7],
     "ambient": [0.01, 0.02, 0.03], "attenuation": [1, 0.5, 0.25]},
    {"type": "point", "position": [0, 0, 0], "colour": [0.4, 0.4, 0.4]},
    {"type": "directional", "direction": [0, 0, -2], "colour": [0.3, 0.3, 0.3],
     "specular": [0.2, 0.2, 0.2], "ambient": [0.05, 0.05, 0.05]}
  ],
  "materials": [
    {"name": "red", "ka": 0.5, "kd": 0.6, "ks": 0.7, "n": 20, "od": [1, 0, 0], "os": [0, 1, 0],
     "alpha": 0.5},
    {"name": "plain"}
  ],
  "objects": [
    {"name": "ball", "mesh": {"generator": "sphere", "radius": 2, "stacks": 4, "slices": 6},
     "material": "red", "colour": [0, 1, 0, 0.5], "transforms": [{"translate": [1, 0, 0]}]},
    {"name": "box", "mesh": {"generator": "cube", "subdivisions": 2},
     "material": {"kd": 0.3, "od": [0, 0, 1]}, "pattern": "checker"},
    {"name": "tri", "mesh": {"positions": [[0, 0, 0], [1, 0, 0], [0, 1, 0]],
                             "normals": [[0, 0, 2], [0, 0, 1], [0, 0, 1]],
                             "colours": [[1, 0, 0], [0, 1, 0], [0, 0, 1, 0.5]],
                             "texcoords": [[0, 0], [1, 0], [0, 1]], "triangles": [[0, 1, 2]]},
     "transforms": [{"matrix": [1, 0, 0, 5, 0, 1, 0, 6, 0, 0, 1, 7, 0, 0, 0, 1]},
                    {"rotate_x": 90}, {"rotate_z": 90}, {"scale": [1, 2, 3]}]},
    {"name": "floor", "mesh": {"generator": "plane", "nx": 2, "ny": 3}, "material": "default",
     "pattern": "stone"},
    {"mesh": {"generator": "cone", "radius": 0.5, "height": 1, "slices": 8, "cap": false},
     "pattern": "rings"},
    {"mesh": {"generator": "cylinder", "radius": 0.5, "height": 1, "slices": 9, "caps": false},
     "material": "plain"},
    {"mesh": {"generator": "torus", "major_radius": 2, "minor_radius": 0.5, "major_segments": 10,
              "minor_segments": 5}},
    {"name": "model", "mesh": {"file": "box.obj"}}
  ],
  "options": {"chunk_size": 16, "clip": "scissor", "shading": "flat", "depth_func": "gequal",
              "cull": "front", "profile": "gl", "threads": 3}
})";

TEST(SceneLoaderTest, EveryKeyLandsInItsField) {
    const std::string dir = make_temp_dir();
    write_file(dir, "box.obj", kBoxObj);
    write_file(dir, "box.mtl", kBoxMtl);
    const Scene s = load_scene(write_file(dir, "every.json", kEveryKey));

    EXPECT_EQ(s.width, 320);
    EXPECT_EQ(s.height, 200);
    EXPECT_EQ(s.background, glm::vec3(0.1f, 0.2f, 0.3f));

    EXPECT_EQ(s.camera.vrp, glm::vec3(1, 2, 3));
    EXPECT_EQ(s.camera.vpn, glm::vec3(0, 0, 2));
    EXPECT_EQ(s.camera.vup, glm::vec3(0, 1, 0));
    EXPECT_EQ(s.camera.prp, glm::vec3(0.5f, 0.25f, 4));
    EXPECT_EQ(s.camera.umin, -2.0f);
    EXPECT_EQ(s.camera.umax, 2.0f);
    EXPECT_EQ(s.camera.vmin, -1.0f);
    EXPECT_EQ(s.camera.vmax, 1.5f);
    EXPECT_EQ(s.camera.front, 1.0f);
    EXPECT_EQ(s.camera.back, -50.0f);
    EXPECT_EQ(s.camera.projection, Projection::Parallel);

    ASSERT_EQ(s.lights.size(), 4u);
    EXPECT_EQ(s.lights[0].type, LightType::Ambient);
    EXPECT_EQ(s.lights[0].colour, glm::vec3(0.1f, 0.2f, 0.3f));
    EXPECT_EQ(s.lights[1].type, LightType::Point);
    EXPECT_EQ(s.lights[1].position, glm::vec3(1, 2, 3));
    EXPECT_EQ(s.lights[1].colour, glm::vec3(0.5f, 0.6f, 0.7f));
    EXPECT_EQ(s.lights[1].specular, glm::vec3(0.9f, 0.8f, 0.7f));
    EXPECT_EQ(s.lights[1].ambient, glm::vec3(0.01f, 0.02f, 0.03f));
    EXPECT_EQ(s.lights[1].attenuation, glm::vec3(1, 0.5f, 0.25f));
    // Defaults: specular = colour, no ambient, constant attenuation.
    EXPECT_EQ(s.lights[2].specular, glm::vec3(0.4f));
    EXPECT_EQ(s.lights[2].ambient, glm::vec3(0.0f));
    EXPECT_EQ(s.lights[2].attenuation, glm::vec3(1, 0, 0));
    EXPECT_EQ(s.lights[3].type, LightType::Directional);
    expect_vec_near(s.lights[3].direction, {0, 0, -1});  // unit length
    EXPECT_EQ(s.lights[3].colour, glm::vec3(0.3f));
    EXPECT_EQ(s.lights[3].specular, glm::vec3(0.2f));
    EXPECT_EQ(s.lights[3].ambient, glm::vec3(0.05f));

    // default, red, plain, the box's inline material, then the model's two.
    ASSERT_EQ(s.materials.size(), 6u);
    EXPECT_EQ(s.materials[0].name, "default");
    EXPECT_EQ(s.materials[0].kd, Material{}.kd);
    const Material& red = s.materials[1];
    EXPECT_EQ(red.name, "red");
    EXPECT_EQ(red.ka, 0.5f);
    EXPECT_EQ(red.kd, 0.6f);
    EXPECT_EQ(red.ks, 0.7f);
    EXPECT_EQ(red.n, 20.0f);
    EXPECT_EQ(red.od, glm::vec3(1, 0, 0));
    EXPECT_EQ(red.os, glm::vec3(0, 1, 0));
    EXPECT_EQ(red.alpha, 0.5f);
    const Material& plain = s.materials[2];
    EXPECT_EQ(plain.name, "plain");
    EXPECT_EQ(plain.ka, 1.0f);
    EXPECT_EQ(plain.ks, 0.0f);
    EXPECT_EQ(plain.od, glm::vec3(0.8f));
    EXPECT_EQ(s.materials[3].kd, 0.3f);
    EXPECT_EQ(s.materials[3].od, glm::vec3(0, 0, 1));
    EXPECT_EQ(s.materials[4].name, "side");
    EXPECT_EQ(s.materials[4].od, glm::vec3(1, 0, 0));
    EXPECT_EQ(s.materials[5].name, "end");
    EXPECT_EQ(s.materials[5].alpha, 0.5f);

    ASSERT_EQ(s.objects.size(), 9u);
    const Object& ball = s.objects[0];
    EXPECT_EQ(ball.name, "ball");
    EXPECT_EQ(ball.material, 1u);
    EXPECT_EQ(ball.mesh->triangles.size(), 2u * 6 * 3);
    for (const glm::vec3& p : ball.mesh->positions) EXPECT_NEAR(glm::length(p), 2.0f, 1e-5f);
    ASSERT_EQ(ball.mesh->colours.size(), ball.mesh->positions.size());
    for (const glm::vec4& c : ball.mesh->colours) EXPECT_EQ(c, glm::vec4(0, 1, 0, 0.5f));
    expect_vec_near(apply(ball.transform, {0, 0, 0}), {1, 0, 0});

    const Object& box = s.objects[1];
    EXPECT_EQ(box.material, 3u);
    EXPECT_EQ(box.mesh->triangles.size(), 48u);
    EXPECT_EQ(box.mesh->colours.size(), box.mesh->positions.size());

    const Object& tri = s.objects[2];
    const Mesh& tm = *tri.mesh;
    ASSERT_EQ(tm.positions.size(), 3u);
    EXPECT_EQ(tm.positions[1], glm::vec3(1, 0, 0));
    EXPECT_EQ(tm.normals[0], glm::vec3(0, 0, 1));  // normalised
    EXPECT_EQ(tm.colours[0], glm::vec4(1, 0, 0, 1));
    EXPECT_EQ(tm.colours[2], glm::vec4(0, 0, 1, 0.5f));
    EXPECT_EQ(tm.texcoords[2], glm::vec2(0, 1));
    EXPECT_EQ(tm.triangles[0].v[0], 0u);
    EXPECT_EQ(tm.triangles[0].v[2], 2u);
    EXPECT_EQ(tri.material, 0u);
    // (1,0,0) -> matrix translates by (5,6,7): (6,6,7) -> rotate_x 90 takes (y,z) to (-z,y):
    // (6,-7,6) -> rotate_z 90 takes (x,y) to (-y,x): (7,6,6) -> scale (1,2,3): (7,12,18).
    expect_vec_near(apply(tri.transform, {1, 0, 0}), {7, 12, 18}, 1e-4f);

    EXPECT_EQ(s.objects[3].name, "floor");
    EXPECT_EQ(s.objects[3].material, 0u);
    EXPECT_EQ(s.objects[3].mesh->triangles.size(), 12u);
    EXPECT_FALSE(s.objects[3].mesh->colours.empty());
    EXPECT_EQ(s.objects[4].name, "object4");  // unnamed objects are named by their index
    EXPECT_EQ(s.objects[4].mesh->triangles.size(), 8u);
    EXPECT_FALSE(s.objects[4].mesh->colours.empty());
    EXPECT_EQ(s.objects[5].material, 2u);
    EXPECT_EQ(s.objects[5].mesh->triangles.size(), 18u);
    EXPECT_EQ(s.objects[6].mesh->triangles.size(), 100u);
    EXPECT_EQ(s.objects[7].name, "model/part0");
    EXPECT_EQ(s.objects[7].material, 4u);
    EXPECT_EQ(s.objects[7].mesh->triangles.size(), 8u);
    EXPECT_EQ(s.objects[8].name, "model/part1");
    EXPECT_EQ(s.objects[8].material, 5u);
    EXPECT_EQ(s.objects[8].mesh->triangles.size(), 4u);

    EXPECT_EQ(s.options.chunk_size, 16);
    EXPECT_EQ(s.options.clip, ClipMode::Scissor);
    EXPECT_EQ(s.options.shading, Shading::Flat);
    EXPECT_EQ(s.options.depth_func, DepthFunc::GreaterEqual);
    EXPECT_EQ(s.options.cull, CullMode::Front);
    EXPECT_EQ(s.options.profile, Profile::GL);
    EXPECT_EQ(s.options.threads, 3);
}

TEST(SceneLoaderTest, DefaultsWhenKeysAreAbsent) {
    const Scene s = parse(R"({"objects": []})");
    EXPECT_EQ(s.width, 640);
    EXPECT_EQ(s.height, 480);
    EXPECT_EQ(s.background, glm::vec3(0));
    // Look-at from (0,0,5) at the origin: the view plane one unit in front of the eye.
    expect_vec_near(s.camera.vrp, {0, 0, 4});
    expect_vec_near(glm::normalize(s.camera.vpn), {0, 0, 1});
    expect_vec_near(eye_position(s.camera), {0, 0, 5});
    EXPECT_NEAR(s.camera.vmax, std::tan(22.5 * 3.14159265358979 / 180), 1e-6);
    ASSERT_EQ(s.lights.size(), 2u);
    EXPECT_EQ(s.lights[0].type, LightType::Ambient);
    EXPECT_EQ(s.lights[0].colour, glm::vec3(0.2f));
    EXPECT_EQ(s.lights[1].type, LightType::Directional);
    EXPECT_EQ(s.lights[1].colour, glm::vec3(0.8f));
    expect_vec_near(s.lights[1].direction, glm::vec3(-1) / std::sqrt(3.0f));
    ASSERT_EQ(s.materials.size(), 1u);
    EXPECT_EQ(s.materials[0].name, "default");
    EXPECT_TRUE(s.objects.empty());
    EXPECT_EQ(s.options.chunk_size, Options{}.chunk_size);
    EXPECT_EQ(s.options.cull, Options{}.cull);
    EXPECT_EQ(s.options.profile, Profile::Thesis);

    EXPECT_TRUE(parse(R"({"lights": [], "objects": []})").lights.empty());
    // A sphere's defaults: radius 1, 16 stacks, 32 slices.
    const Scene sphere = parse(R"({"objects": [{"mesh": {"generator": "sphere"}}]})");
    EXPECT_EQ(sphere.objects[0].mesh->triangles.size(), 2u * 32 * 15);
    EXPECT_EQ(sphere.objects[0].transform, glm::mat4(1.0f));
}

TEST(SceneLoaderTest, TransformsApplyInListOrder) {
    const auto transform = [](const std::string& list) {
        return parse(R"({"objects": [{"mesh": {"generator": "cube"}, "transforms": )" + list +
                     "}]}")
            .objects[0]
            .transform;
    };
    // Translate first, then rotate about Z by 90 degrees: the origin goes to (1,0,0), then (0,1,0).
    expect_vec_near(apply(transform(R"([{"translate": [1, 0, 0]}, {"rotate_z": 90}])"), {0, 0, 0}),
                    {0, 1, 0});
    // The other way round the rotation leaves the origin where it is.
    expect_vec_near(apply(transform(R"([{"rotate_z": 90}, {"translate": [1, 0, 0]}])"), {0, 0, 0}),
                    {1, 0, 0});
    // Scale 2 then translate: (1,1,1) -> (2,2,2) -> (3,2,2).
    expect_vec_near(apply(transform(R"([{"scale": 2}, {"translate": [1, 0, 0]}])"), {1, 1, 1}),
                    {3, 2, 2});
    // rotate_y 90 takes +Z to +X; rotate_x 90 takes +Y to +Z.
    expect_vec_near(apply(transform(R"([{"rotate_y": 90}])"), {0, 0, 1}), {1, 0, 0});
    expect_vec_near(apply(transform(R"([{"rotate_x": 90}])"), {0, 1, 0}), {0, 0, 1});
    // The matrix is row-major: its last column is the translation.
    expect_vec_near(
        apply(transform(R"([{"matrix": [2,0,0,1, 0,3,0,2, 0,0,4,3, 0,0,0,1]}])"), {1, 1, 1}),
        {3, 5, 7});
}

TEST(SceneLoaderTest, LookAtAspectFollowsSizeOverride) {
    const std::string json = R"({
      "viewport": {"width": 100, "height": 100},
      "camera": {"look_at": {"eye": [0, 0, 3], "target": [0, 0, 0], "fovy": 90, "near": 1, "far": 10}},
      "objects": []})";
    const Scene square = parse(json);
    EXPECT_NEAR(square.camera.umax, 1.0f, 1e-6f);  // tan(45 degrees), one unit from the eye
    EXPECT_NEAR(square.camera.vmax, 1.0f, 1e-6f);
    LoadOptions wide;
    wide.width = 200;
    const Scene s = parse(json, wide);
    EXPECT_EQ(s.width, 200);
    EXPECT_EQ(s.height, 100);
    EXPECT_NEAR(s.camera.umin, -2.0f, 1e-6f);
    EXPECT_NEAR(s.camera.umax, 2.0f, 1e-6f);
    EXPECT_NEAR(s.camera.vmax, 1.0f, 1e-6f);
    LoadOptions tall;
    tall.height = 400;
    const Scene t = parse(json, tall);
    EXPECT_NEAR(t.camera.umax, 0.25f, 1e-6f);
    EXPECT_NEAR(t.camera.vmax, 1.0f, 1e-6f);
    // near 1 and far 10 from the eye, which sits at n = 1 in VRC.
    EXPECT_NEAR(s.camera.front, 0.0f, 1e-6f);
    EXPECT_NEAR(s.camera.back, -9.0f, 1e-6f);
    LoadOptions bad;
    bad.width = 0;
    EXPECT_NE(error_message([&] { parse(json, bad); }).find("test.json: width override"),
              std::string::npos);
}

TEST(SceneLoaderTest, MeshesAreShared) {
    const std::string dir = make_temp_dir();
    write_file(dir, "m/box.obj", kBoxObj);
    write_file(dir, "m/box.mtl", kBoxMtl);
    const Scene s = load_scene(write_file(dir, "s.json", R"({"objects": [
      {"mesh": {"generator": "sphere", "stacks": 5}},
      {"mesh": {"generator": "sphere", "stacks": 5}},
      {"mesh": {"generator": "sphere", "stacks": 6}},
      {"mesh": {"file": "m/box.obj"}},
      {"mesh": {"file": "m/../m/box.obj"}, "material": "default"}
    ]})"));
    ASSERT_EQ(s.objects.size(), 7u);
    EXPECT_EQ(s.objects[0].mesh, s.objects[1].mesh);
    EXPECT_NE(s.objects[0].mesh, s.objects[2].mesh);
    EXPECT_EQ(s.objects[3].mesh, s.objects[5].mesh);
    EXPECT_EQ(s.objects[4].mesh, s.objects[6].mesh);
    EXPECT_EQ(s.materials.size(), 3u);  // the model's materials are added once
    EXPECT_EQ(s.objects[3].material, 1u);
    EXPECT_EQ(s.objects[4].material, 2u);
    EXPECT_EQ(s.objects[5].material, 0u);  // "material" overrides the model's, every part
    EXPECT_EQ(s.objects[6].material, 0u);
}

// Parses `json` as "bad.json" and returns the error message.
std::string scene_error(const std::string& json) {
    return error_message([&] { parse_scene(json, "bad.json", make_temp_dir()); });
}

TEST(SceneLoaderTest, BadInputNamesFileAndKey) {
    const std::string cube = R"({"generator": "cube"})";
    const auto with_object = [&](const std::string& object) {
        return R"({"objects": [{"mesh": )" + cube + "}, " + object + "]}";
    };
    const std::pair<std::string, std::string> cases[] = {
        {"{\n  \"objects\": [\n    1,,\n  ]\n}", "bad.json:3:7: parse error: "},
        {R"({"objects": [)", "bad.json:1:14: parse error: "},
        {R"({"objects": [], "viewport": {"width": NaN}})", "bad.json:1:39: parse error: "},
        {R"([])", "bad.json: top level: expected an object, got an array"},
        {R"({})", "bad.json: top level: missing key 'objects'"},
        {R"({"objects": [], "colour": 1})", "bad.json: top level: unknown key 'colour'"},
        {R"({"objects": [], "objects": []})", "bad.json: top level: duplicate key 'objects'"},
        {R"({"objects": [{"mesh": {"generator": "cube", "subdivisions": 1, "subdivisions": 2}}]})",
         "bad.json: objects[0].mesh: duplicate key 'subdivisions'"},
        {with_object(R"({"mesh": {"generator": "sphere", "radius": "big"}})"),
         "bad.json: objects[1].mesh.radius: expected a number, got a string"},
        {with_object(R"({"mesh": {"generator": "sphere", "radius": 0}})"),
         "bad.json: objects[1].mesh.radius: must be greater than 0"},
        {with_object(R"({"mesh": {"generator": "sphere", "radius": -2}})"),
         "bad.json: objects[1].mesh.radius: must be greater than 0"},
        {with_object(R"({"mesh": {"generator": "sphere", "radius": 1e999}})"),
         "bad.json: objects[1].mesh.radius: number is out of range"},
        {with_object(R"({"mesh": {"generator": "sphere", "radius": 1e39}})"),
         "bad.json: objects[1].mesh.radius: number is out of range"},
        {with_object(R"({"mesh": {"generator": "sphere", "stacks": 5000}})"),
         "bad.json: objects[1].mesh.stacks: must be an integer in 2..4096, got 5000"},
        {with_object(R"({"mesh": {"generator": "sphere", "stacks": 2.5}})"),
         "bad.json: objects[1].mesh.stacks: expected an integer, got 2.5"},
        {with_object(R"({"mesh": {"generator": "cube", "subdivisions": 4096}})"),
         "bad.json: objects[1].mesh: the scene would have 201326604 triangles, more than the "
         "limit"},
        {with_object(R"({"mesh": {"generator": "torus", "minor_radius": 2}})"),
         "bad.json: objects[1].mesh.minor_radius: must not exceed major_radius"},
        {with_object(R"({"mesh": {"generator": "blob"}})"),
         "bad.json: objects[1].mesh.generator: unknown generator 'blob'"},
        {with_object(R"({"mesh": {"generator": "cube", "radius": 1}})"),
         "bad.json: objects[1].mesh: unknown key 'radius'"},
        {with_object(R"({"mesh": {}})"), "bad.json: objects[1].mesh: expected \"file\""},
        {with_object(R"({"mesh": {"positions": [], "triangles": [[0, 1, 2]]}})"),
         "bad.json: objects[1].mesh.positions: the mesh has no vertices"},
        {with_object(R"({"mesh": {"positions": [[0, 0, 0]], "triangles": []}})"),
         "bad.json: objects[1].mesh: the mesh has no triangles, lines or points"},
        {with_object(R"({"mesh": {"positions": [[0, 0, 0], [1, 0, 0]], "lines": [[0]]}})"),
         "bad.json: objects[1].mesh.lines[0]: expected an array of 2 or more vertex indices, got "
         "1"},
        {with_object(R"({"mesh": {"positions": [[0, 0, 0], [1, 0, 0]], "line_loops": [[0, 2]]}})"),
         "bad.json: objects[1].mesh.line_loops[0][1]: must be an integer in 0..1, got 2"},
        {with_object(R"({"mesh": {"positions": [[0, 0, 0]], "points": [0, -1]}})"),
         "bad.json: objects[1].mesh.points[1]: must be an integer in 0..0, got -1"},
        {with_object(R"({"mesh": {"positions": [[0, 0, 0]], "points": [0]},
                         "material": {"line_width": 0}})"),
         "bad.json: objects[1].material.line_width: must lie in (0, 255], got 0"},
        {with_object(R"({"mesh": {"positions": [[0, 0, 0]], "points": [0]},
                         "material": {"point_size": 256}})"),
         "bad.json: objects[1].material.point_size: must lie in (0, 255], got 256"},
        {with_object(
             R"({"mesh": {"positions": [[0,0,0],[1,0,0],[0,1,0]], "triangles": [[0,1,5]]}})"),
         "bad.json: objects[1].mesh.triangles[0][2]: must be an integer in 0..2, got 5"},
        {with_object(
             R"({"mesh": {"positions": [[0,0,0],[1,0,0],[0,1,0]], "triangles": [[0,1,-1]]}})"),
         "bad.json: objects[1].mesh.triangles[0][2]: must be an integer in 0..2, got -1"},
        {with_object(R"({"mesh": {"positions": [[0,0,0],[1,0,0],[0,1,0]], "triangles": [[0,1]]}})"),
         "bad.json: objects[1].mesh.triangles[0]: expected an array of 3 vertex indices"},
        {with_object(R"({"mesh": {"positions": [[0,0,0],[1,0]], "triangles": [[0,1,1]]}})"),
         "bad.json: objects[1].mesh.positions[1]: expected an array of 3 numbers, got 2 elements"},
        {with_object(R"({"mesh": {"positions": [[0,0,0],[1,0,0],[0,1,0]], "normals": [[0,0,1]],
                          "triangles": [[0,1,2]]}})"),
         "bad.json: objects[1].mesh.normals: expected one entry per position (3), got 1"},
        {with_object(R"({"mesh": {"positions": [[0,0,0],[1,0,0],[0,1,0]], "triangles": [[0,1,2]]},
                         "pattern": "rings"})"),
         "bad.json: objects[1].pattern: the mesh has no texture coordinates"},
        {with_object(R"({"mesh": {"generator": "cube"}, "pattern": "plaid"})"),
         "bad.json: objects[1].pattern: unknown pattern 'plaid'"},
        {with_object(R"({"mesh": {"generator": "cube"}, "pattern": "rings", "colour": [1,0,0]})"),
         "bad.json: objects[1].colour: cannot be combined with \"pattern\""},
        {with_object(R"({"mesh": {"generator": "cube"}, "colour": [1, 0, 2]})"),
         "bad.json: objects[1].colour: colour components must lie in [0, 1]"},
        {with_object(R"({"mesh": {"generator": "cube"}, "material": "gold"})"),
         "bad.json: objects[1].material: unknown material 'gold'"},
        {with_object(R"({"mesh": {"generator": "cube"}, "material": 3})"),
         "bad.json: objects[1].material: expected a material name or an object, got a number"},
        {with_object(R"({"mesh": {"generator": "cube"}, "material": {"name": "x"}})"),
         "bad.json: objects[1].material: unknown key 'name'"},
        {with_object(
             R"({"mesh": {"generator": "cube"}, "transforms": [{"scale": 2}, {"rotate_w": 9}]})"),
         "bad.json: objects[1].transforms[1]: unknown key 'rotate_w'"},
        {with_object(
             R"({"mesh": {"generator": "cube"}, "transforms": [{"scale": 2, "rotate_x": 9}]})"),
         "bad.json: objects[1].transforms[0]: expected exactly one of"},
        {with_object(R"({"mesh": {"generator": "cube"}, "transforms": [{"scale": [1, 0, 1]}]})"),
         "bad.json: objects[1].transforms[0].scale: scale factors must not be 0"},
        {with_object(
             R"({"mesh": {"generator": "cube"}, "transforms": [{"matrix": [1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,1,1]}]})"),
         "bad.json: objects[1].transforms[0].matrix: the last row must be [0, 0, 0, 1]"},
        {with_object(
             R"({"mesh": {"generator": "cube"}, "transforms": [{"matrix": [1,0,0,0, 0,1,0,0, 0,0,0,0, 0,0,0,1]}]})"),
         "bad.json: objects[1].transforms: the composite transform is singular"},
        {with_object(R"({"mesh": {"generator": "cube"}, "name": 7})"),
         "bad.json: objects[1].name: expected a string, got a number"},
        {with_object(R"({"name": "x"})"), "bad.json: objects[1]: missing key 'mesh'"},
        {with_object(R"(5)"), "bad.json: objects[1]: expected an object, got a number"},
        {R"({"objects": {}})", "bad.json: objects: expected an array, got an object"},
        {R"({"objects": [], "lights": [{"type": "point", "position": [0, 0, 0], "colour": [1, 1]}]})",
         "bad.json: lights[0].colour: expected an array of 3 numbers"},
        {R"({"objects": [], "lights": [{"type": "point", "colour": [1, 1, 1]}]})",
         "bad.json: lights[0]: missing key 'position'"},
        {R"({"objects": [], "lights": [{"type": "spot", "colour": [1, 1, 1]}]})",
         "bad.json: lights[0]: missing key 'direction'"},
        {R"({"objects": [], "lights": [{"type": "spot", "position": [0, 0, 0], "direction": [0, 0, -1], "cutoff": 95, "colour": [1, 1, 1]}]})",
         "bad.json: lights[0].cutoff: must be 0..90 degrees"},
        {R"({"objects": [], "lights": [{"type": "spot", "position": [0, 0, 0], "direction": [0, 0, -1], "exponent": -1, "colour": [1, 1, 1]}]})",
         "bad.json: lights[0].exponent: must be 0..128"},
        {R"({"objects": [], "lights": [{"type": "ambient", "colour": [1, 1, 1], "position": [0, 0, 0]}]})",
         "bad.json: lights[0]: unknown key 'position'"},
        {R"({"objects": [], "lights": [{"type": "directional", "direction": [0, 0, 0], "colour": [1, 1, 1]}]})",
         "bad.json: lights[0].direction: must not be the zero vector"},
        {R"({"objects": [], "lights": [{"type": "point", "position": [0, 0, 0], "colour": [1, 1, 1], "attenuation": [0, 0, 0]}]})",
         "bad.json: lights[0].attenuation: expected [c1, c2, c3], each >= 0 and not all 0"},
        {R"({"objects": [], "lights": [{"type": "ambient", "colour": [1, -1, 1]}]})",
         "bad.json: lights[0].colour: intensities must be >= 0"},
        {R"({"objects": [], "materials": [{"name": "a"}, {"name": "a"}]})",
         "bad.json: materials[1].name: material 'a' is defined twice"},
        {R"({"objects": [], "materials": [{"name": "default"}]})",
         "bad.json: materials[0].name: 'default' is the name of the built-in material"},
        {R"({"objects": [], "materials": [{"kd": 1}]})",
         "bad.json: materials[0]: missing key 'name'"},
        {R"({"objects": [], "materials": [{"name": "a", "alpha": 1.5}]})",
         "bad.json: materials[0].alpha: must lie in [0, 1], got 1.5"},
        {R"({"objects": [], "materials": [{"name": "a", "ks": -1}]})",
         "bad.json: materials[0].ks: must be 0 or more"},
        {R"({"objects": [], "viewport": {"width": 0}})",
         "bad.json: viewport.width: must be an integer in 1..16384, got 0"},
        {R"({"objects": [], "viewport": {"width": 16385}})",
         "bad.json: viewport.width: must be an integer in 1..16384, got 16385"},
        {R"({"objects": [], "viewport": {"width": 1e999}})",
         "bad.json: viewport.width: number is out of range"},
        {R"({"objects": [], "viewport": {"background": [0, 1e999, 0]}})",
         "bad.json: viewport.background[1]: number is out of range ('1e999')"},
        {R"({"objects": [], "lights": [{"type": "ambient", "colour": [0, 0, 1]}, {"type": "ambient", "colour": [-1e999, 0, 1]}]})",
         "bad.json: lights[1].colour[0]: number is out of range ('-1e999')"},
        {R"({"objects": [], "viewport": {"width": 1e300}})",
         "bad.json: viewport.width: must be an integer in 1..16384"},
        {R"({"objects": [], "viewport": {"width": 18446744073709551615}})",
         "bad.json: viewport.width: must be an integer in 1..16384"},
        {R"({"objects": [], "viewport": {"background": [0, 0, "x"]}})",
         "bad.json: viewport.background: expected an array of 3 numbers, element 2 is a string"},
        {R"({"objects": [], "camera": {"look_at": {"eye": [0, 0, 1], "target": [0, 0, 0]}, "vrp": [0, 0, 0]}})",
         "bad.json: camera: mixes the look_at form with the VRC form's key 'vrp'"},
        {R"({"objects": [], "camera": {"look_at": {"eye": [0, 0, 1], "target": [0, 0, 1]}}})",
         "bad.json: camera.look_at.target: must differ from eye"},
        {R"({"objects": [], "camera": {"look_at": {"eye": [0, 0, 1], "target": [0, 0, 0], "up": [0, 0, 1]}}})",
         "bad.json: camera.look_at.up: must not be zero or parallel"},
        {R"({"objects": [], "camera": {"look_at": {"eye": [0, 0, 1], "target": [0, 0, 0], "fovy": 180}}})",
         "bad.json: camera.look_at.fovy: must lie between 0 and 180 degrees"},
        {R"({"objects": [], "camera": {"look_at": {"eye": [0, 0, 1], "target": [0, 0, 0], "near": 2, "far": 1}}})",
         "bad.json: camera.look_at.far: far (1) must be greater than near (2)"},
        {R"({"objects": [], "camera": {"look_at": {"target": [0, 0, 0]}}})",
         "bad.json: camera.look_at: missing key 'eye'"},
        {R"({"objects": [], "camera": {"projection": "fisheye"}})",
         "bad.json: camera.projection: unknown value 'fisheye'"},
        {R"({"objects": [], "camera": {"window": [1, -1, -1, 1]}})",
         "bad.json: camera.window: expected [umin, umax, vmin, vmax] with umin < umax"},
        {R"({"objects": [], "camera": {"front": -1, "back": 0}})",
         "bad.json: camera.back: back (0) must lie behind front (-1)"},
        {R"({"objects": [], "camera": {"vpn": [0, 1, 0]}})",
         "bad.json: camera.vpn: is parallel to the default vup [0, 1, 0]: give \"vup\""},
        {R"({"objects": [], "options": {"chunk_size": 12}})",
         "bad.json: options.chunk_size: must be 8, 16, 32, 64 or 128, got 12"},
        {R"({"objects": [], "options": {"clip": "bogus"}})",
         "bad.json: options.clip: unknown value 'bogus' (expected clip or scissor)"},
        {R"({"objects": [], "options": {"depth_func": "lessequal"}})",
         "bad.json: options.depth_func: unknown value 'lessequal'"},
        {R"({"objects": [], "options": {"cull": true}})",
         "bad.json: options.cull: expected a string, got a boolean"},
        {R"({"objects": [], "options": {"profile": "opengl"}})",
         "bad.json: options.profile: unknown value 'opengl' (expected thesis or gl)"},
        {R"({"objects": [], "options": {"threads": -1}})",
         "bad.json: options.threads: must be an integer in 0..1024, got -1"},
        {R"({"objects": [], "options": {"shading": "phong\n"}})",
         "bad.json: options.shading: unknown value 'phong\\x0a'"},
    };
    for (const auto& [json, expected] : cases) {
        SCOPED_TRACE(json);
        const std::string message = scene_error(json);
        EXPECT_NE(message.find(expected), std::string::npos) << "message: " << message;
        EXPECT_EQ(message.rfind("bad.json", 0), 0u) << message;
        EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    }
}

// Every prefix of a valid scene, and a few thousand random byte changes to it, either load or
// throw tessera::Error with a one-line message naming the file (after the model's name, when the
// damage is in a model path); nothing else escapes.
TEST(SceneLoaderTest, DamagedInputOnlyEverGivesErrors) {
    const std::string dir = make_temp_dir();
    write_file(dir, "box.obj", kBoxObj);
    write_file(dir, "box.mtl", kBoxMtl);
    const std::string text = kEveryKey;
    int loaded = 0, errors = 0;
    const auto attempt = [&](const std::string& json) {
        try {
            parse_scene(json, "damaged.json", dir);
            ++loaded;
        } catch (const Error& e) {
            const std::string m = e.what();
            EXPECT_NE(m.find("damaged.json"), std::string::npos) << m;
            EXPECT_EQ(m.find('\n'), std::string::npos) << m;
            ++errors;
        } catch (const std::exception& e) {
            ADD_FAILURE() << "not a tessera::Error: " << e.what() << "\ninput: " << json;
        }
    };
    for (std::size_t n = 0; n < text.size(); n += 3) attempt(text.substr(0, n));
    std::uint32_t seed = 12345;
    const auto next = [&] { return seed = seed * 1664525u + 1013904223u; };
    const char replacements[] = "0123456789-+.eE,:[]{}\"\\ atfnu\x01\xff";
    for (int i = 0; i < 3000; ++i) {
        std::string json = text;
        for (int k = 0; k < 1 + static_cast<int>(next() % 3); ++k)
            json[next() % json.size()] = replacements[next() % (sizeof replacements - 1)];
        attempt(json);
    }
    EXPECT_GT(errors, 1000);
    EXPECT_GT(loaded, 0);
}

TEST(SceneLoaderTest, MissingFiles) {
    const std::string dir = make_temp_dir();
    const std::string missing = dir + "/scene.json";
    EXPECT_EQ(error_message([&] { load_scene(missing); }), missing + ": cannot open file");
    EXPECT_EQ(error_message([&] { load_scene(dir); }), dir + ": is a directory");

    const std::string scene = write_file(
        dir, "scene.json",
        R"({"objects": [{"mesh": {"generator": "cube"}}, {"mesh": {"file": "models/x.obj"}}]})");
    const std::string obj = (fs::path(dir) / "models/x.obj").string();
    EXPECT_EQ(error_message([&] { load_scene(scene); }),
              obj + ": cannot open file (referenced by " + scene + ": objects[1].mesh.file)");
    // A bad model names itself and the scene that refers to it.
    write_file(dir, "models/x.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n");
    const std::string bad = error_message([&] { load_scene(scene); });
    EXPECT_EQ(bad.rfind(obj + ":4: ", 0), 0u) << bad;
    EXPECT_NE(bad.find("(referenced by " + scene + ": objects[1].mesh.file)"), std::string::npos)
        << bad;
}

TEST(SceneLoaderTest, EveryRepositorySceneLoads) {
    std::vector<fs::path> files;
    const fs::path root(TESSERA_SOURCE_DIR);
    if (fs::is_directory(root / "scenes"))
        for (const auto& e : fs::recursive_directory_iterator(root / "scenes"))
            if (e.is_regular_file() && e.path().extension() == ".json") files.push_back(e.path());
    if (fs::is_directory(root / "bench"))
        for (const auto& e : fs::directory_iterator(root / "bench"))
            if (e.is_regular_file() && e.path().extension() == ".json") files.push_back(e.path());
    EXPECT_GE(files.size(), 3u);  // scenes/examples at least
    for (const fs::path& f : files) {
        SCOPED_TRACE(f.string());
        try {
            const Scene s = load_scene(f.string());
            EXPECT_FALSE(s.objects.empty());
        } catch (const Error& e) {
            ADD_FAILURE() << e.what();
        }
    }
}

}  // namespace
}  // namespace tessera

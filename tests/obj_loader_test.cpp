// OBJ models: parts per material, MTL colours mapped onto equation 3.2's material, polygons
// triangulated, smooth normals when the file has none, errors naming the file; and the scene
// that frames a bare model.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>
#include <numbers>

#include "tessera/error.h"
#include "tessera/loaders.h"
#include "test_util.h"

namespace tessera {
namespace {

double signed_volume(const Mesh& m) {
    double v = 0;
    for (const Triangle& t : m.triangles)
        v += glm::dot(glm::dvec3(m.positions[t.v[0]]),
                      glm::cross(glm::dvec3(m.positions[t.v[1]]), glm::dvec3(m.positions[t.v[2]])));
    return v / 6.0;
}

double area(const Mesh& m) {
    double a = 0;
    for (const Triangle& t : m.triangles)
        a += 0.5 * glm::length(glm::cross(glm::dvec3(m.positions[t.v[1]] - m.positions[t.v[0]]),
                                          glm::dvec3(m.positions[t.v[2]] - m.positions[t.v[0]])));
    return a;
}

const std::string kBox = "scenes/examples/models/two_tone_box.obj";

TEST(ObjLoaderTest, PartsPerMaterialWithMtlColours) {
    const LoadedModel m = load_obj(source_path(kBox));
    ASSERT_EQ(m.parts.size(), 2u);
    ASSERT_EQ(m.materials.size(), 2u);
    ASSERT_EQ(m.part_material.size(), 2u);
    EXPECT_EQ(m.materials[m.part_material[0]].name, "body");
    EXPECT_EQ(m.materials[m.part_material[1]].name, "lid");
    // Five quads, each corner its own (v, vt, vn) tuple; the lid one quad.
    EXPECT_EQ(m.parts[0]->triangles.size(), 10u);
    EXPECT_EQ(m.parts[0]->positions.size(), 20u);
    EXPECT_EQ(m.parts[1]->triangles.size(), 2u);
    EXPECT_EQ(m.parts[1]->positions.size(), 4u);
    for (const glm::vec3& n : m.parts[1]->normals) EXPECT_EQ(n, glm::vec3(0, 1, 0));
    EXPECT_EQ(m.parts[0]->texcoords.size(), 20u);
    // Together a closed box of edge 2, wound outwards.
    EXPECT_NEAR(signed_volume(*m.parts[0]) + signed_volume(*m.parts[1]), 8.0, 1e-9);

    const Material& body = m.materials[0];  // Ka .2 .1 .05, Kd .8 .4 .2, Ks .5 .5 .25, Ns 32
    EXPECT_EQ(body.od, glm::vec3(0.8f, 0.4f, 0.2f));
    EXPECT_EQ(body.kd, 1.0f);
    EXPECT_NEAR(body.ka, (0.35 / 3) / (1.4 / 3), 1e-6);
    EXPECT_FLOAT_EQ(body.ks, 0.5f);
    EXPECT_NEAR(glm::length(body.os - glm::vec3(1, 1, 0.5f)), 0.0f, 1e-6f);
    EXPECT_EQ(body.n, 32.0f);
    EXPECT_EQ(body.alpha, 1.0f);
    const Material& lid = m.materials[1];  // Ka 0 0 0, Ks 0 0 0, d 0.75
    EXPECT_EQ(lid.ka, 1.0f);               // a black Ka counts as absent
    EXPECT_EQ(lid.ks, 0.0f);
    EXPECT_EQ(lid.os, glm::vec3(1.0f));
    EXPECT_EQ(lid.alpha, 0.75f);
}

TEST(ObjLoaderTest, MissingNormalsBecomeSmooth) {
    // A cube of 8 shared corners without normals or an MTL: the angle-weighted normal at each
    // corner is the corner's direction.
    const std::string path = write_temp_file("cube.obj", R"(mtllib missing.mtl
v -1 -1 -1
v 1 -1 -1
v 1 1 -1
v -1 1 -1
v -1 -1 1
v 1 -1 1
v 1 1 1
v -1 1 1
usemtl nothing
f 5 6 7 8
f 2 1 4 3
f 6 2 3 7
f 1 5 8 4
f 8 7 3 4
f 1 2 6 5
)");
    const LoadedModel m = load_obj(path);
    ASSERT_EQ(m.parts.size(), 1u);
    ASSERT_EQ(m.materials.size(), 1u);  // the missing MTL leaves the default
    EXPECT_EQ(m.materials[0].name, "default");
    const Mesh& mesh = *m.parts[0];
    EXPECT_EQ(mesh.positions.size(), 8u);
    EXPECT_EQ(mesh.triangles.size(), 12u);
    EXPECT_TRUE(mesh.texcoords.empty());
    ASSERT_EQ(mesh.normals.size(), 8u);
    for (std::size_t i = 0; i < 8; ++i)
        EXPECT_NEAR(glm::length(mesh.normals[i] - glm::normalize(mesh.positions[i])), 0.0f, 1e-6f);
}

TEST(ObjLoaderTest, PolygonsAreTriangulated) {
    // A convex pentagon and a concave L-shaped hexagon of area 3, in the z = 0 plane.
    const LoadedModel pent = load_obj(
        write_temp_file("pent.obj", "v 0 0 0\nv 2 0 0\nv 3 1 0\nv 1 2 0\nv -1 1 0\nf 1 2 3 4 5\n"));
    ASSERT_EQ(pent.parts.size(), 1u);
    EXPECT_EQ(pent.parts[0]->triangles.size(), 3u);
    EXPECT_NEAR(area(*pent.parts[0]), 5.0, 1e-6);  // shoelace: 2 + 3 + ... = 5
    const LoadedModel ell = load_obj(write_temp_file(
        "ell.obj", "v 0 0 0\nv 2 0 0\nv 2 1 0\nv 1 1 0\nv 1 2 0\nv 0 2 0\nf 1 2 3 4 5 6\n"));
    ASSERT_EQ(ell.parts.size(), 1u);
    EXPECT_EQ(ell.parts[0]->triangles.size(), 4u);
    EXPECT_NEAR(area(*ell.parts[0]), 3.0, 1e-6);  // no triangle strays over the notch
}

TEST(ObjLoaderTest, FaceSizeIsBounded) {
    // A 1000-cornered convex face loads (1000 - 2 triangles); one of 5000 corners, which
    // tinyobjloader's ear clipping could take hours over, is refused before it is parsed.
    const auto polygon = [](int n) {
        std::string text;
        for (int i = 0; i < n; ++i) {
            const double a = 2 * std::numbers::pi * i / n;
            text += "v " + std::to_string(std::cos(a)) + " " + std::to_string(std::sin(a)) + " 0\n";
        }
        text += "f";
        for (int i = 1; i <= n; ++i) text += " " + std::to_string(i);
        return text + "\n";
    };
    const LoadedModel ok = load_obj(write_temp_file("big.obj", polygon(1000)));
    EXPECT_EQ(ok.parts[0]->triangles.size(), 998u);
    const std::string path = write_temp_file("huge.obj", polygon(5000));
    EXPECT_EQ(error_message([&] { load_obj(path); }),
              path + ":5001: a face with 5000 corners; at most 1024 are supported");
}

TEST(ObjLoaderTest, BadFilesNameThemselves) {
    const std::pair<std::string, std::string> cases[] = {
        {"v 0 0 0\nv 1 0 0\n", ": nothing to draw (no faces, lines or points)"},
        {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n",
         ":4: a face or line refers to vertex 9 but the file has 3"},
        {"v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf 1 2 9 4\n",
         ":5: a face or line refers to vertex 9"},
        {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n", ":4: 'f': vertex index 0"},
        {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf -9 1 2\n", ":4: 'f': relative vertex index -9"},
        {"v 0 0 0\nv 1e999 0 0\nv 0 1 0\nf 1 2 3\n", ":2: 'v': number '1e999' is out of range"},
        {"v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//1 3//4\n",
         ":5: a face or line refers to normal 4"},
    };
    for (const auto& [text, expected] : cases) {
        SCOPED_TRACE(text);
        const std::string path = write_temp_file("bad.obj", text);
        const std::string message = error_message([&] { load_obj(path); });
        EXPECT_EQ(message.rfind(path + expected, 0), 0u) << message;
        EXPECT_NE(message.find(expected), std::string::npos) << message;
        EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    }
    const std::string missing = make_temp_dir() + "/none.obj";
    EXPECT_EQ(error_message([&] { load_obj(missing); }), missing + ": cannot open file");
}

TEST(ObjLoaderTest, DamagedModelsOnlyEverGiveErrors) {
    std::ifstream in(source_path(kBox));
    const std::string text((std::istreambuf_iterator<char>(in)), {});
    const std::string dir = make_temp_dir();
    write_file(dir, "two_tone_box.mtl", "newmtl body\nKd 1 0 0\nnewmtl lid\nKd 0 0 1\n");
    std::uint32_t seed = 777;
    const auto next = [&] { return seed = seed * 1664525u + 1013904223u; };
    const char replacements[] = "0123456789-+.e/ \nfvtn#\x01\xff";
    int loaded = 0;
    for (int i = 0; i < 400; ++i) {
        std::string obj = text;
        for (int k = 0; k < 1 + static_cast<int>(next() % 4); ++k)
            obj[next() % obj.size()] = replacements[next() % (sizeof replacements - 1)];
        const std::string path = write_file(dir, "two_tone_box.obj", obj);
        try {
            const LoadedModel m = load_obj(path);
            for (const auto& part : m.parts) {
                ASSERT_FALSE(part->triangles.empty());
                for (const Triangle& t : part->triangles)
                    for (std::uint32_t v : t.v) ASSERT_LT(v, part->positions.size());
                ASSERT_EQ(part->normals.size(), part->positions.size());
            }
            ++loaded;
        } catch (const Error& e) {
            EXPECT_EQ(std::string(e.what()).rfind(path, 0), 0u) << e.what();
        } catch (const std::exception& e) {
            ADD_FAILURE() << "not a tessera::Error: " << e.what();
        }
    }
    EXPECT_GT(loaded, 0);
}

TEST(ObjLoaderTest, ModelSceneFramesTheModel) {
    const std::string path = source_path(kBox);
    ModelSceneOptions opt;
    opt.width = 300;
    opt.height = 200;
    opt.view = ModelView::Front;
    const Scene s = load_model_scene(path, opt);
    EXPECT_EQ(s.width, 300);
    EXPECT_EQ(s.height, 200);
    ASSERT_EQ(s.objects.size(), 2u);
    EXPECT_EQ(s.objects[0].name, "two_tone_box/part0");
    EXPECT_EQ(s.objects[1].name, "two_tone_box/part1");
    ASSERT_EQ(s.materials.size(), 3u);
    EXPECT_EQ(s.materials[s.objects[0].material].name, "body");
    EXPECT_EQ(s.materials[s.objects[1].material].name, "lid");
    EXPECT_EQ(s.options.cull, CullMode::None);

    // The bounding sphere: centre 0, radius sqrt(3); the front view puts the eye on +Z at
    // r / sin(22.5 deg) * 1.1 (the vertical field of view is the narrower one at 3:2).
    const double r = std::sqrt(3.0);
    const double dist = r / std::sin(22.5 * std::numbers::pi / 180) * 1.1;
    const glm::vec3 eye = eye_position(s.camera);
    EXPECT_NEAR(eye.x, 0.0, 1e-5);
    EXPECT_NEAR(eye.y, 0.0, 1e-5);
    EXPECT_NEAR(eye.z, dist, 1e-4);
    // Every vertex inside the view volume: the window lies one unit in front of the eye, the
    // clipping planes at n = front and n = back with the eye at n = 1.
    const float near_d = 1.0f - s.camera.front, far_d = 1.0f - s.camera.back;
    EXPECT_GT(near_d, 0.0f);
    EXPECT_NEAR(s.camera.vmax, std::tan(22.5 * std::numbers::pi / 180), 1e-6);
    EXPECT_NEAR(s.camera.umax / s.camera.vmax, 1.5f, 1e-5f);
    for (const Object& o : s.objects) {
        for (const glm::vec3& p : o.mesh->positions) {
            const glm::vec3 q = p - eye;
            const float depth = -q.z;
            EXPECT_GT(depth, near_d);
            EXPECT_LT(depth, far_d);
            EXPECT_LT(std::fabs(q.y) / depth, s.camera.vmax);
            EXPECT_LT(std::fabs(q.x) / depth, s.camera.umax);
        }
    }
    // Ambient light and the three-point rig, fixed to the camera: the key from above the
    // camera's left shoulder, the fill from the right, the rim from behind.
    ASSERT_EQ(s.lights.size(), 4u);
    EXPECT_EQ(s.lights[0].type, LightType::Ambient);
    for (int i = 1; i < 4; ++i) EXPECT_EQ(s.lights[i].type, LightType::Directional);
    const glm::vec3 key = -s.lights[1].direction, fill = -s.lights[2].direction,
                    rim = -s.lights[3].direction;
    EXPECT_LT(key.x, 0.0f);
    EXPECT_GT(key.y, 0.0f);
    EXPECT_GT(key.z, 0.0f);
    EXPECT_GT(fill.x, 0.0f);
    EXPECT_LT(rim.z, 0.0f);
    EXPECT_GT(s.lights[1].colour.x, 2.0f * s.lights[2].colour.x);

    EXPECT_NE(error_message([&] { load_model_scene(path, 0, 10); }).find(path), std::string::npos);
}

}  // namespace
}  // namespace tessera

namespace tessera {
namespace {

std::string slurp(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

// Files written on Windows: folders separated by '\', names with spaces (in the MTL file's
// name, the material's and the texture's), as other tools resolve them.
TEST(ObjLoaderTest, WindowsPathsAndNamesWithSpacesResolve) {
    const std::string dir = make_temp_dir();
    write_file(dir, "textures/old wood.png", slurp(source_path("tests/fuzz/files/tex.png")));
    write_file(dir, "mats/my materials.mtl",
               "newmtl dark oak\nKd 1 1 1\nmap_Kd ..\\textures\\old wood.png\n");
    const std::string obj = write_file(dir, "m.obj",
                                       "mtllib mats\\my materials.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\n"
                                       "vt 0 0\nvt 1 0\nvt 0 1\nusemtl dark oak\nf 1/1 2/2 3/3\n");
    const LoadedModel m = load_obj(obj);
    ASSERT_EQ(m.parts.size(), 1u);
    const Material& mat = m.materials[m.part_material[0]];
    EXPECT_EQ(mat.name, "dark oak");
    ASSERT_NE(mat.texture, nullptr);
    EXPECT_EQ(mat.texture->width(), load_texture(dir + "/textures/old wood.png")->width());
}

TEST(ObjLoaderTest, LinesAndPointsLoadBesideFacesAndAlone) {
    const std::string body = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
    // Faces first: the face's corners are vertices 0, 1, 2 of the one (default-material) part;
    // `l 1 2` is one segment, `l 2 3 1` a polyline of two, `p 3` one point.
    const LoadedModel m =
        load_obj(write_temp_file("mixed.obj", body + "f 1 2 3\nl 1 2\np 3\nl 2 3 1\n"));
    ASSERT_EQ(m.parts.size(), 1u);
    const Mesh& mesh = *m.parts[0];
    EXPECT_EQ(mesh.triangles.size(), 1u);
    EXPECT_EQ(mesh.positions.size(), 3u);
    ASSERT_EQ(mesh.lines.size(), 3u);
    const std::uint32_t expected[3][2] = {{0, 1}, {1, 2}, {2, 0}};
    for (int i = 0; i < 3; ++i) {
        EXPECT_EQ(mesh.lines[i].v[0], expected[i][0]) << i;
        EXPECT_EQ(mesh.lines[i].v[1], expected[i][1]) << i;
    }
    ASSERT_EQ(mesh.points.size(), 1u);
    EXPECT_EQ(mesh.points[0], 2u);
    // Lines and points alone: a mesh without faces, and without normals (drawn unlit).
    const LoadedModel wire = load_obj(write_temp_file("wire.obj", body + "l 1 2 3\np 1\n"));
    ASSERT_EQ(wire.parts.size(), 1u);
    EXPECT_TRUE(wire.parts[0]->triangles.empty());
    EXPECT_TRUE(wire.parts[0]->normals.empty());
    EXPECT_EQ(wire.parts[0]->lines.size(), 2u);
    EXPECT_EQ(wire.parts[0]->points.size(), 1u);
    const std::string path = write_temp_file("bad_line.obj", body + "l 1 7\n");
    EXPECT_NE(error_message([&] { load_obj(path); }).find(path), std::string::npos);
}

}  // namespace
}  // namespace tessera

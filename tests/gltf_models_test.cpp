// glTF 2.0 files made by others (Debian's assimp-testmodels: Khronos sample models, the glTF asset
// generator's primitive modes, a camera file, texture transforms, binary and embedded variants,
// and deliberately broken files). Valid files render with content; the broken ones fail with one
// line. Where a file's geometry is simple, the pixels are checked against what that geometry
// must project to, computed here from the numbers in the file's JSON.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <string>

#include "tessera/error.h"
#include "tessera/loaders.h"
#include "tessera/renderer.h"
#include "test_util.h"

namespace tessera {
namespace {

namespace fs = std::filesystem;
const std::string kModels = "/usr/share/assimp/models/glTF2/";

#define SKIP_WITHOUT_MODELS() \
    if (!fs::exists(kModels)) GTEST_SKIP() << kModels << " missing: install assimp-testmodels"

struct Picture {
    int pixels = 0;  // not background
    int x0 = 1 << 30, y0 = 1 << 30, x1 = -1, y1 = -1;
};

Picture render(const std::string& file, ModelSceneOptions o) {
    const Scene s = load_model_scene(kModels + file, o);
    Renderer r;
    FrameBuffer fb;
    r.render(s, fb);
    Picture p;
    for (int y = 0; y < fb.height; ++y)
        for (int x = 0; x < fb.width; ++x) {
            const std::uint8_t* c = &fb.rgba[(static_cast<std::size_t>(y) * fb.width + x) * 4];
            if (c[0] == 0 && c[1] == 0 && c[2] == 0) continue;
            ++p.pixels;
            p.x0 = std::min(p.x0, x), p.y0 = std::min(p.y0, y);
            p.x1 = std::max(p.x1, x), p.y1 = std::max(p.y1, y);
        }
    return p;
}

ModelSceneOptions size(int w, int h) {
    ModelSceneOptions o;
    o.width = w;
    o.height = h;
    return o;
}

TEST(GltfModels, EveryValidFileRendersWithContent) {
    SKIP_WITHOUT_MODELS();
    const char* valid[] = {
        "2CylinderEngine-glTF-Binary/2CylinderEngine.glb",
        "BoxBadNormals-glTF-Binary/BoxBadNormals.glb",
        "BoxTexcoords-glTF/boxTexcoords.gltf",
        "BoxTextured-glTF-Binary/BoxTextured.glb",
        "BoxTextured-glTF-Embedded/BoxTextured.gltf",
        "BoxTextured-glTF-pbrSpecularGlossiness/BoxTextured.gltf",
        "BoxTextured-glTF/BoxTextured.gltf",
        "ClearCoat-glTF/ClearCoatTest.gltf",
        "IncorrectVertexArrays/Cube.gltf",
        "cameras/Cameras.gltf",
        "glTF-Sample-Models/AnimatedMorphCube-glTF/AnimatedMorphCube.gltf",
        "issue_3269/texcoord_crash.gltf",
        "simple_skin/simple_skin.gltf",
        "textureTransform/TextureTransformTest.gltf",
    };
    for (const char* f : valid) {
        SCOPED_TRACE(f);
        try {
            // At least 2% of the picture: a framed model fills far more, a lost one nothing.
            EXPECT_GT(render(f, size(160, 120)).pixels, 160 * 120 / 50);
        } catch (const Error& e) {
            ADD_FAILURE() << e.what();
        }
    }
}

// The asset generator's squares, one per triangle mode and index type, framed from the front:
// the bounding sphere of a square of side s has radius s / sqrt(2) and is framed at distance
// r / sin(fovy / 2) * 1.1, so the square's side on screen is H cos(fovy / 2) / (1.1 sqrt 2)
// pixels whatever s is. The default material is single-sided, so a wrongly wound strip or fan
// is culled away and fails the count.
TEST(GltfModels, PrimitiveModeSquaresCoverTheirProjectedArea) {
    SKIP_WITHOUT_MODELS();
    const int h = 240;
    const double side = h * std::cos(22.5 * std::numbers::pi / 180) / (1.1 * std::sqrt(2.0));
    for (const char* n : {"04", "05", "06", "11", "12", "13", "14", "15"}) {
        const std::string f =
            std::string("glTF-Asset-Generator/Mesh_PrimitiveMode/Mesh_PrimitiveMode_") + n +
            ".gltf";
        SCOPED_TRACE(f);
        ModelSceneOptions o = size(320, h);
        o.view = ModelView::Front;
        const Picture p = render(f, o);
        EXPECT_NEAR(p.pixels, side * side, 0.02 * side * side);
        EXPECT_NEAR(p.x1 - p.x0 + 1, side, 2.0);
        EXPECT_NEAR(p.y1 - p.y0 + 1, side, 2.0);
        EXPECT_NEAR((p.x0 + p.x1 + 1) / 2.0, 160.0, 1.0);
    }
}

// Cameras.gltf: the square [0, 1]^2 turned -45 degrees about x by its node (the quaternion in the
// file), seen by a perspective camera (yfov 0.7) and an orthographic one (ymag 1), both at
// (0.5, 0.5, 3) looking down -Z. Its corners project to pixels computed here.
TEST(GltfModels, FileCamerasSeeTheSquareWhereTheyMust) {
    SKIP_WITHOUT_MODELS();
    const int n = 240;  // square viewport, as the file's aspect ratio 1 asks
    const double c = std::cos(std::numbers::pi / 4);
    const double corners[4][3] = {{0, 0, 0}, {1, 0, 0}, {0, c, -c}, {1, c, -c}};
    const auto to_pixel = [&](double ndc) { return (ndc + 1) / 2 * n; };
    for (const int cam : {0, 1}) {
        SCOPED_TRACE(cam);
        double x0 = 1e9, x1 = -1e9, y0 = 1e9, y1 = -1e9;
        for (const auto& p : corners) {
            const double depth = 3 - p[2];
            const double scale = cam == 0 ? 1 / (depth * std::tan(0.35)) : 1.0;
            const double x = to_pixel((p[0] - 0.5) * scale), y = n - to_pixel((p[1] - 0.5) * scale);
            x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
        }
        ModelSceneOptions o = size(n, n);
        o.camera = std::to_string(cam);
        const Picture p = render("cameras/Cameras.gltf", o);
        // Covered pixel centres lie inside the projected outline.
        EXPECT_NEAR(p.x0, std::ceil(x0 - 0.5), 1);
        EXPECT_NEAR(p.x1, std::floor(x1 - 0.5), 1);
        EXPECT_NEAR(p.y0, std::ceil(y0 - 0.5), 1);
        EXPECT_NEAR(p.y1, std::floor(y1 - 0.5), 1);
    }
    ModelSceneOptions o = size(n, n);
    o.camera = "7";
    const std::string e =
        error_message([&] { load_model_scene(kModels + "cameras/Cameras.gltf", o); });
    EXPECT_NE(e.find("--camera 7: no such camera in the scene (it places 0, 1)"), std::string::npos)
        << e;
}

TEST(GltfModels, EveryBrokenFileFailsWithOneLine) {
    SKIP_WITHOUT_MODELS();
    const std::pair<const char*, const char*> broken[] = {
        {"BoxWithInfinites-glTF-Binary/BoxWithInfinites.glb", "not finite"},
        {"IndexOutOfRange/AllIndicesOutOfRange.gltf", "is out of range"},
        {"IndexOutOfRange/IndexOutOfRange.gltf", "index 255 (element 0) is out of range"},
        {"MissingBin/BoxTextured.gltf", "BoxTextured0.bin: cannot open file"},
        {"RecursiveNodes/RecursiveNodes.gltf", "loops back"},
        {"SchemaFailures/sceneWrongType.gltf", "scene: expected an integer >= 0, got a string"},
        {"TestNoRootNode/NoScene.gltf", "scene: scene 0 does not exist"},
        {"TestNoRootNode/SceneWithoutNodes.gltf", "nothing to draw"},
        {"draco/2CylinderEngine.gltf", "KHR_draco_mesh_compression"},
        {"BoxTextured-glTF-techniqueWebGL/BoxTextured.gltf", "KHR_technique_webgl"},
        {"wrongTypes/badArray.gltf", "meshes[0].primitives: expected an array, got an object"},
        {"wrongTypes/badExtension.gltf", "KHR_texture_transform: expected an object, got a string"},
        {"wrongTypes/badNumber.gltf", "materials[0].normalTexture"},
        {"wrongTypes/badObject.gltf", "pbrMetallicRoughness: expected an object, got an array"},
        {"wrongTypes/badString.gltf", "scenes[0].name: expected a string, got an integer"},
        {"wrongTypes/badUint.gltf", "baseColorTexture.index: expected an integer >= 0, got -1"},
    };
    for (const auto& [file, says] : broken) {
        const std::string path = kModels + file;
        const std::string e = error_message([&] { load_gltf(path); });
        EXPECT_EQ(e.rfind(path, 0), 0u) << e;
        EXPECT_NE(e.find(says), std::string::npos) << e;
        EXPECT_EQ(e.find('\n'), std::string::npos) << e;
    }
}

// A scene file places a whole glTF model as one object: each part's node matrix (the file's
// y-up correction, read here from its JSON) under the object's own transforms.
TEST(GltfModels, SceneFilesPlaceAModelThroughItsNodes) {
    SKIP_WITHOUT_MODELS();
    const std::string gltf = kModels + "BoxTextured-glTF/BoxTextured.gltf";
    const nlohmann::json doc = nlohmann::json::parse(std::ifstream(gltf));
    glm::mat4 node(1.0f);
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) node[c][r] = doc["nodes"][0]["matrix"][c * 4 + r].get<float>();
    const std::string scene =
        write_temp_file("box.json", R"({"objects": [{"mesh": {"file": ")" + gltf +
                                        R"("}, "transforms": [{"translate": [3, 0, 0]}]}]})");
    const Scene s = load_scene(scene);
    ASSERT_EQ(s.objects.size(), 1u);
    glm::mat4 expected = node;
    expected[3] += glm::vec4(3, 0, 0, 0);
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) EXPECT_NEAR(s.objects[0].transform[c][r], expected[c][r], 1e-6);
    EXPECT_TRUE(s.materials[s.objects[0].material].texture != nullptr);
}

// The Asset Generator's point and line modes, with and without indices: 1024 points, and a
// square's outline of 4 segments as LINES (8 corners or indices), LINE_LOOP (4) and LINE_STRIP
// (5, the last back at the first).
TEST(GltfModelsTest, PointAndLineModesLoad) {
    const std::pair<const char*, std::pair<std::size_t, std::size_t>> modes[] = {
        {"00", {0, 1024}}, {"01", {4, 0}}, {"02", {4, 0}}, {"03", {4, 0}},
        {"07", {0, 1024}}, {"08", {4, 0}}, {"09", {4, 0}}, {"10", {4, 0}},
    };
    for (const auto& [n, counts] : modes) {
        const std::string path = kModels + "glTF-Asset-Generator/Mesh_PrimitiveMode/" +
                                 "Mesh_PrimitiveMode_" + n + ".gltf";
        SCOPED_TRACE(path);
        const LoadedModel m = load_gltf(path);
        ASSERT_EQ(m.parts.size(), 1u);
        EXPECT_TRUE(m.parts[0]->triangles.empty());
        EXPECT_TRUE(m.parts[0]->normals.empty());  // none in the file: drawn unlit
        EXPECT_EQ(m.parts[0]->lines.size(), counts.first);
        EXPECT_EQ(m.parts[0]->points.size(), counts.second);
    }
}

}  // namespace
}  // namespace tessera

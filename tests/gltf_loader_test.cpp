// glTF 2.0 input (docs/gltf.md): files written here, byte by byte, with known geometry. What is
// checked is computed from that geometry alone (where a quad must land in pixels under an
// orthographic camera, how many pixels it covers, the colour an unlit surface must have), and
// every malformed file is refused with one line naming the file and what is wrong.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tessera/error.h"
#include "tessera/loaders.h"
#include "tessera/renderer.h"
#include "test_util.h"

namespace tessera {
namespace {

using nlohmann::json;

std::string base64(const std::vector<std::uint8_t>& b) {
    static const char* t = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    for (std::size_t i = 0; i < b.size(); i += 3) {
        const std::uint32_t n = std::uint32_t{b[i]} << 16 |
                                (i + 1 < b.size() ? std::uint32_t{b[i + 1]} << 8 : 0) |
                                (i + 2 < b.size() ? b[i + 2] : 0);
        out += t[n >> 18 & 63];
        out += t[n >> 12 & 63];
        out += i + 1 < b.size() ? t[n >> 6 & 63] : '=';
        out += i + 2 < b.size() ? t[n & 63] : '=';
    }
    return out;
}

// A glTF document under construction: one buffer, views and accessors appended to it.
struct Gltf {
    json doc = {{"asset", {{"version", "2.0"}}}};
    std::vector<std::uint8_t> bin;

    template <typename T>
    int view(const std::vector<T>& values, int stride = 0) {
        while (bin.size() % 4) bin.push_back(0);
        const std::size_t at = bin.size();
        bin.resize(at + values.size() * sizeof(T));
        std::memcpy(bin.data() + at, values.data(), values.size() * sizeof(T));
        json v = {{"buffer", 0}, {"byteOffset", at}, {"byteLength", values.size() * sizeof(T)}};
        if (stride) v["byteStride"] = stride;
        doc["bufferViews"].push_back(v);
        return static_cast<int>(doc["bufferViews"].size() - 1);
    }
    int accessor(int view, int component, std::size_t count, const char* type) {
        json a = {{"componentType", component}, {"count", count}, {"type", type}};
        if (view >= 0) a["bufferView"] = view;
        doc["accessors"].push_back(a);
        return static_cast<int>(doc["accessors"].size() - 1);
    }
    // The buffer as a data URI (default), beside the file, or as a .glb's BIN chunk.
    std::string write_gltf(const std::string& dir, const std::string& name) {
        json d = doc;
        d["buffers"] = {{{"byteLength", bin.size()},
                         {"uri", "data:application/octet-stream;base64," + base64(bin)}}};
        return write_file(dir, name, d.dump());
    }
    std::string write_with_bin(const std::string& dir, const std::string& name) {
        json d = doc;
        d["buffers"] = {{{"byteLength", bin.size()}, {"uri", name + ".bin"}}};
        write_file(dir, name + ".bin", std::string(bin.begin(), bin.end()));
        return write_file(dir, name + ".gltf", d.dump());
    }
    std::string write_glb(const std::string& dir, const std::string& name) {
        json d = doc;
        d["buffers"] = {{{"byteLength", bin.size()}}};
        std::string text = d.dump();
        while (text.size() % 4) text += ' ';
        std::vector<std::uint8_t> b = bin;
        while (b.size() % 4) b.push_back(0);
        std::string out = "glTF";
        const auto u32 = [&](std::uint32_t v) {
            for (int k = 0; k < 4; ++k) out += static_cast<char>(v >> (8 * k) & 255);
        };
        u32(2);
        u32(static_cast<std::uint32_t>(12 + 8 + text.size() + 8 + b.size()));
        u32(static_cast<std::uint32_t>(text.size()));
        u32(0x4E4F534A);
        out += text;
        u32(static_cast<std::uint32_t>(b.size()));
        u32(0x004E4942);
        out.append(b.begin(), b.end());
        return write_file(dir, name, out);
    }
};

constexpr int kFloat = 5126, kU8 = 5121, kU16 = 5123, kU32 = 5125;

// The unit quad [-0.5, 0.5]^2 at z = 0, counter-clockwise seen from +Z, red and unlit; under a
// node translated by (0.25, 0, 0) whose child scales by 0.5, so it covers x in [0, 0.5] and
// y in [-0.25, 0.25]. An orthographic camera (xmag = ymag = 1) at z = 5 looks down -Z.
Gltf quad_file(bool matrix_node = false) {
    Gltf g;
    g.doc["extensionsUsed"] = {"KHR_materials_unlit"};
    g.doc["materials"] = {{{"pbrMetallicRoughness", {{"baseColorFactor", {1, 0, 0, 1}}}},
                           {"extensions", {{"KHR_materials_unlit", json::object()}}}}};
    g.doc["cameras"] = {
        {{"type", "orthographic"},
         {"orthographic", {{"xmag", 1}, {"ymag", 1}, {"znear", 0.1}, {"zfar", 10}}}}};
    json parent = {{"children", {1}}};
    if (matrix_node)
        parent["matrix"] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0.25, 0, 0, 1};
    else
        parent["translation"] = {0.25, 0, 0};
    g.doc["nodes"] = {parent,
                      {{"scale", {0.5, 0.5, 0.5}}, {"mesh", 0}},
                      {{"camera", 0}, {"translation", {0, 0, 5}}}};
    g.doc["scenes"] = {{{"nodes", {0, 2}}}};
    g.doc["scene"] = 0;
    return g;
}

const std::vector<float> kQuad = {-0.5f, -0.5f, 0, 0.5f, -0.5f, 0, 0.5f, 0.5f, 0, -0.5f, 0.5f, 0};

void add_primitive(Gltf& g, int position, int indices, int mode) {
    json p = {{"attributes", {{"POSITION", position}}}, {"material", 0}, {"mode", mode}};
    if (indices >= 0) p["indices"] = indices;
    g.doc["meshes"] = {{{"primitives", {p}}}};
}

// The quad indexed by unsigned bytes: positions are bufferViews[0] and accessors[0] (48 bytes
// at 0), the indices bufferViews[1] and accessors[1] (6 bytes at 48).
void add_quad(Gltf& g) {
    const int position = g.accessor(g.view(kQuad), kFloat, 4, "VEC3");
    const int indices =
        g.accessor(g.view(std::vector<std::uint8_t>{0, 1, 2, 0, 2, 3}), kU8, 6, "SCALAR");
    add_primitive(g, position, indices, 4);
}

struct Coverage {
    int pixels = 0;
    int x0 = 1 << 30, y0 = 1 << 30, x1 = -1, y1 = -1;
    std::uint8_t r = 0, gr = 0, b = 0;  // the colour of the last covered pixel
};

Coverage render_camera(const std::string& path) {
    ModelSceneOptions o;
    o.width = o.height = 200;
    o.camera = "0";
    const Scene s = load_model_scene(path, o);
    Renderer renderer;
    FrameBuffer fb;
    renderer.render(s, fb);
    Coverage c;
    for (int y = 0; y < fb.height; ++y)
        for (int x = 0; x < fb.width; ++x) {
            const std::uint8_t* p = &fb.rgba[(static_cast<std::size_t>(y) * fb.width + x) * 4];
            if (p[0] == 0 && p[1] == 0 && p[2] == 0) continue;
            ++c.pixels;
            c.x0 = std::min(c.x0, x), c.y0 = std::min(c.y0, y);
            c.x1 = std::max(c.x1, x), c.y1 = std::max(c.y1, y);
            c.r = p[0], c.gr = p[1], c.b = p[2];
        }
    return c;
}

// x in [0, 0.5], y in [-0.25, 0.25] under the 200x200 orthographic view of [-1, 1]^2: pixel
// columns 100..149 and rows 75..124 (row 0 at the top), 2500 pixel centres, all red.
void expect_placed_quad(const std::string& path) {
    SCOPED_TRACE(path);
    const Coverage c = render_camera(path);
    EXPECT_EQ(c.pixels, 2500);
    EXPECT_EQ(c.x0, 100);
    EXPECT_EQ(c.x1, 149);
    EXPECT_EQ(c.y0, 75);
    EXPECT_EQ(c.y1, 124);
    EXPECT_EQ(c.r, 255);
    EXPECT_EQ(c.gr, 0);
    EXPECT_EQ(c.b, 0);
}

TEST(GltfLoader, NodeHierarchyPlacesTheQuadWhereTheTransformsSay) {
    const std::string dir = make_temp_dir();
    for (const bool matrix : {false, true}) {
        Gltf g = quad_file(matrix);
        const int pos = g.accessor(g.view(kQuad), kFloat, 4, "VEC3");
        const int idx =
            g.accessor(g.view(std::vector<std::uint16_t>{0, 1, 2, 0, 2, 3}), kU16, 6, "SCALAR");
        add_primitive(g, pos, idx, 4);
        expect_placed_quad(g.write_gltf(dir, matrix ? "matrix.gltf" : "trs.gltf"));
    }
}

TEST(GltfLoader, EveryIndexTypeAndTriangleModeDrawsTheSameQuad) {
    const std::string dir = make_temp_dir();
    struct Case {
        const char* name;
        int mode;
        std::vector<std::uint32_t> indices;  // empty: not indexed
        int component;
    };
    const Case cases[] = {
        {"u8", 4, {0, 1, 2, 0, 2, 3}, kU8},   {"u16", 4, {0, 1, 2, 0, 2, 3}, kU16},
        {"u32", 4, {0, 1, 2, 0, 2, 3}, kU32}, {"strip", 5, {0, 1, 3, 2}, kU16},
        {"fan", 6, {0, 1, 2, 3}, kU8},        {"strip_degenerate", 5, {0, 1, 3, 2, 2}, kU32},
    };
    for (const Case& c : cases) {
        Gltf g = quad_file();
        const int pos = g.accessor(g.view(kQuad), kFloat, 4, "VEC3");
        int idx = -1;
        if (c.component == kU8)
            idx = g.view(std::vector<std::uint8_t>(c.indices.begin(), c.indices.end()));
        else if (c.component == kU16)
            idx = g.view(std::vector<std::uint16_t>(c.indices.begin(), c.indices.end()));
        else
            idx = g.view(c.indices);
        const int acc = g.accessor(idx, c.component, c.indices.size(), "SCALAR");
        add_primitive(g, pos, acc, c.mode);
        expect_placed_quad(g.write_gltf(dir, std::string(c.name) + ".gltf"));
    }
    // Not indexed: the six corners of the two triangles in order.
    Gltf g = quad_file();
    const std::vector<float> corners = {-0.5f, -0.5f, 0, 0.5f, -0.5f, 0, 0.5f,  0.5f, 0,
                                        -0.5f, -0.5f, 0, 0.5f, 0.5f,  0, -0.5f, 0.5f, 0};
    add_primitive(g, g.accessor(g.view(corners), kFloat, 6, "VEC3"), -1, 4);
    expect_placed_quad(g.write_gltf(dir, "plain.gltf"));
}

TEST(GltfLoader, StridesSparseAccessorsAndEveryContainerReadTheSameBytes) {
    const std::string dir = make_temp_dir();
    const auto indices = [](Gltf& g) {
        return g.accessor(g.view(std::vector<std::uint8_t>{0, 1, 2, 0, 2, 3}), kU8, 6, "SCALAR");
    };
    {  // interleaved: each position followed by three floats of something else, 24 bytes apart
        Gltf g = quad_file();
        std::vector<float> v;
        for (int i = 0; i < 4; ++i) {
            for (int k = 0; k < 3; ++k) v.push_back(kQuad[static_cast<std::size_t>(3 * i + k)]);
            for (int k = 0; k < 3; ++k) v.push_back(99.0f);
        }
        const int pos = g.accessor(g.view(v, 24), kFloat, 4, "VEC3");
        add_primitive(g, pos, indices(g), 4);
        expect_placed_quad(g.write_gltf(dir, "stride.gltf"));
    }
    {  // dense data with a wrong corner, put right by a sparse substitution
        Gltf g = quad_file();
        std::vector<float> wrong = kQuad;
        wrong[6] = wrong[7] = 40.0f;
        const int pos = g.accessor(g.view(wrong), kFloat, 4, "VEC3");
        g.doc["accessors"][pos]["sparse"] = {
            {"count", 1},
            {"indices",
             {{"bufferView", g.view(std::vector<std::uint16_t>{2, 0})}, {"componentType", kU16}}},
            {"values", {{"bufferView", g.view(std::vector<float>{0.5f, 0.5f, 0})}}}};
        add_primitive(g, pos, indices(g), 4);
        expect_placed_quad(g.write_gltf(dir, "sparse.gltf"));
    }
    {  // no dense data at all: zeros, every corner substituted
        Gltf g = quad_file();
        const int pos = g.accessor(-1, kFloat, 4, "VEC3");
        g.doc["accessors"][pos]["sparse"] = {
            {"count", 4},
            {"indices",
             {{"bufferView", g.view(std::vector<std::uint8_t>{0, 1, 2, 3})},
              {"componentType", kU8}}},
            {"values", {{"bufferView", g.view(kQuad)}}}};
        add_primitive(g, pos, indices(g), 4);
        expect_placed_quad(g.write_gltf(dir, "sparse_only.gltf"));
    }
    Gltf g = quad_file();
    add_quad(g);
    expect_placed_quad(g.write_with_bin(dir, "external"));
    expect_placed_quad(g.write_glb(dir, "binary.glb"));
}

TEST(GltfLoader, LinesKeepTheirNormalsUnlessOneIsZero) {
    const std::string dir = make_temp_dir();
    for (const bool zero : {false, true}) {
        Gltf g = quad_file();
        const int pos = g.accessor(g.view(kQuad), kFloat, 4, "VEC3");
        std::vector<float> normals = {0, 0, 2, 0, 0, 2, 0, 0, 2, 0, 0, 2};  // unit after loading
        if (zero) normals[3 * 2 + 2] = 0;  // the third vertex's normal is zero
        const int nrm = g.accessor(g.view(normals), kFloat, 4, "VEC3");
        add_primitive(g, pos, -1, 2);  // LINE_LOOP
        g.doc["meshes"][0]["primitives"][0]["attributes"]["NORMAL"] = nrm;
        const LoadedModel m = load_gltf(g.write_gltf(dir, zero ? "zero.gltf" : "unit.gltf"));
        ASSERT_EQ(m.parts.size(), 1u);
        const Mesh& mesh = *m.parts[0];
        EXPECT_EQ(mesh.lines.size(), 4u);
        // A zero normal has no flat stand-in for a line: the lines are drawn unlit, as lines
        // without normals are.
        if (zero) {
            EXPECT_TRUE(mesh.normals.empty());
        } else {
            ASSERT_EQ(mesh.normals.size(), 4u);
            for (const glm::vec3& n : mesh.normals) EXPECT_EQ(n, glm::vec3(0, 0, 1));
        }
    }
}

TEST(GltfLoader, BaseColourIsLinearAndEncodedToSrgb) {
    // Linear 0.5 is sRGB 188 (0.7354 * 255): a fact of the sRGB curve, not of the code.
    const std::string dir = make_temp_dir();
    Gltf g = quad_file();
    g.doc["materials"][0]["pbrMetallicRoughness"]["baseColorFactor"] = {0.5, 0.5, 0.5, 1};
    add_quad(g);
    const Coverage c = render_camera(g.write_gltf(dir, "grey.gltf"));
    EXPECT_EQ(c.pixels, 2500);
    EXPECT_NEAR(c.r, 188, 1);
    EXPECT_NEAR(c.gr, 188, 1);
}

TEST(GltfLoader, SharedMeshesAreOneMeshPlacedTwice) {
    const std::string dir = make_temp_dir();
    Gltf g = quad_file();
    add_quad(g);
    g.doc["nodes"].push_back({{"mesh", 0}, {"translation", {-0.6, 0.5, 0}}});
    g.doc["scenes"][0]["nodes"].push_back(3);
    const LoadedModel m = load_gltf(g.write_gltf(dir, "twice.gltf"));
    ASSERT_EQ(m.parts.size(), 2u);
    EXPECT_EQ(m.parts[0].get(), m.parts[1].get());
    ASSERT_EQ(m.part_transform.size(), 2u);
    EXPECT_EQ(m.part_transform[1][3], glm::vec4(-0.6f, 0.5f, 0.0f, 1.0f));
    EXPECT_EQ(m.part_transform[0][0][0], 0.5f);  // the child's scale, under the parent
    EXPECT_EQ(m.part_transform[0][3], glm::vec4(0.25f, 0.0f, 0.0f, 1.0f));
    ASSERT_EQ(m.cameras.size(), 1u);
    EXPECT_TRUE(m.cameras[0].orthographic);
    // The file's default material is single-sided, but this one is unlit and says nothing:
    // doubleSided false, so back faces may be culled.
    EXPECT_TRUE(m.back_faces_hidden);
}

// KHR_lights_punctual: placed by their nodes; a point light's intensity I becomes equation 3.1's
// c3 = 1 / I (fatt = I / d^2, the inverse-square law); a directional light shines along its
// node's -Z, here turned 90 degrees about +Y so that it travels along -X.
TEST(GltfLoader, PunctualLightsArePlacedByTheirNodes) {
    const std::string dir = make_temp_dir();
    Gltf g = quad_file();
    add_quad(g);
    g.doc["extensionsUsed"].push_back("KHR_lights_punctual");
    g.doc["extensions"]["KHR_lights_punctual"]["lights"] = {
        {{"type", "point"}, {"intensity", 40}, {"color", {1, 0.5, 0.25}}},
        {{"type", "directional"}, {"intensity", 0.5}}};
    const double h = std::sqrt(0.5);
    g.doc["nodes"].push_back(
        {{"translation", {1, 2, 3}}, {"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}});
    g.doc["nodes"].push_back(
        {{"rotation", {0, h, 0, h}}, {"extensions", {{"KHR_lights_punctual", {{"light", 1}}}}}});
    g.doc["scenes"][0]["nodes"] = {0, 2, 3, 4};
    const LoadedModel m = load_gltf(g.write_gltf(dir, "lights.gltf"));
    ASSERT_EQ(m.lights.size(), 2u);
    EXPECT_EQ(m.lights[0].type, LightType::Point);
    EXPECT_EQ(m.lights[0].position, glm::vec3(1, 2, 3));
    EXPECT_EQ(m.lights[0].colour, glm::vec3(1, 0.5f, 0.25f));
    EXPECT_EQ(m.lights[0].attenuation, glm::vec3(0, 0, 1.0f / 40));
    EXPECT_EQ(m.lights[1].type, LightType::Directional);
    EXPECT_NEAR(glm::length(m.lights[1].direction - glm::vec3(-1, 0, 0)), 0.0f, 1e-6f);
    EXPECT_EQ(m.lights[1].colour, glm::vec3(0.5f));
    // The bare-model scene uses the file's lights, with a little ambient light, not the rig.
    ModelSceneOptions o;
    const Scene s = load_model_scene(dir + "/lights.gltf", o);
    ASSERT_EQ(s.lights.size(), 3u);
    EXPECT_EQ(s.lights[0].type, LightType::Ambient);
}

// A spot light: GL's cone at outerConeAngle (0.5 rad = 28.648 degrees), no falloff inside
// (exponent 0), pointing along its node's -Z, here turned 90 degrees about +Y: along -X. An
// inner angle not below the outer one is refused.
TEST(GltfLoader, SpotLightsKeepTheirOuterCone) {
    const std::string dir = make_temp_dir();
    Gltf g = quad_file();
    add_quad(g);
    g.doc["extensionsUsed"].push_back("KHR_lights_punctual");
    g.doc["extensions"]["KHR_lights_punctual"]["lights"] = {
        {{"type", "spot"},
         {"intensity", 10},
         {"spot", {{"innerConeAngle", 0.2}, {"outerConeAngle", 0.5}}}}};
    const double h = std::sqrt(0.5);
    g.doc["nodes"].push_back({{"translation", {1, 2, 3}},
                              {"rotation", {0, h, 0, h}},
                              {"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}});
    g.doc["scenes"][0]["nodes"] = {0, 2, 3};
    const LoadedModel m = load_gltf(g.write_gltf(dir, "spot.gltf"));
    ASSERT_EQ(m.lights.size(), 1u);
    EXPECT_EQ(m.lights[0].type, LightType::Spot);
    EXPECT_EQ(m.lights[0].position, glm::vec3(1, 2, 3));
    EXPECT_NEAR(glm::length(m.lights[0].direction - glm::vec3(-1, 0, 0)), 0.0f, 1e-6f);
    EXPECT_NEAR(m.lights[0].spot_cutoff, 0.5 * 180 / 3.14159265358979, 1e-4);
    EXPECT_EQ(m.lights[0].spot_exponent, 0.0f);
    EXPECT_EQ(m.lights[0].attenuation, glm::vec3(0, 0, 0.1f));

    g.doc["extensions"]["KHR_lights_punctual"]["lights"][0]["spot"]["innerConeAngle"] = 0.6;
    const std::string bad = g.write_gltf(dir, "bad_spot.gltf");
    const std::string msg = error_message([&] { load_gltf(bad); });
    EXPECT_NE(msg.find("lights[0].spot: expected 0 <= innerConeAngle < outerConeAngle <= pi / 2"),
              std::string::npos)
        << msg;
}

// ---- hostile input --------------------------------------------------------------------------

// A valid quad file, then `spoil` applied to it before it is written.
std::string spoiled(const std::string& dir, const std::string& name,
                    const std::function<void(Gltf&)>& spoil, bool glb = false) {
    Gltf g = quad_file();
    add_quad(g);
    spoil(g);
    return glb ? g.write_glb(dir, name) : g.write_gltf(dir, name);
}

void expect_refused(const std::string& path, const std::string& must_say) {
    const std::string e = error_message([&] { load_gltf(path); });
    EXPECT_EQ(e.rfind(path, 0), 0u) << e;
    EXPECT_NE(e.find(must_say), std::string::npos) << e;
    EXPECT_EQ(e.find('\n'), std::string::npos) << e;
}

TEST(GltfHostile, EveryCountIsCheckedAgainstTheBytesPresent) {
    const std::string dir = make_temp_dir();
    expect_refused(
        spoiled(dir, "index.gltf", [](Gltf& g) { g.bin[48 + 2] = 7; }),  // the third index: 7 of 4
        "meshes[0].primitives[0].indices: accessors[1]: index 7 (element 2) is out of "
        "range");
    expect_refused(spoiled(dir, "count.gltf", [](Gltf& g) { g.doc["accessors"][0]["count"] = 5; }),
                   "accessors[0] (meshes[0].primitives[0].attributes.POSITION): the elements: 5 "
                   "elements");
    expect_refused(
        spoiled(dir, "huge.gltf", [](Gltf& g) { g.doc["accessors"][0]["count"] = 2147483647; }),
        "accessors[0]");
    expect_refused(
        spoiled(dir, "view.gltf", [](Gltf& g) { g.doc["bufferViews"][0]["byteLength"] = 4096; }),
        "bufferViews[0] (bytes 0 to 4096) runs past the end of buffers[0]");
    expect_refused(
        spoiled(dir, "stride.gltf", [](Gltf& g) { g.doc["bufferViews"][0]["byteStride"] = 4; }),
        "byteStride 4");
    expect_refused(spoiled(dir, "nan.gltf",
                           [](Gltf& g) {
                               const float nan = std::nanf("");
                               std::memcpy(g.bin.data() + 4, &nan, 4);
                           }),
                   "element 0 has a component that is not finite");
    expect_refused(
        spoiled(dir, "type.gltf", [](Gltf& g) { g.doc["accessors"][0]["type"] = "VEC2"; }),
        "type VEC2, expected VEC3");
    expect_refused(spoiled(dir, "component.gltf",
                           [](Gltf& g) { g.doc["accessors"][1]["componentType"] = kFloat; }),
                   "componentType FLOAT is not allowed here");
    expect_refused(spoiled(dir, "sparse.gltf",
                           [](Gltf& g) {
                               g.doc["accessors"][0]["sparse"] = {
                                   {"count", 1},
                                   {"indices",
                                    {{"bufferView", g.view(std::vector<std::uint8_t>{9})},
                                     {"componentType", kU8}}},
                                   {"values", {{"bufferView", 0}}}};
                           }),
                   "sparse index 9 is out of range (count 4)");
    expect_refused(spoiled(dir, "noposition.gltf",
                           [](Gltf& g) {
                               g.doc["meshes"][0]["primitives"][0]["attributes"] = {{"NORMAL", 0}};
                           }),
                   "meshes[0].primitives[0].attributes: no POSITION");
}

TEST(GltfHostile, StructureAndContainerErrorsNameWhatIsWrong) {
    const std::string dir = make_temp_dir();
    expect_refused(write_file(dir, "one.glb", "g"), "at least 20 bytes");
    {
        const std::string path = spoiled(
            dir, "cut.glb", [](Gltf&) {}, true);
        std::string bytes;
        {
            std::ifstream in(path, std::ios::binary);
            bytes.assign(std::istreambuf_iterator<char>(in), {});
        }
        write_file(dir, "cut.glb", bytes.substr(0, bytes.size() - 8));
        expect_refused(path, "the header says");
    }
    expect_refused(spoiled(dir, "loop.gltf", [](Gltf& g) { g.doc["nodes"][1]["children"] = {0}; }),
                   "nodes[0]: the node hierarchy loops back to nodes[0]");
    expect_refused(
        spoiled(dir, "draco.gltf",
                [](Gltf& g) { g.doc["extensionsRequired"] = {"KHR_draco_mesh_compression"}; }),
        "extensionsRequired[0]: the file requires \"KHR_draco_mesh_compression\"");
    expect_refused(
        spoiled(dir, "wrongtype.gltf", [](Gltf& g) { g.doc["nodes"][1]["mesh"] = "zero"; }),
        "nodes[1].mesh: expected an integer >= 0, got a string");
    expect_refused(spoiled(dir, "negative.gltf", [](Gltf& g) { g.doc["nodes"][1]["mesh"] = -1; }),
                   "nodes[1].mesh: expected an integer >= 0, got -1");
    expect_refused(spoiled(dir, "nomesh.gltf", [](Gltf& g) { g.doc["nodes"][1]["mesh"] = 3; }),
                   "nodes[1].mesh: mesh 3 does not exist");
    expect_refused(write_file(dir, "notjson.gltf", "{\"asset\": "), "not valid JSON");
    expect_refused(spoiled(dir, "deep.gltf",
                           [](Gltf& g) {
                               // 2000 nodes, each the child of the one before: a deep chain, not
                               // a loop.
                               for (int i = 3; i < 2003; ++i) {
                                   g.doc["nodes"].push_back(json::object());
                                   g.doc["nodes"][i - 1]["children"] = {i};
                               }
                               g.doc["scenes"][0]["nodes"] = {2};
                           }),
                   "the node hierarchy is more than 1024 levels deep");
    {
        Gltf g = quad_file();
        add_primitive(g, g.accessor(g.view(kQuad), kFloat, 4, "VEC3"), -1, 4);
        const std::string path = g.write_with_bin(dir, "nobin");
        std::filesystem::remove(dir + "/nobin.bin");
        expect_refused(path, "nobin.bin: cannot open file");
    }
    {
        const std::string sub = dir + "/inner";
        write_file(dir, "secret.bin", std::string(48, '\0'));
        Gltf g = quad_file();
        add_primitive(g, g.accessor(g.view(kQuad), kFloat, 4, "VEC3"), -1, 4);
        json d = g.doc;
        d["buffers"] = {{{"byteLength", 48}, {"uri", "../secret.bin"}}};
        const std::string path = write_file(sub, "climb.gltf", d.dump());
        const std::string e = error_message([&] { load_gltf(path); });
        EXPECT_NE(e.find("outside the glTF file's folder"), std::string::npos) << e;
    }
}

}  // namespace
}  // namespace tessera

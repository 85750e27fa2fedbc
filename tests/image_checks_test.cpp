// What rendered images show, against values computed here: a written PNG read back with libpng
// (orientation, channels), the texture modes on a one-texel texture, an MTL's map_Kd, flat
// shading under a point light with a specular term (equation 3.2 at the centroid), and the CLI's
// flags drawing the same image as the scene options they override.
#include <gtest/gtest.h>
#include <png.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "tessera/loaders.h"
#include "tessera/renderer.h"
#include "test_util.h"

namespace tessera {
namespace {

// A PNG read with libpng's simplified API as RGBA8, row 0 at the top.
std::vector<std::uint8_t> read_png(const std::string& path, int& w, int& h) {
    png_image image{};
    image.version = PNG_IMAGE_VERSION;
    if (!png_image_begin_read_from_file(&image, path.c_str())) return {};
    image.format = PNG_FORMAT_RGBA;
    std::vector<std::uint8_t> pixels(PNG_IMAGE_SIZE(image));
    if (!png_image_finish_read(&image, nullptr, pixels.data(), 0, nullptr)) return {};
    w = static_cast<int>(image.width);
    h = static_cast<int>(image.height);
    return pixels;
}

std::uint8_t quantize(double c) {
    return static_cast<std::uint8_t>(std::floor(std::clamp(c, 0.0, 1.0) * 255.0 + 0.5));
}

TEST(ImageChecks, AWrittenPngReadsBackPixelForPixel) {
    FrameBuffer fb;
    fb.width = 7;
    fb.height = 5;
    for (int y = 0; y < fb.height; ++y)
        for (int x = 0; x < fb.width; ++x)
            for (const int v : {x * 30, y * 50, (x + y) * 17, 255 - x * y})
                fb.rgba.push_back(static_cast<std::uint8_t>(v));
    const std::string path = make_temp_dir() + "/out.png";
    write_png(fb, path);
    int w = 0, h = 0;
    const std::vector<std::uint8_t> back = read_png(path, w, h);
    ASSERT_EQ(w, 7);
    ASSERT_EQ(h, 5);
    EXPECT_EQ(back, fb.rgba);  // row 0 first, R G B A in that order
}

// A screen-filling quad, unlit (no normals: colour = Ia ka Od with Ia = 1), vertex colour c,
// textured with one texel t under `mode`.
FrameBuffer textured_quad(TextureMode mode, glm::vec4 c, std::array<std::uint8_t, 4> t) {
    Scene s;
    s.width = 16;
    s.height = 12;
    s.camera = look_at({0, 0, 2}, {0, 0, 0}, {0, 1, 0}, 90.0f, 16.0f / 12.0f, 0.5f, 10.0f);
    Light ambient;
    ambient.type = LightType::Ambient;
    ambient.colour = glm::vec3(1.0f);
    s.lights = {ambient};
    s.materials[0].texture = Texture::create("t", 1, 1, {t[0], t[1], t[2], t[3]});
    s.materials[0].sampler.mode = mode;
    auto mesh = std::make_shared<Mesh>();
    mesh->positions = {{-4, -4, 0}, {4, -4, 0}, {4, 4, 0}, {-4, 4, 0}};
    mesh->colours.assign(4, c);
    mesh->texcoords = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    mesh->triangles = {Triangle{{0, 1, 2}}, Triangle{{0, 2, 3}}};
    s.objects.push_back({"quad", mesh, glm::mat4(1.0f), 0});
    Renderer r;
    FrameBuffer fb;
    r.render(s, fb);
    return fb;
}

void expect_every_pixel(const FrameBuffer& fb, std::array<double, 3> rgb, const char* what) {
    for (std::size_t i = 0; i < fb.rgba.size(); i += 4)
        for (int k = 0; k < 3; ++k)
            ASSERT_NEAR(fb.rgba[i + k], quantize(rgb[k]), 1) << what << ", channel " << k;
}

TEST(ImageChecks, TextureModesCombineAsDocumented) {
    const glm::vec4 c(0.5f, 0.25f, 1.0f, 1.0f);
    const std::array<std::uint8_t, 4> t{200, 100, 50, 64};
    const double tr = 200 / 255.0, tg = 100 / 255.0, tb = 50 / 255.0, ta = 64 / 255.0;
    expect_every_pixel(textured_quad(TextureMode::Off, c, t), {0.5, 0.25, 1.0}, "off");
    expect_every_pixel(textured_quad(TextureMode::Replace, c, t), {tr, tg, tb}, "replace");
    expect_every_pixel(textured_quad(TextureMode::Blend, c, t), {0.5 * tr, 0.25 * tg, tb}, "blend");
    expect_every_pixel(textured_quad(TextureMode::Decal, c, t),
                       {0.5 + (tr - 0.5) * ta, 0.25 + (tg - 0.25) * ta, 1.0 + (tb - 1.0) * ta},
                       "decal");
}

TEST(ImageChecks, MtlMapKdTexturesTheModel) {
    const std::string dir = make_temp_dir();
    FrameBuffer texel;
    texel.width = texel.height = 1;
    texel.rgba = {40, 160, 220, 255};
    write_png(texel, dir + "/t.png");
    write_file(dir, "m.mtl", "newmtl m\nKd 1 1 1\nmap_Kd t.png\n");
    const LoadedModel model = load_obj(write_file(
        dir, "m.obj",
        "mtllib m.mtl\nv -4 -4 0\nv 4 -4 0\nv 4 4 0\nv -4 4 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
        "vn 0 0 1\nusemtl m\nf 1/1/1 2/2/1 3/3/1 4/4/1\n"));
    ASSERT_EQ(model.materials.size(), 1u);
    ASSERT_NE(model.materials[0].texture, nullptr);
    Scene s;
    s.width = 16;
    s.height = 12;
    s.camera = look_at({0, 0, 2}, {0, 0, 0}, {0, 1, 0}, 90.0f, 16.0f / 12.0f, 0.5f, 10.0f);
    Light ambient;
    ambient.type = LightType::Ambient;
    ambient.colour = glm::vec3(1.0f);
    s.lights = {ambient};
    s.materials = {model.materials[0]};
    s.objects.push_back({"m", model.parts[0], glm::mat4(1.0f), 0});
    Renderer r;
    FrameBuffer fb;
    r.render(s, fb);
    // Od = Kd = 1 and only ambient light of 1: the lit colour is 1, times the texel.
    expect_every_pixel(fb, {40 / 255.0, 160 / 255.0, 220 / 255.0}, "map_Kd");
}

// Flat shading lights a triangle once, at its centroid with its face normal (equation 3.2,
// thesis profile: Phong's R.V, attenuation clamped at 1).
TEST(ImageChecks, FlatShadingWithAPointLightAndSpecularIsEquation32AtTheCentroid) {
    Scene s;
    s.width = 32;
    s.height = 24;
    const glm::dvec3 eye(0, 0, 3), light(0.5, 0.5, 1.0);
    s.camera = look_at(glm::vec3(eye), {0, 0, 0}, {0, 1, 0}, 60.0f, 32.0f / 24.0f, 0.5f, 10.0f);
    s.options.shading = Shading::Flat;
    Light ambient, point;
    ambient.type = LightType::Ambient;
    ambient.colour = glm::vec3(0.1f);
    point.type = LightType::Point;
    point.position = glm::vec3(light);
    point.colour = glm::vec3(0.7f);
    point.specular = glm::vec3(0.9f);
    point.attenuation = {1.0f, 0.0f, 0.0f};
    s.lights = {ambient, point};
    Material& m = s.materials[0];
    m.ka = 1.0f;
    m.kd = 0.8f;
    m.ks = 0.6f;
    m.n = 10.0f;
    m.od = {0.9f, 0.5f, 0.2f};
    m.os = {1.0f, 1.0f, 1.0f};
    auto mesh = std::make_shared<Mesh>();
    mesh->positions = {{-1, -1, 0}, {1, -1, 0}, {0, 1, 0}};
    mesh->normals.assign(3, glm::vec3(0, 0, 1));
    mesh->triangles = {Triangle{{0, 1, 2}}};
    s.objects.push_back({"tri", mesh, glm::mat4(1.0f), 0});
    Renderer r;
    FrameBuffer fb;
    r.render(s, fb);

    const glm::dvec3 centroid(0.0, -1.0 / 3.0, 0.0), n(0, 0, 1);
    const glm::dvec3 l = glm::normalize(light - centroid), v = glm::normalize(eye - centroid);
    const glm::dvec3 refl = 2.0 * glm::dot(n, l) * n - l;
    const double diffuse = std::max(glm::dot(n, l), 0.0);
    const double specular = std::pow(std::max(glm::dot(refl, v), 0.0), 10.0);
    ASSERT_GT(specular, 0.01);  // the highlight is in the term being checked
    std::array<double, 3> expected{};
    const double od[3] = {0.9, 0.5, 0.2};
    for (int k = 0; k < 3; ++k)
        expected[k] = 0.1 * od[k] + 0.7 * 0.8 * od[k] * diffuse + 0.9 * 0.6 * specular;
    int covered = 0;
    for (std::size_t i = 0; i < fb.rgba.size(); i += 4) {
        if (fb.rgba[i] == 0 && fb.rgba[i + 1] == 0 && fb.rgba[i + 2] == 0) continue;
        ++covered;
        for (int k = 0; k < 3; ++k) ASSERT_NEAR(fb.rgba[i + k], quantize(expected[k]), 1) << k;
    }
    EXPECT_GT(covered, 80);  // the triangle covers about 97 pixels
}

// The CLI's flags: each draws what the scene option it overrides draws, and not the default.
std::vector<std::uint8_t> cli_image(const std::string& scene_json, const std::string& flags) {
    static int n = 0;
    const std::string dir = make_temp_dir();
    const std::string scene = write_file(dir, "s.json", scene_json);
    const std::string png = dir + "/o" + std::to_string(n++) + ".png";
    const std::string cmd = std::string(TESSERA_CLI) + " render " + scene + " " + flags + " -o " +
                            png + " >/dev/null 2>&1";
    EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
    int w = 0, h = 0;
    return read_png(png, w, h);
}

TEST(ImageChecks, CliFlagsDrawWhatTheirSceneOptionsDraw) {
    const auto scene = [](const std::string& options, const std::string& texture) {
        return R"({"viewport": {"width": 48, "height": 36},
          "camera": {"look_at": {"eye": [0, 1.5, 3], "target": [0, 0, 0]}},
          "lights": [{"type": "ambient", "colour": [0.2, 0.2, 0.2]},
                     {"type": "point", "position": [2, 2, 2], "colour": [0.8, 0.8, 0.8]}],
          "textures": [{"name": "t", "procedural": "checker", "size": 64)" +
               texture + R"(}],
          "materials": [{"name": "m", "texture": "t", "ks": 0.5, "n": 20}],
          "objects": [{"mesh": {"generator": "sphere"}, "material": "m"},
                      {"mesh": {"generator": "plane"}, "material": "m",
                       "transforms": [{"rotate_x": -80}, {"scale": 3}, {"translate": [0, -1, 0]}]}],
          "options": {)" +
               options + "}}";
    };
    Renderer renderer;
    FrameBuffer plain_fb;
    renderer.render(parse_scene(scene("", ""), "s.json", "."), plain_fb);
    const std::vector<std::uint8_t> plain(plain_fb.rgba.begin(), plain_fb.rgba.end());
    ASSERT_FALSE(plain.empty());
    const std::pair<std::string, std::pair<std::string, std::string>> cases[] = {
        {"--shading flat", {R"("shading": "flat")", ""}},
        {"--shading phong", {R"("shading": "phong")", ""}},
        {"--cull front", {R"("cull": "front")", ""}},
        {"--depth-func greater", {R"("depth_func": "greater")", ""}},
        {"--antialias abuffer8", {R"("antialias": "abuffer8")", ""}},
        {"--interpolation affine", {R"("interpolation": "affine")", ""}},
        {"--profile gl", {R"("profile": "gl")", ""}},
        {"--chunk-size 8 --threads 1", {R"("chunk_size": 8, "threads": 1)", ""}},
        {"--filter nearest", {"", R"(, "filter": "nearest")"}},
        {"--lod primitive", {"", R"(, "lod": "primitive")"}},
    };
    for (const auto& [flags, option] : cases) {
        SCOPED_TRACE(flags);
        const std::vector<std::uint8_t> by_flag = cli_image(scene("", ""), flags);
        // The option's image rendered here, through the library.
        Renderer r;
        FrameBuffer by_option;
        r.render(parse_scene(scene(option.first, option.second), "s.json", "."), by_option);
        EXPECT_EQ(by_flag, by_option.rgba);
        // Chunk size and thread count never change the image; every other flag does here.
        if (flags.rfind("--chunk-size", 0) == 0)
            EXPECT_EQ(by_flag, plain);
        else
            EXPECT_NE(by_flag, plain);
    }
    int w = 0, h = 0;
    const std::string dir = make_temp_dir();
    const std::string png = dir + "/sized.png";
    ASSERT_EQ(std::system((std::string(TESSERA_CLI) + " render " +
                           write_file(dir, "s.json", scene("", "")) +
                           " --width 20 --height 10 -o " + png + " >/dev/null")
                              .c_str()),
              0);
    read_png(png, w, h);
    EXPECT_EQ(w, 20);
    EXPECT_EQ(h, 10);
}

}  // namespace
}  // namespace tessera

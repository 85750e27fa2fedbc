// Environment maps (raster/environment_map.h): a mirror sphere under a parallel camera shows the
// sphere map as GL_SPHERE_MAP defines it, texel for texel, at the level of detail its constant
// derivatives give; mirror quads show the cube-map face and texel of OpenGL's table 3.21,
// evaluated here from the faces' axis vectors; reflectivity mixes; the image is the same for
// every thread count and chunk size; and the scene keys' refusals.
#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "pixel_scene.h"
#include "scene/environment_read.h"
#include "tessera/tessera.h"
#include "test_util.h"

namespace tessera {
namespace {

// Parallel camera looking along -d (its VPN d), window [-h, h]^2, w x w pixels, lit by an
// ambient light of 1 alone.
Scene parallel_scene(int w, float h, glm::vec3 d, glm::vec3 up) {
    Scene s = window_scene::pixel_scene(w, w);
    s.camera.vpn = d;
    s.camera.vup = up;
    s.camera.prp = {0, 0, 10};
    s.camera.umin = s.camera.vmin = -h;
    s.camera.umax = s.camera.vmax = h;
    return s;
}

// A material mirroring `map`, its surface colour `od` lit by the ambient light alone.
std::uint32_t add_mirror(Scene& s, std::shared_ptr<EnvironmentMap> map, glm::vec3 od) {
    Material m;
    m.od = od;
    m.ka = 1.0f;
    m.kd = 0.0f;
    m.environment = std::move(map);
    s.materials.push_back(m);
    return static_cast<std::uint32_t>(s.materials.size() - 1);
}

glm::dvec3 pixel(const FrameBuffer& fb, int x, int y) {
    const std::uint8_t* p = &fb.rgba[(static_cast<std::size_t>(y) * fb.width + x) * 4];
    return {p[0], p[1], p[2]};
}

// ---- (a) the sphere map's definition ----

constexpr int kSphereTexels = 64;

// The sphere map's texel (i, j), j counted from the bottom: smooth ramps and a ripple.
glm::dvec3 sphere_texel(int i, int j) {
    return {4.0 * i + 2.0, 4.0 * j + 2.0,
            std::round(128.0 + 100.0 * std::sin(2.0 * M_PI * (i + 2 * j) / 32.0))};
}

std::shared_ptr<const Texture> sphere_texture() {
    std::vector<std::uint8_t> rgba;
    for (int r = 0; r < kSphereTexels; ++r)  // the file's top row first
        for (int i = 0; i < kSphereTexels; ++i) {
            const glm::dvec3 c = sphere_texel(i, kSphereTexels - 1 - r);
            rgba.insert(rgba.end(), {std::uint8_t(c.r), std::uint8_t(c.g), std::uint8_t(c.b), 255});
        }
    return Texture::create("sphere map", kSphereTexels, kSphereTexels, rgba);
}

// OpenGL's GL_LINEAR at (s, t), clamp to edge, in double.
glm::dvec3 bilinear(double s, double t) {
    const double x = s * kSphereTexels - 0.5, y = t * kSphereTexels - 0.5;
    const int i0 = int(std::floor(x)), j0 = int(std::floor(y));
    const double a = x - i0, b = y - j0;
    const auto at = [](int i, int j) {
        return sphere_texel(std::clamp(i, 0, kSphereTexels - 1),
                            std::clamp(j, 0, kSphereTexels - 1));
    };
    return (1 - a) * (1 - b) * at(i0, j0) + a * (1 - b) * at(i0 + 1, j0) +
           (1 - a) * b * at(i0, j0 + 1) + a * b * at(i0 + 1, j0 + 1);
}

constexpr int kSphereView = 160;      // pixels a side
constexpr float kSphereHalf = 1.25f;  // the window's half-width, world units: the disc is 128 px

Scene mirror_sphere(std::shared_ptr<EnvironmentMap> map) {
    Scene s = parallel_scene(kSphereView, kSphereHalf, {0, 0, 1}, {0, 1, 0});
    const std::uint32_t m = add_mirror(s, std::move(map), glm::vec3(0.0f));
    s.objects.push_back(
        {"ball", std::make_shared<Mesh>(make_sphere(1.0f, 128, 256)), glm::mat4(1.0f), m});
    return s;
}

// The world (x, y) of pixel (px, py)'s centre, image row 0 at the top.
glm::dvec2 world_xy(int px, int py) {
    return {-kSphereHalf + 2.0 * kSphereHalf * (px + 0.5) / kSphereView,
            kSphereHalf - 2.0 * kSphereHalf * (py + 0.5) / kSphereView};
}

TEST(EnvironmentMap, MirrorSphereUnderParallelCameraShowsTheSphereMap) {
    // The mirror ball's point (x, y) has normal (x, y, nz): r = (2 nz x, 2 nz y, 2 nz^2 - 1),
    // m = 4 nz and (s, t) = ((x + 1) / 2, (y + 1) / 2), GL_SPHERE_MAP's inverse. The disc is 128
    // pixels across a 64-texel map: magnified, GL_LINEAR of level 0.
    auto map = std::make_shared<EnvironmentMap>();
    map->kind = EnvironmentKind::Sphere;
    map->faces[0] = sphere_texture();
    map->sampler.wrap_s = map->sampler.wrap_t = TextureWrap::Clamp;
    const Scene s = mirror_sphere(map);
    Renderer r;
    FrameBuffer fb;
    const Stats& st = r.render(s, fb);
    double worst = 0;
    int checked = 0;
    for (int py = 0; py < kSphereView; ++py)
        for (int px = 0; px < kSphereView; ++px) {
            const glm::dvec2 p = world_xy(px, py);
            if (glm::dot(p, p) > 0.95 * 0.95) continue;  // the tessellated outline lies outside
            const glm::dvec3 want = bilinear((p.x + 1) / 2, (p.y + 1) / 2);
            const glm::dvec3 got = pixel(fb, px, py);
            for (int k = 0; k < 3; ++k) worst = std::max(worst, std::abs(got[k] - want[k]));
            ++checked;
        }
    EXPECT_GT(checked, 11000);
    // Rounding to 8 bits (0.5) and the interpolated normals' error across 96 x 192 facets
    // times the ripple's slope (at most 20 a texel): measured 0.6 (128 x 256 facets).
    EXPECT_LE(worst, 1.0);
    EXPECT_GE(st.pixels_reflected, std::uint64_t(checked));
    EXPECT_GT(st.texels_fetched, 4 * std::uint64_t(checked) - 1);
}

// One BC1 block of the colour (r5, g6, b5), every index 0.
std::vector<std::uint8_t> bc1_constant(int r5, int g6, int b5) {
    const int c = (r5 << 11) | (g6 << 5) | b5;
    return {std::uint8_t(c & 255),
            std::uint8_t(c >> 8),
            std::uint8_t(c & 255),
            std::uint8_t(c >> 8),
            0,
            0,
            0,
            0};
}

// Level l's colour (RGB565, widened by repeating high bits as S3TC decodes it).
glm::ivec3 level_565(int l) { return {(l * 4) & 31, 63 - 8 * l, (l % 2) * 31}; }
glm::dvec3 level_colour(int l) {
    const glm::ivec3 c = level_565(l);
    return {(c.r << 3) | (c.r >> 2), (c.g << 2) | (c.g >> 4), (c.b << 3) | (c.b >> 2)};
}

// How far lambda may stray from log2(rho): the facets' renormalized normals differ from the
// sphere's in their derivative to first order in the facet's size (pi / 128 here), growing
// with the distance from the disc's centre: within 0.8 of the radius 0.035 is exceeded.
constexpr double kLodError = 0.05;

TEST(EnvironmentMap, SphereMapLevelOfDetailIsTheLookupCoordinatesDerivative) {
    // (s, t) is affine across the disc, ds/dx = 1 / 128 pixels; a 256-texel map gives
    // rho = 2, and with lod_bias b the trilinear blend of levels floor(1 + b) and the next by
    // frac(1 + b). Each level is one colour of its own (BC1 blocks given level by level).
    constexpr int n = 256;
    std::vector<std::vector<std::uint8_t>> levels;
    for (int l = 0, w = n; w >= 1; ++l, w = std::max(1, w / 2)) {
        std::vector<std::uint8_t> lv;
        const int blocks = ((w + 3) / 4) * ((w + 3) / 4);
        for (int b = 0; b < blocks; ++b) {
            const glm::ivec3 c = level_565(l);
            const auto block = bc1_constant(c.r, c.g, c.b);
            lv.insert(lv.end(), block.begin(), block.end());
        }
        levels.push_back(lv);
        if (w == 1) break;
    }
    auto map = std::make_shared<EnvironmentMap>();
    map->kind = EnvironmentKind::Sphere;
    map->faces[0] = Texture::from_blocks("levels", TextureFormat::BC1, n, n, levels);
    map->sampler.wrap_s = map->sampler.wrap_t = TextureWrap::Clamp;
    for (const float bias : {0.0f, 0.3f, 1.6f}) {
        map->sampler.lod_bias = bias;
        const Scene s = mirror_sphere(map);
        Renderer r;
        FrameBuffer fb;
        r.render(s, fb);
        // Each channel's range over lambda' within kLodError of lambda = log2(rho) + bias.
        const double lambda = std::log2(n / 128.0) + bias;
        glm::dvec3 lo(1e9), hi(-1e9);
        for (int k = -20; k <= 20; ++k) {
            const double l = lambda + kLodError * k / 20.0;
            const int l0 = int(std::floor(l));
            const double f = l - l0;
            const glm::dvec3 c = (1 - f) * level_colour(l0) + f * level_colour(l0 + 1);
            lo = glm::min(lo, c);
            hi = glm::max(hi, c);
        }
        int outside = 0, checked = 0;
        for (int py = 0; py < kSphereView; ++py)
            for (int px = 0; px < kSphereView; ++px) {
                const glm::dvec2 p = world_xy(px, py);
                if (glm::dot(p, p) > 0.8 * 0.8) continue;
                const glm::dvec3 got = pixel(fb, px, py);
                ++checked;
                for (int k = 0; k < 3; ++k) outside += got[k] < lo[k] - 1 || got[k] > hi[k] + 1;
            }
        EXPECT_GT(checked, 8000);
        EXPECT_EQ(outside, 0) << "lod_bias " << bias;
    }
}

// ---- (b), (c) cube maps ----

constexpr int kFace = 7;  // texels a side: odd, so a face's centre is a texel's centre

// Face f's texel in column i, row k from the face's top (t = 0).
glm::dvec3 cube_texel(int f, int i, int k) { return {30.0 * f + 20, 32.0 * i + 16, 32.0 * k + 16}; }

std::shared_ptr<EnvironmentMap> cube_map() {
    auto map = std::make_shared<EnvironmentMap>();
    map->kind = EnvironmentKind::Cube;
    for (int f = 0; f < 6; ++f) {
        std::vector<std::uint8_t> rgba;
        for (int k = 0; k < kFace; ++k)
            for (int i = 0; i < kFace; ++i) {
                const glm::dvec3 c = cube_texel(f, i, k);
                rgba.insert(rgba.end(),
                            {std::uint8_t(c.r), std::uint8_t(c.g), std::uint8_t(c.b), 255});
            }
        map->faces[std::size_t(f)] = Texture::create("face", kFace, kFace, rgba);
    }
    map->sampler.filter = TextureFilter::Nearest;
    map->sampler.wrap_s = map->sampler.wrap_t = TextureWrap::Clamp;
    return map;
}

// Each face's major axis and its s and t axes, OpenGL 2.1 table 3.21 as vectors:
// s = (r.S / |r.M| + 1) / 2, t = (r.T / |r.M| + 1) / 2.
struct FaceAxes {
    glm::dvec3 major, s, t;
};
const FaceAxes kAxes[6] = {
    {{1, 0, 0}, {0, 0, -1}, {0, -1, 0}}, {{-1, 0, 0}, {0, 0, 1}, {0, -1, 0}},
    {{0, 1, 0}, {1, 0, 0}, {0, 0, 1}},   {{0, -1, 0}, {1, 0, 0}, {0, 0, -1}},
    {{0, 0, 1}, {1, 0, 0}, {0, -1, 0}},  {{0, 0, -1}, {-1, 0, 0}, {0, -1, 0}}};

glm::vec3 up_for(const glm::dvec3& d) {
    return std::abs(d.y) > 0.5 ? glm::vec3(0, 0, 1) : glm::vec3(0, 1, 0);
}

// A mirror square of half-size 3 at distance 2 along -d, facing +d (towards the camera).
void add_mirror_quad(Scene& s, std::uint32_t material, const glm::dvec3& d) {
    const glm::vec3 n(d), up = up_for(d), a = glm::normalize(glm::cross(up, n)),
                          b = glm::cross(n, a);
    glm::mat4 m(1.0f);
    m[0] = glm::vec4(3.0f * a, 0);
    m[1] = glm::vec4(3.0f * b, 0);
    m[2] = glm::vec4(n, 0);
    m[3] = glm::vec4(-2.0f * n, 1);
    s.objects.push_back({"mirror", std::make_shared<Mesh>(make_plane(2, 2)), m, material});
}

TEST(EnvironmentMap, MirrorQuadShowsTheCubeFaceAndTexelOfTable321) {
    constexpr int w = 64;
    for (int f = 0; f < 6; ++f) {
        const glm::dvec3 d = kAxes[f].major;
        Scene s;
        s.width = s.height = w;
        s.camera = look_at({0, 0, 0}, -glm::vec3(d), up_for(d), 60.0f, 1.0f, 0.5f, 20.0f);
        Light ambient;
        ambient.type = LightType::Ambient;
        s.lights = {ambient};
        add_mirror_quad(s, add_mirror(s, cube_map(), glm::vec3(0.0f)), d);
        Renderer r;
        FrameBuffer fb;
        r.render(s, fb);
        // The eye ray through each pixel centre, mirrored about d.
        const glm::dvec3 fwd = -d, up0(up_for(d)), right = glm::normalize(glm::cross(fwd, up0));
        const glm::dvec3 up = glm::cross(right, fwd);
        const double tan_half = std::tan(M_PI / 6);
        int checked = 0, wrong = 0;
        for (int py = 0; py < w; ++py)
            for (int px = 0; px < w; ++px) {
                const double x = (2.0 * (px + 0.5) / w - 1) * tan_half;
                const double y = (1 - 2.0 * (py + 0.5) / w) * tan_half;
                const glm::dvec3 e = glm::normalize(fwd + x * right + y * up);
                const glm::dvec3 rv = e - 2 * glm::dot(e, d) * d;
                ASSERT_GT(glm::dot(rv, d),
                          std::max({std::abs(rv.x), std::abs(rv.y), std::abs(rv.z)}) - 1e-12);
                const double ss = (glm::dot(rv, kAxes[f].s) / glm::dot(rv, d) + 1) / 2 * kFace;
                const double tt = (glm::dot(rv, kAxes[f].t) / glm::dot(rv, d) + 1) / 2 * kFace;
                const auto near_edge = [](double v) { return std::abs(v - std::round(v)) < 1e-3; };
                if (near_edge(ss) || near_edge(tt)) continue;
                const glm::dvec3 want = cube_texel(f, int(ss), int(tt));
                ++checked;
                if (pixel(fb, px, py) != want) ++wrong;
            }
        EXPECT_GT(checked, w * w - 200) << "face " << f;
        EXPECT_EQ(wrong, 0) << "face " << f;
    }
}

TEST(EnvironmentMap, AxisAlignedReflectionsReachEachFaceCentreAndReflectivityMixes) {
    // Under a parallel camera looking along -d a mirror facing it reflects d exactly at every
    // pixel: the centre texel (3, 3) of face d. With reflectivity 1/2 the pixel is half that
    // and half the surface's own colour. Anti-aliased, through the fragment path's shading.
    const glm::vec3 od(0.2f, 0.6f, 1.0f);
    for (int f = 0; f < 6; ++f) {
        const glm::dvec3 d = kAxes[f].major;
        for (const float k : {1.0f, 0.5f})
            for (const Antialias aa : {Antialias::None, Antialias::ABuffer8}) {
                Scene s = parallel_scene(32, 1.0f, glm::vec3(d), up_for(d));
                s.options.antialias = aa;  // the opaque path, and the fragment path's
                auto map = cube_map();
                map->reflectivity = k;
                add_mirror_quad(s, add_mirror(s, map, od), d);
                // The quad sits at -2 d; move the view volume's VRP there.
                s.camera.vrp = -2.0f * glm::vec3(d);
                Renderer r;
                FrameBuffer fb;
                r.render(s, fb);
                const glm::dvec3 want =
                    double(k) * cube_texel(f, 3, 3) + (1.0 - k) * 255.0 * glm::dvec3(od);
                int wrong = 0;
                for (int py = 0; py < 32; ++py)
                    for (int px = 0; px < 32; ++px) {
                        const glm::dvec3 got = pixel(fb, px, py);
                        for (int c = 0; c < 3; ++c) wrong += std::abs(got[c] - want[c]) > 0.51;
                    }
                EXPECT_EQ(wrong, 0)
                    << "face " << f << " reflectivity " << k << " " << to_string(aa);
            }
    }
}

// ---- (d) the same image for every thread count and chunk size ----

TEST(EnvironmentMap, SameBitsForEveryThreadCountChunkSizeAndPath) {
    auto sphere = std::make_shared<EnvironmentMap>();
    sphere->kind = EnvironmentKind::Sphere;
    sphere->faces[0] = sphere_texture();
    sphere->sampler.wrap_s = sphere->sampler.wrap_t = TextureWrap::Clamp;
    Scene s;
    s.width = 96;
    s.height = 80;
    s.camera = look_at({0.5f, 1.0f, 4.0f}, {0, 0, 0}, {0, 1, 0}, 45.0f, 1.2f, 0.5f, 20.0f);
    Light l;
    l.type = LightType::Directional;
    l.direction = {-0.3f, -1.0f, -0.5f};
    s.lights = {l};
    auto cube = cube_map();
    cube->sampler.filter = TextureFilter::Trilinear;
    cube->reflectivity = 0.7f;
    const std::uint32_t a = add_mirror(s, sphere, glm::vec3(0.8f, 0.3f, 0.1f));
    const std::uint32_t b = add_mirror(s, cube, glm::vec3(0.1f, 0.8f, 0.3f));
    s.objects.push_back({"ball", std::make_shared<Mesh>(make_sphere(0.8f, 24, 48)),
                         glm::translate(glm::mat4(1.0f), {-0.7f, 0, 0}), a});
    s.objects.push_back({"ring", std::make_shared<Mesh>(make_torus(0.6f, 0.25f, 48, 24)),
                         glm::translate(glm::mat4(1.0f), {0.9f, 0, 0}), b});
    for (const Antialias aa : {Antialias::None, Antialias::ABuffer8}) {
        std::vector<std::uint8_t> first;  // the first configuration's image
        for (const int threads : {1, 2})
            for (const int chunk : {8, 32, 64}) {
                s.options.antialias = aa;
                s.options.threads = threads;
                s.options.chunk_size = chunk;
                Renderer r;
                FrameBuffer fb;
                const Stats& st = r.render(s, fb);
                EXPECT_GT(st.pixels_reflected, 1000u);
                const std::vector<std::uint8_t> image(fb.rgba.begin(), fb.rgba.end());
                if (first.empty()) first = image;
                EXPECT_EQ(image, first) << threads << " threads, chunk " << chunk;
            }
    }
}

// ---- the instrumented model ----

TEST(EnvironmentMap, ModelTracesTheTexelsTheLookupsRead) {
    // With counters, the chunks' traced texel reads (the texture cache model's input) are the
    // sampler's own count, environment lookups included, on both paths.
    auto cube = cube_map();
    cube->sampler.filter = TextureFilter::Trilinear;
    auto sphere = std::make_shared<EnvironmentMap>();
    sphere->kind = EnvironmentKind::Sphere;
    sphere->faces[0] = sphere_texture();
    for (const Antialias aa : {Antialias::None, Antialias::ABuffer8}) {
        Scene s;
        s.width = 64;
        s.height = 48;
        s.camera = look_at({0.3f, 0.8f, 3.5f}, {0, 0, 0}, {0, 1, 0}, 45.0f, 4.0f / 3.0f, 0.5f, 20);
        s.options.antialias = aa;
        s.options.counters = true;
        const std::uint32_t a = add_mirror(s, cube, glm::vec3(0.5f));
        const std::uint32_t b = add_mirror(s, sphere, glm::vec3(0.5f));
        s.objects.push_back({"ring", std::make_shared<Mesh>(make_torus(0.6f, 0.25f, 32, 16)),
                             glm::translate(glm::mat4(1.0f), {-0.6f, 0, 0}), a});
        s.objects.push_back({"ball", std::make_shared<Mesh>(make_sphere(0.5f, 16, 32)),
                             glm::translate(glm::mat4(1.0f), {0.8f, 0, 0}), b});
        Renderer r;
        FrameBuffer fb;
        const Stats st = r.render(s, fb);
        std::uint64_t texels = 0;
        for (const ChunkFigures& c : st.chunk_figures) texels += c.texels;
        EXPECT_GT(st.pixels_reflected, 500u);
        EXPECT_EQ(texels, st.texels_fetched) << to_string(aa);
    }
}

// ---- the scene keys ----

TEST(EnvironmentMap, SceneKeysAreReadAndBadOnesRefused) {
    const auto scene = [](const std::string& env) {
        return "{\"textures\": [{\"name\": \"sq\", \"procedural\": \"checker\", \"size\": 16}, "
               "{\"name\": \"wide\", \"procedural\": \"checker\", \"size\": 16}], "
               "\"materials\": [{\"name\": \"chrome\", \"environment\": " +
               env +
               "}], \"objects\": [{\"mesh\": {\"generator\": \"sphere\"}, \"material\": "
               "\"chrome\"}]}";
    };
    const Scene sphere =
        parse_scene(scene("{\"sphere\": \"sq\", \"reflectivity\": 0.25}"), "f.json", ".");
    ASSERT_TRUE(sphere.materials[1].environment);
    EXPECT_EQ(sphere.materials[1].environment->kind, EnvironmentKind::Sphere);
    EXPECT_EQ(sphere.materials[1].environment->reflectivity, 0.25f);
    EXPECT_EQ(sphere.materials[1].environment->sampler.wrap_s, TextureWrap::Clamp);
    const Scene cube = parse_scene(
        scene("{\"cube\": [\"sq\", \"sq\", \"sq\", \"sq\", \"sq\", \"sq\"]}"), "f.json", ".");
    ASSERT_TRUE(cube.materials[1].environment);
    EXPECT_EQ(cube.materials[1].environment->kind, EnvironmentKind::Cube);
    for (const auto& [env, key] :
         {std::pair<std::string, std::string>{"{\"sphere\": \"nothing\"}", "environment.sphere"},
          {"{\"sphere\": \"sq\", \"cube\": \"sq\"}", "environment.cube"},
          {"{}", "environment"},
          {"{\"cube\": [\"sq\", \"sq\"]}", "environment.cube"},
          {"{\"cube\": \"sq\"}", "environment.cube"},
          {"{\"sphere\": \"sq\", \"reflectivity\": 1.5}", "environment.reflectivity"},
          {"{\"sphere\": \"sq\", \"shine\": 1}", "shine"},
          {"\"sq\"", "environment"}}) {
        const std::string text = scene(env);  // a lambda may not capture a structured binding
        const std::string want = key;
        const std::string e = error_message([&] { parse_scene(text, "f.json", "."); });
        EXPECT_NE(e.find("f.json"), std::string::npos) << e;
        EXPECT_NE(e.find(want), std::string::npos) << env << ": " << e;
        EXPECT_EQ(e.find('\n'), std::string::npos) << e;
    }
}

TEST(EnvironmentMap, MapsBuiltInCodeAreValidated) {
    // A scene built in code meets the same checks as a file's: no face missing, square faces
    // of one size, reflectivity in [0, 1]; refused by render in one line, not dereferenced.
    const auto refused = [](std::shared_ptr<EnvironmentMap> map, const std::string& what) {
        Scene s = mirror_sphere(map);
        Renderer r;
        FrameBuffer fb;
        const std::string e = error_message([&] { r.render(s, fb); });
        EXPECT_NE(e.find("materials[1]"), std::string::npos) << e;
        EXPECT_NE(e.find(what), std::string::npos) << e;
    };
    auto sphere = std::make_shared<EnvironmentMap>();
    refused(sphere, "no texture for face 0");
    auto cube = cube_map();
    cube->faces[4] = nullptr;
    refused(cube, "no texture for face 4");
    cube = cube_map();
    cube->faces[2] = sphere_texture();
    refused(cube, "face 2 is 64x64");
    cube = cube_map();
    cube->reflectivity = -0.5f;
    refused(cube, "reflectivity");
}

TEST(EnvironmentMap, CrossIsSplitIntoTheSixFacesAsLaidOut) {
    // A 4n x 3n cross: -x, +z, +x, -z along the middle row, +y above +z, -y below. Each square
    // filled with its face's index; the split faces must hold those, their top rows the
    // squares' top rows.
    constexpr int n = 4;
    const int column[6] = {2, 0, 1, 1, 1, 3}, row[6] = {1, 1, 0, 2, 1, 1};
    std::vector<std::uint8_t> rgba(std::size_t(4 * n) * 3 * n * 4, 0);
    for (int f = 0; f < 6; ++f)
        for (int y = 0; y < n; ++y)
            for (int x = 0; x < n; ++x) {
                std::uint8_t* p =
                    &rgba[((std::size_t(row[f]) * n + y) * 4 * n + column[f] * n + x) * 4];
                p[0] = std::uint8_t(40 * f + 10);
                p[1] = std::uint8_t(y);  // the row within the square, from its top
                p[3] = 255;
            }
    const auto cross = Texture::create("cross", 4 * n, 3 * n, rgba);
    const auto faces = split_cross(*cross);
    for (int f = 0; f < 6; ++f) {
        ASSERT_EQ(faces[std::size_t(f)]->width(), n);
        for (int y = 0; y < n; ++y) {
            // texel row y from the bottom is the square's row n - 1 - y from its top.
            const std::uint32_t t = faces[std::size_t(f)]->texel(0, 1, y);
            EXPECT_EQ(int(t & 255), 40 * f + 10) << "face " << f;
            EXPECT_EQ(int((t >> 8) & 255), n - 1 - y) << "face " << f;
        }
    }
}

}  // namespace
}  // namespace tessera

// Lighting models (section 1.8) and per-pixel shading (sections 1.15.2, 1.15.3): each model at
// single points against its formula in double precision, energy sanity over random directions,
// Fast Phong against Phong, and the cost of per-pixel lighting counted in the statistics.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <numbers>
#include <random>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "lighting/light_model.h"
#include "lit_sphere_scene.h"
#include "raster/pixel_lighting.h"
#include "raster/setup.h"
#include "tessera/loaders.h"
#include "tessera/renderer.h"
#include "test_util.h"

namespace tessera {
namespace {

using glm::dvec3;
constexpr double kPi = std::numbers::pi;

// --- the formulas, in double, written from the thesis and the papers, not from reflectance.cpp.

double phong_spec(dvec3 n, dvec3 l, dvec3 v, double e) {
    const dvec3 r = 2.0 * glm::dot(n, l) * n - l;
    return std::max(0.0, std::pow(std::max(0.0, glm::dot(r, v)), e));
}

double cook_torrance_rs_nl(dvec3 n, dvec3 l, dvec3 v, double m, double eta) {
    // Rs (N.L) = F D G / (pi (N.V))
    const dvec3 h = glm::normalize(l + v);
    const double nh = glm::dot(n, h), nv = glm::dot(n, v), nl = glm::dot(n, l), vh = glm::dot(v, h);
    const double beta = std::acos(nh);
    const double d = std::exp(-std::pow(std::tan(beta) / m, 2)) / (4 * m * m * std::pow(nh, 4));
    const double g = std::min({1.0, 2 * nh * nv / vh, 2 * nh * nl / vh});
    // Equation 1.14: the mean of the two polarizations, by Snell's law.
    const double ti = std::acos(vh), tt = std::asin(std::sin(ti) / eta);
    const double f = ti == 0 ? std::pow((eta - 1) / (eta + 1), 2)
                             : 0.5 * (std::pow(std::sin(ti - tt) / std::sin(ti + tt), 2) +
                                      std::pow(std::tan(ti - tt) / std::tan(ti + tt), 2));
    return f * d * g / (kPi * nv);
}

double strauss_f(double x) {
    const double kf = 1.12;
    return (1 / ((x - kf) * (x - kf)) - 1 / (kf * kf)) /
           (1 / ((1 - kf) * (1 - kf)) - 1 / (kf * kf));
}
double strauss_g(double x) {
    const double kg = 1.01;
    return (1 / ((1 - kg) * (1 - kg)) - 1 / ((x - kg) * (x - kg))) /
           (1 / ((1 - kg) * (1 - kg)) - 1 / (kg * kg));
}
// Qd + Qs for a white light, channel of colour c.
dvec3 strauss(dvec3 n, dvec3 l, dvec3 v, dvec3 c, double s, double m, double t) {
    const double nl = glm::dot(n, l), nv = glm::dot(n, v);
    const double d = 1 - m * s, rd = (1 - s * s * s) * (1 - t);
    const dvec3 qd = nl * d * rd * c;
    const double rn = (1 - t) - rd;
    const double a = std::acos(nl) / (kPi / 2), g = std::acos(nv) / (kPi / 2);
    const double j = strauss_f(a) * strauss_g(a) * strauss_g(g);
    const double rj = std::min(1.0, rn + (rn + 0.1) * j);
    const dvec3 r = 2 * nl * n - l;
    const double rs = std::pow(std::max(0.0, glm::dot(r, v)), 3 / (1 - s)) * rj;
    const dvec3 cs = dvec3(1) + m * (1 - strauss_f(a)) * (c - dvec3(1));
    return qd + rs * cs;
}

glm::vec3 total(const Reflected& r) { return r.diffuse + r.specular; }

dvec3 dir(double theta_deg, double phi_deg = 0) {
    const double t = theta_deg * kPi / 180, p = phi_deg * kPi / 180;
    return {std::sin(t) * std::cos(p), std::sin(t) * std::sin(p), std::cos(t)};
}

struct Case {
    const char* name;
    dvec3 l, v;
};
// Normal incidence, the specular peak off the normal, grazing light and grazing view.
const Case kCases[] = {
    {"normal incidence", dir(0), dir(0)},     {"specular peak", dir(40), dir(40, 180)},
    {"near the peak", dir(35), dir(42, 175)}, {"grazing light", dir(88), dir(10, 180)},
    {"grazing view", dir(30), dir(87, 180)},  {"off-specular", dir(70), dir(60, 180)}};

void expect_near(glm::vec3 got, dvec3 want, const char* what) {
    for (int k = 0; k < 3; ++k)
        EXPECT_NEAR(got[k], want[k], 1e-5 + 2e-5 * std::abs(want[k])) << what << " channel " << k;
}

TEST(LightingModels, PhongAndBlinnMatchEquation32) {
    LightingMaterial m;
    m.kd = 0.7f, m.ks = 0.5f, m.n = 20.0f, m.os = {1.0f, 0.9f, 0.8f};
    const dvec3 od(0.6, 0.4, 0.2), n(0, 0, 1);
    for (const Case& c : kCases) {
        const double nl = glm::dot(n, c.l);
        const dvec3 want_phong = nl * 0.7 * od + 0.5 * dvec3(m.os) * phong_spec(n, c.l, c.v, 20);
        m.model = LightingModel::Phong;
        expect_near(
            total(reflect_light(m, od, n, c.l, c.v, glm::vec3(1), glm::vec3(1), Profile::Thesis)),
            want_phong, c.name);
        const dvec3 h = glm::normalize(c.l + c.v);
        const dvec3 want_blinn = nl * 0.7 * od + 0.5 * dvec3(m.os) * std::pow(glm::dot(n, h), 20.0);
        m.model = LightingModel::Blinn;
        expect_near(
            total(reflect_light(m, od, n, c.l, c.v, glm::vec3(1), glm::vec3(1), Profile::Thesis)),
            want_blinn, c.name);
    }
    // At the peak both are ks Os + kd Od (N.L).
    const Case& peak = kCases[1];
    m.model = LightingModel::Phong;
    expect_near(reflect_light(m, od, n, peak.l, peak.v, glm::vec3(1), glm::vec3(1), Profile::Thesis)
                    .specular,
                0.5 * dvec3(m.os), "peak");
}

TEST(LightingModels, CookTorranceMatchesBeckmannAndFullFresnel) {
    for (double rough : {0.15, 0.3, 0.6}) {
        for (double eta : {1.5, 4.0}) {
            LightingMaterial m;
            m.model = LightingModel::CookTorrance;
            m.kd = 0.4f, m.ks = 1.0f, m.roughness = float(rough), m.ior = float(eta);
            const dvec3 od(0.5, 0.5, 0.5), n(0, 0, 1);
            for (const Case& c : kCases) {
                const dvec3 want = glm::dot(n, c.l) * 0.4 * od +
                                   dvec3(cook_torrance_rs_nl(n, c.l, c.v, rough, eta));
                expect_near(total(reflect_light(m, od, n, c.l, c.v, glm::vec3(1), glm::vec3(1),
                                                Profile::Thesis)),
                            want, c.name);
            }
        }
    }
    // The c, g form of the Fresnel term agrees with Snell's-law form, and with F0 at normal
    // incidence; ior_from_f0 inverts it.
    EXPECT_NEAR(fresnel(1.0f, 1.5f), 0.04f, 1e-6);
    EXPECT_NEAR(fresnel(1.0f, ior_from_f0(0.9f)), 0.9f, 1e-4);
    EXPECT_NEAR(fresnel(0.0f, 1.5f), 1.0f, 1e-6);  // grazing: total reflection
}

TEST(LightingModels, StraussMatchesBags) {
    EXPECT_NEAR(strauss_fresnel(0.0f), 0.0f, 1e-6);
    EXPECT_NEAR(strauss_fresnel(1.0f), 1.0f, 1e-6);
    EXPECT_NEAR(strauss_shadow(0.0f), 1.0f, 1e-6);
    EXPECT_NEAR(strauss_shadow(1.0f), 0.0f, 1e-6);
    for (double s : {0.0, 0.5, 0.9}) {
        for (double metal : {0.0, 1.0}) {
            LightingMaterial m;
            m.model = LightingModel::Strauss;
            m.smoothness = float(s), m.metalness = float(metal), m.transparency = 0.2f;
            const dvec3 c(0.9, 0.6, 0.2), n(0, 0, 1);
            for (const Case& k : kCases) {
                expect_near(total(reflect_light(m, c, n, k.l, k.v, glm::vec3(1), glm::vec3(1),
                                                Profile::Thesis)),
                            strauss(n, k.l, k.v, c, s, metal, 0.2), k.name);
            }
        }
    }
}

// No model returns a negative or NaN colour for any unit normal, light and view direction.
TEST(LightingModels, NoNegativeOrNanOverRandomDirections) {
    std::mt19937 rng(5);
    std::normal_distribution<float> g;
    const auto unit = [&] {
        glm::vec3 d;
        do d = {g(rng), g(rng), g(rng)};
        while (glm::length(d) < 1e-3f);
        return glm::normalize(d);
    };
    std::vector<LightingMaterial> materials;
    for (LightingModel model : {LightingModel::Phong, LightingModel::Blinn,
                                LightingModel::CookTorrance, LightingModel::Strauss}) {
        for (float p : {0.0f, 0.5f, 1.0f}) {
            LightingMaterial m;
            m.model = model;
            m.ks = 1.0f, m.n = 100.0f * p;
            m.roughness = std::max(p, 0.05f), m.ior = 1.0f + 10.0f * p;
            m.smoothness = p, m.metalness = 1.0f - p, m.transparency = p * 0.5f;
            materials.push_back(m);
        }
    }
    const glm::vec3 od(0.7f, 0.3f, 1.0f);
    for (int i = 0; i < 100000; ++i) {
        const glm::vec3 n = unit(), l = unit(), v = unit();
        for (const LightingMaterial& m : materials) {
            const glm::vec3 c =
                total(reflect_light(m, od, n, l, v, glm::vec3(1), glm::vec3(1), Profile::Thesis));
            for (int k = 0; k < 3; ++k) ASSERT_TRUE(std::isfinite(c[k]) && c[k] >= 0.0f) << i;
        }
    }
    for (const LightingMaterial& m : materials) {
        const glm::vec3 a = ambient_light(glm::vec3(1), m, od);
        EXPECT_TRUE(a.x >= 0 && a.y >= 0 && a.z >= 0);
    }
}

// --- Fast Phong against Phong on hand-made primitives.

struct Tri {
    ScreenVertex v[3];
    VertexAttributes a[3];
};

// A triangle lit per pixel, at screen positions s with world normals nrm and positions p.
void setup_lit(const Tri& t, Primitive& p, LitPlanes& planes) {
    SetupParams params;
    params.width = params.height = 256;
    ASSERT_EQ(setup_triangle(t.v, t.a, nullptr, nullptr, params, p, &planes), SetupResult::Ok);
}

float max_difference(const Tri& t, const LightingMaterial& m, const LightingEnvironment& env,
                     int* pixels = nullptr) {
    Primitive p{};
    LitPlanes planes;
    setup_lit(t, p, planes);
    FastPhongTerms terms;
    EXPECT_TRUE(fast_phong_setup(t.v, t.a, p, planes, m, env, terms));
    const SpecularTable table = make_specular_table(m.n);
    float worst = 0;
    int count = 0;
    for (int y = p.ymin; y <= p.ymax; ++y)
        for (int x = p.xmin; x <= p.xmax; ++x) {
            if (p.edge[0].at(x, y) < 0 || p.edge[1].at(x, y) < 0 || p.edge[2].at(x, y) < 0)
                continue;
            const glm::vec4 a = phong_pixel(p, planes, x, y, m, env);
            const glm::vec4 b = fast_phong_pixel(p, terms, table, x, y);
            worst = std::max(worst, glm::length(glm::vec3(a - b)) / std::sqrt(3.0f));
            for (int k = 0; k < 3; ++k) worst = std::max(worst, std::abs(a[k] - b[k]));
            ++count;
        }
    if (pixels) *pixels = count;
    return worst;
}

LightingEnvironment directional_env(bool parallel) {
    LightingEnvironment env;
    env.ambient = glm::vec3(0.1f);
    LightSource l;
    l.directional = true;
    l.direction = glm::normalize(glm::vec3(0.3f, -0.4f, -1.0f));
    env.lights = {l};
    env.eye_at_infinity = parallel;
    env.eye = parallel ? glm::vec3(0, 0, 1) : glm::vec3(0.2f, 0.1f, 5.0f);
    return env;
}

Tri flat_triangle() {
    Tri t;
    const glm::vec2 s[3] = {{10.3f, 12.1f}, {200.7f, 30.2f}, {60.2f, 220.9f}};
    for (int i = 0; i < 3; ++i) {
        t.v[i] = {s[i].x, s[i].y, 0.5f, 1.0f / (1.0f + 0.01f * i)};
        t.a[i].colour = {0.8f, 0.5f, 0.3f, 1.0f};
        t.a[i].uv = {0, 0};
        t.a[i].normal = glm::normalize(glm::vec3(0.1f, 0.2f, 1.0f));
        t.a[i].position = {s[i].x / 100.0f, s[i].y / 100.0f, 0.0f};
    }
    return t;
}

// A plane with one normal under a directional light: N.L is constant, the Taylor polynomial is
// its constant term, and Fast Phong is Phong to float rounding. With a parallel projection V is
// constant too and the specular term is exact as well (up to the table's interpolation).
TEST(FastPhong, ExactOnAFlatLitPlaneUnderADirectionalLight) {
    LightingMaterial m;
    m.kd = 0.8f, m.ks = 0.0f;
    EXPECT_LE(max_difference(flat_triangle(), m, directional_env(false)), 2e-6f);
    m.ks = 0.6f, m.n = 12.0f;
    EXPECT_LE(max_difference(flat_triangle(), m, directional_env(true)), 2e-5f);
}

// A patch of a unit sphere seen at `pixels_per_unit`: vertex normals spread over the triangle,
// so the Taylor expansion is only approximate, and worse the larger the triangle.
Tri sphere_triangle(float size_pixels, float angle_degrees) {
    Tri t;
    const float a = glm::radians(angle_degrees);
    const glm::vec3 dirs[3] = {glm::normalize(glm::vec3(0, 0, 1)),
                               glm::normalize(glm::vec3(std::sin(a), 0, std::cos(a))),
                               glm::normalize(glm::vec3(0, std::sin(a), std::cos(a)))};
    for (int i = 0; i < 3; ++i) {
        const float scale = size_pixels / std::max(std::sin(a), 1e-6f);
        t.v[i] = {100.0f + dirs[i].x * scale, 100.0f + dirs[i].y * scale, 0.5f, 1.0f};
        t.a[i].colour = {0.8f, 0.8f, 0.8f, 1.0f};
        t.a[i].uv = {0, 0};
        t.a[i].normal = dirs[i];
        t.a[i].position = dirs[i];
    }
    return t;
}

// Phong along a row (its lighting in vector lanes, geometry/lighting.h) against phong_pixel at
// each pixel, on every SIMD target: runs from one pixel to a row of 70, both projections, with
// and without a specular term, and a spot light (which the lanes leave to phong_pixel).
TEST(PixelShading, PhongRunIsPhongPixelBitForBit) {
    for_each_simd_target([] {
        int compared = 0;
        for (const Tri& t : {flat_triangle(), sphere_triangle(60.0f, 30.0f)}) {
            Primitive p{};
            LitPlanes planes;
            setup_lit(t, p, planes);
            for (int variant = 0; variant < 4; ++variant) {
                LightingEnvironment env = directional_env(variant % 2 == 0);
                LightSource point;
                point.position = {0.5f, 0.8f, 3.0f};
                point.attenuation = {1.0f, 0.1f, 0.02f};
                env.lights.push_back(point);
                if (variant == 3) {
                    env.lights[1].spot = true;
                    env.lights[1].spot_cos_cutoff = 0.9f;
                }
                LightingMaterial m;
                m.kd = 0.8f, m.ks = variant == 1 ? 0.0f : 0.6f, m.n = 15.0f;
                const int y = (p.ymin + p.ymax) / 2;
                for (const int n : {1, 3, 15, 16, 17, 70}) {
                    std::vector<glm::vec4> run(n);
                    phong_run(p, planes, p.xmin, y, n, m, env, run.data());
                    for (int j = 0; j < n; ++j) {
                        const glm::vec4 one = phong_pixel(p, planes, p.xmin + j, y, m, env);
                        ASSERT_EQ(0, std::memcmp(&one, &run[j], sizeof one))
                            << "variant " << variant << " run " << n << " pixel " << j;
                        ++compared;
                    }
                }
            }
        }
        EXPECT_EQ(compared, 2 * 4 * (1 + 3 + 15 + 16 + 17 + 70));
    });
}

// The error bound: on triangles up to 50 pixels of area whose vertex normals differ by up to
// 10 degrees (a sphere of 36 x 18 quads), Fast Phong is within 1/255 of Phong with a specular
// exponent of 20 (measured: see docs/benchmarks.md); with the diffuse term alone, within 1/1000.
TEST(FastPhong, WithinBoundOfPhongOnSmallTriangles) {
    const LightingEnvironment env = directional_env(true);
    LightingMaterial diffuse;
    diffuse.kd = 0.9f;
    LightingMaterial shiny = diffuse;
    shiny.ks = 0.5f, shiny.n = 20.0f;
    int pixels = 0;
    EXPECT_LE(max_difference(sphere_triangle(10.0f, 10.0f), diffuse, env, &pixels), 1e-3f);
    EXPECT_GT(pixels, 30);
    EXPECT_LE(pixels, 60);
    EXPECT_LE(max_difference(sphere_triangle(10.0f, 10.0f), shiny, env), 1.0f / 255);
    // Larger triangles and normal spreads: the error grows (third-order terms), as documented.
    EXPECT_GT(max_difference(sphere_triangle(100.0f, 40.0f), shiny, env),
              max_difference(sphere_triangle(10.0f, 10.0f), shiny, env));
}

// --- whole frames.

// Three overlapping spheres: hidden pixels that lazy shading never lights.
Scene sphere_scene(Shading shading, Antialias aa) {
    LitSpheres spec;
    spec.centres = {{-0.7f, 0, 0}, {0, 0, -0.5f}, {0.7f, 0, -1.0f}};
    spec.shading = shading;
    Scene s = lit_sphere_scene(spec);
    s.options.antialias = aa;
    return s;
}

TEST(PixelShading, LitOncePerVisiblePixelNotPerRasterizedPixel) {
    Renderer r;
    FrameBuffer fb;
    for (Shading sh : {Shading::Phong, Shading::FastPhong}) {
        const Stats st = r.render(sphere_scene(sh, Antialias::None), fb);
        EXPECT_EQ(st.pixels_lit_per_pixel, st.pixels_shaded);
        EXPECT_LT(st.pixels_lit_per_pixel, st.pixels_depth_passed);
        EXPECT_EQ(st.vertices_lit, 0u);
        // With anti-aliasing: once per (primitive, pixel) the resolve reaches.
        const Stats aa = r.render(sphere_scene(sh, Antialias::ABuffer8), fb);
        EXPECT_EQ(aa.pixels_lit_per_pixel, aa.pixels_shaded);
        EXPECT_LT(aa.pixels_lit_per_pixel, aa.pixels_rasterized);
    }
    const Stats gouraud = r.render(sphere_scene(Shading::Gouraud, Antialias::None), fb);
    EXPECT_EQ(gouraud.pixels_lit_per_pixel, 0u);
}

// Fast Phong's forward differences restart at absolute x multiples of 8: the same bits for every
// chunk size and thread count.
TEST(PixelShading, FastPhongIsTheSameForEveryChunkSizeAndThreadCount) {
    Renderer r;
    FrameBuffer ref, fb;
    Scene s = sphere_scene(Shading::FastPhong, Antialias::None);
    s.options.chunk_size = 32;
    s.options.threads = 1;
    r.render(s, ref);
    for (int chunk : {8, 16, 64, 128}) {
        for (int threads : {1, 2}) {
            s.options.chunk_size = chunk;
            s.options.threads = threads;
            r.render(s, fb);
            EXPECT_EQ(fb.rgba, ref.rgba) << chunk << " " << threads;
        }
    }
}

// Flat and Gouraud shading light with every model too (at faces and vertices).
TEST(PixelShading, EveryModelUnderEveryShading) {
    Renderer r;
    FrameBuffer fb;
    for (LightingModel model : {LightingModel::Phong, LightingModel::Blinn,
                                LightingModel::CookTorrance, LightingModel::Strauss}) {
        ImageVector<std::uint8_t> previous;
        for (Shading sh : {Shading::Flat, Shading::Gouraud, Shading::Phong, Shading::FastPhong}) {
            Scene s = sphere_scene(sh, Antialias::None);
            s.materials[1].model = model;
            s.materials[1].ks = 1.0f;
            r.render(s, fb);
            std::uint64_t lit = 0;
            for (std::size_t i = 0; i < fb.rgba.size(); i += 4) lit += fb.rgba[i] > 40;
            EXPECT_GT(lit, 1000u) << to_string(model) << " " << to_string(sh);
            // Fast Phong covers the Phong and Blinn models; Cook-Torrance and Strauss primitives
            // fall back to Phong shading, the same image.
            const bool fallback =
                sh == Shading::FastPhong &&
                (model == LightingModel::CookTorrance || model == LightingModel::Strauss);
            if (fallback)
                EXPECT_EQ(fb.rgba, previous) << to_string(model);
            else
                EXPECT_NE(fb.rgba, previous) << to_string(model) << " " << to_string(sh);
            previous = fb.rgba;
        }
    }
}

}  // namespace
}  // namespace tessera

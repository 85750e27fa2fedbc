// The golden model (docs/fixed-point.md): hand-worked fixed-point values of one triangle from the
// formats' formulas, images within the per-stage error bounds of the float pipeline's, the same
// bits for every thread count and chunk size, and test vectors that replay (and fail when one bit
// of a recorded output is flipped).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "golden/fixed_stages.h"
#include "layers.h"
#include "raster/setup.h"
#include "scene/fixed_support.h"
#include "tessera/tessera.h"
#include "tessera/vectors.h"
#include "test_util.h"

namespace tessera {
namespace {

using namespace golden;

// A triangle through setup: vertices at pixel centres, attributes at the vertices.
struct Made {
    Primitive p{};
    FixedPrimitive f;
};

Made make(const ScreenVertex v[3], const VertexAttributes a[3], Interpolation interp) {
    SetupParams sp;
    sp.width = sp.height = 128;
    sp.interpolation = interp;
    Made m;
    EXPECT_EQ(setup_triangle(v, a, nullptr, nullptr, sp, m.p), SetupResult::Ok);
    m.p.material = 0;
    RasterMaterial material;
    ShadingContext shading;
    shading.materials = std::span(&material, 1);
    m.f = fixed_setup(setup_input(m.p, 0, shading));
    return m;
}

// The right triangle (0.5, 0.5), (64.5, 0.5), (0.5, 64.5): its planes' gradients are 1/64 of the
// attribute's differences, exact in binary, so every format's formula can be worked by hand.
TEST(FixedPoint, HandWorkedDepthAndColourOfOneTriangle) {
    const ScreenVertex v[3] = {
        {0.5f, 0.5f, 0.25f, 1}, {64.5f, 0.5f, 0.75f, 1}, {0.5f, 64.5f, 0.5f, 1}};
    VertexAttributes a[3] = {};
    a[0].colour = {0.0f, 1.0f, 0.2f, 1};
    a[1].colour = {1.0f, 0.0f, 0.2f, 1};
    a[2].colour = {0.5f, 0.0f, 0.2f, 1};
    const Made m = make(v, a, Interpolation::Affine);
    const SamplePattern& centre = sample_pattern(Antialias::None);
    const SamplePattern& grid = sample_pattern(Antialias::ABuffer16);
    for (const auto& [px, py] : {std::pair{0, 0}, {10, 20}, {3, 50}, {40, 7}}) {
        // z = 0.25 + 0.5 x/64 + 0.25 y/64 at the centre, x, y from vertex 0; depth 1.0 = 2^24.
        const double z = 0.25 + 0.5 * px / 64.0 + 0.25 * py / 64.0;
        const DepthResult d =
            fixed_depth_check(m.f, centre, DepthFunc::Less, false, px, py, 0, kDepthOne);
        EXPECT_EQ(d.z, std::llround(z * 16777216.0)) << px << "," << py;
        EXPECT_TRUE(d.pass);
        // At a sample (dx, dy)/256 from the centre: the same formula there.
        for (int s = 0; s < 16; ++s) {
            const double zs = z + (0.5 * grid.dx[s] + 0.25 * grid.dy[s]) / (64.0 * 256.0);
            EXPECT_EQ(fixed_depth_check(m.f, grid, DepthFunc::Always, false, px, py, s, 0).z,
                      std::llround(zs * 16777216.0))
                << px << "," << py << " sample " << s;
        }
        // Colour, 1.0 = 2^16, rounded: r = x/64 + 0.5 y/64, g = 1 - x/64 - y/64, b = 0.2.
        const double r = px / 64.0 + 0.5 * py / 64.0, g = 1.0 - px / 64.0 - py / 64.0;
        const FixedColour c = fixed_shade(m.f, px, py);
        EXPECT_EQ(c.c[0], std::llround(r * 65536.0)) << px << "," << py;
        EXPECT_EQ(c.c[1], std::llround(g * 65536.0)) << px << "," << py;
        // 0.2f is not 0.2: the float vertex colour, whose plane is constant, rounded once.
        EXPECT_EQ(c.c[2], std::llround(static_cast<double>(0.2f) * 65536.0));
        // And to 8 bits as the frame buffer rounds: (c 255 + 2^15) >> 16.
        const Rgb8 b = fixed_resolve(std::span(&c, 1));
        EXPECT_EQ(b.r, static_cast<std::int64_t>(std::llround(r * 65536.0) * 255 + 32768) >> 16);
    }
    // Depth gradients of 2^-22 and 3 2^-23 per pixel: a sample 1/8 pixel off the centre moves the
    // depth by half a unit of 2^-24 or less, so the formula's rounding (to nearest, halves up)
    // decides the last bit.
    const ScreenVertex vr[3] = {{0.5f, 0.5f, 0.5f, 1},
                                {64.5f, 0.5f, 0.5f + 0x1p-16f, 1},
                                {0.5f, 64.5f, 0.5f + 0x3p-17f, 1}};
    const Made mr = make(vr, a, Interpolation::Affine);
    for (const auto& [px, py] : {std::pair{0, 0}, {5, 9}, {33, 17}}) {
        for (int s = 0; s < 16; ++s) {
            const double zs =
                0.5 + 0x1p-22 * (px + grid.dx[s] / 256.0) + 0x3p-23 * (py + grid.dy[s] / 256.0);
            EXPECT_EQ(fixed_depth_check(mr.f, grid, DepthFunc::Always, false, px, py, s, 0).z,
                      static_cast<std::int64_t>(std::floor(zs * 16777216.0 + 0.5)))
                << px << "," << py << " sample " << s;
        }
    }
    // Perspective: w = 1, 2, 4 at the vertices. The exact perspective-correct colour
    // (sum of l_i c_i / w_i over sum of l_i / w_i, l the affine weights) within the shading
    // stage's bound, one unit of 2^-16.
    const ScreenVertex vp[3] = {
        {0.5f, 0.5f, 0.25f, 1.0f}, {64.5f, 0.5f, 0.75f, 0.5f}, {0.5f, 64.5f, 0.5f, 0.25f}};
    const Made mp = make(vp, a, Interpolation::Perspective);
    for (const auto& [px, py] : {std::pair{1, 1}, {10, 20}, {30, 30}, {60, 2}}) {
        const double l1 = px / 64.0, l2 = py / 64.0, l0 = 1 - l1 - l2;
        const double q = l0 * 1.0 + l1 * 0.5 + l2 * 0.25;
        const double r = (l0 * 0.0 * 1.0 + l1 * 1.0 * 0.5 + l2 * 0.5 * 0.25) / q;
        EXPECT_LE(std::abs(static_cast<double>(fixed_shade(mp.f, px, py).c[0]) - r * 65536.0), 1.0)
            << px << "," << py;
    }
}

// The per-stage bounds of docs/fixed-point.md, in colour units (1.0 = full scale), from the
// formats' bits.
struct Bound {
    double colour = 0;
    int layers = 0;  // transparent fragments a sample composites at most
};

double texture_error(int side, TextureFilter filter, LodRule lod = LodRule::Pixel) {
    // u's error in texture units: half a unit of 2^-24 from its rounding, and the planes'
    // rounding (2^13 raw units at most) over 1/w (at least 2^45 r raw, r = the least over the
    // most 1/w in the primitive's box), times 1 + |u|: below 2^-16 when (1 + |u|) / r <= 2^15.
    const double du = std::ldexp(1.0, -16);
    // A bilinear weight: rounded to 1/256 (half a unit), plus u's error times the level's side;
    // two axes, each moving the value by at most the weight's error; the division to 2^-16.
    const double weight = 0.5 / (1 << kSubtexelBits) + side * du;
    double e = 2 * weight + 0.5 / double(kColourOne);
    // Trilinear: lambda truncated to 2^-8, the bias rounded to 2^-9, and (per pixel) log2 of
    // rho's relative error (side du for rho >= 1 texel) over ln 2: the level weight's error, times
    // at most 1. The primitive rule's lambda is exact but for its truncation.
    // The anisotropic filter's probes are trilinear, and their mean errs no more than they do
    // (plus 2^-17 for its rounding; a probe's position is off by 2^-25 more).
    if (filter == TextureFilter::Anisotropic) e += 0.5 / double(kColourOne);
    if (filter == TextureFilter::Trilinear || filter == TextureFilter::Anisotropic)
        e += 1.0 / (1 << kLodBits) + 0.5 / (1 << kLodBits) +
             (lod == LodRule::Pixel ? 1.5 * side * du : 0.0);
    return e;
}

// Fast Phong (section 4.5), against the float pipeline's forward differences of the same
// polynomials. A cosine errs by e_cos = 2^-15: the centre rounded to 2^-16 pixel (2^-17 each way,
// times the polynomial's gradient, under 1 a pixel on primitives that span pixels), the rounding
// to 2^-16 (2^-17), and the float side's seven forward-difference steps and row start (about
// 2^-20). cos^n moves by n e_cos, its table entries and interpolation by 2^-15; Od by one unit
// of 2^-16 (Gouraud's bound); each colour term's rounding to 2^-16 by 2^-17. Not bounded: a pixel
// whose N.L lies within e_cos of 0, where the light's term is a decision.
double fast_phong_error(const Scene& s, const Material& m) {
    const double unit = 1.0 / double(kColourOne), e_cos = 2 * unit;
    double ambient = 0, e = 0.5 * unit;  // the sum's final rounding
    for (const Light& l : s.lights) {
        const double bright = std::max({l.colour.r, l.colour.g, l.colour.b});
        if (l.type == LightType::Ambient) {
            ambient += bright;
            continue;
        }
        const double att = l.type == LightType::Directional ? 1.0 : 1.0 / l.attenuation.x;
        const double spec = std::max({l.specular.r, l.specular.g, l.specular.b}) * att * m.ks;
        const double diffuse = bright * att * m.kd;
        ambient += std::max({l.ambient.r, l.ambient.g, l.ambient.b}) * att;
        e += diffuse * (e_cos + unit) + 0.5 * unit + spec * (m.n * e_cos + 2 * unit) + 0.5 * unit;
    }
    return e + ambient * m.ka * unit + 0.5 * unit;
}

Bound scene_bound(const Scene& s) {
    Bound b;
    b.colour = 1.0 / double(kColourOne);  // shading: rounding and the planes, one unit of 2^-16
    for (const Material& m : s.materials)
        if (m.shading.value_or(s.options.shading) == Shading::FastPhong)
            b.colour = std::max(b.colour, fast_phong_error(s, m));
    double texture = 0;
    for (const Material& m : s.materials) {
        if (!m.texture || m.sampler.mode == TextureMode::Off) continue;
        texture = std::max(texture, texture_error(std::max(m.texture->width(), m.texture->height()),
                                                  m.sampler.filter, m.sampler.lod));
    }
    b.colour += texture;
    return b;
}

// Bytes: each layer's alpha rounded to 8 bits moves its colour by half a unit of 1/255, the
// float pipeline's own rounding (2^-18 is generous), and the last rounding to 8 bits.
int byte_bound(const Bound& b) {
    return static_cast<int>(
               std::floor(255.0 * (b.colour + std::ldexp(1.0, -18)) + 0.5 * b.layers)) +
           1;
}

FrameBuffer render(Scene s, Arithmetic arithmetic, int chunk = 32, int threads = 0) {
    s.options.arithmetic = arithmetic;
    s.options.chunk_size = chunk;
    s.options.threads = threads;
    Renderer r;
    FrameBuffer fb;
    r.render(s, fb);
    return fb;
}

// Whether a scene's image layers (if any) can be composited under fixed arithmetic: the
// compositor's own check (they cannot).
bool layers_take_fixed(Scene s) {
    s.options.arithmetic = Arithmetic::Fixed;
    if (s.layers.empty()) return true;
    try {
        validate_layers(s, {}, "scene");
    } catch (const Error&) {
        return false;
    }
    return true;
}

// The gallery's scenes that fixed arithmetic supports, and the cone anti-aliased.
std::vector<GalleryScene> supported_scenes(int w, int h) {
    std::vector<GalleryScene> out;
    for (GalleryScene& g : gallery(w, h)) {
        // The golden model ends at texture mapping and has no stencil stage.
        bool ok = !g.scene.fog && g.scene.passes.empty() && layers_take_fixed(g.scene);
        for (const Material& m : g.scene.materials)
            ok = ok && m.shading.value_or(g.scene.options.shading) != Shading::Phong &&
                 m.shading.value_or(g.scene.options.shading) != Shading::FastPhong;
        if (ok) out.push_back(std::move(g));
    }
    // Scenes with per-pixel lighting, Fast Phong throughout, where the golden model takes them.
    for (GalleryScene& g : gallery(w, h)) {
        bool lit = false;
        for (Material& m : g.scene.materials) {
            const Shading sh = m.shading.value_or(g.scene.options.shading);
            lit = lit || sh == Shading::Phong || sh == Shading::FastPhong;
            if (sh == Shading::Phong) m.shading = Shading::FastPhong;
        }
        Scene fixed = g.scene;
        fixed.options.arithmetic = Arithmetic::Fixed;
        bool supported = lit && layers_take_fixed(fixed);
        try {
            validate_fixed_support(fixed, "scene");
        } catch (const Error&) {
            supported = false;
        }
        if (supported) {
            g.name += "_fast_phong";
            out.push_back(std::move(g));
        }
    }
    for (const GalleryScene& g : std::vector<GalleryScene>(out))
        if (g.name == "fig5_2_cone" || g.name == "fig5_3_transparent_quad") {
            GalleryScene aa = g;
            aa.name += "_abuffer16";
            aa.scene.options.antialias = Antialias::ABuffer16;
            out.push_back(aa);
        }
    return out;
}

// The scene drawn both ways: every byte within its bound, every depth within 2^-20.
void expect_within_bound_of_float(const Scene& s, const std::string& name) {
    Bound b = scene_bound(s);
    for (const Material& m : s.materials) b.layers += m.alpha < 1.0f ? 1 : 0;
    const int bound = byte_bound(b);
    const FrameBuffer f = render(s, Arithmetic::Float);
    const FrameBuffer x = render(s, Arithmetic::Fixed);
    int worst = 0;
    double worst_depth = 0;
    for (std::size_t i = 0; i < f.rgba.size(); ++i)
        worst = std::max(worst, std::abs(int(f.rgba[i]) - int(x.rgba[i])));
    // Depth: half a unit of 2^-24 in fixed, the float plane's own rounding (a few units): a depth
    // test can only decide differently between surfaces as close as that.
    for (std::size_t i = 0; i < f.depth.size(); ++i)
        worst_depth = std::max(worst_depth, double(std::abs(f.depth[i] - x.depth[i])));
    EXPECT_LE(worst, bound) << name;
    EXPECT_LE(worst_depth, std::ldexp(1.0, -20)) << name;
}

// Section 4.5 by hand: two lights' Taylor polynomials given to setup, the colour at pixels from
// the polynomials evaluated in double and Phong's sum with the exact cos^n. The bound: each colour
// coefficient rounded to 2^-16 (2^-17 each), a cosine's error (the centre's 2^-17 pixel times
// the gradient, under 0.1 here, plus its rounding, 2^-17), cos^n's n times that, the table's
// entries (2^-17 each) and its linear interpolation (h^2 / 8 max (cos^n)'' with h = 2^-10), the
// final rounding 2^-17.
TEST(FixedPoint, FastPhongWorkedByHand) {
    SetupInput in{};
    in.primitive.inv_w = {0, 0, 1};
    in.fast_phong = 1;
    FastPhongTerms& t = in.fast;
    t.cx = 10.3f, t.cy = 20.7f;
    t.lights = 2;
    t.constant_od = true;
    t.od = {0.8f, 0.5f, 0.25f, 0.75f};
    t.ambient = {0.1f, 0.05f, 0.2f};
    t.diffuse[0] = {0.7f, 0.6f, 0.5f};
    t.specular[0] = {0.4f, 0.3f, 0.2f};
    t.n_dot_l[0] = {0.6f, 0.01f, -0.02f, 0.0005f, -0.0003f, 0.0002f};
    t.spec_cos[0] = {0.97f, 0.004f, 0.002f, -0.0001f, 0.00005f, -0.00002f};
    // The second light is behind the surface over the whole box: it adds nothing.
    t.diffuse[1] = {0.9f, 0.9f, 0.9f};
    t.specular[1] = {0.9f, 0.9f, 0.9f};
    t.n_dot_l[1] = {-0.3f, 0.001f, 0, 0, 0, 0};
    t.spec_cos[1] = {0.99f, 0, 0, 0, 0, 0};
    const float n = 20;
    in.specular_exponent = n;
    const FixedPrimitive p = fixed_setup(in);
    ASSERT_EQ(p.saturated, 0);
    const auto poly = [](const Quadratic& q, double u, double v) {
        return q.c0 + q.cu * u + q.cv * v + q.cuu * u * u + q.cuv * u * v + q.cvv * v * v;
    };
    const double unit = 1.0 / 65536, e_cos = 0.1 * unit / 2 + unit / 2;
    const double interpolation = std::ldexp(1.0, -20) / 8 * n * (n - 1);
    int lit_pixels = 0, saturated_pixels = 0;
    for (int py = 16; py <= 26; py += 2) {
        for (int px = 4; px <= 16; px += 3) {
            const double u = px + 0.5 - t.cx, v = py + 0.5 - t.cy;
            const double nl = poly(t.n_dot_l[0], u, v), sc = poly(t.spec_cos[0], u, v);
            ASSERT_GT(nl, 0);
            ASSERT_LT(poly(t.n_dot_l[1], u, v), 0);
            const double spec = std::pow(std::min(sc, 1.0), n);
            lit_pixels += sc < 1 ? 1 : 0;
            saturated_pixels += sc >= 1 ? 1 : 0;
            FixedColour od;
            for (int k = 0; k < 4; ++k) od.c[k] = std::llrint(t.od[k] * 65536.0);
            const FixedColour c = fixed_fast_phong(p.fast, od, px, py);
            for (int k = 0; k < 3; ++k) {
                const double exact =
                    std::clamp(t.ambient[k] * t.od[k] + t.diffuse[0][k] * t.od[k] * nl +
                                   t.specular[0][k] * spec,
                               0.0, 1.0);
                const double bound = 3 * unit / 2 + t.diffuse[0][k] * e_cos +
                                     t.specular[0][k] * (n * e_cos + unit + interpolation) +
                                     unit / 2;
                EXPECT_LE(std::abs(c.c[k] * unit - exact), bound)
                    << px << "," << py << " channel " << k;
            }
            EXPECT_EQ(c.c[3], od.c[3]);
        }
    }
    EXPECT_GT(lit_pixels, 10);  // both sides of the table's end
    EXPECT_GT(saturated_pixels, 0);
    // Through the shading stage: Od from setup, the same colour.
    const FixedColour via_shade = fixed_shade(p, 7, 18);
    FixedColour od;
    for (int k = 0; k < 4; ++k) od.c[k] = p.fast.od[k];
    EXPECT_EQ(via_shade.c[0], fixed_fast_phong(p.fast, od, 7, 18).c[0]);
    // A centre far outside any viewport saturates instead of overflowing the 128-bit sums.
    t.cx = 1e30f;
    EXPECT_EQ(fixed_setup(in).saturated, 1);
    fixed_fast_phong(fixed_setup(in).fast, od, 8191, 8191);
}

TEST(FixedPoint, ImagesWithinThePerStageBoundOfFloat) {
    int checked = 0, fast_phong = 0;
    for (const GalleryScene& g : supported_scenes(96, 72)) {
        expect_within_bound_of_float(g.scene, g.name);
        ++checked;
        fast_phong += g.name.ends_with("_fast_phong") ? 1 : 0;
    }
    EXPECT_GE(checked, 8);
    EXPECT_GE(fast_phong, 1);
}

// Every textured gallery scene with the primitive rule, bilinear (the nearest level) and
// trilinear: within the bound, whose lambda term is the truncation's and the bias's only. And the
// vectors of such a frame replay.
TEST(FixedPoint, PrimitiveLodRuleImagesWithinThePerStageBoundOfFloat) {
    int checked = 0;
    for (GalleryScene& g : supported_scenes(96, 72)) {
        bool textured = false;
        for (Material& m : g.scene.materials) {
            if (!m.texture || m.sampler.mode == TextureMode::Off) continue;
            m.sampler.lod = LodRule::Primitive;
            textured = true;
        }
        if (!textured) continue;
        for (TextureFilter filter : {TextureFilter::Bilinear, TextureFilter::Trilinear}) {
            for (Material& m : g.scene.materials) m.sampler.filter = filter;
            expect_within_bound_of_float(g.scene, g.name + " " + std::string(to_string(filter)));
        }
        if (checked++ == 0) {
            Scene s = g.scene;
            s.width = s.height = 32;
            const std::string dir = make_temp_dir() + "/v";
            EXPECT_GT(write_vectors(s, dir, {}), 0);
            EXPECT_EQ(check_vectors(dir).mismatch, "") << g.name;
        }
    }
    EXPECT_GE(checked, 3);
}

// The same with the anisotropic filter (at most 8 probes): within the trilinear bound plus the
// mean's rounding, and its vectors (several probes a pixel) replay.
TEST(FixedPoint, AnisotropicImagesWithinThePerStageBoundOfFloat) {
    int checked = 0;
    for (GalleryScene& g : supported_scenes(96, 72)) {
        bool textured = false;
        for (Material& m : g.scene.materials) {
            if (!m.texture || m.sampler.mode == TextureMode::Off) continue;
            m.sampler.filter = TextureFilter::Anisotropic;
            m.sampler.max_anisotropy = 8;
            textured = true;
        }
        if (!textured) continue;
        expect_within_bound_of_float(g.scene, g.name);
        if (g.name == "checker_plane") {
            Scene s = g.scene;
            s.width = s.height = 32;
            const std::string dir = make_temp_dir() + "/v";
            EXPECT_GT(write_vectors(s, dir, {}), 0);
            EXPECT_EQ(check_vectors(dir).mismatch, "") << g.name;
        }
        ++checked;
    }
    EXPECT_GE(checked, 3);
}

TEST(FixedPoint, BitIdenticalAcrossThreadsAndChunkSizes) {
    for (const GalleryScene& g : supported_scenes(53, 37)) {  // partial chunks at the edges
        const FrameBuffer ref = render(g.scene, Arithmetic::Fixed, 32, 1);
        for (const auto& [chunk, threads] : {std::pair{8, 2}, {16, 3}, {128, 1}}) {
            const FrameBuffer fb = render(g.scene, Arithmetic::Fixed, chunk, threads);
            ASSERT_TRUE(fb.rgba == ref.rgba)
                << g.name << " chunk " << chunk << " threads " << threads;
            ASSERT_TRUE(fb.depth == ref.depth) << g.name << " chunk " << chunk;
        }
    }
}

// Every distinct vector line of the frame, but setup's (whose primitive is whole in every chunk
// it reaches) and coverage's (whose pixels are the box cut to the chunk): the stages' 16- and
// 24-bit values, which an 8-bit image can hide.
std::set<std::string> stage_lines(const Scene& s, int chunk) {
    Scene c = s;
    c.options.chunk_size = chunk;
    const std::string dir = make_temp_dir() + "/v";
    write_vectors(c, dir, {});
    std::set<std::string> lines;
    for (const auto& folder : std::filesystem::directory_iterator(dir)) {
        if (!folder.is_directory()) continue;
        for (const char* stage : {"depth_check", "shade", "texture_level", "texel_address",
                                  "texture_filter", "blend", "resolve"}) {
            std::ifstream f(folder.path() / (std::string(stage) + ".txt"));
            for (std::string l; std::getline(f, l);)
                if (!l.empty() && l[0] != '#') lines.insert(std::string(stage) + ": " + l);
        }
    }
    return lines;
}

TEST(FixedPoint, StageValuesIdenticalAcrossChunkSizes) {
    // Textured, transparent, anti-aliased: every stage runs.
    Scene s = gallery(40, 30)[1].scene;
    s.options.antialias = Antialias::ABuffer8;
    const std::set<std::string> ref = stage_lines(s, 32);
    EXPECT_GT(ref.size(), 1000u);
    for (int chunk : {8, 16}) EXPECT_TRUE(stage_lines(s, chunk) == ref) << "chunk " << chunk;
}

TEST(FixedPoint, UnsupportedOptionsAreOneLineErrors) {
    Scene s = gallery(32, 24).front().scene;
    s.options.arithmetic = Arithmetic::Fixed;
    s.options.shading = Shading::Phong;
    for (Material& m : s.materials) m.shading.reset();
    FrameBuffer fb;
    Renderer r;
    EXPECT_EQ(error_message([&] { r.render(s, fb); }),
              "scene: options.arithmetic: fixed does not support phong shading of materials[0] "
              "(flat, gouraud and fast_phong only: Phong's per-pixel square roots are no stage "
              "of section 4's)");
    // Fast Phong where setup would fall back to Phong.
    s.options.shading = Shading::FastPhong;
    s.materials[0].model = LightingModel::CookTorrance;
    EXPECT_EQ(error_message([&] { r.render(s, fb); }),
              "scene: options.arithmetic: fixed does not support fast_phong shading of "
              "materials[0] (with the cook_torrance model: Fast Phong expands phong and blinn "
              "only)");
    s.materials[0].model = LightingModel::Phong;
    Light spot;
    spot.type = LightType::Spot;
    s.lights.push_back(spot);
    EXPECT_EQ(error_message([&] { r.render(s, fb); }),
              "scene: options.arithmetic: fixed does not support fast_phong shading of "
              "materials[0] (under a spot light: its cone is no low-order polynomial)");
    s.lights.pop_back();
    s.options.shading = Shading::Gouraud;
    s.options.organisation = Organisation::Heresy;
    s.options.antialias = Antialias::None;  // which Heresy refuses first
    EXPECT_EQ(error_message([&] { r.render(s, fb); }),
              "scene: options.arithmetic: fixed does not support organisation heresy (the golden "
              "model is of tessera's own chunks)");
    // Its planes' budget (fixed_types.h) holds to 8192 pixels a side; the float pipeline's to
    // kMaxViewport. Refused before anything is allocated.
    s.options.organisation = Organisation::Tessera;
    s.width = 8193;
    EXPECT_EQ(error_message([&] { r.render(s, fb); }),
              "scene: options.arithmetic: fixed does not support a 8193x24 viewport (at most 8192 "
              "pixels a side: its planes' int64 budget)");
}

int cli(const std::string& args) {
    const int raw =
        std::system((std::string(TESSERA_CLI) + " " + args + " >/dev/null 2>&1").c_str());
    return WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
}

// Flips the lowest bit of the last output of the first line of `file`; returns that line's number.
int flip_first_output(const std::string& file) {
    std::ifstream in(file);
    std::vector<std::string> lines;
    for (std::string l; std::getline(in, l);) lines.push_back(l);
    in.close();
    for (std::size_t i = 0; i < lines.size(); ++i) {
        if (lines[i].empty() || lines[i][0] == '#') continue;
        std::string& l = lines[i];
        const std::size_t end = l.find_last_not_of(' ');
        const char c = l[end];
        const int digit = c <= '9' ? c - '0' : c - 'a' + 10;
        l[end] = "0123456789abcdef"[digit ^ 1];
        std::ofstream out(file);
        for (const std::string& k : lines) out << k << "\n";
        return static_cast<int>(i + 1);
    }
    return 0;
}

TEST(FixedPoint, VectorsReplayAndAFlippedBitFails) {
    // The transparent quad over the textured stone, anti-aliased: every stage has lines.
    Scene s = gallery(48, 40)[1].scene;
    ASSERT_EQ(gallery(48, 40)[1].name, "fig5_3_transparent_quad");
    s.options.antialias = Antialias::ABuffer8;
    s.options.chunk_size = 16;
    const std::string dir = make_temp_dir() + "/vectors";
    ASSERT_EQ(write_vectors(s, dir, {{1, 1}}), 1);
    const VectorCheck ok = check_vectors(dir);
    EXPECT_EQ(ok.mismatch, "");
    EXPECT_GT(ok.lines, 1000u);
    for (const char* stage : {"setup", "coverage", "depth_check", "shade", "texture_level",
                              "texel_address", "texture_filter", "blend", "resolve"}) {
        std::ifstream f(dir + "/chunk_1_1/" + stage + ".txt");
        std::string l;
        int data = 0;
        while (std::getline(f, l)) data += !l.empty() && l[0] != '#';
        EXPECT_GT(data, 0) << stage;
    }
    for (const char* stage : {"depth_check", "texture_filter", "blend"}) {
        const std::string copy = make_temp_dir() + "/v";
        std::filesystem::copy(dir, copy, std::filesystem::copy_options::recursive);
        const std::string file = copy + "/chunk_1_1/" + stage + ".txt";
        const int line = flip_first_output(file);
        const VectorCheck bad = check_vectors(copy);
        EXPECT_EQ(bad.mismatch.rfind(file + ":" + std::to_string(line) + ": " + stage, 0), 0u)
            << bad.mismatch;
        if (std::string(stage) == "blend") {
            EXPECT_EQ(cli("vectors --check " + copy), 1);
            EXPECT_EQ(cli("vectors --check " + dir), 0);
            EXPECT_EQ(
                cli("vectors gallery:fig5_2_cone --width 32 --height 32 --chunk 1,0 -o " + copy),
                2);  // the frame has one chunk
        }
    }
    EXPECT_EQ(cli("render gallery:highlight_gouraud_phong --width 16 --height 16 --arithmetic "
                  "fixed -o " +
                  make_temp_dir() + "/x.png"),
              2);
}

}  // namespace
}  // namespace tessera

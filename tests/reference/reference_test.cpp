// Differential tests: tessera under the gl profile against Mesa's llvmpipe drawing the same scene
// with fixed-function OpenGL (reference.cpp). Every gallery scene and the dedicated scenes of
// scenes/; thresholds per scene, justified in docs/testing.md. On a failure the three images
// (tessera, llvmpipe, difference) are written to $TESSERA_REFERENCE_OUT or a temporary folder;
// with TESSERA_REFERENCE_OUT set, every comparison's are.
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <limits>
#include <string>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "geometry/viewing.h"
#include "reference.h"
#include "resolve.h"
#include "tessera/tessera.h"

namespace tessera::reference {
namespace {

namespace fs = std::filesystem;

constexpr int kWidth = 256, kHeight = 192;
constexpr double kExact = std::numeric_limits<double>::infinity();

// A scene's thresholds: PSNR over RGB at least `min_psnr` dB, and at most `max_over` of the
// pixels differing by more than 2/255 in a channel.
struct Threshold {
    double min_psnr;
    double max_over;  // fraction of the pixels
};
// Gouraud-lit opaque scenes (docs/testing.md: where their few differing pixels come from).
constexpr Threshold kLit{55.0, 0.0002};
// Scenes without specular highlights or depth ties (flat faces whose centroid and provoking
// vertex get the same colour; unlit meshes): no pixel over 2/255.
constexpr Threshold kNoOutliers{55.0, 0.0};
// Coverage and constant colours only: the same pixels, the same bits.
constexpr Threshold kIdentical{kExact, 0.0};

Scene load(const std::string& name) {
    LoadOptions lo;
    lo.width = kWidth;
    lo.height = kHeight;
    return load_scene(std::string(TESSERA_REFERENCE_SCENES) + "/" + name + ".json", lo);
}

// The scene under the gl profile with only the options the reference models (clip, shading,
// depth function, culling); every other option at its default, so anti-aliasing is off (the
// anti-aliased comparisons turn it on themselves).
Scene gl_profile(const Scene& in) {
    Scene s = in;
    Options o;
    o.chunk_size = in.options.chunk_size;
    o.clip = in.options.clip;
    o.shading = in.options.shading;
    o.depth_func = in.options.depth_func;
    o.cull = in.options.cull;
    o.profile = Profile::GL;
    s.options = o;
    return s;
}

fs::path artefact_dir() {
    const char* env = std::getenv("TESSERA_REFERENCE_OUT");
    fs::path dir = env && *env ? fs::path(env) : fs::temp_directory_path() / "tessera_reference";
    fs::create_directories(dir);
    return dir;
}

Comparison render_and_compare(const Scene& scene, const std::string& label,
                              FrameBuffer* ours_out = nullptr, const ReferenceOptions& ro = {}) {
    Scene s = scene;
    s.options.threads = 1;  // ctest runs tests side by side; the image is the same for any count
    Renderer renderer;
    FrameBuffer ours;
    renderer.render(s, ours);
    const FrameBuffer ref = render_reference(s, ro);
    const Comparison c = compare(ours, ref);
    // The figures docs/testing.md quotes.
    std::cout << fmt::format(
        "[reference] {}: PSNR {:.2f} dB, {} of {} pixels over 2/255, largest "
        "difference {}\n",
        label, c.psnr, c.over, c.pixels, c.max_difference);
    if (ours_out) *ours_out = ours;
    return c;
}

void expect_within(const Scene& scene, const std::string& label, Threshold t,
                   const ReferenceOptions& ro = {}) {
    FrameBuffer ours;
    const Comparison c = render_and_compare(scene, label, &ours, ro);
    const bool ok = c.psnr >= t.min_psnr && c.over_fraction() <= t.max_over;
    EXPECT_GE(c.psnr, t.min_psnr) << label;
    EXPECT_LE(c.over_fraction(), t.max_over) << label << ": " << c.over << " pixels over 2/255";
    // With TESSERA_REFERENCE_OUT set, every comparison leaves its images (to look at them).
    const char* keep = std::getenv("TESSERA_REFERENCE_OUT");
    if (!ok || (keep && *keep)) {
        Scene s = scene;
        s.options.threads = 1;
        const FrameBuffer ref = render_reference(s, ro);
        std::string stem = label;
        for (char& ch : stem)
            if (ch == '/' || ch == ' ' || ch == ':') ch = '_';
        const fs::path dir = artefact_dir();
        write_png(ours, (dir / (stem + ".tessera.png")).string());
        write_png(ref, (dir / (stem + ".llvmpipe.png")).string());
        write_png(difference_image(ours, ref), (dir / (stem + ".diff.png")).string());
        if (!ok)
            ADD_FAILURE() << "images written to " << (dir / stem).string()
                          << ".{tessera,llvmpipe,diff}.png";
    }
}

Scene gallery_scene(const std::string& name) {
    for (GalleryScene& g : gallery(kWidth, kHeight))
        if (g.name == name) return gl_profile(g.scene);
    throw Error("no gallery scene " + name);
}

// Textured scenes: measured, then set a little below (docs/testing.md, "Textures", gives each
// figure and where its differences come from). Level selection: llvmpipe computes lambda once per
// 2x2 quad from finite differences, tessera per pixel from the analytic derivatives, so pixels
// near a level boundary read different levels (large differences, few pixels). Filtering:
// llvmpipe's bilinear weights are 8-bit fixed point, and minified far texels are sensitive to the
// different interpolation set-up (snapped or unsnapped vertices).
Threshold textured_plane_threshold(TextureFilter f) {
    switch (f) {
        case TextureFilter::Nearest:
            return {45.0, 0.001};  // 47.76 dB, 24 pixels over (level boundaries)
        case TextureFilter::Bilinear:
            return {42.0, 0.008};  // 44.81 dB, 289 pixels over (level boundaries)
        default:
            return {50.0, 0.04};  // 52.11 dB, 1,526 pixels over (blend weight frac(lambda))
    }
}
Threshold level0_threshold(TextureFilter f) {
    if (f == TextureFilter::Nearest) return kNoOutliers;  // 81.13 dB, none over
    return {53.0, 0.0125};  // 56.25 dB, 506 pixels over, all near the horizon
}
Threshold wrap_threshold(TextureFilter) { return kNoOutliers; }
// The receding plane with four repeats, each wrap: measured over the three wraps, then set a
// little below; the differences are the level selection's (docs/testing.md, item 11).
Threshold receding_threshold(TextureFilter f) {
    switch (f) {
        case TextureFilter::Nearest:
            return kNoOutliers;  // 81.56-81.96 dB, none over
        case TextureFilter::Bilinear:
            return {44.0, 0.01};  // 45.70-46.78 dB, 390-399 pixels over (level boundaries)
        default:
            return {50.0, 0.02};  // 52.07-54.00 dB, 827-846 pixels over (frac(lambda))
    }
}  // 58.5-99.8 dB, none over
Threshold steep_threshold() { return {50.0, 0.005}; }  // 52.97 dB, 169 pixels over (levels)
// Anisotropic filtering: set from the measurement (docs/testing.md).
constexpr Threshold kAnisotropic{33.0, 0.21};  // 34.56 dB, 9,512 pixels (19.4%) over

// The gallery: the textured scenes with their own thresholds.
Threshold gallery_threshold(const std::string& name) {
    if (name == "checker_plane") return textured_plane_threshold(TextureFilter::Trilinear);
    if (name == "fig5_4_ring_cube") return {58.0, 0.0005};  // 63.26 dB, 12 over by 3/255
    return kLit;
}

// ---- the gallery -------------------------------------------------------------------------------

class Gallery : public ::testing::TestWithParam<std::string> {};

TEST_P(Gallery, MatchesLlvmpipe) {
    for (GalleryScene& g : gallery(kWidth, kHeight)) {
        if (g.name != GetParam()) continue;
        // Transparent scenes as they are: the reference composites their layers by depth.
        std::string label = "gallery/" + g.name;
        Scene s = gl_profile(g.scene);
        // Per-pixel shading and the lighting models past Phong's have no fixed-function
        // counterpart: such scenes compare Gouraud-shaded with the Phong model (in the gl
        // profile, Blinn's), which still checks their geometry and visibility.
        bool fixed_function =
            s.options.shading == Shading::Flat || s.options.shading == Shading::Gouraud;
        for (const Material& m : s.materials)
            fixed_function =
                fixed_function && m.model == LightingModel::Phong &&
                (!m.shading || *m.shading == Shading::Flat || *m.shading == Shading::Gouraud);
        if (!fixed_function) {
            label += " (gouraud, phong model)";
            s.options.shading = Shading::Gouraud;
            for (Material& m : s.materials) {
                m.shading.reset();
                m.model = LightingModel::Phong;
            }
        }
        expect_within(s, label, gallery_threshold(g.name));
        return;
    }
    FAIL() << "no gallery scene " << GetParam();
}

std::vector<std::string> gallery_names() {
    std::vector<std::string> names;
    for (const GalleryScene& g : gallery(16, 16)) names.push_back(g.name);
    return names;
}

INSTANTIATE_TEST_SUITE_P(Reference, Gallery, ::testing::ValuesIn(gallery_names()),
                         [](const auto& p) { return p.param; });

// ---- dedicated scenes --------------------------------------------------------------------------

TEST(Reference, GouraudWithSeveralPointAndDirectionalLights) {
    expect_within(load("lights"), "lights", kLit);
}

class DepthFuncs : public ::testing::TestWithParam<DepthFunc> {};

TEST_P(DepthFuncs, MatchLlvmpipe) {
    Scene s = load("depth");
    s.options.depth_func = GetParam();
    expect_within(s, fmt::format("depth/{}", to_string(GetParam())), kLit);
}

INSTANTIATE_TEST_SUITE_P(Reference, DepthFuncs,
                         ::testing::Values(DepthFunc::Never, DepthFunc::Less, DepthFunc::Equal,
                                           DepthFunc::LessEqual, DepthFunc::Greater,
                                           DepthFunc::NotEqual, DepthFunc::GreaterEqual,
                                           DepthFunc::Always),
                         [](const auto& p) { return std::string(to_string(p.param)); });

class Culling : public ::testing::TestWithParam<CullMode> {};

TEST_P(Culling, MatchesLlvmpipe) {
    Scene s = load("cull");
    s.options.cull = GetParam();
    expect_within(s, fmt::format("cull/{}", to_string(GetParam())), kLit);
}

INSTANTIATE_TEST_SUITE_P(Reference, Culling,
                         ::testing::Values(CullMode::None, CullMode::Back, CullMode::Front),
                         [](const auto& p) { return std::string(to_string(p.param)); });

class Clipping : public ::testing::TestWithParam<ClipMode> {};

// Objects through each of the six planes and a triangle through the eye plane (w changes sign).
TEST_P(Clipping, AllSixPlanesAndTheEyePlane) {
    Scene s = load("clip");
    s.options.clip = GetParam();
    expect_within(s, fmt::format("clip/{}", to_string(GetParam())), kLit);
}

INSTANTIATE_TEST_SUITE_P(Reference, Clipping, ::testing::Values(ClipMode::Clip, ClipMode::Scissor),
                         [](const auto& p) { return std::string(to_string(p.param)); });

TEST(Reference, ParallelProjectionViewerAtInfinity) {
    expect_within(load("parallel"), "parallel", kLit);
}

TEST(Reference, ObliquePerspectiveVrcCamera) { expect_within(load("oblique"), "oblique", kLit); }

// Flat faces lit by directional lights without specular: the centroid (tessera) and the
// provoking vertex (GL) get the same colour, up to float rounding.
TEST(Reference, FlatShadingOfFacetedMeshes) { expect_within(load("flat"), "flat", kNoOutliers); }

// Unlit triangles with vertices and edges on pixel centres: the fill rule decides every such
// pixel, and the gl profile's rule must decide it as llvmpipe does.
TEST(Reference, EdgesThroughPixelCentresFollowTheFillRule) {
    expect_within(load("edges"), "edges", kIdentical);
}

// Meshes built in code may come without normals: tessera lights them by the ambient term alone,
// which the reference draws unlit with those colours (docs/testing.md).
TEST(Reference, MeshesWithoutNormalsGetTheAmbientTermAlone) {
    Scene s = load("cull");
    for (Object& o : s.objects) {
        Mesh m = *o.mesh;
        m.normals.clear();
        o.mesh = std::make_shared<const Mesh>(std::move(m));
    }
    expect_within(s, "cull without normals", kNoOutliers);
}

// ---- textures ----------------------------------------------------------------------------------

// The gallery's receding checkerboard (24 repeats of an 8x8 checker on a 60x60 plane) under each
// filter: magnified near the eye, minified through every level towards the horizon.
class TexturedPlane : public ::testing::TestWithParam<TextureFilter> {};

TEST_P(TexturedPlane, MatchesLlvmpipe) {
    Scene s = gallery_scene("checker_plane");
    for (Material& m : s.materials) m.sampler.filter = GetParam();
    expect_within(s, fmt::format("textured plane/{}", to_string(GetParam())),
                  textured_plane_threshold(GetParam()));
}

INSTANTIATE_TEST_SUITE_P(Reference, TexturedPlane,
                         ::testing::Values(TextureFilter::Nearest, TextureFilter::Bilinear,
                                           TextureFilter::Trilinear),
                         [](const auto& p) { return std::string(to_string(p.param)); });

// The same plane with the level of detail clamped to level 0 (max_lod 0): every pixel samples
// level 0, so the filters and texture coordinates are compared without the level selection.
class TexturedPlaneLevel0 : public ::testing::TestWithParam<TextureFilter> {};

TEST_P(TexturedPlaneLevel0, MatchesLlvmpipe) {
    Scene s = gallery_scene("checker_plane");
    for (Material& m : s.materials) {
        m.sampler.filter = GetParam();
        m.sampler.max_lod = 0.0f;
    }
    expect_within(s, fmt::format("textured plane, level 0/{}", to_string(GetParam())),
                  level0_threshold(GetParam()));
}

INSTANTIATE_TEST_SUITE_P(Reference, TexturedPlaneLevel0,
                         ::testing::Values(TextureFilter::Nearest, TextureFilter::Bilinear,
                                           TextureFilter::Trilinear),
                         [](const auto& p) { return std::string(to_string(p.param)); });

// Each wrap under each filter on the receding plane: texture coordinates -1.5..2.5 across it
// (four repeats of the 8x8 checker, mirrored, or the edge texels smeared), magnified near the
// eye and minified through the levels towards the horizon.
struct RecedingCase {
    TextureWrap wrap;
    TextureFilter filter;
};
class RecedingWraps : public ::testing::TestWithParam<RecedingCase> {};

TEST_P(RecedingWraps, MatchLlvmpipe) {
    Scene s = gallery_scene("checker_plane");
    for (Material& m : s.materials) {
        m.sampler.wrap_s = m.sampler.wrap_t = GetParam().wrap;
        m.sampler.filter = GetParam().filter;
    }
    for (Object& o : s.objects) {
        Mesh m = *o.mesh;
        for (glm::vec2& t : m.texcoords) t = t / 24.0f * 4.0f - 1.5f;  // the gallery's 0..24
        o.mesh = std::make_shared<const Mesh>(std::move(m));
    }
    expect_within(s,
                  fmt::format("receding wrap/{} {}", to_string(GetParam().wrap),
                              to_string(GetParam().filter)),
                  receding_threshold(GetParam().filter));
}

INSTANTIATE_TEST_SUITE_P(
    Reference, RecedingWraps,
    ::testing::Values(RecedingCase{TextureWrap::Repeat, TextureFilter::Nearest},
                      RecedingCase{TextureWrap::Clamp, TextureFilter::Nearest},
                      RecedingCase{TextureWrap::Mirror, TextureFilter::Nearest},
                      RecedingCase{TextureWrap::Repeat, TextureFilter::Bilinear},
                      RecedingCase{TextureWrap::Clamp, TextureFilter::Bilinear},
                      RecedingCase{TextureWrap::Mirror, TextureFilter::Bilinear},
                      RecedingCase{TextureWrap::Repeat, TextureFilter::Trilinear},
                      RecedingCase{TextureWrap::Clamp, TextureFilter::Trilinear},
                      RecedingCase{TextureWrap::Mirror, TextureFilter::Trilinear}),
    [](const auto& p) {
        return fmt::format("{}_{}", to_string(p.param.wrap), to_string(p.param.filter));
    });

// The stone quad facing the camera with texture coordinates -1.5..2.5 on both axes: four
// repeats, mirrored, or the edge texels smeared, magnified bilinearly (and nearest).
struct WrapCase {
    TextureWrap wrap;
    TextureFilter filter;
};
class TextureWraps : public ::testing::TestWithParam<WrapCase> {};

TEST_P(TextureWraps, MatchLlvmpipe) {
    Scene s = gallery_scene("fig5_1_stone_quad");
    for (Material& m : s.materials) {
        m.sampler.wrap_s = m.sampler.wrap_t = GetParam().wrap;
        m.sampler.filter = GetParam().filter;
    }
    for (Object& o : s.objects) {
        Mesh m = *o.mesh;
        for (glm::vec2& t : m.texcoords) t = t * 4.0f - 1.5f;
        o.mesh = std::make_shared<const Mesh>(std::move(m));
    }
    expect_within(s,
                  fmt::format("wrap/{} {}", to_string(GetParam().wrap),
                              to_string(GetParam().filter)),
                  wrap_threshold(GetParam().filter));
}

INSTANTIATE_TEST_SUITE_P(
    Reference, TextureWraps,
    ::testing::Values(WrapCase{TextureWrap::Repeat, TextureFilter::Bilinear},
                      WrapCase{TextureWrap::Clamp, TextureFilter::Bilinear},
                      WrapCase{TextureWrap::Mirror, TextureFilter::Bilinear},
                      WrapCase{TextureWrap::Repeat, TextureFilter::Nearest},
                      WrapCase{TextureWrap::Clamp, TextureFilter::Nearest},
                      WrapCase{TextureWrap::Mirror, TextureFilter::Nearest}),
    [](const auto& p) {
        return fmt::format("{}_{}", to_string(p.param.wrap), to_string(p.param.filter));
    });

// The stone quad (two triangles) turned 75 degrees away from the camera: affine interpolation
// would bend the texture along the diagonal; both sides must interpolate perspective-correctly.
TEST(Reference, PerspectiveCorrectTexturedQuadAtASteepAngle) {
    Scene s = gallery_scene("fig5_1_stone_quad");
    for (Object& o : s.objects)
        o.transform = glm::rotate(glm::scale(glm::mat4(1.0f), {1.6f, 1.6f, 1.0f}),
                                  glm::radians(-75.0f), glm::vec3(1, 0, 0)) *
                      o.transform;
    for (Material& m : s.materials) m.sampler.filter = TextureFilter::Bilinear;
    expect_within(s, "steep textured quad", steep_threshold());
}

// The three wraps give three different pictures on the quad of the wrap tests (so that each
// test checks its own mode).
TEST(Reference, WrapModesAreToldApart) {
    auto render = [](TextureWrap w) {
        Scene s = gallery_scene("fig5_1_stone_quad");
        for (Material& m : s.materials) m.sampler.wrap_s = m.sampler.wrap_t = w;
        for (Object& o : s.objects) {
            Mesh m = *o.mesh;
            for (glm::vec2& t : m.texcoords) t = t * 4.0f - 1.5f;
            o.mesh = std::make_shared<const Mesh>(std::move(m));
        }
        return render_reference(s);
    };
    const FrameBuffer repeat = render(TextureWrap::Repeat), clamp = render(TextureWrap::Clamp),
                      mirror = render(TextureWrap::Mirror);
    EXPECT_GT(compare(repeat, clamp).over, 1000u);
    EXPECT_GT(compare(repeat, mirror).over, 1000u);
    EXPECT_GT(compare(clamp, mirror).over, 1000u);
}

// ---- the comparison has teeth ------------------------------------------------------------------

// The thesis profile (clamped attenuation, Phong's R.V) must fail the threshold the gl profile
// passes on the same scene: the test can tell the two lighting equations apart.
TEST(Reference, ThesisLightingIsDistinguishedFromGL) {
    Scene s = load("lights");
    s.options.profile = Profile::Thesis;
    const Comparison c = render_and_compare(s, "lights under the thesis profile");
    EXPECT_TRUE(c.psnr < kLit.min_psnr || c.over_fraction() > kLit.max_over) << c.psnr;
}

TEST(Reference, ThesisFillRuleIsDistinguishedFromGL) {
    Scene s = load("edges");
    s.options.profile = Profile::Thesis;
    const Comparison c = render_and_compare(s, "edges under the thesis profile");
    EXPECT_GT(c.over, 100u);
}

// The depth scene draws one ball twice at the same depth: less keeps the first, lequal the
// second, notequal the first; so the eight functions are told apart by the scene itself.
TEST(Reference, DepthSceneSeparatesTheFunctions) {
    auto render = [](DepthFunc f) {
        Scene s = load("depth");
        s.options.depth_func = f;
        return render_reference(s);
    };
    const FrameBuffer less = render(DepthFunc::Less), lequal = render(DepthFunc::LessEqual);
    const FrameBuffer always = render(DepthFunc::Always), notequal = render(DepthFunc::NotEqual);
    EXPECT_GT(compare(less, lequal).over, 1000u);
    EXPECT_GT(compare(lequal, always).over, 1000u);
    EXPECT_GT(compare(less, notequal).over, 1000u);
}

// ---- transparency ------------------------------------------------------------------------------

// A see-through ball drawn with both faces, an opaque ring through it, a tinted quad cutting into
// it, a checkered film in front, given in no depth order: the reference composites each pixel's
// layers by depth (intersections included), as tessera's A-buffer does.
TEST(Reference, TransparentSurfacesThroughEachOtherInAnyOrder) {
    expect_within(load("transparent"), "transparent", kLit);
}

// The comparison has teeth: GL blending in submission order (what an application without
// sorting gets) is wrong where surfaces overlap out of order, and fails the same threshold.
TEST(Reference, BlendingInSubmissionOrderIsToldApart) {
    ReferenceOptions submission;
    submission.transparency = Transparency::Submission;
    for (const char* name : {"fig5_4_transparent_front_to_back", "fig5_4_transparent_shuffled"}) {
        const Comparison c = render_and_compare(gallery_scene(name),
                                                fmt::format("{} blended in submission order", name),
                                                nullptr, submission);
        EXPECT_TRUE(c.psnr < kLit.min_psnr || c.over_fraction() > kLit.max_over) << name;
    }
    const Comparison c = render_and_compare(load("transparent"),
                                            "transparent blended in submission order", nullptr,
                                            submission);
    EXPECT_TRUE(c.psnr < kLit.min_psnr || c.over_fraction() > kLit.max_over);
}

// The oracle itself: the reference's layers give the same bits whatever order the panes come in,
// and GL's own blending agrees with them when the panes are given back to front.
TEST(Reference, ReferenceLayersDoNotDependOnOrder) {
    const FrameBuffer a = render_reference(gallery_scene("fig5_4_transparent_back_to_front"));
    const FrameBuffer b = render_reference(gallery_scene("fig5_4_transparent_front_to_back"));
    const FrameBuffer c = render_reference(gallery_scene("fig5_4_transparent_shuffled"));
    EXPECT_EQ(a.rgba, b.rgba);
    EXPECT_EQ(a.rgba, c.rgba);
    ReferenceOptions submission;
    submission.transparency = Transparency::Submission;
    const FrameBuffer blended =
        render_reference(gallery_scene("fig5_4_transparent_back_to_front"), submission);
    const Comparison d = compare(a, blended);
    EXPECT_GE(d.psnr, kLit.min_psnr);
    EXPECT_LE(d.over_fraction(), kLit.max_over);
}

// The compositing arithmetic on hand-made layers: two layers over an opaque pixel, given in
// either order, against the over operator written out.
TEST(ReferenceResolve, CompositesLayersNearestFirst) {
    const std::uint8_t base[4] = {200, 100, 0, 255};
    const Layer near{0, 0.25f, {255, 0, 0, 128}}, far{0, 0.5f, {0, 0, 255, 64}};
    for (bool reversed : {false, true}) {
        std::vector<Layer> layers = reversed ? std::vector<Layer>{far, near}
                                             : std::vector<Layer>{near, far};
        std::vector<std::uint8_t> pixel(base, base + 4);
        composite_layers(layers, pixel);
        const double an = 128 / 255.0, af = 64 / 255.0;
        for (int k = 0; k < 3; ++k) {
            const double expected = an * near.rgba[k] + (1 - an) * af * far.rgba[k] +
                                    (1 - an) * (1 - af) * base[k];
            EXPECT_NEAR(pixel[k], expected, 0.5 + 1e-9) << k;
        }
        EXPECT_EQ(pixel[3], 255);
    }
}

// The downsample averages the 16 samples of each block, or the 8 of its checkerboard whose
// (column + row from the top) is even; GL's rows count from the bottom.
TEST(ReferenceResolve, DownsampleAveragesTesserasSamples) {
    constexpr int f = 4;
    std::vector<std::uint8_t> src(f * f * 4, 0);
    for (int j = 0; j < f; ++j)      // row from the top
        for (int i = 0; i < f; ++i)  // column
            src[((f - 1 - j) * f + i) * 4] = (i + j) % 2 == 0 ? 200 : 40;
    EXPECT_EQ(downsample(src, 1, 1, f, Antialias::ABuffer16)[0], 120);
    EXPECT_EQ(downsample(src, 1, 1, f, Antialias::ABuffer8)[0], 200);
}

// ---- anti-aliasing -----------------------------------------------------------------------------

// The reference draws an anti-aliased scene 4 times as wide and high and averages each 4x4 block
// over tessera's samples: the block's pixel centres are tessera's sample positions, GL's fill
// rule decides the ties at them, so coverage can be compared exactly.
Scene antialiased(Scene s, Antialias a) {
    s.options.antialias = a;
    return s;
}

// Every triangle one constant, unlit colour: what each pixel shows is then its samples' coverage
// alone, and the two sides must agree to rounding.
Scene constant_colours(const Scene& in) {
    return unlit_triangles(in, [](std::uint32_t id) {
        const std::uint32_t h = (id + 1) * 2654435761u;
        return glm::vec4(float(h & 255) / 255.0f, float((h >> 8) & 255) / 255.0f,
                         float((h >> 16) & 255) / 255.0f, 1.0f);
    });
}

// Triangles of every slope and size, overlapping at distinct constant depths, with their vertices
// on the 1/256-pixel grid under a parallel camera whose window is the viewport (one unit, one
// pixel). Both sides then snap every vertex to itself (tessera to 1/256 of a pixel, llvmpipe to
// 1/256 of a supersampled pixel, a finer grid holding the same points), edges pass exactly
// through sample positions where the fill rule decides, and coverage must agree to the sample.
Scene snapped_triangles(int count) {
    Scene s = load("edges");
    s.objects.clear();
    Mesh m;
    std::uint32_t state = 12345;
    const auto next = [&state](int n) {
        state = state * 1664525u + 1013904223u;
        return static_cast<int>((state >> 8) % static_cast<std::uint32_t>(n));
    };
    for (int i = 0; i < count; ++i) {
        const int size = 5 + next(56);  // pixels
        const int cx = 8 + next(240), cy = 8 + next(176);
        const float z = -4.0f + 8.0f * (float(next(count * 4)) + 0.5f) / float(count * 4);
        for (int k = 0; k < 3; ++k) {
            const int x = std::clamp(cx * 256 + next(2 * size * 256) - size * 256, 0, 256 * 256);
            const int y = std::clamp(cy * 256 + next(2 * size * 256) - size * 256, 0, 192 * 256);
            m.positions.push_back({float(x) / 256.0f, float(y) / 256.0f, z});
        }
        const auto v = static_cast<std::uint32_t>(3 * i);
        m.triangles.push_back({{v, v + 1, v + 2}});
    }
    s.objects.push_back({"snapped triangles", std::make_shared<const Mesh>(std::move(m)),
                         glm::mat4(1.0f), 0});
    return s;
}

struct CoverageCase {
    const char* scene;  // a gallery scene, "edges", or "snapped"
    Antialias antialias;
    Threshold threshold;
};
class AntialiasedCoverage : public ::testing::TestWithParam<CoverageCase> {};

TEST_P(AntialiasedCoverage, MatchesSupersampledLlvmpipe) {
    const CoverageCase& p = GetParam();
    const std::string name = p.scene;
    const Scene base = name == "edges"     ? load(name)
                       : name == "snapped" ? snapped_triangles(400)
                                           : gallery_scene(name);
    expect_within(antialiased(constant_colours(base), p.antialias),
                  fmt::format("coverage/{} {}", name, to_string(p.antialias)), p.threshold);
}

// Perspective scenes: their vertices land off the 1/256 grid, and llvmpipe snaps them to a grid
// 4 times finer than tessera's, so an edge can sit up to 1/512 pixel apart on the two sides and a
// sample that close to it flips (docs/testing.md). Measured, then set a little above.
INSTANTIATE_TEST_SUITE_P(
    Reference, AntialiasedCoverage,
    ::testing::Values(CoverageCase{"edges", Antialias::ABuffer16, kNoOutliers},
                      CoverageCase{"edges", Antialias::ABuffer8, kNoOutliers},
                      CoverageCase{"snapped", Antialias::ABuffer16, kNoOutliers},
                      CoverageCase{"snapped", Antialias::ABuffer8, kNoOutliers},
                      CoverageCase{"fig5_2_cone", Antialias::ABuffer16, {58.0, 0.001}},
                      CoverageCase{"fig5_2_cone", Antialias::ABuffer8, {55.0, 0.0005}},
                      CoverageCase{"fig5_4_ring_cube", Antialias::ABuffer16, {58.0, 0.001}},
                      CoverageCase{"spheres", Antialias::ABuffer16, {45.0, 0.03}},
                      CoverageCase{"spheres", Antialias::ABuffer8, {42.0, 0.018}}),
    [](const auto& p) { return fmt::format("{}_{}", p.param.scene, to_string(p.param.antialias)); });

// Lit and textured, anti-aliased: tessera shades a primitive once a pixel (lazily, at the pixel
// centre) where the supersampled reference shades each of its 16 samples, and filters a texture
// once at level lambda where the reference averages 16 probes two levels finer. The thresholds
// are set from those differences (docs/testing.md, "Anti-aliasing").
struct LitCase {
    const char* scene;
    Antialias antialias;
    Threshold threshold;
};
class AntialiasedLit : public ::testing::TestWithParam<LitCase> {};

TEST_P(AntialiasedLit, MatchesSupersampledLlvmpipe) {
    const LitCase& p = GetParam();
    const std::string name = p.scene;
    const Scene base = name == "transparent" || name == "lights" ? load(name) : gallery_scene(name);
    expect_within(antialiased(base, p.antialias),
                  fmt::format("antialiased/{} {}", name, to_string(p.antialias)), p.threshold);
}

INSTANTIATE_TEST_SUITE_P(
    Reference, AntialiasedLit,
    ::testing::Values(LitCase{"fig5_2_cone", Antialias::ABuffer16, {60.0, 0.001}},
                      LitCase{"lights", Antialias::ABuffer16, {50.0, 0.02}},
                      LitCase{"spheres", Antialias::ABuffer16, {42.0, 0.13}},
                      LitCase{"transparent", Antialias::ABuffer16, {53.0, 0.012}},
                      LitCase{"fig5_4_transparent_shuffled", Antialias::ABuffer16, {53.0, 0.006}},
                      LitCase{"fig5_4_ring_cube", Antialias::ABuffer16, {52.0, 0.016}}),
    [](const auto& p) { return fmt::format("{}_{}", p.param.scene, to_string(p.param.antialias)); });

// ---- more texture filters ----------------------------------------------------------------------

// The per-primitive level of detail (section 4.3.1): one lambda a triangle. The reference draws
// each triangle with GL's lambda clamped to the value it computes from the triangle's window and
// texture areas, so the filters compare without the per-pixel level selection's differences.
class PrimitiveLod : public ::testing::TestWithParam<TextureFilter> {};

TEST_P(PrimitiveLod, MatchesLlvmpipe) {
    // A receding plane wholly in front of the eye, 16 x 40 units from 2 to 42 units away,
    // tessellated finely enough that the level steps from triangle to triangle. Scissoring
    // rather than clipping: tessera takes the level of a clipped triangle per clipped piece,
    // whose texel-to-pixel ratio differs under perspective from the whole triangle's.
    Scene s = gallery_scene("checker_plane");
    Mesh plane = make_plane(16, 24);
    for (glm::vec2& t : plane.texcoords) t *= glm::vec2(8.0f, 20.0f);
    s.objects[0].mesh = std::make_shared<const Mesh>(std::move(plane));
    s.objects[0].transform =
        glm::translate(glm::mat4(1.0f), {0, 0, -18}) *
        glm::rotate(glm::scale(glm::mat4(1.0f), {8, 1, 20}), glm::radians(-90.0f),
                    glm::vec3(1, 0, 0));
    s.options.clip = ClipMode::Scissor;
    for (Material& m : s.materials) {
        m.sampler.filter = GetParam();
        m.sampler.lod = LodRule::Primitive;
    }
    // Nearest: a pixel centre within rounding of a texel boundary can pick the neighbour (2
    // pixels measured).
    const Threshold t = GetParam() == TextureFilter::Nearest ? Threshold{48.0, 0.0001} : kNoOutliers;
    expect_within(s, fmt::format("per-primitive lod/{}", to_string(GetParam())), t);
}

INSTANTIATE_TEST_SUITE_P(Reference, PrimitiveLod,
                         ::testing::Values(TextureFilter::Nearest, TextureFilter::Bilinear,
                                           TextureFilter::Trilinear),
                         [](const auto& p) { return std::string(to_string(p.param)); });

// Anisotropic filtering: llvmpipe's is an elliptical weighted average (Gaussian weights over the
// footprint's ellipse, after softpipe's), tessera's N trilinear probes along the major axis
// (EXT_texture_filter_anisotropic's outline). They keep the same detail sharp but do not agree
// texel for texel: the threshold is measured (docs/testing.md), and the comparison must show
// tessera's anisotropic image nearer llvmpipe's than tessera's trilinear image is.
TEST(Reference, AnisotropicFilteringOnTheRecedingPlane) {
    Scene s = gallery_scene("checker_plane");
    for (Material& m : s.materials) m.sampler.filter = TextureFilter::Anisotropic;
    expect_within(s, "textured plane/anisotropic", kAnisotropic);
    Scene trilinear = s;
    for (Material& m : trilinear.materials) m.sampler.filter = TextureFilter::Trilinear;
    trilinear.options.threads = s.options.threads = 1;
    Renderer renderer;
    FrameBuffer ours_anisotropic, ours_trilinear;
    renderer.render(s, ours_anisotropic);
    renderer.render(trilinear, ours_trilinear);
    const FrameBuffer theirs = render_reference(s);
    const Comparison near = compare(ours_anisotropic, theirs), far = compare(ours_trilinear, theirs);
    std::cout << fmt::format("[reference] textured plane: trilinear against llvmpipe's anisotropic: "
                             "PSNR {:.2f} dB, {} pixels over 2/255\n",
                             far.psnr, far.over);
    EXPECT_GT(near.psnr, far.psnr + 2.0);
    EXPECT_LT(near.over, far.over);
}

// ---- the GL camera ----------------------------------------------------------------------------

// The reference's projection (glFrustum/glOrtho from the camera's parameters) and tessera's
// viewing matrices (section 3.5.1) with the affine z remap z_gl = -2 z - w must be the same
// projective map: equal up to a positive factor, so that both clip against the same planes.
TEST(GLCameraTest, AgreesWithTesseraViewingUpToScale) {
    std::vector<Camera> cameras;
    cameras.push_back(look_at({0, 0, 5}, {0, 0, 0}, {0, 1, 0}, 45, 4.0f / 3.0f, 0.5f, 100));
    cameras.push_back(look_at({3, 2, -4}, {0.5f, 0, 1}, {0, 1, 0.2f}, 70, 2.0f, 0.1f, 20));
    Camera c;
    c.vrp = {0, 0, 2};
    c.vpn = {0, 0.2f, 1};
    c.prp = {0.6f, -0.3f, 3};
    c.umin = -1.2f, c.umax = 1.6f, c.vmin = -0.9f, c.vmax = 1.2f;
    c.front = 1;
    c.back = -8;
    cameras.push_back(c);
    c.projection = Projection::Parallel;
    cameras.push_back(c);
    c.prp = {0, 0, 10};
    cameras.push_back(c);
    glm::mat4 remap(1.0f);
    remap[2][2] = -2.0f;
    remap[3][2] = -1.0f;  // z_gl = -2 z - w, so depth (z_gl/w + 1)/2 = -z/w
    for (std::size_t i = 0; i < cameras.size(); ++i) {
        SCOPED_TRACE(i);
        const glm::dmat4 ours(remap * view_transform(cameras[i]).world_to_clip);
        const GLCamera g = gl_camera(cameras[i]);
        const glm::dmat4 theirs = glm::dmat4(g.projection) * glm::dmat4(g.eye_from_world);
        // The factor from the largest entry; every entry must then agree.
        double k = 0, largest = 0;
        for (int col = 0; col < 4; ++col)
            for (int row = 0; row < 4; ++row)
                if (std::abs(theirs[col][row]) > largest) {
                    largest = std::abs(theirs[col][row]);
                    k = ours[col][row] / theirs[col][row];
                }
        EXPECT_GT(k, 0.0);
        for (int col = 0; col < 4; ++col)
            for (int row = 0; row < 4; ++row)
                EXPECT_NEAR(ours[col][row], k * theirs[col][row], 1e-5 * std::abs(k) * largest)
                    << col << "," << row;
    }
}

}  // namespace
}  // namespace tessera::reference

int main(int argc, char** argv) {
    // One llvmpipe thread per test process: ctest runs the tests side by side. Read when the
    // first OSMesa context is made.
    setenv("LP_NUM_THREADS", "1", 0);
    ::testing::InitGoogleTest(&argc, argv);
    return RUN_ALL_TESTS();
}

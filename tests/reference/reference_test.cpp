// Differential tests: tessera under the gl profile against Mesa's llvmpipe drawing the same scene
// with fixed-function OpenGL (reference.cpp). Here: every gallery scene, the dedicated scenes of
// scenes/, that the comparison can tell conventions apart, and the GL camera; textures are in
// texture_reference_test.cpp, transparency and anti-aliasing in blend_reference_test.cpp.
// Thresholds per scene, justified in docs/testing.md.
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <string>
#include <utility>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "differential.h"
#include "geometry/viewing.h"

namespace tessera::reference {
namespace {

// The gallery: the textured scenes with their own thresholds.
Threshold gallery_threshold(const std::string& name) {
    if (name == "checker_plane") return textured_plane_threshold(TextureFilter::Trilinear);
    // Its floor is checker_plane's texture, trilinear; compared without its reflections.
    if (name == "environment_maps") return textured_plane_threshold(TextureFilter::Trilinear);
    if (name == "fig5_4_ring_cube") return {58.0, 0.0005};  // 63.26 dB, 12 over by 3/255
    // Its ground is checker_plane's texture, trilinear, under the ring cube's.
    if (name == "layers_composited") return textured_plane_threshold(TextureFilter::Trilinear);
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
        // profile, Blinn's), which still checks their geometry and visibility. Nor have
        // per-pixel environment maps (GL's texgen is per vertex): compared without them.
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
                m.environment.reset();
            }
        }
        // Fixed-function GL has no shadow maps: the shadowing scenes compare unshadowed (their
        // shadows are tested against geometry in tests/shadow_test.cpp).
        bool shadowed = false;
        for (Light& l : s.lights) shadowed = std::exchange(l.shadow, std::nullopt) || shadowed;
        if (shadowed) label += " (no shadows)";
        // Nor image layers: a layered scene compares as one image of all its objects (the
        // compositor is tested against formulas in tests/layers_test.cpp).
        if (!s.layers.empty()) {
            s.layers.clear();
            for (Object& o : s.objects) o.layer = 0;
            label += " (one layer)";
        }
        // Nor ground fog: compared without it (tests/fog_test.cpp checks it against quadrature).
        if (s.fog && is_ground_fog(s.fog->mode)) {
            s.fog.reset();
            label += " (no ground fog)";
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

// Two spot lights (a falloff exponent, a hard cone) and a point light on a tessellated floor and
// a ball: GL_SPOT_DIRECTION, GL_SPOT_CUTOFF and GL_SPOT_EXPONENT against tessera's spot lights.
TEST(Reference, GouraudWithSpotLights) { expect_within(load("spot"), "spot", kLit); }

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

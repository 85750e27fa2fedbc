// Differential tests of fog (raster/fog.h) against llvmpipe's fixed-function glFog, evaluated per
// fragment: each of OpenGL's three equations on the gallery's colonnade (|z| as the coordinate,
// GL's default), the radial distance (NV_fog_distance) on a finely tessellated floor, and fog
// under anti-aliasing. Thresholds and their error model in docs/testing.md ("Fog").
#include <memory>
#include <string>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "differential.h"

namespace tessera::reference {
namespace {

// The unlit floor's Gouraud colours differ by 1/255 at many pixels with or without fog (52.99 dB
// without): no pixel may differ by more (docs/testing.md, "Fog").
constexpr Threshold kFogFloor{50.0, 0.0};

Scene colonnade(FogMode mode) {
    Scene s = gallery_scene("fog_colonnade");
    Fog& f = *s.fog;
    f.mode = mode;
    f.start = 2.0f;
    f.end = 30.0f;
    f.density = mode == FogMode::Exp ? 0.12f : 0.08f;
    return s;
}

// A floor of 1 x 1 unit squares seen from 1.5 units above it, unlit (vertex colours), fading
// into fog by its distance from the eye: per-vertex radial distance, interpolated, is within
// 1/1000 of the exact distance on squares this small (docs/testing.md).
Scene floor_scene(FogMode mode, FogCoordinate coordinate) {
    Scene s;
    s.width = kWidth;
    s.height = kHeight;
    s.background = {0.3f, 0.3f, 0.35f};
    s.camera = look_at({0, 1.5f, 4.0f}, {0, 0.5f, -10.0f}, {0, 1, 0}, 60.0f,
                       float(kWidth) / float(kHeight), 0.5f, 100.0f);
    Light ambient;
    ambient.type = LightType::Ambient;
    ambient.colour = glm::vec3(1.0f);
    s.lights = {ambient};
    auto mesh = std::make_shared<Mesh>(make_plane(24, 60));
    mesh->normals.clear();
    for (const glm::vec3& p : mesh->positions)
        mesh->colours.push_back({0.5f + 0.5f * p.x, 0.8f, 0.5f - 0.4f * p.y, 1.0f});
    Object o;
    o.name = "floor";
    o.mesh = mesh;
    o.transform = glm::rotate(glm::scale(glm::mat4(1.0f), {12, 1, 30}), glm::radians(-90.0f),
                              glm::vec3(1, 0, 0));
    s.objects.push_back(o);
    Fog f;
    f.mode = mode;
    f.coordinate = coordinate;
    f.start = 1.0f;
    f.end = 25.0f;
    f.density = mode == FogMode::Exp ? 0.15f : 0.1f;
    f.colour = {0.85f, 0.85f, 0.9f};
    s.fog = f;
    s.options.profile = Profile::GL;
    return s;
}

class FogModes : public ::testing::TestWithParam<FogMode> {};

TEST_P(FogModes, ColonnadeMatchesLlvmpipe) {
    expect_within(colonnade(GetParam()),
                  std::string("fog/colonnade_") + std::string(to_string(GetParam())), kLit);
}

TEST_P(FogModes, UnlitFloorByDepthMatchesLlvmpipe) {
    expect_within(floor_scene(GetParam(), FogCoordinate::Depth),
                  std::string("fog/floor_depth_") + std::string(to_string(GetParam())), kFogFloor);
}

TEST_P(FogModes, UnlitFloorByDistanceMatchesLlvmpipe) {
    expect_within(floor_scene(GetParam(), FogCoordinate::Distance),
                  std::string("fog/floor_distance_") + std::string(to_string(GetParam())),
                  kFogFloor);
}

// The floor without fog: the baseline the fogged floors' figures are read against.
TEST(Reference, UnlitFloorWithoutFog) {
    Scene s = floor_scene(FogMode::Linear, FogCoordinate::Depth);
    s.fog.reset();
    expect_within(s, "fog/floor_without_fog", kFogFloor);
}

INSTANTIATE_TEST_SUITE_P(Reference, FogModes,
                         ::testing::Values(FogMode::Linear, FogMode::Exp, FogMode::Exp2),
                         [](const auto& p) { return std::string(to_string(p.param)); });

// Anti-aliased: the reference draws 4x as wide and high and averages tessera's sample positions;
// constant colours, so that what differs is coverage (a perspective scene's edges: llvmpipe snaps
// to a finer grid) and fog. Fog must add nothing to the coverage differences the same scene has
// without it (it only scales them by f): the fogged figures are held to the unfogged ones.
TEST(Reference, FogUnderAntialiasing) {
    for (const Antialias aa : {Antialias::ABuffer8, Antialias::ABuffer16}) {
        Scene s = constant_colours(colonnade(FogMode::Exp2));
        s.options.antialias = aa;
        const Comparison fogged =
            render_and_compare(s, fmt::format("fog/colonnade_exp2_{}", to_string(aa)));
        s.fog.reset();
        const Comparison plain =
            render_and_compare(s, fmt::format("fog/colonnade_without_fog_{}", to_string(aa)));
        EXPECT_GE(fogged.psnr, plain.psnr) << to_string(aa);
        EXPECT_LE(fogged.over, plain.over) << to_string(aa);
    }
}

}  // namespace
}  // namespace tessera::reference

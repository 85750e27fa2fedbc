// Lighting under Profile::GL against OpenGL's fixed-function lighting equation (OpenGL 2.1
// specification, section 2.14.1) evaluated in double precision in the test, independently of the
// stage; and the thesis profile staying what it was.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "frame_params.h"
#include "lighting/light_model.h"
#include "lighting_reference.h"

namespace tessera {
namespace {

TEST(LightingGL, MatchesOpenGLEquationLocalViewer) {
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    const Material m = test_material();
    const std::vector<Light> lights = test_lights();
    const LightingEnvironment env =
        test_environment({0.1f, 0.12f, 0.15f}, lights, {0, 0, 6}, false, Profile::GL);
    for (int i = 0; i < 2000; ++i) {
        const glm::vec3 p(u(rng), u(rng), u(rng));
        const glm::vec3 n =
            glm::normalize(glm::vec3(u(rng), u(rng), u(rng)) + glm::vec3(0, 0, 0.01f));
        const glm::vec4 got = light_point(p, n, glm::vec4(m.od, 1), lighting_material(m), env);
        const glm::dvec3 want =
            reference_light(p, n, m.od, m, env.ambient, lights, env.eye, false, Profile::GL);
        for (int k = 0; k < 3; ++k) EXPECT_NEAR(got[k], want[k], 2e-5) << i;
    }
}

TEST(LightingGL, MatchesOpenGLEquationViewerAtInfinity) {
    std::mt19937 rng(12);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    const Material m = test_material();
    const std::vector<Light> lights = test_lights();
    const LightingEnvironment env = test_environment(
        {0, 0, 0}, lights, glm::normalize(glm::vec3(0.2f, 0.3f, 1.0f)), true, Profile::GL);
    for (int i = 0; i < 2000; ++i) {
        const glm::vec3 p(u(rng), u(rng), u(rng));
        const glm::vec3 n =
            glm::normalize(glm::vec3(u(rng), u(rng), u(rng)) + glm::vec3(0, 0, 0.01f));
        const glm::vec4 got = light_point(p, n, glm::vec4(m.od, 1), lighting_material(m), env);
        const glm::dvec3 want =
            reference_light(p, n, m.od, m, env.ambient, lights, env.eye, true, Profile::GL);
        for (int k = 0; k < 3; ++k) EXPECT_NEAR(got[k], want[k], 2e-5) << i;
    }
}

// Spot lights against GL's spotlight effect as the reference evaluates it (double), under both
// profiles: points all over a floor beneath the cone, inside it, outside it and on the way out.
// Points within 1e-4 of the cone's edge (in cosine) are left out: there float and double may
// fall on different sides of it.
TEST(LightingGL, SpotLightsFollowOpenGLsSpotEquation) {
    Light spot;
    spot.type = LightType::Spot;
    spot.position = {0.3f, 2.0f, -0.2f};
    spot.direction = glm::normalize(glm::vec3(0.2f, -1.0f, 0.1f));
    spot.spot_cutoff = 25.0f;
    spot.spot_exponent = 6.0f;
    spot.colour = {0.9f, 0.8f, 0.7f};
    spot.specular = {1.0f, 1.0f, 1.0f};
    spot.ambient = {0.05f, 0.04f, 0.03f};
    spot.attenuation = {1.0f, 0.1f, 0.02f};
    const Material m = test_material();
    std::mt19937 rng(13);
    std::uniform_real_distribution<float> u(-2.0f, 2.0f);
    for (const Profile profile : {Profile::GL, Profile::Thesis}) {
        const LightingEnvironment env =
            test_environment({0.1f, 0.1f, 0.1f}, {spot}, {0, 3, 4}, false, profile);
        int inside = 0, outside = 0;
        for (int i = 0; i < 2000; ++i) {
            const glm::vec3 p(u(rng), 0.0f, u(rng)), n(0, 1, 0);
            const double c =
                glm::dot(glm::normalize(glm::dvec3(p - spot.position)), glm::dvec3(spot.direction));
            const double edge = std::cos(glm::radians(25.0));
            if (std::abs(c - edge) < 1e-4) continue;
            (c > edge ? inside : outside)++;
            const glm::vec4 got = light_point(p, n, glm::vec4(m.od, 1), lighting_material(m), env);
            const glm::dvec3 want =
                reference_light(p, n, m.od, m, env.ambient, {spot}, env.eye, false, profile);
            for (int k = 0; k < 3; ++k) EXPECT_NEAR(got[k], want[k], 2e-5) << i;
        }
        EXPECT_GT(inside, 200);
        EXPECT_GT(outside, 200);
    }
}

TEST(LightingGL, AttenuationIsNotClamped) {
    EXPECT_FLOAT_EQ(attenuation_gl({1, 0, 0}, 10.0f), 1.0f);
    EXPECT_FLOAT_EQ(attenuation_gl({0.1f, 0, 0}, 10.0f), 10.0f);  // the thesis clamps this to 1
    EXPECT_NEAR(attenuation_gl({1, 0.5f, 0.25f}, 2.0f), 1.0 / 3.0, 1e-7);
    // Through light_point: a light at distance 1 with kc = 0.25 quadruples the diffuse term.
    LightingMaterial m;
    m.ka = 0.0f;
    m.kd = 0.1f;
    m.od = {1, 1, 1};
    LightSource l;
    l.position = {0, 0, 1};
    l.colour = l.specular = {0.5f, 0.5f, 0.5f};
    l.attenuation = {0.25f, 0, 0};
    LightingEnvironment env;
    env.lights = {l};
    env.eye = {0, 0, 10};
    EXPECT_NEAR(light_point({0, 0, 0}, {0, 0, 1}, {1, 1, 1, 1}, m, env).r, 0.05f, 1e-6f);
    env.profile = Profile::GL;
    EXPECT_NEAR(light_point({0, 0, 0}, {0, 0, 1}, {1, 1, 1, 1}, m, env).r, 0.2f, 1e-6f);
}

TEST(LightingGL, BlinnDiffersFromPhongOffThePeak) {
    // Light straight above, eye at 45 degrees: Phong's R.V = cos 45, Blinn's N.H = cos 22.5.
    LightingMaterial m;
    m.ka = 0.0f;
    m.kd = 0.0f;
    m.ks = 1.0f;
    m.n = 10.0f;
    m.os = {1, 1, 1};
    LightSource l;
    l.directional = true;
    l.direction = {0, 0, -1};
    l.colour = l.specular = {1, 1, 1};
    LightingEnvironment env;
    env.lights = {l};
    env.eye = glm::normalize(glm::vec3(1, 0, 1));
    env.eye_at_infinity = true;
    const double pi = std::acos(-1.0);
    EXPECT_NEAR(light_point({0, 0, 0}, {0, 0, 1}, {1, 1, 1, 1}, m, env).r,
                std::pow(std::cos(pi / 4), 10.0), 1e-5);
    env.profile = Profile::GL;
    EXPECT_NEAR(light_point({0, 0, 0}, {0, 0, 1}, {1, 1, 1, 1}, m, env).r,
                std::pow(std::cos(pi / 8), 10.0), 1e-5);
    // Gated by N.L: a light behind the surface gives no highlight even where N.H > 0.
    l.direction = glm::normalize(glm::vec3(-1, 0, 0.2f));
    env.lights = {l};
    EXPECT_NEAR(light_point({0, 0, 0}, {0, 0, 1}, {1, 1, 1, 1}, m, env).r, 0.0f, 1e-7f);
}

TEST(LightingGL, ProfileComesFromTheSceneOptions) {
    Scene s;
    EXPECT_EQ(lighting_environment(s).profile, Profile::Thesis);
    s.options.profile = Profile::GL;
    EXPECT_EQ(lighting_environment(s).profile, Profile::GL);
    EXPECT_EQ(parse_profile("gl"), Profile::GL);
    EXPECT_EQ(parse_profile("thesis"), Profile::Thesis);
    EXPECT_FALSE(parse_profile("GL"));
    EXPECT_EQ(to_string(Profile::GL), "gl");
}

}  // namespace
}  // namespace tessera

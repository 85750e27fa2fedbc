// Lighting under Profile::GL against OpenGL's fixed-function lighting equation (OpenGL 2.1
// specification, section 2.14.1) evaluated in double precision in the test, independently of the
// stage; and the thesis profile staying what it was.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "geometry/lighting.h"

namespace tessera {
namespace {

// GL 2.1 equation 2.1 with e_cm = 0, no spot lights, one-sided, local or infinite viewer:
//   c = a_cm a_cs + sum_i att_i [a_cm a_cli + (n . VP) d_cm d_cli + f_i (n . h)^s s_cm s_cli]
// a_cm = ka Od, d_cm = kd Od, s_cm = ks Os, s = n, a_cs = the ambient lights' sum; the dots are
// clamped at 0; f_i = 1 where n . VP > 0; h = unit(VP + VPe). att_i = 1 / (k0 + k1 d + k2 d^2)
// for a point light, 1 for a directional one (w = 0).
glm::dvec3 gl_light(glm::dvec3 p, glm::dvec3 n, glm::dvec3 od, const Material& m, glm::dvec3 a_cs,
                    const std::vector<Light>& lights, glm::dvec3 eye, bool eye_at_infinity) {
    const glm::dvec3 a_cm = double(m.ka) * od, d_cm = double(m.kd) * od;
    const glm::dvec3 s_cm = double(m.ks) * glm::dvec3(m.os);
    glm::dvec3 c = a_cm * a_cs;
    const glm::dvec3 vpe = eye_at_infinity ? eye : glm::normalize(eye - p);
    for (const Light& l : lights) {
        glm::dvec3 vp;
        double att = 1.0;
        if (l.type == LightType::Point) {
            const double d = glm::length(glm::dvec3(l.position) - p);
            vp = (glm::dvec3(l.position) - p) / d;
            const glm::dvec3 k(l.attenuation);
            att = 1.0 / (k.x + k.y * d + k.z * d * d);
        } else {
            vp = -glm::normalize(glm::dvec3(l.direction));
        }
        const double n_vp = std::max(glm::dot(n, vp), 0.0);
        const double f = n_vp != 0.0 ? 1.0 : 0.0;
        const double n_h = std::max(glm::dot(n, glm::normalize(vp + vpe)), 0.0);
        c += att * (a_cm * glm::dvec3(l.ambient) + n_vp * d_cm * glm::dvec3(l.colour) +
                    f * std::pow(n_h, double(m.n)) * s_cm * glm::dvec3(l.specular));
    }
    return glm::clamp(c, 0.0, 1.0);
}

Material test_material() {
    Material m;
    m.ka = 0.3f;
    m.kd = 0.7f;
    m.ks = 0.6f;
    m.n = 12.0f;
    m.od = {0.8f, 0.5f, 0.2f};
    m.os = {1.0f, 0.9f, 0.8f};
    return m;
}

std::vector<Light> test_lights() {
    Light point;
    point.position = {2, 3, 4};
    point.colour = {0.9f, 0.8f, 0.7f};
    point.specular = {1, 1, 1};
    point.ambient = {0.05f, 0.1f, 0.05f};
    point.attenuation = {0.5f, 0.05f, 0.01f};  // below 1 near the light: GL does not clamp
    Light near;
    near.position = {-0.5f, 0.5f, 1.5f};
    near.colour = {0.6f, 0.6f, 0.9f};
    near.specular = {0.7f, 0.7f, 0.7f};
    near.attenuation = {0.2f, 0.1f, 0.0f};
    Light dir;
    dir.type = LightType::Directional;
    dir.direction = glm::normalize(glm::vec3(-1, -2, -1));
    dir.colour = {0.3f, 0.3f, 0.3f};
    dir.specular = {0.5f, 0.4f, 0.3f};
    dir.ambient = {0.02f, 0.02f, 0.02f};
    return {point, near, dir};
}

TEST(LightingGL, MatchesOpenGLEquationLocalViewer) {
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    const Material m = test_material();
    LightingEnvironment env;
    env.ambient = {0.1f, 0.12f, 0.15f};
    env.lights = test_lights();
    env.eye = {0, 0, 6};
    env.profile = Profile::GL;
    for (int i = 0; i < 2000; ++i) {
        const glm::vec3 p(u(rng), u(rng), u(rng));
        const glm::vec3 n =
            glm::normalize(glm::vec3(u(rng), u(rng), u(rng)) + glm::vec3(0, 0, 0.01f));
        const glm::vec4 got = light_point(p, n, glm::vec4(m.od, 1), m, env);
        const glm::dvec3 want = gl_light(p, n, m.od, m, env.ambient, env.lights, env.eye, false);
        for (int k = 0; k < 3; ++k) EXPECT_NEAR(got[k], want[k], 2e-5) << i;
    }
}

TEST(LightingGL, MatchesOpenGLEquationViewerAtInfinity) {
    std::mt19937 rng(12);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    const Material m = test_material();
    LightingEnvironment env;
    env.lights = test_lights();
    env.eye = glm::normalize(glm::vec3(0.2f, 0.3f, 1.0f));
    env.eye_at_infinity = true;
    env.profile = Profile::GL;
    for (int i = 0; i < 2000; ++i) {
        const glm::vec3 p(u(rng), u(rng), u(rng));
        const glm::vec3 n =
            glm::normalize(glm::vec3(u(rng), u(rng), u(rng)) + glm::vec3(0, 0, 0.01f));
        const glm::vec4 got = light_point(p, n, glm::vec4(m.od, 1), m, env);
        const glm::dvec3 want = gl_light(p, n, m.od, m, env.ambient, env.lights, env.eye, true);
        for (int k = 0; k < 3; ++k) EXPECT_NEAR(got[k], want[k], 2e-5) << i;
    }
}

TEST(LightingGL, AttenuationIsNotClamped) {
    EXPECT_FLOAT_EQ(attenuation_gl({1, 0, 0}, 10.0f), 1.0f);
    EXPECT_FLOAT_EQ(attenuation_gl({0.1f, 0, 0}, 10.0f), 10.0f);  // the thesis clamps this to 1
    EXPECT_NEAR(attenuation_gl({1, 0.5f, 0.25f}, 2.0f), 1.0 / 3.0, 1e-7);
    // Through light_point: a light at distance 1 with kc = 0.25 quadruples the diffuse term.
    Material m;
    m.ka = 0.0f;
    m.kd = 0.1f;
    m.od = {1, 1, 1};
    Light l;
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
    Material m;
    m.ka = 0.0f;
    m.kd = 0.0f;
    m.ks = 1.0f;
    m.n = 10.0f;
    m.os = {1, 1, 1};
    Light l;
    l.type = LightType::Directional;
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

// Lighting at vertices: the vector kernel (geometry/lighting-inl.h) gives light_point's bits, on
// every SIMD target the machine runs, for the models, lights and profiles it takes, and leaves
// the others to the reference.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include "geometry/lighting.h"
#include "lighting/light_model.h"
#include "test_util.h"

namespace tessera {
namespace {

struct Vertices {
    std::vector<glm::vec3> positions, normals;
    std::vector<glm::vec4> colours;
    std::vector<std::uint8_t> used;
};

// `count` vertices around the origin with unit-ish normals (some not unit, some facing away, a
// few zero), colours in and past [0, 1], about a quarter unused; a few lie on a point light.
Vertices random_vertices(std::mt19937& rng, std::size_t count, const glm::vec3& light_at) {
    std::uniform_real_distribution<float> u(-1.0f, 1.0f), c(-0.2f, 1.3f);
    Vertices v;
    for (std::size_t i = 0; i < count; ++i) {
        glm::vec3 p(3.0f * u(rng), 3.0f * u(rng), 3.0f * u(rng));
        if (i % 97 == 5) p = light_at;  // N.L falls back to the normal (distance 0)
        glm::vec3 n(u(rng), u(rng), u(rng));
        if (i % 5 != 0) n = glm::normalize(n);
        if (i % 89 == 3) n = glm::vec3(0.0f);
        v.positions.push_back(p);
        v.normals.push_back(n);
        v.colours.emplace_back(c(rng), c(rng), c(rng), c(rng));
        v.used.push_back(static_cast<std::uint8_t>(i % 4 != 1));
    }
    return v;
}

LightingEnvironment random_environment(std::mt19937& rng, int trial) {
    std::uniform_real_distribution<float> u(-1.0f, 1.0f), pos(0.0f, 1.0f);
    LightingEnvironment env;
    env.ambient = glm::vec3(0.1f, 0.12f, 0.2f) * pos(rng);
    env.profile = trial % 2 ? Profile::GL : Profile::Thesis;
    env.eye_at_infinity = trial % 3 == 0;
    env.eye = env.eye_at_infinity ? glm::normalize(glm::vec3(u(rng), u(rng), 1.0f))
                                  : glm::vec3(u(rng), u(rng), 8.0f);
    for (int k = 0; k < 1 + trial % 3; ++k) {
        LightSource l;
        l.directional = (trial + k) % 4 == 3;
        l.position = glm::vec3(4.0f * u(rng), 4.0f * u(rng), 4.0f * u(rng));
        l.direction = glm::normalize(glm::vec3(u(rng), u(rng), u(rng)));
        l.colour = glm::vec3(pos(rng), pos(rng), pos(rng)) * 1.5f;
        l.specular = glm::vec3(pos(rng), pos(rng), pos(rng));
        l.ambient = glm::vec3(0.05f) * pos(rng);
        // Attenuation that stays below 1 and that exceeds it (clamped in the thesis profile).
        l.attenuation = k % 2 ? glm::vec3(1.0f, 0.05f, 0.01f) : glm::vec3(0.2f, 0.1f, 0.3f);
        env.lights.push_back(l);
    }
    return env;
}

LightingMaterial random_material(std::mt19937& rng, int trial) {
    std::uniform_real_distribution<float> pos(0.0f, 1.0f);
    LightingMaterial m;
    m.model = trial % 5 == 2 ? LightingModel::Blinn : LightingModel::Phong;
    m.ka = pos(rng), m.kd = pos(rng), m.ks = trial % 7 == 4 ? 0.0f : pos(rng);
    m.n = trial % 6 == 1 ? 0.0f : 1.0f + 100.0f * pos(rng);  // n = 0: pow(x, 0) = 1
    m.od = glm::vec3(pos(rng), pos(rng), pos(rng));
    m.os = glm::vec3(pos(rng), pos(rng), pos(rng));
    m.alpha = 1.5f * pos(rng);
    m.emission = glm::vec3(0.05f * pos(rng));
    return m;
}

bool same_bits(const glm::vec4& a, const glm::vec4& b) {
    return std::memcmp(&a, &b, sizeof a) == 0;
}

TEST(VertexLighting, KernelIsLightPointBitForBitOnEveryTarget) {
    for_each_simd_target([] {
        std::mt19937 rng(20261222);
        int compared = 0;
        for (int trial = 0; trial < 60; ++trial) {
            const LightingEnvironment env = random_environment(rng, trial);
            const LightingMaterial m = random_material(rng, trial);
            // Not a multiple of any vector's lanes: the last part block too.
            Vertices v = random_vertices(rng, 203 + trial, env.lights[0].position);
            if (trial % 4 == 0) v.colours.clear();  // the material's Od
            const glm::vec4 unset(-7.0f);
            std::vector<glm::vec4> got(v.positions.size(), unset), want(v.positions.size(), unset);
            const std::uint64_t n_got =
                light_vertices(v.positions, v.normals, v.colours, v.used, m, env, got);
            const std::uint64_t n_want =
                light_vertices_reference(v.positions, v.normals, v.colours, v.used, m, env, want);
            ASSERT_EQ(n_got, n_want);
            for (std::size_t i = 0; i < got.size(); ++i) {
                ASSERT_TRUE(same_bits(got[i], want[i]))
                    << "trial " << trial << " vertex " << i << ": " << got[i].r << " " << got[i].g
                    << " " << got[i].b << " " << got[i].a << " against " << want[i].r << " "
                    << want[i].g << " " << want[i].b << " " << want[i].a;
                compared += v.used[i];
            }
        }
        EXPECT_GT(compared, 8000);
    });
}

TEST(VertexLighting, LightPointsIsLightPointAtEveryCountBitForBit) {
    // Counts 1 to 40: whole vectors and every part block (the last points' lanes stand-ins).
    for_each_simd_target([] {
        std::mt19937 rng(99);
        for (int trial = 0; trial < 12; ++trial) {
            const LightingEnvironment env = random_environment(rng, trial);
            const LightingMaterial m = random_material(rng, trial);
            if (!lit_in_lanes(m, env)) continue;
            const Vertices v = random_vertices(rng, 40, env.lights[0].position);
            for (std::size_t n = 1; n <= 40; ++n) {
                std::vector<glm::vec4> got(n, glm::vec4(-7.0f));
                light_points(v.positions.data(), v.normals.data(), v.colours.data(), n, m, env,
                             got.data());
                for (std::size_t i = 0; i < n; ++i)
                    ASSERT_TRUE(same_bits(
                        got[i], light_point(v.positions[i], v.normals[i], v.colours[i], m, env)))
                        << "trial " << trial << " count " << n << " point " << i;
            }
        }
    });
}

TEST(VertexLighting, TheReferenceIsLightPointAtEachUsedVertexAndLeavesTheOthers) {
    // The reference against light_point itself, and the kernel's fallbacks (a spot light, Cook
    // and Torrance's model) against the reference.
    std::mt19937 rng(7);
    LightingEnvironment env = random_environment(rng, 4);
    LightingMaterial m = random_material(rng, 4);
    const Vertices v = random_vertices(rng, 64, env.lights[0].position);
    const glm::vec4 unset(-7.0f);
    std::vector<glm::vec4> out(v.positions.size(), unset);
    EXPECT_EQ(light_vertices(v.positions, v.normals, v.colours, v.used, m, env, out), 48u);
    for (std::size_t i = 0; i < out.size(); ++i) {
        if (v.used[i])
            EXPECT_TRUE(
                same_bits(out[i], light_point(v.positions[i], v.normals[i], v.colours[i], m, env)))
                << i;
        else
            EXPECT_TRUE(same_bits(out[i], unset)) << i;
    }
    for (int variant = 0; variant < 2; ++variant) {
        LightingEnvironment e = env;
        LightingMaterial mm = m;
        if (variant == 0) {
            e.lights[0].spot = true;
            e.lights[0].spot_cos_cutoff = 0.5f;
            e.lights[0].spot_exponent = 3.0f;
        } else {
            mm.model = LightingModel::CookTorrance;
        }
        std::vector<glm::vec4> got(v.positions.size()), want(v.positions.size());
        light_vertices(v.positions, v.normals, v.colours, v.used, mm, e, got);
        light_vertices_reference(v.positions, v.normals, v.colours, v.used, mm, e, want);
        for (std::size_t i = 0; i < got.size(); ++i)
            if (v.used[i]) EXPECT_TRUE(same_bits(got[i], want[i])) << variant << " " << i;
    }
}

}  // namespace
}  // namespace tessera

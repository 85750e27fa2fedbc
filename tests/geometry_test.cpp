// The geometry stages against values computed by hand or by the thesis's formulas in the test.
#include <cmath>
#include <cstring>
#include <random>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "frame_params.h"
#include "geometry/clip.h"
#include "geometry/lighting.h"
#include "geometry/modeling.h"
#include "geometry/trivial_reject.h"
#include "geometry/viewing.h"
#include "geometry/viewport.h"
#include "lighting_reference.h"
#include "tessera/simd.h"
#include "test_util.h"

namespace tessera {
namespace {

void expect_near(glm::vec3 a, glm::vec3 b, float tol = 1e-5f) {
    EXPECT_NEAR(a.x, b.x, tol);
    EXPECT_NEAR(a.y, b.y, tol);
    EXPECT_NEAR(a.z, b.z, tol);
}

// The vertices' outcodes in vector lanes against outcode() of glm's own product, on every SIMD
// target: a perspective camera's matrix and random ones, vertices anywhere (and counts that
// leave a part vector), vertices exactly on the planes (an identity matrix puts clip x, y and z
// where the test chooses: 1, -1, 0, just past them), NaN and infinities, with and without the
// scissor mode's guard band.
TEST(TrivialReject, OutcodesInLanesAreOutcodeOfTheProduct) {
    const Camera cam = look_at({0, 1, 5}, {0, 0, 0}, {0, 1, 0}, 60.0f, 1.5f, 0.5f, 50.0f);
    const float specials[] = {
        0.0f, -0.0f, 1.0f, -1.0f,   std::nextafter(1.0f, 2.0f), std::nextafter(-1.0f, -2.0f),
        0.5f, -3.0f, NAN,  INFINITY};
    for_each_simd_target([&] {
        std::mt19937 rng(3);
        std::uniform_real_distribution<float> any(-8.0f, 8.0f);
        int outside = 0, telling = 0;
        for (int trial = 0; trial < 60; ++trial) {
            glm::mat4 m(1.0f);
            if (trial % 3 == 1) m = view_transform(cam).world_to_clip;
            if (trial % 3 == 2)
                for (int c = 0; c < 4; ++c)
                    for (int r = 0; r < 4; ++r) m[c][r] = any(rng) / 4.0f;
            std::vector<glm::vec3> world(1 + rng() % 70);
            for (glm::vec3& v : world) {
                for (int k = 0; k < 3; ++k) v[k] = trial % 3 == 0 ? specials[rng() % 10] : any(rng);
                // Half the others moved onto the plane x = w (clip space), a few ulps either
                // side: where the sum's association decides the outcode.
                const float slope = m[0][0] - m[0][3];
                if (trial % 3 != 0 && rng() % 2 && std::abs(slope) > 0.01f) {
                    const float rest =
                        (m[1][0] - m[1][3]) * v.y + (m[2][0] - m[2][3]) * v.z + (m[3][0] - m[3][3]);
                    v.x = -rest / slope;
                    for (int u = static_cast<int>(rng() % 7); u > 0; --u)
                        v.x = std::nextafter(v.x, rng() % 2 ? 100.0f : -100.0f);
                }
            }
            const ClipMode mode = trial % 2 ? ClipMode::Scissor : ClipMode::Clip;
            const ClipPlanes planes = clip_planes(mode, 640, 480, m);
            std::vector<std::uint8_t> codes(world.size());
            outcode_vertices(world, m, planes, codes);
            for (std::size_t i = 0; i < world.size(); ++i) {
                const glm::vec4 p = m * glm::vec4(world[i], 1.0f);
                std::uint8_t want = outcode(p);
                if (mode == ClipMode::Scissor &&
                    (outcode(p, planes.xy_extent) & (kLeft | kRight | kBottom | kTop)) != 0)
                    want |= kGuard;
                ASSERT_EQ(codes[i], want) << "trial " << trial << " vertex " << i;
                outside += want != 0;
                // The same product summed in another order, ((m0 x + m1 y) + m2 z) + m3: the
                // vertices where it gives another code are those that tell the orders apart.
                glm::vec4 q;
                for (int r = 0; r < 4; ++r)
                    q[r] = ((m[0][r] * world[i].x + m[1][r] * world[i].y) + m[2][r] * world[i].z) +
                           m[3][r];
                telling += outcode(q) != outcode(p);
            }
        }
        EXPECT_GT(outside, 500);
        EXPECT_GT(telling, 10);
    });
}

// The modeling kernels against glm's own products, bit for bit, on every SIMD target: random
// transforms (scales that change normals' lengths among them), vertex counts that leave a part
// vector, zero normals (which stay zero), NaN and infinities.
TEST(Modeling, TransformInLanesIsGlmsProductBitForBit) {
    for_each_simd_target([] {
        std::mt19937 rng(11);
        std::uniform_real_distribution<float> any(-4.0f, 4.0f);
        const float odd[] = {0.0f, -0.0f, NAN, INFINITY, 1e-30f};
        for (int trial = 0; trial < 40; ++trial) {
            glm::mat4 t(1.0f);
            for (int c = 0; c < 4; ++c)
                for (int r = 0; r < 3; ++r) t[c][r] = any(rng);
            const ModelingMatrices m = modeling_matrices(t);
            Mesh mesh;
            const std::size_t n = 1 + rng() % 60;
            for (std::size_t i = 0; i < n; ++i) {
                glm::vec3 p(any(rng), any(rng), any(rng)), q(any(rng), any(rng), any(rng));
                if (rng() % 8 == 0) p[rng() % 3] = odd[rng() % 5];
                if (rng() % 8 == 0) q = glm::vec3(odd[rng() % 5]);
                mesh.positions.push_back(p);
                mesh.normals.push_back(q);
            }
            WorldMesh out;
            modeling_transform(mesh, m, out);
            for (std::size_t i = 0; i < n; ++i) {
                const glm::vec3 p = glm::vec3(m.position * glm::vec4(mesh.positions[i], 1.0f));
                const glm::vec3 w = m.normal * mesh.normals[i];
                const float len = glm::length(w);
                const glm::vec3 q = len > 0.0f ? w / len : glm::vec3(0.0f);
                for (int k = 0; k < 3; ++k) {
                    ASSERT_TRUE(std::memcmp(&p[k], &out.positions[i][k], 4) == 0 ||
                                (std::isnan(p[k]) && std::isnan(out.positions[i][k])))
                        << "trial " << trial << " vertex " << i;
                    ASSERT_TRUE(std::memcmp(&q[k], &out.normals[i][k], 4) == 0 ||
                                (std::isnan(q[k]) && std::isnan(out.normals[i][k])))
                        << "trial " << trial << " normal " << i;
                }
            }
        }
    });
}

// The viewport kernel against to_screen for the vertices marked used, every other vertex's
// screen vertex left as it was; on every SIMD target, counts that leave a part vector.
TEST(Viewport, MappingInLanesIsToScreenForUsedVertices) {
    for_each_simd_target([] {
        std::mt19937 rng(12);
        std::uniform_real_distribution<float> any(-3.0f, 3.0f), w(0.1f, 4.0f);
        for (int trial = 0; trial < 40; ++trial) {
            const std::size_t n = 1 + rng() % 70;
            std::vector<glm::vec4> clip(n);
            std::vector<std::uint8_t> used(n);
            for (std::size_t i = 0; i < n; ++i) {
                clip[i] = {any(rng), any(rng), any(rng), rng() % 10 ? w(rng) : -w(rng)};
                used[i] = rng() % 4 != 0;
            }
            const ScreenVertex before{7.0f, 8.0f, 9.0f, 10.0f};
            std::vector<ScreenVertex> out(n, before);
            viewport_transform(clip, used, 640 + trial, 480 - trial, out);
            for (std::size_t i = 0; i < n; ++i) {
                const ScreenVertex want =
                    used[i] ? to_screen(clip[i], 640 + trial, 480 - trial) : before;
                ASSERT_EQ(0, std::memcmp(&want, &out[i], sizeof want))
                    << "trial " << trial << " vertex " << i << " used " << int{used[i]};
            }
        }
    });
}

// The viewing kernel against glm's product for the vertices marked used, every other vertex's
// clip coordinates left as they were; on every SIMD target, counts that leave a part vector.
TEST(Viewing, TransformInLanesIsGlmsProductForUsedVertices) {
    for_each_simd_target([] {
        std::mt19937 rng(13);
        std::uniform_real_distribution<float> any(-6.0f, 6.0f);
        for (int trial = 0; trial < 40; ++trial) {
            glm::mat4 m;
            for (int c = 0; c < 4; ++c)
                for (int r = 0; r < 4; ++r) m[c][r] = any(rng) / 3.0f;
            const std::size_t n = 1 + rng() % 70;
            std::vector<glm::vec3> world(n);
            std::vector<std::uint8_t> used(n);
            for (std::size_t i = 0; i < n; ++i) {
                world[i] = {any(rng), any(rng), any(rng)};
                used[i] = rng() % 4 != 0;
            }
            const glm::vec4 before(7.0f, 8.0f, 9.0f, 10.0f);
            std::vector<glm::vec4> clip(n, before);
            viewing_transform(world, used, m, clip);
            for (std::size_t i = 0; i < n; ++i) {
                const glm::vec4 want = used[i] ? m * glm::vec4(world[i], 1.0f) : before;
                ASSERT_EQ(0, std::memcmp(&want, &clip[i], sizeof want))
                    << "trial " << trial << " vertex " << i << " used " << int{used[i]};
            }
        }
    });
}

TEST(Modeling, CompositeMatrixAndNormalsByInverseTranspose) {
    // Scale x by 2, then rotate 90 degrees about z, then translate by (1, 2, 3).
    glm::mat4 m = glm::translate(glm::mat4(1.0f), glm::vec3(1, 2, 3)) *
                  glm::rotate(glm::mat4(1.0f), glm::radians(90.0f), glm::vec3(0, 0, 1)) *
                  glm::scale(glm::mat4(1.0f), glm::vec3(2, 1, 1));
    Mesh mesh;
    mesh.positions = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    mesh.normals = {{1, 1, 0}, {1, 1, 0}, {0, 0, 1}};
    for (auto& n : mesh.normals) n = glm::normalize(n);
    mesh.triangles = {{{0, 1, 2}}};
    WorldMesh w;
    modeling_transform(mesh, modeling_matrices(m), w);
    // (1,0,0) -> scale (2,0,0) -> rotate (0,2,0) -> translate (1,4,3).
    expect_near(w.positions[0], {1, 4, 3});
    // (0,1,0) -> (0,1,0) -> (-1,0,0) -> (0,2,3).
    expect_near(w.positions[1], {0, 2, 3});
    expect_near(w.positions[2], {1, 2, 4});
    // The plane x + y = c (normal (1,1,0)) under scale x by 2 becomes x/2 + y = c: normal (1,2,0)
    // before rotation, (-2,1,0) after it.
    expect_near(w.normals[0], glm::normalize(glm::vec3(-2, 1, 0)));
    expect_near(w.normals[2], {0, 0, 1});
}

TEST(Viewing, OrientationMapsVrcAxesOntoWorldAxes) {
    Camera c;
    c.vrp = {1, 2, 3};
    c.vpn = {1, 0, 1};
    c.vup = {0, 1, 0};
    const glm::mat4 r = view_orientation(c);
    expect_near(glm::vec3(r * glm::vec4(c.vrp, 1)), {0, 0, 0});
    // A point one unit along VPN from the VRP lands on +z.
    expect_near(glm::vec3(r * glm::vec4(c.vrp + glm::normalize(c.vpn), 1)), {0, 0, 1});
    // VUP lands in the y-z plane with positive y.
    const glm::vec3 up = glm::vec3(r * glm::vec4(c.vup, 0));
    EXPECT_NEAR(up.x, 0.0f, 1e-6f);
    EXPECT_GT(up.y, 0.0f);
    // u = vup x vpn: here (1/sqrt2)(1,0,-1) maps to +x.
    expect_near(glm::vec3(r * glm::vec4(glm::normalize(glm::vec3(1, 0, -1)), 0)), {1, 0, 0});
}

// The eight corners of the view volume of `c`, in VRC: the window's corners projected from the
// PRP (perspective) or along the direction of projection (parallel) onto the front and back
// planes.
std::vector<glm::vec3> view_volume_corners(const Camera& c) {
    std::vector<glm::vec3> corners;
    for (float n : {c.front, c.back}) {
        for (float u : {c.umin, c.umax}) {
            for (float v : {c.vmin, c.vmax}) {
                const glm::vec3 w(u, v, 0.0f);
                glm::vec3 p;
                if (c.projection == Projection::Perspective) {
                    const float t = (n - c.prp.z) / (0.0f - c.prp.z);
                    p = c.prp + t * (w - c.prp);
                } else {
                    const glm::vec3 cw((c.umin + c.umax) / 2, (c.vmin + c.vmax) / 2, 0);
                    const glm::vec3 dop = cw - c.prp;
                    p = w + dop * (n / dop.z);
                }
                corners.push_back(p);
            }
        }
    }
    return corners;
}

void expect_canonical_corners(const Camera& c) {
    const glm::mat4 n = view_normalization(c);
    int i = 0;
    for (const glm::vec3& p : view_volume_corners(c)) {
        const glm::vec4 h = n * glm::vec4(p, 1);
        ASSERT_GT(h.w, 0.0f);
        const glm::vec3 q = glm::vec3(h) / h.w;
        const float ez = i < 4 ? 0.0f : -1.0f;  // front plane -> z = 0, back plane -> z = -1
        const float ex = (i % 4) < 2 ? -1.0f : 1.0f;
        const float ey = (i % 2) == 0 ? -1.0f : 1.0f;
        expect_near(q, {ex, ey, ez}, 1e-4f);
        ++i;
    }
}

TEST(Viewing, PerspectiveNormalizationMapsCornersToCanonicalVolume) {
    Camera c;
    c.prp = {0.3f, -0.2f, 2.0f};  // off-centre: exercises the shear
    c.umin = -1.5f;
    c.umax = 0.5f;
    c.vmin = -0.4f;
    c.vmax = 1.0f;
    c.front = 1.0f;
    c.back = -30.0f;
    expect_canonical_corners(c);
}

TEST(Viewing, ParallelNormalizationMapsCornersToCanonicalVolume) {
    Camera c;
    c.projection = Projection::Parallel;
    c.prp = {0.5f, 0.25f, 4.0f};  // oblique
    c.umin = -2.0f;
    c.umax = 1.0f;
    c.vmin = -1.0f;
    c.vmax = 1.5f;
    c.front = 2.0f;
    c.back = -5.0f;
    expect_canonical_corners(c);
}

TEST(Viewing, LookAtPutsTargetAtScreenCentreAndFrontPlaneAtNear) {
    const Camera c = look_at({1, 2, 5}, {1, 2, -3}, {0, 1, 0}, 60.0f, 1.5f, 0.5f, 50.0f);
    const ViewTransform v = view_transform(c);
    const ScreenVertex s = to_screen(v.world_to_clip * glm::vec4(1, 2, -3, 1), 300, 200);
    EXPECT_NEAR(s.x, 150.0f, 1e-3f);
    EXPECT_NEAR(s.y, 100.0f, 1e-3f);
    // A point at distance `near` straight ahead has depth 0, at `far` depth 1.
    EXPECT_NEAR(to_screen(v.world_to_clip * glm::vec4(1, 2, 4.5f, 1), 300, 200).z, 0.0f, 1e-5f);
    EXPECT_NEAR(to_screen(v.world_to_clip * glm::vec4(1, 2, -45.0f, 1), 300, 200).z, 1.0f, 1e-4f);
    // The top of the field of view at distance 10: tan(30 deg) * 10 above the axis -> row 0.
    const float top = std::tan(glm::radians(30.0f)) * 10.0f;
    EXPECT_NEAR(to_screen(v.world_to_clip * glm::vec4(1, 2 + top, -5, 1), 300, 200).y, 0.0f, 1e-3f);
    // And the right edge: aspect 1.5.
    EXPECT_NEAR(to_screen(v.world_to_clip * glm::vec4(1 + 1.5f * top, 2, -5, 1), 300, 200).x,
                300.0f, 1e-2f);
    expect_near(eye_position(c), {1, 2, 5});
}

TEST(TrivialReject, OutcodesClassifyTriangles) {
    const Camera c = look_at({0, 0, 5}, {0, 0, 0}, {0, 1, 0}, 90.0f, 1.0f, 1.0f, 20.0f);
    const glm::mat4 m = view_transform(c).world_to_clip;
    // At z = 0 (distance 5) the view spans x, y in [-5, 5].
    std::vector<glm::vec3> p = {
        {0, 0, 0},    {1, 0, 0},    {0, 1, 0},     // inside
        {6, 0, 0},    {7, 0, 0},    {6, 1, 0},     // right of the volume
        {4, 0, 0},    {6, 0, 0},    {4, 1, 0},     // crosses x = w
        {0, 0, 4.5f}, {1, 0, 4.5f}, {0, 1, 4.5f},  // in front of near
        {-6, 0, 0},   {6, 0, 0},    {0, 6, 0}};    // outside 3 planes, no common one
    std::vector<Triangle> t = {
        {{0, 1, 2}}, {{3, 4, 5}}, {{6, 7, 8}}, {{9, 10, 11}}, {{12, 13, 14}}};
    std::vector<std::uint8_t> codes(p.size()), used(p.size());
    std::vector<TriangleClass> cls(t.size());
    const auto r = trivial_reject(p, t, m, clip_planes(ClipMode::Clip, 640, 480), codes, cls, used);
    EXPECT_EQ(cls[0], TriangleClass::Accept);
    EXPECT_EQ(cls[1], TriangleClass::Reject);
    EXPECT_EQ(cls[2], TriangleClass::Clip);
    EXPECT_EQ(cls[3], TriangleClass::Reject);
    EXPECT_EQ(cls[4], TriangleClass::Clip);
    EXPECT_EQ(r.accepted, 1u);
    EXPECT_EQ(r.rejected, 2u);
    EXPECT_EQ(r.clipped, 2u);
    EXPECT_EQ(used[3], 0);  // vertices of rejected triangles are not lit
    EXPECT_EQ(used[0], 1);
    EXPECT_EQ(codes[3], kRight);
    EXPECT_EQ(codes[9], kFront);
}

TEST(Lighting, MatchesEquations31And32) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    const Material m = test_material();
    const std::vector<Light> lights = test_lights();
    const LightingEnvironment env =
        test_environment({0.2f, 0.25f, 0.3f}, lights, {0, 0, 6}, false, Profile::Thesis);
    for (int i = 0; i < 1000; ++i) {
        const glm::vec3 p(u(rng), u(rng), u(rng));
        const glm::vec3 n =
            glm::normalize(glm::vec3(u(rng), u(rng), u(rng)) + glm::vec3(0, 0, 0.01f));
        const glm::vec4 got = light_point(p, n, glm::vec4(m.od, 1), lighting_material(m), env);
        const glm::dvec3 want =
            reference_light(p, n, m.od, m, env.ambient, lights, env.eye, false, Profile::Thesis);
        for (int k = 0; k < 3; ++k) EXPECT_NEAR(got[k], want[k], 2e-5) << i;
    }
}

TEST(Lighting, AttenuationIsClampedAtOne) {
    EXPECT_FLOAT_EQ(attenuation({1, 0, 0}, 10.0f), 1.0f);
    EXPECT_FLOAT_EQ(attenuation({0.1f, 0, 0}, 10.0f), 1.0f);  // 1/0.1 = 10 clamps to 1
    EXPECT_NEAR(attenuation({1, 0.5f, 0.25f}, 2.0f), 1.0 / 3.0, 1e-7);
}

TEST(Lighting, SpecularPeakAndGrazingIncidence) {
    LightingMaterial m;
    m.ka = 0.0f;
    m.kd = 0.0f;
    m.ks = 1.0f;
    m.n = 50.0f;
    m.os = {1, 1, 1};
    LightingEnvironment env;
    LightSource l;
    l.position = {0, 0, 10};
    l.colour = l.specular = {0.5f, 0.5f, 0.5f};
    env.lights = {l};
    env.eye = {0, 0, 10};
    // Light and eye straight above: R = V, the highlight's peak: ks Ip = 0.5.
    EXPECT_NEAR(light_point({0, 0, 0}, {0, 0, 1}, {1, 1, 1, 1}, m, env).r, 0.5f, 1e-6f);
    // A normal perpendicular to the light: no diffuse, no specular.
    m.kd = 1.0f;
    EXPECT_NEAR(light_point({0, 0, 0}, {1, 0, 0}, {1, 1, 1, 1}, m, env).r, 0.0f, 1e-6f);
}

}  // namespace
}  // namespace tessera

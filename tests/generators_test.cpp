// The built-in meshes: triangle counts by formula, unit normals, outward (counter-clockwise)
// winding, closed surfaces whose volume matches the inscribed polyhedron's, and the patterns.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>
#include <set>
#include <tuple>

#include "scene/mesh_build.h"
#include "tessera/error.h"
#include "tessera/loaders.h"

namespace tessera {
namespace {

constexpr double kPi = std::numbers::pi;

glm::dvec3 d(glm::vec3 v) { return glm::dvec3(v); }

// Signed volume by the divergence theorem: positive for a closed surface wound outwards.
double signed_volume(const Mesh& m) {
    double v = 0;
    for (const Triangle& t : m.triangles)
        v += glm::dot(d(m.positions[t.v[0]]),
                      glm::cross(d(m.positions[t.v[1]]), d(m.positions[t.v[2]])));
    return v / 6.0;
}

glm::dvec3 face_normal(const Mesh& m, const Triangle& t) {
    const glm::dvec3 a = d(m.positions[t.v[0]]), b = d(m.positions[t.v[1]]),
                     c = d(m.positions[t.v[2]]);
    return glm::cross(b - a, c - a);
}

glm::dvec3 centroid(const Mesh& m, const Triangle& t) {
    return (d(m.positions[t.v[0]]) + d(m.positions[t.v[1]]) + d(m.positions[t.v[2]])) / 3.0;
}

// Lists consistent, indices in range, normals unit, texcoords in [0, 1].
void expect_well_formed(const Mesh& m) {
    const std::size_t n = m.positions.size();
    ASSERT_GT(n, 0u);
    ASSERT_EQ(m.normals.size(), n);
    ASSERT_EQ(m.texcoords.size(), n);
    for (const Triangle& t : m.triangles)
        for (std::uint32_t i : t.v) ASSERT_LT(i, n);
    for (const glm::vec3& nn : m.normals) EXPECT_NEAR(glm::length(nn), 1.0f, 1e-5f);
    for (const glm::vec2& uv : m.texcoords) {
        EXPECT_GE(uv.x, 0.0f);
        EXPECT_LE(uv.x, 1.0f);
        EXPECT_GE(uv.y, 0.0f);
        EXPECT_LE(uv.y, 1.0f);
    }
}

// Every triangle's geometric normal agrees with the vertex normals it carries: the winding and
// the normals say the same about which side is outside.
void expect_winding_matches_normals(const Mesh& m) {
    int bad = 0;
    for (const Triangle& t : m.triangles) {
        const glm::dvec3 avg = d(m.normals[t.v[0]]) + d(m.normals[t.v[1]]) + d(m.normals[t.v[2]]);
        if (!(glm::dot(face_normal(m, t), avg) > 0)) ++bad;
    }
    EXPECT_EQ(bad, 0);
}

// Convex shapes around the origin: each triangle faces away from the centre.
void expect_outward_convex(const Mesh& m) {
    int bad = 0;
    for (const Triangle& t : m.triangles)
        if (!(glm::dot(face_normal(m, t), centroid(m, t)) > 0)) ++bad;
    EXPECT_EQ(bad, 0);
}

// A closed, consistently wound surface: each edge (by vertex position, since seams duplicate
// vertices) appears once in each direction.
void expect_closed(const Mesh& m) {
    using P = std::tuple<float, float, float>;
    const auto key = [&](std::uint32_t i) {
        const glm::vec3 p = m.positions[i];
        return P{p.x, p.y, p.z};
    };
    std::map<std::pair<P, P>, int> edges;
    for (const Triangle& t : m.triangles)
        for (int k = 0; k < 3; ++k) ++edges[{key(t.v[k]), key(t.v[(k + 1) % 3])}];
    int unmatched = 0;
    for (const auto& [e, count] : edges) {
        const auto back = edges.find({e.second, e.first});
        if (count != 1 || back == edges.end() || back->second != 1) ++unmatched;
    }
    EXPECT_EQ(unmatched, 0);
}

// Area of the regular n-gon with circumradius r.
double ngon_area(int n, double r) { return 0.5 * n * r * r * std::sin(2 * kPi / n); }

TEST(GeneratorTest, PlaneCountsAndFacing) {
    const Mesh m = make_plane(3, 5);
    expect_well_formed(m);
    EXPECT_EQ(m.triangles.size(), 2u * 3 * 5);
    EXPECT_EQ(m.positions.size(), 4u * 6);
    for (const glm::vec3& p : m.positions) {
        EXPECT_EQ(p.z, 0.0f);
        EXPECT_LE(std::fabs(p.x), 1.0f);
        EXPECT_LE(std::fabs(p.y), 1.0f);
    }
    double area = 0;
    for (const Triangle& t : m.triangles) {
        const glm::dvec3 n = face_normal(m, t);
        EXPECT_GT(n.z, 0.0);  // counter-clockwise seen from +Z
        area += 0.5 * glm::length(n);
    }
    EXPECT_NEAR(area, 4.0, 1e-9);
    expect_winding_matches_normals(m);
}

TEST(GeneratorTest, CubeIsClosedWithVolumeEight) {
    for (int s : {1, 2, 5}) {
        SCOPED_TRACE(s);
        const Mesh m = make_cube(s);
        expect_well_formed(m);
        EXPECT_EQ(m.triangles.size(), 12u * s * s);
        EXPECT_EQ(m.positions.size(), 6u * (s + 1) * (s + 1));  // faces share no vertices
        EXPECT_NEAR(signed_volume(m), 8.0, 1e-9);
        expect_outward_convex(m);
        expect_winding_matches_normals(m);
        expect_closed(m);
        for (const glm::vec3& p : m.positions)
            EXPECT_EQ(std::max({std::fabs(p.x), std::fabs(p.y), std::fabs(p.z)}), 1.0f);
    }
}

TEST(GeneratorTest, SphereCountsMatchFormula) {
    // Poles as single vertices: 2 slices fan triangles + 2 slices (stacks - 2) in the bands.
    for (auto [stacks, slices] : {std::pair{2, 3}, {5, 10}, {7, 4}, {14, 28}}) {
        const Mesh m = make_sphere(1.0f, stacks, slices);
        EXPECT_EQ(m.triangles.size(),
                  static_cast<std::size_t>(2 * slices + 2 * slices * (stacks - 2)));
        EXPECT_EQ(m.positions.size(), static_cast<std::size_t>(2 + (stacks - 1) * (slices + 1)));
    }
    // The benchmark's S stacks and 2S slices: 4 S (S - 1).
    for (int s : {5, 14, 42})
        EXPECT_EQ(make_sphere(0.62f, s, 2 * s).triangles.size(),
                  static_cast<std::size_t>(4 * s * (s - 1)));
    EXPECT_EQ(make_sphere(1.0f, 5, 10).triangles.size(), 80u);
}

TEST(GeneratorTest, SphereGeometry) {
    const float r = 2.5f;
    const int stacks = 9, slices = 14;
    const Mesh m = make_sphere(r, stacks, slices);
    expect_well_formed(m);
    for (std::size_t i = 0; i < m.positions.size(); ++i) {
        EXPECT_NEAR(glm::length(m.positions[i]), r, 1e-5f * r);
        // The normal is the position's direction.
        EXPECT_NEAR(glm::length(m.normals[i] - m.positions[i] / r), 0.0f, 1e-5f);
    }
    expect_outward_convex(m);
    expect_winding_matches_normals(m);
    expect_closed(m);
    // The inscribed polyhedron is a stack of frusta of regular n-gons (the band quads are planar
    // trapezoids): V = sum h/3 (A1 + A2 + sqrt(A1 A2)).
    double expected = 0;
    for (int i = 0; i < stacks; ++i) {
        const double a0 = kPi * i / stacks, a1 = kPi * (i + 1) / stacks;
        const double h = r * (std::cos(a0) - std::cos(a1));
        const double A0 = ngon_area(slices, r * std::sin(a0)),
                     A1 = ngon_area(slices, r * std::sin(a1));
        expected += h / 3 * (A0 + A1 + std::sqrt(A0 * A1));
    }
    EXPECT_NEAR(signed_volume(m), expected, 1e-5 * expected);
    EXPECT_LT(expected, 4.0 / 3.0 * kPi * r * r * r);
    // Texture coordinates: v = stack / stacks from the south pole, u = slice / slices.
    for (std::size_t i = 0; i < m.positions.size(); ++i) {
        const double phi = std::acos(std::clamp(-m.positions[i].y / r, -1.0f, 1.0f));
        EXPECT_NEAR(m.texcoords[i].y, phi / kPi, 1e-5);
    }
}

TEST(GeneratorTest, ConeGeometry) {
    const float r = 0.8f, h = 1.5f;
    const int slices = 24;
    for (bool cap : {false, true}) {
        const Mesh m = make_cone(r, h, slices, cap);
        expect_well_formed(m);
        EXPECT_EQ(m.triangles.size(), static_cast<std::size_t>(cap ? 2 * slices : slices));
        expect_outward_convex(m);
        expect_winding_matches_normals(m);
        float top = -1e9f, bottom = 1e9f;
        for (const glm::vec3& p : m.positions) {
            top = std::max(top, p.y);
            bottom = std::min(bottom, p.y);
        }
        EXPECT_FLOAT_EQ(top, h / 2);
        EXPECT_FLOAT_EQ(bottom, -h / 2);
        if (cap) {
            expect_closed(m);
            EXPECT_NEAR(signed_volume(m), ngon_area(slices, r) * h / 3, 1e-5);
        }
    }
    // Side normals are perpendicular to the slant: dot((h d, r), (-r d, h)) = 0.
    const Mesh m = make_cone(r, h, slices, false);
    for (std::size_t i = 0; i < m.positions.size(); ++i) {
        const glm::vec3 n = m.normals[i];
        const glm::vec2 radial = glm::normalize(glm::vec2(n.x, n.z));
        EXPECT_NEAR(glm::dot(glm::vec2(glm::length(glm::vec2(n.x, n.z)), n.y), glm::vec2(-r, h)),
                    0.0f, 1e-5f);
        EXPECT_GT(glm::length(radial), 0.5f);
    }
}

TEST(GeneratorTest, CylinderGeometry) {
    const float r = 0.5f, h = 3.0f;
    const int slices = 17;
    for (bool caps : {false, true}) {
        const Mesh m = make_cylinder(r, h, slices, caps);
        expect_well_formed(m);
        EXPECT_EQ(m.triangles.size(), static_cast<std::size_t>(caps ? 4 * slices : 2 * slices));
        expect_outward_convex(m);
        expect_winding_matches_normals(m);
        if (caps) {
            expect_closed(m);
            EXPECT_NEAR(signed_volume(m), ngon_area(slices, r) * h, 1e-5);
        }
    }
}

TEST(GeneratorTest, TorusGeometry) {
    const double R = 1.0, r = 0.3;
    const int M = 20, N = 11;
    const Mesh m = make_torus(float(R), float(r), M, N);
    expect_well_formed(m);
    EXPECT_EQ(m.triangles.size(), static_cast<std::size_t>(2 * M * N));
    expect_winding_matches_normals(m);
    expect_closed(m);
    // Each point is r from the core circle, its normal pointing away from it.
    for (std::size_t i = 0; i < m.positions.size(); ++i) {
        const glm::dvec3 p = d(m.positions[i]);
        const glm::dvec3 core = R * glm::normalize(glm::dvec3(p.x, 0, p.z));
        EXPECT_NEAR(glm::length(p - core), r, 1e-5);
        EXPECT_NEAR(glm::length(glm::normalize(p - core) - d(m.normals[i])), 0.0, 1e-5);
    }
    int inward = 0;
    for (const Triangle& t : m.triangles) {
        const glm::dvec3 c = centroid(m, t);
        const glm::dvec3 core = R * glm::normalize(glm::dvec3(c.x, 0, c.z));
        if (!(glm::dot(face_normal(m, t), c - core) > 0)) ++inward;
    }
    EXPECT_EQ(inward, 0);
    // Inscribed: a regular N-gon of area A swept along a regular M-gon; each of the M sectors
    // has volume sin(2 pi / M) * A * R (its cross-section's centroid is at distance R).
    const double expected = M * std::sin(2 * kPi / M) * ngon_area(N, r) * R;
    EXPECT_NEAR(signed_volume(m), expected, 1e-5 * expected);
    // Inscribed, so a little less than the torus, 2 pi^2 R r^2 (7% less at this coarse N).
    EXPECT_LT(expected, 2 * kPi * kPi * R * r * r);
    EXPECT_GT(expected, 0.9 * 2 * kPi * kPi * R * r * r);
}

TEST(GeneratorTest, RejectsBadParameters) {
    EXPECT_THROW(make_plane(0, 1), Error);
    EXPECT_THROW(make_plane(1, 5000), Error);
    EXPECT_THROW(make_cube(0), Error);
    EXPECT_THROW(make_cube(4096), Error);  // 201 million triangles
    EXPECT_THROW(make_sphere(0.0f, 4, 8), Error);
    EXPECT_THROW(make_sphere(-1.0f, 4, 8), Error);
    EXPECT_THROW(make_sphere(NAN, 4, 8), Error);
    EXPECT_THROW(make_sphere(INFINITY, 4, 8), Error);
    EXPECT_THROW(make_sphere(1.0f, 1, 8), Error);
    EXPECT_THROW(make_sphere(1.0f, 4, 2), Error);
    EXPECT_THROW(make_cone(1.0f, 0.0f, 8, true), Error);
    EXPECT_THROW(make_cylinder(1.0f, 1.0f, 2, true), Error);
    EXPECT_THROW(make_torus(1.0f, 2.0f, 8, 8), Error);
    EXPECT_THROW(make_torus(1.0f, 0.5f, 2, 8), Error);
}

TEST(GeneratorTest, SmoothNormalsAreAngleWeighted) {
    // A cube with 8 shared corners, its faces split along different diagonals: at each corner
    // every face meets at 90 degrees in all, however it is split, so the normal is the corner's
    // diagonal direction.
    Mesh m;
    for (int i = 0; i < 8; ++i)
        m.positions.push_back({i & 1 ? 1.f : -1.f, i & 2 ? 1.f : -1.f, i & 4 ? 1.f : -1.f});
    const std::uint32_t quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                                       {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    for (int f = 0; f < 6; ++f) {
        const auto* q = quads[f];
        if (f % 2 == 0) {
            m.triangles.push_back({{q[0], q[1], q[2]}});
            m.triangles.push_back({{q[0], q[2], q[3]}});
        } else {
            m.triangles.push_back({{q[0], q[1], q[3]}});
            m.triangles.push_back({{q[1], q[2], q[3]}});
        }
    }
    ASSERT_NEAR(signed_volume(m), 8.0, 1e-9);  // wound outwards
    compute_smooth_normals(m);
    ASSERT_EQ(m.normals.size(), 8u);
    for (int i = 0; i < 8; ++i)
        EXPECT_NEAR(glm::length(m.normals[i] - glm::normalize(m.positions[i])), 0.0f, 1e-6f) << i;
}

TEST(GeneratorTest, PatternsColourFromTexcoords) {
    Mesh plane = make_plane(20, 20);  // texcoords on a 0.05 grid
    apply_pattern(plane, "rings");
    ASSERT_EQ(plane.colours.size(), plane.positions.size());
    const auto colour_at = [&](const Mesh& m, float u, float v) {
        for (std::size_t i = 0; i < m.texcoords.size(); ++i)
            if (std::fabs(m.texcoords[i].x - u) < 1e-4f && std::fabs(m.texcoords[i].y - v) < 1e-4f)
                return m.colours[i];
        ADD_FAILURE() << "no vertex at " << u << "," << v;
        return glm::vec4(-1);
    };
    const glm::vec4 centre = colour_at(plane, 0.5f, 0.5f);
    const glm::vec4 on_ring = colour_at(plane, 0.85f, 0.5f);  // 0.35 from the centre
    const glm::vec4 corner = colour_at(plane, 0.0f, 0.0f);
    EXPECT_EQ(centre, glm::vec4(1.0f));
    EXPECT_EQ(corner, glm::vec4(1.0f));
    EXPECT_GT(on_ring.r, 0.5f);
    EXPECT_LT(on_ring.g, 0.3f);
    EXPECT_LT(on_ring.b, 0.3f);

    Mesh checker = make_plane(16, 16);  // texcoords on a 1/16 grid: two vertices per square
    apply_pattern(checker, "checker");
    const glm::vec4 a = colour_at(checker, 1.f / 16, 1.f / 16),
                    b = colour_at(checker, 3.f / 16, 1.f / 16);
    const glm::vec4 c = colour_at(checker, 3.f / 16, 3.f / 16);
    EXPECT_NE(a, b);
    EXPECT_EQ(a, c);
    std::set<std::tuple<float, float, float>> distinct;
    for (const glm::vec4& col : checker.colours) distinct.insert({col.r, col.g, col.b});
    EXPECT_EQ(distinct.size(), 2u);

    Mesh s1 = make_cube(8), s2 = make_cube(8);
    apply_pattern(s1, "stone");
    apply_pattern(s2, "stone");
    EXPECT_EQ(s1.colours, s2.colours);  // deterministic
    std::set<float> greys;
    for (const glm::vec4& col : s1.colours) {
        for (int k = 0; k < 4; ++k) {
            EXPECT_GE(col[k], 0.0f);
            EXPECT_LE(col[k], 1.0f);
        }
        EXPECT_NEAR(col.r, col.g, 1e-6f);  // grey
        greys.insert(col.r);
    }
    EXPECT_GT(greys.size(), 10u);  // mottled, not flat

    Mesh no_uv;
    no_uv.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    no_uv.triangles = {{{0, 1, 2}}};
    EXPECT_THROW(apply_pattern(no_uv, "rings"), Error);
    EXPECT_THROW(apply_pattern(plane, "plaid"), Error);
}

}  // namespace
}  // namespace tessera

// Built-in meshes for scenes and tests (display traversal's input, chapter 2's object data): the
// plane, cube, UV sphere, cone, cylinder and torus, each with unit normals and texture coordinates,
// triangles counter-clockwise seen from outside; and procedural vertex colouring.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "scene/mesh_build.h"
#include "scene/patterns.h"
#include "scene/scene_keys.h"
#include "tessera/error.h"
#include "tessera/loaders.h"

namespace tessera {
namespace {

using scene_keys::kMaxSceneTriangles;
using scene_keys::kMaxTessellation;

constexpr double kPi = std::numbers::pi;

void check_count(const char* fn, const char* what, int value, int lo) {
    if (value < lo || value > kMaxTessellation)
        throw Error(
            fmt::format("{}: {} must be {}..{}, got {}", fn, what, lo, kMaxTessellation, value));
}

void check_length(const char* fn, const char* what, float value) {
    if (!(std::isfinite(value) && value > 0.0f))
        throw Error(fmt::format("{}: {} must be a finite number > 0, got {}", fn, what, value));
}

void check_total(const char* fn, std::uint64_t triangles) {
    if (triangles > kMaxSceneTriangles)
        throw Error(fmt::format("{}: {} triangles is more than the limit of {}", fn, triangles,
                                kMaxSceneTriangles));
}

// Appends vertices and triangles; indices stay below 2^32 because counts are bounded above.
class Builder {
  public:
    explicit Builder(Mesh& m) : m_(m) {}
    void reserve(std::size_t vertices, std::uint64_t triangles) {
        m_.positions.reserve(vertices);
        m_.normals.reserve(vertices);
        m_.texcoords.reserve(vertices);
        m_.triangles.reserve(static_cast<std::size_t>(triangles));
    }
    std::uint32_t vertex(glm::vec3 p, glm::vec3 n, glm::vec2 uv) {
        m_.positions.push_back(p);
        m_.normals.push_back(n);
        m_.texcoords.push_back(uv);
        return static_cast<std::uint32_t>(m_.positions.size() - 1);
    }
    void triangle(std::uint32_t a, std::uint32_t b, std::uint32_t c) {
        m_.triangles.push_back(Triangle{{a, b, c}});
    }
    // A quad a-b-c-d, counter-clockwise.
    void quad(std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d) {
        triangle(a, b, c);
        triangle(a, c, d);
    }

  private:
    Mesh& m_;
};

// Unit direction in the x/z plane at angle step j of n, measured from +Z towards +X, so that
// increasing j runs counter-clockwise seen from +Y. j == n gives exactly the j == 0 direction,
// which keeps seam vertices bit-identical.
glm::vec3 around_y(int j, int n) {
    const double a = 2.0 * kPi * static_cast<double>(j % n) / static_cast<double>(n);
    return {static_cast<float>(std::sin(a)), 0.0f, static_cast<float>(std::cos(a))};
}

float ratio(int a, int b) { return static_cast<float>(a) / static_cast<float>(b); }

// A disc of the given radius at height y facing up (+Y) or down, as a triangle fan.
void disc(Builder& b, float radius, float y, bool up, int slices) {
    const glm::vec3 n(0.0f, up ? 1.0f : -1.0f, 0.0f);
    const std::uint32_t centre = b.vertex({0.0f, y, 0.0f}, n, {0.5f, 0.5f});
    std::vector<std::uint32_t> ring(static_cast<std::size_t>(slices));
    for (int j = 0; j < slices; ++j) {
        const glm::vec3 d = around_y(j, slices);
        ring[static_cast<std::size_t>(j)] =
            b.vertex(radius * d + glm::vec3(0.0f, y, 0.0f), n,
                     {0.5f + 0.5f * d.x, 0.5f + (up ? -0.5f : 0.5f) * d.z});
    }
    for (int j = 0; j < slices; ++j) {
        const std::uint32_t r0 = ring[static_cast<std::size_t>(j)];
        const std::uint32_t r1 = ring[static_cast<std::size_t>((j + 1) % slices)];
        if (up)
            b.triangle(centre, r0, r1);
        else
            b.triangle(centre, r1, r0);
    }
}

std::uint64_t u64(int v) { return v > 0 ? static_cast<std::uint64_t>(v) : 0; }

}  // namespace

std::uint64_t plane_triangles(int nx, int ny) { return 2 * u64(nx) * u64(ny); }
std::uint64_t cube_triangles(int s) { return 12 * u64(s) * u64(s); }
std::uint64_t sphere_triangles(int stacks, int slices) {
    return stacks < 2 ? 0 : 2 * u64(slices) * u64(stacks - 1);
}
std::uint64_t cone_triangles(int slices, bool cap) { return u64(slices) * (cap ? 2 : 1); }
std::uint64_t cylinder_triangles(int slices, bool caps) { return u64(slices) * (caps ? 4 : 2); }
std::uint64_t torus_triangles(int major, int minor) { return 2 * u64(major) * u64(minor); }

Mesh make_plane(int nx, int ny) {
    check_count("make_plane", "nx", nx, 1);
    check_count("make_plane", "ny", ny, 1);
    Mesh m;
    Builder b(m);
    b.reserve(static_cast<std::size_t>(nx + 1) * static_cast<std::size_t>(ny + 1),
              plane_triangles(nx, ny));
    const glm::vec3 n(0.0f, 0.0f, 1.0f);
    for (int y = 0; y <= ny; ++y)
        for (int x = 0; x <= nx; ++x)
            b.vertex({ratio(2 * x - nx, nx), ratio(2 * y - ny, ny), 0.0f}, n,
                     {ratio(x, nx), ratio(y, ny)});
    const auto at = [&](int x, int y) { return static_cast<std::uint32_t>(y * (nx + 1) + x); };
    for (int y = 0; y < ny; ++y)
        for (int x = 0; x < nx; ++x) b.quad(at(x, y), at(x + 1, y), at(x + 1, y + 1), at(x, y + 1));
    return m;
}

Mesh make_cube(int s) {
    check_count("make_cube", "subdivisions", s, 1);
    check_total("make_cube", cube_triangles(s));
    // Each face: outward normal n and in-face axes u, v with cross(u, v) = n.
    struct Face {
        glm::vec3 n, u, v;
    };
    const Face faces[6] = {
        {{1, 0, 0}, {0, 0, -1}, {0, 1, 0}}, {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},
        {{0, 1, 0}, {1, 0, 0}, {0, 0, -1}}, {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}},
        {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},  {{0, 0, -1}, {-1, 0, 0}, {0, 1, 0}},
    };
    Mesh m;
    Builder b(m);
    const auto side = static_cast<std::size_t>(s + 1);
    b.reserve(6 * side * side, cube_triangles(s));
    for (const Face& f : faces) {
        const auto first = static_cast<std::uint32_t>(m.positions.size());
        for (int j = 0; j <= s; ++j)
            for (int i = 0; i <= s; ++i)
                b.vertex(f.n + ratio(2 * i - s, s) * f.u + ratio(2 * j - s, s) * f.v, f.n,
                         {ratio(i, s), ratio(j, s)});
        const auto at = [&](int i, int j) {
            return first + static_cast<std::uint32_t>(j * (s + 1) + i);
        };
        for (int j = 0; j < s; ++j)
            for (int i = 0; i < s; ++i)
                b.quad(at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1));
    }
    return m;
}

Mesh make_sphere(float radius, int stacks, int slices) {
    check_length("make_sphere", "radius", radius);
    check_count("make_sphere", "stacks", stacks, 2);
    check_count("make_sphere", "slices", slices, 3);
    Mesh m;
    Builder b(m);
    const auto row = static_cast<std::size_t>(slices + 1);  // the seam column is duplicated
    b.reserve(2 + static_cast<std::size_t>(stacks - 1) * row, sphere_triangles(stacks, slices));
    // Stack i runs from the south pole (i = 0, v = 0) to the north pole (i = stacks, v = 1).
    const std::uint32_t south = b.vertex({0, -radius, 0}, {0, -1, 0}, {0.5f, 0.0f});
    for (int i = 1; i < stacks; ++i) {
        const double phi = kPi * static_cast<double>(i) / static_cast<double>(stacks);
        const auto y = static_cast<float>(-std::cos(phi));
        const auto ring = static_cast<float>(std::sin(phi));
        for (int j = 0; j <= slices; ++j) {
            const glm::vec3 d = around_y(j, slices);
            const glm::vec3 n(ring * d.x, y, ring * d.z);
            b.vertex(radius * n, glm::normalize(n), {ratio(j, slices), ratio(i, stacks)});
        }
    }
    const std::uint32_t north = b.vertex({0, radius, 0}, {0, 1, 0}, {0.5f, 1.0f});
    const auto at = [&](int i, int j) {  // i in 1..stacks-1
        return 1 + static_cast<std::uint32_t>(static_cast<std::size_t>(i - 1) * row +
                                              static_cast<std::size_t>(j));
    };
    for (int j = 0; j < slices; ++j) {
        b.triangle(south, at(1, j + 1), at(1, j));
        b.triangle(at(stacks - 1, j), at(stacks - 1, j + 1), north);
    }
    for (int i = 1; i + 1 < stacks; ++i)
        for (int j = 0; j < slices; ++j)
            b.quad(at(i, j), at(i, j + 1), at(i + 1, j + 1), at(i + 1, j));
    return m;
}

namespace {

// The cone and the cylinder stand on the Y axis from -height/2 to height/2 with `slices` around
// it: the same checks, then `build` fills a mesh reserved for their vertices and triangles.
template <typename Build>
Mesh on_the_y_axis(const char* fn, float radius, float height, int slices, std::size_t vertices,
                   std::uint64_t triangles, Build build) {
    check_length(fn, "radius", radius);
    check_length(fn, "height", height);
    check_count(fn, "slices", slices, 3);
    Mesh m;
    Builder b(m);
    b.reserve(vertices, triangles);
    build(b, 0.5f * height);
    return m;
}

}  // namespace

Mesh make_cone(float radius, float height, int slices, bool cap) {
    return on_the_y_axis(
        "make_cone", radius, height, slices, static_cast<std::size_t>(slices) * 3 + 2,
        cone_triangles(slices, cap), [&](Builder& b, float half) {
            // The side's outward normal at angle theta is (h d(theta), r) normalised: perpendicular
            // to both the ring's tangent and the slant line from (r d, -h/2) to the apex (0, h/2).
            const auto side_normal = [&](glm::vec3 d) {
                return glm::normalize(glm::vec3(height * d.x, radius, height * d.z));
            };
            std::vector<std::uint32_t> base(static_cast<std::size_t>(slices) + 1);
            for (int j = 0; j <= slices; ++j) {
                const glm::vec3 d = around_y(j, slices);
                base[static_cast<std::size_t>(j)] = b.vertex(
                    radius * d + glm::vec3(0, -half, 0), side_normal(d), {ratio(j, slices), 0.0f});
            }
            // One apex vertex per slice with the normal halfway round it: a single apex vertex
            // would need one normal for every direction.
            for (int j = 0; j < slices; ++j) {
                const double a =
                    2.0 * kPi * (static_cast<double>(j) + 0.5) / static_cast<double>(slices);
                const glm::vec3 d(static_cast<float>(std::sin(a)), 0.0f,
                                  static_cast<float>(std::cos(a)));
                const std::uint32_t apex =
                    b.vertex({0, half, 0}, side_normal(d),
                             {(static_cast<float>(j) + 0.5f) / static_cast<float>(slices), 1.0f});
                b.triangle(base[static_cast<std::size_t>(j)], base[static_cast<std::size_t>(j) + 1],
                           apex);
            }
            if (cap) disc(b, radius, -half, false, slices);
        });
}

Mesh make_cylinder(float radius, float height, int slices, bool caps) {
    return on_the_y_axis(
        "make_cylinder", radius, height, slices, static_cast<std::size_t>(slices) * 4 + 4,
        cylinder_triangles(slices, caps), [&](Builder& b, float half) {
            for (int j = 0; j <= slices; ++j) {
                const glm::vec3 d = around_y(j, slices);
                const float u = ratio(j, slices);
                b.vertex(radius * d + glm::vec3(0, -half, 0), d, {u, 0.0f});
                b.vertex(radius * d + glm::vec3(0, half, 0), d, {u, 1.0f});
            }
            for (int j = 0; j < slices; ++j) {
                const std::uint32_t lo0 = 2 * static_cast<std::uint32_t>(j), hi0 = lo0 + 1;
                const std::uint32_t lo1 = lo0 + 2, hi1 = lo0 + 3;
                b.quad(lo0, lo1, hi1, hi0);
            }
            if (caps) {
                disc(b, radius, half, true, slices);
                disc(b, radius, -half, false, slices);
            }
        });
}

Mesh make_torus(float major_radius, float minor_radius, int major_segments, int minor_segments) {
    check_length("make_torus", "major_radius", major_radius);
    check_length("make_torus", "minor_radius", minor_radius);
    if (minor_radius > major_radius)
        throw Error(fmt::format("make_torus: minor_radius ({}) must not exceed major_radius ({})",
                                minor_radius, major_radius));
    check_count("make_torus", "major_segments", major_segments, 3);
    check_count("make_torus", "minor_segments", minor_segments, 3);
    Mesh m;
    Builder b(m);
    const auto row = static_cast<std::size_t>(minor_segments + 1);
    b.reserve(static_cast<std::size_t>(major_segments + 1) * row,
              torus_triangles(major_segments, minor_segments));
    // Around the Y axis (major angle theta, as around_y) and around the tube (minor angle phi,
    // 0 at the outer equator, rising towards +Y first).
    for (int i = 0; i <= major_segments; ++i) {
        const glm::vec3 d = around_y(i, major_segments);
        for (int j = 0; j <= minor_segments; ++j) {
            const double phi = 2.0 * kPi * static_cast<double>(j % minor_segments) /
                               static_cast<double>(minor_segments);
            const auto c = static_cast<float>(std::cos(phi));
            const auto s = static_cast<float>(std::sin(phi));
            const glm::vec3 n(c * d.x, s, c * d.z);
            b.vertex(major_radius * d + minor_radius * n, n,
                     {ratio(i, major_segments), ratio(j, minor_segments)});
        }
    }
    const auto at = [&](int i, int j) {
        return static_cast<std::uint32_t>(static_cast<std::size_t>(i) * row +
                                          static_cast<std::size_t>(j));
    };
    for (int i = 0; i < major_segments; ++i)
        for (int j = 0; j < minor_segments; ++j)
            b.quad(at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1));
    return m;
}

void compute_smooth_normals(Mesh& mesh) {
    const std::size_t nv = mesh.positions.size();
    std::vector<glm::dvec3> sum(nv, glm::dvec3(0.0));
    for (const Triangle& t : mesh.triangles) {
        if (t.v[0] >= nv || t.v[1] >= nv || t.v[2] >= nv) continue;  // validate() reports these
        const glm::dvec3 p[3] = {mesh.positions[t.v[0]], mesh.positions[t.v[1]],
                                 mesh.positions[t.v[2]]};
        const glm::dvec3 face = glm::cross(p[1] - p[0], p[2] - p[0]);
        const double len = glm::length(face);
        if (!(len > 0.0) || !std::isfinite(len)) continue;
        for (int k = 0; k < 3; ++k) {
            const glm::dvec3 e1 = p[(k + 1) % 3] - p[k], e2 = p[(k + 2) % 3] - p[k];
            const double l1 = glm::length(e1), l2 = glm::length(e2);
            if (!(l1 > 0.0 && l2 > 0.0)) continue;
            const double angle = std::acos(std::clamp(glm::dot(e1, e2) / (l1 * l2), -1.0, 1.0));
            sum[t.v[k]] += (angle / len) * face;
        }
    }
    mesh.normals.resize(nv);
    for (std::size_t i = 0; i < nv; ++i) {
        const double len = glm::length(sum[i]);
        mesh.normals[i] =
            len > 0.0 && std::isfinite(len) ? glm::vec3(sum[i] / len) : glm::vec3(0.0f, 0.0f, 1.0f);
    }
}

void apply_pattern(Mesh& mesh, const std::string& pattern) {
    const patterns::PatternFn fn = patterns::find(pattern);
    if (!fn)
        throw Error(
            fmt::format("apply_pattern: unknown pattern '{}' (expected rings, stone or "
                        "checker)",
                        pattern));
    if (mesh.texcoords.empty() || mesh.texcoords.size() != mesh.positions.size())
        throw Error("apply_pattern: the mesh has no texture coordinates to place the pattern by");
    mesh.colours.resize(mesh.positions.size());
    for (std::size_t i = 0; i < mesh.positions.size(); ++i) mesh.colours[i] = fn(mesh.texcoords[i]);
}

}  // namespace tessera

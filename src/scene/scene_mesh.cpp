// Scene files, an object's "mesh" (an OBJ file, a generator or inline lists) -> shared meshes,
// and its "transforms" -> the composite modeling matrix of section 3.1.
#include "scene/scene_mesh.h"

#include <fmt/format.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <functional>
#include <glm/gtc/matrix_transform.hpp>

#include "core/limits.h"
#include "scene/mesh_build.h"
#include "scene/scene_keys.h"
#include "scene/unit_vector.h"
#include "tessera/error.h"

namespace tessera {
namespace {

namespace fs = std::filesystem;
namespace keys = scene_keys;
using scene_json::Value;

int count_or(const Value& v, std::string_view key, int lo, int fallback) {
    return scene_json::integer_or(v, key, lo, keys::kMaxTessellation, fallback);
}

// What an inline mesh draws, counted as triangles (the limit's and the frame memory's unit): its
// triangles, and two for each line segment and point (setup draws each as a quad).
std::uint64_t inline_primitives(const Value& v) {
    std::uint64_t n = 0;
    if (const auto t = v.find("triangles")) n += t->array_size();
    for (const bool loop : {false, true})
        if (const auto list = v.find(loop ? "line_loops" : "lines"))
            for (std::size_t i = 0; i < list->array_size(); ++i) {
                const std::size_t k = list->at(i).array_size();
                n += 2 * (loop ? k : k - std::min<std::size_t>(k, 1));
            }
    if (const auto p = v.find("points")) n += 2 * p->array_size();
    return n;
}

// "lines" (polylines: each entry's consecutive indices are joined, so a pair is one segment),
// "line_loops" (closed too: the last index back to the first) and "points" -> the mesh's
// segments and points.
void read_inline_lines(const Value& v, int last, Mesh& m) {
    for (const bool loop : {false, true}) {
        const auto list = v.find(loop ? "line_loops" : "lines");
        if (!list) continue;
        for (std::size_t i = 0; i < list->array_size(); ++i) {
            const Value strip = list->at(i);
            const std::size_t k = strip.array_size();
            if (k < 2)
                strip.fail(fmt::format("expected an array of 2 or more vertex indices, got {}", k));
            const auto index = [&](std::size_t j) {
                return static_cast<std::uint32_t>(strip.at(j).integer(0, last));
            };
            const std::uint32_t first = index(0);
            std::uint32_t previous = first;
            for (std::size_t j = 1; j < k; ++j) {
                const std::uint32_t next = index(j);
                m.lines.push_back({{previous, next}});
                m.line_continues.push_back(j > 1 ? 1 : 0);
                previous = next;
            }
            if (loop) {
                m.lines.push_back({{previous, first}});
                m.line_continues.push_back(1);
            }
        }
    }
    if (const auto list = v.find("points"))
        for (std::size_t i = 0; i < list->array_size(); ++i)
            m.points.push_back(static_cast<std::uint32_t>(list->at(i).integer(0, last)));
}

}  // namespace

// The bytes of a mesh: its vertices and triangles.
std::uint64_t mesh_bytes(std::uint64_t vertices, std::uint64_t triangles) {
    return vertices * memory::kBytesPerVertex + triangles * memory::kBytesPerMeshTriangle;
}

void MeshReader::charge(const Value& where, std::uint64_t triangles) {
    triangles_ += triangles;
    if (triangles_ > keys::kMaxSceneTriangles)
        where.fail(fmt::format("the scene would have {} triangles, more than the limit of {}",
                               triangles_, keys::kMaxSceneTriangles));
    budget_.charge(triangles * memory::kFrameBytesPerTriangle, [&] {
        return where.file() + ": " + (where.path().empty() ? "top level" : where.path());
    });
}

MeshReader::Plan MeshReader::plan(const Value& v) {
    Plan p;
    try {
        if (!v.is_object()) return p;
        if (v.has("generator")) {
            const Generator g = generator(v);
            p.triangles = g.triangles;
            // Every generator makes at most 2 T + 2 vertices for T triangles.
            if (planned_.insert(v.json().dump()).second)
                p.mesh_bytes = mesh_bytes(2 * g.triangles + 2, g.triangles);
        } else if (!v.has("file") && v.has("positions")) {
            p.triangles = inline_primitives(v);
            p.mesh_bytes = mesh_bytes(v["positions"].array_size(), p.triangles);
        }
    } catch (const Error&) {
        return Plan{};
    }
    return p;
}

MeshParts MeshReader::read(const Value& v) {
    if (!v.is_object())
        v.fail(fmt::format("expected an object, got {}", scene_json::type_name(v.json())));
    if (v.has("generator")) return read_generator(v);
    if (v.has("file")) return read_file(v);
    if (v.has("positions") || v.has("triangles")) return read_inline(v);
    v.fail(
        "expected \"file\", \"generator\" or an inline mesh (\"positions\" and \"triangles\", "
        "\"lines\", \"line_loops\" or \"points\")");
}

MeshReader::Generator MeshReader::generator(const Value& v) {
    const Value g = v["generator"];
    const std::string& kind = g.string();
    std::uint64_t triangles = 0;
    std::function<Mesh()> make;
    if (kind == "plane") {
        v.expect_object(keys::kPlaneMesh);
        const int nx = count_or(v, "nx", 1, 1);
        const int ny = count_or(v, "ny", 1, nx);
        triangles = plane_triangles(nx, ny);
        make = [=] { return make_plane(nx, ny); };
    } else if (kind == "cube") {
        v.expect_object(keys::kCubeMesh);
        const int s = count_or(v, "subdivisions", 1, 1);
        triangles = cube_triangles(s);
        make = [=] { return make_cube(s); };
    } else if (kind == "sphere") {
        v.expect_object(keys::kSphereMesh);
        const float r = scene_json::positive_or(v, "radius", 1.0f);
        const int stacks = count_or(v, "stacks", 2, 16);
        const int slices = count_or(v, "slices", 3, std::min(2 * stacks, keys::kMaxTessellation));
        triangles = sphere_triangles(stacks, slices);
        make = [=] { return make_sphere(r, stacks, slices); };
    } else if (kind == "cone") {
        v.expect_object(keys::kConeMesh);
        const float r = scene_json::positive_or(v, "radius", 1.0f);
        const float h = scene_json::positive_or(v, "height", 2.0f);
        const int slices = count_or(v, "slices", 3, 32);
        const bool cap = scene_json::boolean_or(v, "cap", true);
        triangles = cone_triangles(slices, cap);
        make = [=] { return make_cone(r, h, slices, cap); };
    } else if (kind == "cylinder") {
        v.expect_object(keys::kCylinderMesh);
        const float r = scene_json::positive_or(v, "radius", 1.0f);
        const float h = scene_json::positive_or(v, "height", 2.0f);
        const int slices = count_or(v, "slices", 3, 32);
        const bool caps = scene_json::boolean_or(v, "caps", true);
        triangles = cylinder_triangles(slices, caps);
        make = [=] { return make_cylinder(r, h, slices, caps); };
    } else if (kind == "torus") {
        v.expect_object(keys::kTorusMesh);
        const float major = scene_json::positive_or(v, "major_radius", 1.0f);
        const float minor = scene_json::positive_or(v, "minor_radius", 0.25f);
        if (minor > major)
            v["minor_radius"].fail(
                fmt::format("must not exceed major_radius ({}), got {}", major, minor));
        const int nmajor = count_or(v, "major_segments", 3, 48);
        const int nminor = count_or(v, "minor_segments", 3, 24);
        triangles = torus_triangles(nmajor, nminor);
        make = [=] { return make_torus(major, minor, nmajor, nminor); };
    } else {
        g.fail(
            fmt::format("unknown generator {} (expected plane, cube, sphere, cone, cylinder "
                        "or torus)",
                        scene_json::quote(kind)));
    }
    return {triangles, std::move(make)};
}

MeshParts MeshReader::read_generator(const Value& v) {
    const auto [triangles, make] = generator(v);
    charge(v, triangles);
    // Objects asking for the same generator mesh share it (the benchmark's 144 spheres).
    MeshParts out;
    out.key =
        "generator:" + v.json().dump(-1, ' ', false, scene_json::Json::error_handler_t::replace);
    auto& cached = meshes_[out.key];
    if (!cached) {
        budget_.charge(mesh_bytes(2 * triangles + 2, triangles),
                       [&] { return v.file() + ": " + v.path(); });
        try {
            cached = std::make_shared<const Mesh>(make());
        } catch (const Error& e) {
            meshes_.erase(out.key);
            v.fail(e.what());
        }
    }
    out.parts = {cached};
    return out;
}

MeshParts MeshReader::read_file(const Value& v) {
    v.expect_object(keys::kFileMesh);
    const Value f = v["file"];
    if (f.string().empty()) f.fail("must not be empty");
    fs::path path(f.string());
    if (path.is_relative()) path = base_ / path;
    const std::string key = path.lexically_normal().string();
    auto it = models_.find(key);
    if (it == models_.end()) {
        try {
            it = models_.emplace(key, load_model_within(key, budget_)).first;
        } catch (const Error& e) {
            throw Error(fmt::format("{} (referenced by {}: {})", e.what(), f.file(), f.path()));
        }
    }
    MeshParts out;
    out.parts = it->second.parts;
    out.model = &it->second;
    out.model_key = key;
    out.key = "file:" + key;
    std::uint64_t triangles = 0;
    for (const auto& part : out.parts) triangles += part->triangles.size();
    charge(v, triangles);
    return out;
}

MeshParts MeshReader::read_inline(const Value& v) {
    v.expect_object(keys::kInlineMesh);
    Mesh m;
    const Value positions = v["positions"];
    const std::size_t nv = positions.array_size();
    if (nv == 0) positions.fail("the mesh has no vertices");
    if (nv > kMaxMeshVertices) positions.fail("the mesh has too many vertices");
    const auto triangles = v.find("triangles");
    const std::size_t nt = triangles ? triangles->array_size() : 0;
    const std::uint64_t drawn = inline_primitives(v);
    charge(v, drawn);
    budget_.charge(mesh_bytes(nv, drawn), [&] { return v.file() + ": " + v.path(); });

    m.positions.reserve(nv);
    for (std::size_t i = 0; i < nv; ++i) m.positions.push_back(positions.at(i).vec3());
    const auto same_length = [&](const Value& list) {
        const std::size_t n = list.array_size();
        if (n != nv) list.fail(fmt::format("expected one entry per position ({}), got {}", nv, n));
    };
    if (const auto list = v.find("normals")) {
        same_length(*list);
        m.normals.reserve(nv);
        for (std::size_t i = 0; i < nv; ++i) {
            const Value e = list->at(i);
            const glm::vec3 n = e.vec3();
            if (n == glm::vec3(0.0f)) e.fail("a normal must not be zero");
            m.normals.push_back(divided_by_length(n));
        }
    }
    if (const auto list = v.find("colours")) {
        same_length(*list);
        m.colours.reserve(nv);
        for (std::size_t i = 0; i < nv; ++i) m.colours.push_back(list->at(i).rgba());
    }
    if (const auto list = v.find("texcoords")) {
        same_length(*list);
        m.texcoords.reserve(nv);
        for (std::size_t i = 0; i < nv; ++i) m.texcoords.push_back(list->at(i).vec2());
    }
    m.triangles.reserve(nt);
    const int last = static_cast<int>(nv - 1);
    for (std::size_t t = 0; t < nt; ++t) {
        const Value tri = triangles->at(t);
        const std::size_t n = tri.array_size();
        if (n != 3) tri.fail(fmt::format("expected an array of 3 vertex indices, got {}", n));
        Triangle out{};
        for (std::size_t k = 0; k < 3; ++k)
            out.v[k] = static_cast<std::uint32_t>(tri.at(k).integer(0, last));
        m.triangles.push_back(out);
    }
    read_inline_lines(v, last, m);  // a polyline of fewer than 2 indices is named there
    if (drawn == 0)
        v.fail(
            "the mesh has no triangles, lines or points (\"triangles\", \"lines\", "
            "\"line_loops\", \"points\")");
    // Normals come from the faces; a mesh of lines and points alone has none (lit by the ambient
    // term, as a mesh without normals is).
    if (m.normals.empty() && nt > 0) compute_smooth_normals(m);
    MeshParts out;
    out.parts = {std::make_shared<const Mesh>(std::move(m))};
    return out;
}

std::shared_ptr<const Mesh> MeshReader::recoloured(const Value& object, const MeshParts& mesh,
                                                   std::size_t k, const std::string& pattern,
                                                   const std::optional<glm::vec4>& colour) {
    std::string key;
    if (!mesh.key.empty())
        key = colour ? fmt::format("{}#{}|colour={},{},{},{}", mesh.key, k, colour->x, colour->y,
                                   colour->z, colour->w)
                     : fmt::format("{}#{}|pattern={}", mesh.key, k, pattern);
    if (!key.empty())
        if (const auto it = meshes_.find(key); it != meshes_.end()) return it->second;
    budget_.charge(mesh_bytes(mesh.parts[k]->positions.size(), mesh.parts[k]->triangles.size()),
                   [&] { return object.file() + ": " + object.path(); });
    Mesh copy = *mesh.parts[k];
    if (colour)
        copy.colours.assign(copy.positions.size(), *colour);
    else
        apply_pattern(copy, pattern);
    auto shared = std::make_shared<const Mesh>(std::move(copy));
    if (!key.empty()) meshes_[key] = shared;
    return shared;
}

double relative_determinant(const glm::mat4& m) {
    const glm::dmat3 linear{glm::mat3(m)};
    double largest = 0.0;
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r) largest = std::max(largest, std::fabs(linear[c][r]));
    return largest > 0.0 ? glm::determinant(linear / largest) : 0.0;
}

glm::mat4 read_transforms(const Value& list) {
    glm::mat4 m(1.0f);
    const std::size_t n = list.array_size();
    for (std::size_t i = 0; i < n; ++i) {
        const Value t = list.at(i);
        t.expect_object(keys::kTransform);
        if (t.json().size() != 1)
            t.fail(fmt::format("expected exactly one of {}, got {} keys",
                               fmt::join(keys::kTransform, ", "), t.json().size()));
        const std::string& kind = t.json().begin().key();
        const Value arg = t[kind];
        glm::mat4 step(1.0f);
        if (kind == "translate") {
            step = glm::translate(glm::mat4(1.0f), arg.vec3());
        } else if (kind == "scale") {
            const glm::vec3 s = arg.is_number() ? glm::vec3(arg.number()) : arg.vec3();
            if (s.x == 0.0f || s.y == 0.0f || s.z == 0.0f) arg.fail("scale factors must not be 0");
            step = glm::scale(glm::mat4(1.0f), s);
        } else if (kind == "matrix") {
            float a[16];
            arg.numbers(a, 16);
            if (a[12] != 0.0f || a[13] != 0.0f || a[14] != 0.0f || a[15] != 1.0f)
                arg.fail("the last row must be [0, 0, 0, 1]: only affine transforms are allowed");
            for (int r = 0; r < 4; ++r)
                for (int c = 0; c < 4; ++c) step[c][r] = a[r * 4 + c];  // glm is column-major
        } else {
            const glm::vec3 axis = kind == "rotate_x"   ? glm::vec3(1, 0, 0)
                                   : kind == "rotate_y" ? glm::vec3(0, 1, 0)
                                                        : glm::vec3(0, 0, 1);
            step = glm::rotate(glm::mat4(1.0f), glm::radians(arg.number()), axis);
        }
        // Composed in double, so that the step at fault is the one named when the product
        // leaves single precision (two scales of 1e20 make 1e40).
        const glm::dmat4 product = glm::dmat4(step) * glm::dmat4(m);
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r)
                if (!(std::fabs(product[c][r]) <= double{FLT_MAX}))
                    t.fail("the composite transform up to here exceeds single-precision range");
        m = glm::mat4(product);
    }
    // Normals go through the inverse transpose (section 3.1): it must exist.
    const double relative = relative_determinant(m);
    if (!(std::fabs(relative) >= kMinRelativeDeterminant))
        list.fail(
            fmt::format("the composite transform is singular (determinant {} relative to "
                        "its scale)",
                        relative));
    return m;
}

}  // namespace tessera

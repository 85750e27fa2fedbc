// Scene input: a glTF 2.0 document -> chapter 2's object data: one shared Mesh per primitive,
// placed by the node hierarchy's composite matrices (section 3.1), with the materials, cameras
// and lights the nodes carry (docs/gltf.md maps every key).
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <glm/gtc/quaternion.hpp>
#include <map>
#include <set>

#include "core/limits.h"
#include "scene/gltf_accessor.h"
#include "scene/gltf_document.h"
#include "scene/gltf_material.h"
#include "scene/mesh_build.h"
#include "scene/scene_keys.h"
#include "scene/scene_mesh.h"
#include "scene/unit_vector.h"
#include "tessera/error.h"
#include "tessera/loaders.h"

namespace tessera {
namespace {

using gltf::AccessorUse;
using gltf::Document;

// Node instances a file may place: a hierarchy that shares subtrees can name exponentially many.
constexpr std::size_t kMaxNodeInstances = 1'000'000;
// Levels of node hierarchy: the traversal recurses once a level, and real files nest a few dozen.
constexpr std::size_t kMaxNodeDepth = 1024;

// One primitive, built once however many nodes place it.
struct Part {
    std::shared_ptr<const Mesh> mesh;  // null: nothing to draw (hidden, or empty)
    std::uint32_t material = 0;        // index into LoadedModel::materials
    bool double_sided = false;
};

class Builder {
  public:
    Builder(Document& doc, memory::Budget& budget)
        : doc_(doc), budget_(budget), materials_(doc, budget) {}

    LoadedModel build() {
        const auto& m = doc_.model;
        std::vector<int> roots;
        if (m.defaultScene >= 0 || !m.scenes.empty()) {
            const int s = m.defaultScene >= 0 ? m.defaultScene : 0;
            if (static_cast<std::size_t>(s) >= m.scenes.size())
                fail("scene",
                     fmt::format("scene {} does not exist (the file has {})", s, m.scenes.size()));
            roots = m.scenes[static_cast<std::size_t>(s)].nodes;
        } else {
            // No scene: every node no other node names as a child, as viewers do.
            std::vector<std::uint8_t> child(m.nodes.size(), 0);
            for (const auto& n : m.nodes)
                for (const int c : n.children)
                    if (c >= 0 && static_cast<std::size_t>(c) < m.nodes.size())
                        child[static_cast<std::size_t>(c)] = 1;
            for (std::size_t i = 0; i < m.nodes.size(); ++i)
                if (!child[i]) roots.push_back(static_cast<int>(i));
        }
        for (const int r : roots) visit(r, glm::dmat4(1.0), "scene.nodes");
        if (out_.parts.empty())
            throw Error(fmt::format(
                "{}: nothing to draw (the scene places no mesh with triangles, lines or points)",
                doc_.path));
        bool morphs = false;
        for (const auto& mesh : m.meshes)
            for (const auto& p : mesh.primitives) morphs |= !p.targets.empty();
        if (!m.skins.empty() || !m.animations.empty() || morphs)
            std::fprintf(stderr,
                         "tessera: warning: %s: skins, morph targets and animations are not "
                         "supported: the static pose is drawn\n",
                         doc_.path.c_str());
        out_.back_faces_hidden = all_single_sided_;
        return std::move(out_);
    }

  private:
    [[noreturn]] void fail(const std::string& where, const std::string& what) const {
        throw Error(fmt::format("{}: {}: {}", doc_.path, where, what));
    }

    // A node's local matrix: `matrix`, or translation * rotation * scale.
    glm::dmat4 local(const tinygltf::Node& n, const std::string& where) const {
        const auto finite = [&](const std::vector<double>& v, const char* key, std::size_t size) {
            if (!v.empty() && v.size() != size)
                fail(where + "." + key, fmt::format("expected {} numbers, got {}", size, v.size()));
            for (const double x : v)
                if (!std::isfinite(x)) fail(where + "." + key, "a number is not finite");
        };
        finite(n.matrix, "matrix", 16);
        finite(n.translation, "translation", 3);
        finite(n.rotation, "rotation", 4);
        finite(n.scale, "scale", 3);
        glm::dmat4 m(1.0);
        if (!n.matrix.empty()) {
            for (int c = 0; c < 4; ++c)
                for (int r = 0; r < 4; ++r) m[c][r] = n.matrix[static_cast<std::size_t>(c * 4 + r)];
            return m;
        }
        if (!n.translation.empty())
            m[3] = glm::dvec4(n.translation[0], n.translation[1], n.translation[2], 1.0);
        glm::dmat4 r(1.0);
        if (!n.rotation.empty()) {
            glm::dquat q(n.rotation[3], n.rotation[0], n.rotation[1], n.rotation[2]);  // w first
            const double len = glm::length(q);
            if (!(len > 0.0)) fail(where + ".rotation", "the quaternion is zero");
            r = glm::mat4_cast(q / len);
        }
        glm::dmat4 s(1.0);
        if (!n.scale.empty())
            for (int k = 0; k < 3; ++k) s[k][k] = n.scale[static_cast<std::size_t>(k)];
        return m * r * s;
    }

    void visit(int index, const glm::dmat4& parent, const std::string& named_by) {
        const auto& nodes = doc_.model.nodes;
        if (index < 0 || static_cast<std::size_t>(index) >= nodes.size())
            fail(named_by,
                 fmt::format("node {} does not exist (the file has {})", index, nodes.size()));
        const std::string where = fmt::format("nodes[{}]", index);
        if (on_stack_.empty()) on_stack_.assign(nodes.size(), 0);
        if (on_stack_[static_cast<std::size_t>(index)])
            fail(where, fmt::format("the node hierarchy loops back to nodes[{}] (through {})",
                                    index, named_by));
        if (depth_ >= kMaxNodeDepth)
            fail(where,
                 fmt::format("the node hierarchy is more than {} levels deep", kMaxNodeDepth));
        if (++instances_ > kMaxNodeInstances)
            fail(where, fmt::format("the hierarchy places more than {} nodes", kMaxNodeInstances));
        const tinygltf::Node& n = nodes[static_cast<std::size_t>(index)];
        const glm::dmat4 world = parent * local(n, where);
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r)
                if (!(std::fabs(world[c][r]) <= double{FLT_MAX}))
                    fail(where, "the composite transform exceeds single-precision range");
        if (n.mesh >= 0) place_mesh(n.mesh, glm::mat4(world), where);
        if (n.camera >= 0) add_camera(n.camera, world, where);
        if (const auto e = n.extensions.find("KHR_lights_punctual"); e != n.extensions.end())
            if (e->second.Has("light") && e->second.Get("light").IsNumber())
                add_light(e->second.Get("light").GetNumberAsInt(), world, where);
        on_stack_[static_cast<std::size_t>(index)] = 1;
        ++depth_;
        for (std::size_t k = 0; k < n.children.size(); ++k)
            visit(n.children[k], world, fmt::format("{}.children[{}]", where, k));
        --depth_;
        on_stack_[static_cast<std::size_t>(index)] = 0;
    }

    void place_mesh(int index, const glm::mat4& world, const std::string& node) {
        const auto& meshes = doc_.model.meshes;
        if (static_cast<std::size_t>(index) >= meshes.size())
            fail(node + ".mesh",
                 fmt::format("mesh {} does not exist (the file has {})", index, meshes.size()));
        // Normals go through the inverse transpose (section 3.1): a flattening node hides its
        // meshes instead of failing the file (scale 0 is how glTF files hide things).
        if (!(std::fabs(relative_determinant(world)) >= kMinRelativeDeterminant)) return;
        const bool mirrored = glm::determinant(glm::mat3(world)) < 0.0f;
        const auto& prims = meshes[static_cast<std::size_t>(index)].primitives;
        for (std::size_t p = 0; p < prims.size(); ++p) {
            const Part& part = primitive(index, static_cast<int>(p));
            if (!part.mesh) continue;
            // A mirroring transform turns the winding around: culling would hide the front.
            if (part.double_sided || mirrored) all_single_sided_ = false;
            // A line segment or a point is drawn as two triangles (raster/line_setup.h).
            triangles_ += part.mesh->triangles.size() +
                          2 * (part.mesh->lines.size() + part.mesh->points.size());
            if (triangles_ > scene_keys::kMaxSceneTriangles)
                fail(node, fmt::format("the model would draw more than {} triangles",
                                       scene_keys::kMaxSceneTriangles));
            out_.parts.push_back(part.mesh);
            out_.part_material.push_back(part.material);
            out_.part_transform.push_back(world);
        }
    }

    const Part& primitive(int mesh, int index) {
        const auto key = std::make_pair(mesh, index);
        if (const auto it = parts_.find(key); it != parts_.end()) return it->second;
        Part part = build_primitive(mesh, index);
        return parts_.emplace(key, std::move(part)).first->second;
    }

    std::uint32_t material_slot(int index, const gltf::MaterialInfo& info) {
        auto [it, fresh] =
            material_slots_.try_emplace(index, static_cast<std::uint32_t>(out_.materials.size()));
        if (fresh) out_.materials.push_back(info.material);
        return it->second;
    }

    Part build_primitive(int mesh, int index) {
        const tinygltf::Primitive& prim = doc_.model.meshes[static_cast<std::size_t>(mesh)]
                                              .primitives[static_cast<std::size_t>(index)];
        const std::string where = fmt::format("meshes[{}].primitives[{}]", mesh, index);
        Part part;
        const int mode = prim.mode < 0 ? TINYGLTF_MODE_TRIANGLES : prim.mode;
        if (mode < 0 || mode > TINYGLTF_MODE_TRIANGLE_FAN)
            fail(where + ".mode", fmt::format("{} is not a primitive mode (0..6)", mode));
        // Compressed data: the accessors are placeholders, drawing them would draw nothing real.
        if (prim.extensions.count("KHR_draco_mesh_compression"))
            fail(where + ".extensions",
                 "compressed with KHR_draco_mesh_compression, which tessera does not decode");
        const gltf::MaterialInfo& info = materials_.get(prim.material, where);
        const auto attribute = [&](const char* name) {
            const auto it = prim.attributes.find(name);
            return it == prim.attributes.end() ? -1 : it->second;
        };
        const int position = attribute("POSITION");
        if (position < 0) fail(where + ".attributes", "no POSITION");
        const std::string at = where + ".attributes.";
        AccessorUse use{at + "POSITION", TINYGLTF_TYPE_VEC3, true, false, false};
        const std::size_t nv = gltf::accessor_count(doc_, position, use);
        const auto same_count = [&](int accessor, const AccessorUse& u) {
            const std::size_t n = gltf::accessor_count(doc_, accessor, u);
            if (n != nv)
                fail(u.where,
                     fmt::format("accessor {} has {} elements, POSITION has {}", accessor, n, nv));
        };

        // Positions first: reading them checks the vertex count against the bytes present, and
        // every later allocation is bounded by it.
        const std::vector<float> p = gltf::read_floats(doc_, position, use, budget_);
        std::vector<std::uint32_t> corners;
        if (prim.indices >= 0) {
            corners = gltf::read_indices(
                doc_, prim.indices, {where + ".indices", TINYGLTF_TYPE_SCALAR, false, false, true},
                budget_);
            for (std::size_t i = 0; i < corners.size(); ++i)
                if (corners[i] >= nv)
                    fail(where + ".indices",
                         fmt::format("accessors[{}]: index {} (element {}) is out of range: "
                                     "POSITION has {} vertices",
                                     prim.indices, corners[i], i, nv));
        } else {
            budget_.charge(nv * sizeof(std::uint32_t), [&] { return doc_.path + ": " + where; });
            corners.resize(nv);
            for (std::size_t i = 0; i < nv; ++i) corners[i] = static_cast<std::uint32_t>(i);
        }
        std::vector<Triangle> tris;
        std::vector<Line> lines;
        std::vector<std::uint8_t> continues;
        std::vector<std::uint32_t> points;
        if (mode >= TINYGLTF_MODE_TRIANGLES)
            tris = assemble(corners, mode);
        else if (mode == TINYGLTF_MODE_POINTS)
            points = corners;
        else
            lines = assemble_lines(corners, mode, continues);
        if (info.hidden || (tris.empty() && lines.empty() && points.empty())) return part;
        corners.clear();
        corners.shrink_to_fit();

        Mesh m;
        std::vector<float> normals, uv, colours;
        int colour_components = 0;
        if (const int a = attribute("NORMAL"); a >= 0) {
            const AccessorUse u{at + "NORMAL", TINYGLTF_TYPE_VEC3, true, false, false};
            same_count(a, u);
            normals = gltf::read_floats(doc_, a, u, budget_);
        }
        const std::string tc = fmt::format("TEXCOORD_{}", info.texcoord);
        if (const int a = attribute(tc.c_str()); a >= 0 && info.material.texture) {
            const AccessorUse u{at + tc, TINYGLTF_TYPE_VEC2, true, true, false};
            same_count(a, u);
            uv = gltf::read_floats(doc_, a, u, budget_);
        }
        if (const int a = attribute("COLOR_0"); a >= 0) {
            const auto& acc = doc_.model.accessors;
            const int type = static_cast<std::size_t>(a) < acc.size() &&
                                     acc[static_cast<std::size_t>(a)].type == TINYGLTF_TYPE_VEC3
                                 ? TINYGLTF_TYPE_VEC3
                                 : TINYGLTF_TYPE_VEC4;
            const AccessorUse u{at + "COLOR_0", type, true, true, false};
            same_count(a, u);
            colours = gltf::read_floats(doc_, a, u, budget_);
            colour_components = gltf::components(type);
        }

        // Flat normals where the file gives none or a zero one (the spec asks for flat): every
        // triangle its own three vertices. Lines and points keep the file's normals, and without
        // them are drawn unlit (glTF 2.0 section 3.9.6), as tessera draws such meshes; a zero
        // normal among theirs, which has no flat stand-in, leaves them so too.
        bool zero_normal = false;
        for (std::size_t i = 0; i + 2 < normals.size() && !zero_normal; i += 3)
            zero_normal = normals[i] == 0.0f && normals[i + 1] == 0.0f && normals[i + 2] == 0.0f;
        const bool flat = !tris.empty() && (normals.empty() || zero_normal);
        if (tris.empty() && zero_normal) normals.clear();
        const std::uint64_t out_vertices = flat ? 3 * tris.size() : nv;
        if (out_vertices > kMaxMeshVertices) fail(where, "too many vertices");
        budget_.charge(
            out_vertices * memory::kBytesPerVertex +
                (tris.size() + lines.size() + points.size()) * memory::kBytesPerMeshTriangle,
            [&] { return doc_.path + ": " + where; });

        const auto vertex = [&](std::uint32_t i) {
            m.positions.emplace_back(p[3 * i], p[3 * i + 1], p[3 * i + 2]);
            if (!normals.empty() && !flat) {
                const glm::vec3 n(normals[3 * i], normals[3 * i + 1], normals[3 * i + 2]);
                m.normals.push_back(divided_by_length(n));  // in double where float cannot
            }
            if (!uv.empty()) {
                // glTF's v runs down the image, tessera's up (texture.h).
                const glm::vec3 t = info.uv_transform * glm::vec3(uv[2 * i], uv[2 * i + 1], 1.0f);
                // Finite coordinates scaled by the material's transform can leave float's range.
                if (!std::isfinite(t.x) || !std::isfinite(t.y))
                    fail(at + tc,
                         fmt::format("vertex {}: the texture coordinate is not finite once "
                                     "KHR_texture_transform is applied",
                                     i));
                m.texcoords.emplace_back(t.x, 1.0f - t.y);
            }
            if (!colours.empty()) {
                const std::size_t c = static_cast<std::size_t>(colour_components) * i;
                const glm::vec3 rgb(colours[c], colours[c + 1], colours[c + 2]);
                const float alpha = colour_components == 4 ? colours[c + 3] : 1.0f;
                m.colours.emplace_back(gltf::encode_srgb(rgb * info.base_colour),
                                       std::clamp(alpha, 0.0f, 1.0f));
            }
        };
        if (flat) {
            m.triangles.reserve(tris.size());
            for (const Triangle& t : tris) {
                const auto base = static_cast<std::uint32_t>(m.positions.size());
                for (const std::uint32_t v : t.v) vertex(v);
                m.triangles.push_back({{base, base + 1, base + 2}});
                // In double: the cross product of finite float edges may leave float's range.
                const glm::dvec3 a(m.positions[base]), b(m.positions[base + 1]),
                    c(m.positions[base + 2]);
                const glm::dvec3 d = glm::cross(b - a, c - a);
                const double len = glm::length(d);
                const glm::vec3 n = len > 0.0 && std::isfinite(len) ? glm::vec3(d / len)
                                                                    : glm::vec3(0.0f, 0.0f, 1.0f);
                for (int k = 0; k < 3; ++k) m.normals.push_back(n);
            }
        } else {
            for (std::uint32_t i = 0; i < nv; ++i) vertex(i);
            m.triangles = std::move(tris);
            m.lines = std::move(lines);
            m.line_continues = std::move(continues);
            m.points = std::move(points);
        }
        part.mesh = std::make_shared<const Mesh>(std::move(m));
        part.material = material_slot(prim.material, info);
        part.double_sided = info.double_sided;
        return part;
    }

    // TRIANGLES, TRIANGLE_STRIP and TRIANGLE_FAN -> counter-clockwise triangles (glTF 2.0
    // section 3.7.2.1), leaving out those that repeat a vertex (strips restart that way).
    std::vector<Triangle> assemble(const std::vector<std::uint32_t>& c, int mode) {
        std::vector<Triangle> out;
        const std::size_t n = c.size();
        const auto add = [&](std::uint32_t a, std::uint32_t b, std::uint32_t d) {
            if (a != b && b != d && a != d) out.push_back({{a, b, d}});
        };
        if (mode == TINYGLTF_MODE_TRIANGLES) {
            out.reserve(n / 3);
            for (std::size_t i = 0; i + 2 < n; i += 3) add(c[i], c[i + 1], c[i + 2]);
        } else if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
            for (std::size_t i = 0; i + 2 < n; ++i)
                add(c[i], c[i + 1 + (i % 2)], c[i + 2 - (i % 2)]);
        } else {
            for (std::size_t i = 1; i + 1 < n; ++i) add(c[i], c[i + 1], c[0]);
        }
        return out;
    }

    // LINES, LINE_STRIP and LINE_LOOP -> segments (section 3.7.2.1), leaving out those that
    // join a vertex to itself; a strip's or loop's segments after its first continue it.
    static std::vector<Line> assemble_lines(const std::vector<std::uint32_t>& c, int mode,
                                            std::vector<std::uint8_t>& continues) {
        std::vector<Line> out;
        const std::size_t n = c.size();
        const auto add = [&](std::uint32_t a, std::uint32_t b, bool continued) {
            if (a == b) return;
            out.push_back({{a, b}});
            continues.push_back(continued ? 1 : 0);
        };
        if (mode == TINYGLTF_MODE_LINE) {
            for (std::size_t i = 0; i + 1 < n; i += 2) add(c[i], c[i + 1], false);
            return out;
        }
        for (std::size_t i = 0; i + 1 < n; ++i) add(c[i], c[i + 1], i > 0);
        if (mode == TINYGLTF_MODE_LINE_LOOP && n > 1) add(c[n - 1], c[0], true);
        return out;
    }

    void add_camera(int index, const glm::dmat4& world, const std::string& node) {
        const auto& cams = doc_.model.cameras;
        if (static_cast<std::size_t>(index) >= cams.size())
            fail(node + ".camera",
                 fmt::format("camera {} does not exist (the file has {})", index, cams.size()));
        const tinygltf::Camera& c = cams[static_cast<std::size_t>(index)];
        const std::string where = fmt::format("cameras[{}]", index);
        ModelCamera out;
        out.name = c.name;
        out.index = index;
        out.world = glm::mat4(world);
        const auto number = [&](double v, const char* key) {
            if (!std::isfinite(v)) fail(where + "." + key, "not finite");
            return static_cast<float>(v);
        };
        if (c.type == "perspective") {
            out.yfov = number(c.perspective.yfov, "perspective.yfov");
            out.aspect = number(c.perspective.aspectRatio, "perspective.aspectRatio");
            out.znear = number(c.perspective.znear, "perspective.znear");
            out.zfar = number(c.perspective.zfar, "perspective.zfar");
            if (!(out.yfov > 0.0f && out.yfov < 3.1f))
                fail(where + ".perspective.yfov", fmt::format("{} is not in (0, pi)", out.yfov));
            if (!(out.znear > 0.0f)) fail(where + ".perspective.znear", "must be > 0");
            if (out.zfar != 0.0f && !(out.zfar > out.znear))
                fail(where + ".perspective.zfar", "must be greater than znear");
            if (out.aspect < 0.0f) fail(where + ".perspective.aspectRatio", "must be > 0");
        } else if (c.type == "orthographic") {
            out.orthographic = true;
            out.xmag = std::fabs(number(c.orthographic.xmag, "orthographic.xmag"));
            out.ymag = std::fabs(number(c.orthographic.ymag, "orthographic.ymag"));
            out.znear = number(c.orthographic.znear, "orthographic.znear");
            out.zfar = number(c.orthographic.zfar, "orthographic.zfar");
            if (!(out.xmag > 0.0f) || !(out.ymag > 0.0f))
                fail(where + ".orthographic", "xmag and ymag must not be 0");
            if (!(out.znear >= 0.0f) || !(out.zfar > out.znear))
                fail(where + ".orthographic", "needs 0 <= znear < zfar");
        } else {
            fail(where + ".type",
                 fmt::format("'{}' is not perspective or orthographic", one_line(c.type)));
        }
        out_.cameras.push_back(out);
    }

    // KHR_lights_punctual -> the thesis's lights (docs/gltf.md): colour times intensity as Ip,
    // the inverse-square falloff as c3 of equation 3.1, spot lights as GL's with the outer cone.
    void add_light(int index, const glm::dmat4& world, const std::string& node) {
        const auto& lights = doc_.model.lights;
        if (index < 0 || static_cast<std::size_t>(index) >= lights.size())
            fail(node + ".extensions.KHR_lights_punctual.light",
                 fmt::format("light {} does not exist (the file has {})", index, lights.size()));
        const tinygltf::Light& l = lights[static_cast<std::size_t>(index)];
        const std::string where = fmt::format("extensions.KHR_lights_punctual.lights[{}]", index);
        glm::vec3 colour(1.0f);
        if (!l.color.empty()) {
            if (l.color.size() != 3) fail(where + ".color", "expected 3 numbers");
            for (int k = 0; k < 3; ++k)
                colour[k] =
                    static_cast<float>(std::clamp(l.color[static_cast<std::size_t>(k)], 0.0, 1.0));
        }
        if (!std::isfinite(l.intensity) || l.intensity < 0)
            fail(where + ".intensity", "must be a finite number >= 0");
        const auto intensity = static_cast<float>(std::min(l.intensity, 1e30));
        Light out;
        out.specular = out.colour = colour;
        if (l.type == "directional") {
            out.type = LightType::Directional;
            out.colour = out.specular = colour * std::min(intensity, 1.0f);
            out.direction = glm::normalize(glm::vec3(world * glm::dvec4(0, 0, -1, 0)));
        } else if (l.type == "point" || l.type == "spot") {
            out.type = LightType::Point;
            if (l.type == "spot") {
                // GL's cone at outerConeAngle with no falloff inside it (exponent 0): glTF's
                // smooth step from innerConeAngle to outerConeAngle has no fixed-function
                // counterpart (docs/gltf.md).
                const double inner = l.spot.innerConeAngle, outer = l.spot.outerConeAngle;
                if (!(inner >= 0 && inner < outer && outer <= 1.5707963267948966))
                    fail(where + ".spot",
                         "expected 0 <= innerConeAngle < outerConeAngle <= pi / 2");
                out.type = LightType::Spot;
                out.direction = glm::normalize(glm::vec3(world * glm::dvec4(0, 0, -1, 0)));
                out.spot_cutoff = static_cast<float>(glm::degrees(outer));
                out.spot_exponent = 0.0f;
            }
            out.position = glm::vec3(world * glm::dvec4(0, 0, 0, 1));
            // fatt = min(1 / (c3 d^2), 1) with c3 = 1 / intensity: the inverse-square law,
            // clamped where the thesis clamps it.
            out.attenuation = glm::vec3(0.0f, 0.0f, intensity > 0.0f ? 1.0f / intensity : 1.0f);
            if (intensity == 0.0f) out.colour = out.specular = glm::vec3(0.0f);
        } else {
            fail(where + ".type",
                 fmt::format("'{}' is not directional, point or spot", one_line(l.type)));
        }
        if (!std::isfinite(out.direction.x)) out.direction = glm::vec3(0, 0, -1);
        out_.lights.push_back(out);
    }

    Document& doc_;
    memory::Budget& budget_;
    gltf::MaterialReader materials_;
    LoadedModel out_;
    std::map<std::pair<int, int>, Part> parts_;
    std::map<int, std::uint32_t> material_slots_;
    std::vector<std::uint8_t> on_stack_;  // per node: on the path from the root to the one visited
    std::size_t depth_ = 0;
    std::size_t instances_ = 0;
    std::uint64_t triangles_ = 0;
    bool all_single_sided_ = true;
};

}  // namespace

LoadedModel load_gltf_within(const std::string& path, memory::Budget& budget) {
    gltf::Document doc = gltf::read_document(path, budget);
    return Builder(doc, budget).build();
}

LoadedModel load_gltf(const std::string& path, std::uint64_t max_memory) {
    memory::Budget budget(max_memory != 0 ? max_memory : default_max_memory());
    return load_gltf_within(path, budget);
}

}  // namespace tessera

// Scene input: Wavefront OBJ/MTL files (through tinyobjloader) -> meshes with shared vertex lists,
// one per material (chapter 2's object data).
#include <fmt/format.h>
#include <tiny_obj_loader.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <numbers>
#include <sstream>
#include <string_view>
#include <unordered_map>

#include "scene/mesh_build.h"
#include "scene/obj_text.h"
#include "scene/one_line.h"
#include "scene/scene_keys.h"
#include "scene/unit_vector.h"
#include "tessera/error.h"
#include "tessera/loaders.h"

namespace tessera {
namespace {

namespace fs = std::filesystem;

// tinyobjloader reads only the first word of "usemtl" (newmtl takes the whole rest of the line),
// so a material name with spaces is handed to it with each run of spaces as this character and
// turned back in to_material.
constexpr char kNameSpace = '\x1f';

std::string trimmed(std::string_view s) {
    const std::size_t a = s.find_first_not_of(" \t"), b = s.find_last_not_of(" \t");
    return a == std::string_view::npos ? std::string() : std::string(s.substr(a, b - a + 1));
}

// A material name with its runs of spaces and tabs as kNameSpace.
std::string joined_name(std::string_view rest) {
    std::string out;
    bool space = false;
    for (const char c : trimmed(rest)) {
        if (c == ' ' || c == '\t') {
            space = true;
            continue;
        }
        if (space) out += kNameSpace;
        space = false;
        out += c;
    }
    return out;
}

// A file name as exporters on Windows write it ('\' between folders), in the form the file
// system here resolves: '/' where the name as written does not exist but that form does.
std::string resolvable(const fs::path& dir, const std::string& name) {
    std::error_code ec;
    if (name.find('\\') == std::string::npos || fs::exists(dir / name, ec)) return name;
    std::string slashed = name;
    std::replace(slashed.begin(), slashed.end(), '\\', '/');
    return fs::exists(dir / slashed, ec) ? slashed : name;
}

// Whether a line's text after its indentation starts with keyword k and a blank.
bool has_keyword(std::string_view body, std::string_view k) {
    return body.size() > k.size() && body.substr(0, k.size()) == k &&
           (body[k.size()] == ' ' || body[k.size()] == '\t');
}

// text rewritten line by line: rewrite(line, body, out) appends the line's new form to out (body:
// the line without its indentation); each line then ends in '\n'.
template <typename Rewrite>
std::string rewrite_lines(const std::string& text, Rewrite&& rewrite) {
    std::string out;
    out.reserve(text.size());
    std::size_t start = 0;
    while (start < text.size()) {
        std::size_t end = text.find('\n', start);
        if (end == std::string::npos) end = text.size();
        const std::string_view line(text.data() + start, end - start);
        const std::size_t lead = line.find_first_not_of(" \t");
        rewrite(line, lead == std::string_view::npos ? std::string_view() : line.substr(lead), out);
        out += '\n';
        start = end + 1;
    }
    return out;
}

// The checked OBJ text as tinyobjloader must see it: "mtllib" names that tinyobjloader would
// split at spaces or unescape at '\' (the whole rest of the line, when that names a file, is one
// name; otherwise each word is one), and "usemtl" names with spaces joined (kNameSpace).
std::string for_tinyobj(const std::string& text, const fs::path& dir) {
    return rewrite_lines(text, [&](std::string_view line, std::string_view body, std::string& out) {
        if (has_keyword(body, "mtllib")) {
            const std::string rest = trimmed(body.substr(6));
            std::vector<std::string> names;
            std::error_code ec;
            const std::string whole = resolvable(dir, rest);
            if (fs::is_regular_file(dir / whole, ec)) {
                names.push_back(whole);
            } else {
                std::istringstream words(rest);
                for (std::string w; words >> w;) names.push_back(resolvable(dir, w));
            }
            out += "mtllib";
            for (const std::string& n : names) {
                out += ' ';
                for (const char c : n) {
                    if (c == ' ' || c == '\\') out += '\\';
                    out += c;
                }
            }
        } else if (has_keyword(body, "usemtl")) {
            out += "usemtl " + joined_name(body.substr(6));
        } else {
            out += line;
        }
    });
}

// The same for MTL text: "newmtl" names with spaces joined as "usemtl" names are.
std::string mtl_for_tinyobj(const std::string& text) {
    return rewrite_lines(text, [](std::string_view line, std::string_view body, std::string& out) {
        if (has_keyword(body, "newmtl"))
            out += "newmtl " + joined_name(body.substr(6));
        else
            out += line;
    });
}

// The first line of tinyobj's warnings that says a face refers to a missing vertex. tinyobj only
// warns about these (and drops polygons with such indices); a model with holes is an error here.
std::string bad_index_warning(const std::string& warn) {
    std::size_t start = 0;
    while (start < warn.size()) {
        std::size_t end = warn.find('\n', start);
        if (end == std::string::npos) end = warn.size();
        const std::string_view line(warn.data() + start, end - start);
        if (line.find("out of bounds") != std::string_view::npos ||
            line.find("invalid vertex index") != std::string_view::npos)
            return std::string(line);
        start = end + 1;
    }
    return {};
}

bool finite3(const float* v) {
    return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]);
}

// MTL -> the Phong material of equation 3.2. MTL colours carry the reflection coefficients in
// them (Kd = kd Od); tessera keeps colour and coefficient apart, so Od = Kd, kd = 1, and ka is
// the ambient colour's brightness relative to the diffuse one. tinyobj cannot tell "Ka 0 0 0"
// from a missing Ka, and exporters write the former by default, so a black Ka counts as absent
// (ka = 1, as does a black Kd, where ka has nothing to scale).
Material to_material(const tinyobj::material_t& mt, const std::string& mtl_path,
                     memory::Budget& budget) {
    if (!finite3(mt.ambient) || !finite3(mt.diffuse) || !finite3(mt.specular) ||
        !std::isfinite(mt.shininess) || !std::isfinite(mt.dissolve))
        throw Error(fmt::format("{}: material '{}' has a number that is not finite", mtl_path,
                                one_line(mt.name)));
    Material m;
    m.name = mt.name;
    std::replace(m.name.begin(), m.name.end(), kNameSpace, ' ');
    const auto clamp01 = [](float v) { return std::clamp(v, 0.0f, 1.0f); };
    m.od = glm::vec3(clamp01(mt.diffuse[0]), clamp01(mt.diffuse[1]), clamp01(mt.diffuse[2]));
    m.kd = 1.0f;
    const float mean_ka = (mt.ambient[0] + mt.ambient[1] + mt.ambient[2]) / 3.0f;
    const float mean_kd = (m.od.x + m.od.y + m.od.z) / 3.0f;
    m.ka = mean_ka > 0.0f && mean_kd > 0.0f ? std::min(mean_ka / mean_kd, 1e6f) : 1.0f;
    const glm::vec3 ks(std::max(mt.specular[0], 0.0f), std::max(mt.specular[1], 0.0f),
                       std::max(mt.specular[2], 0.0f));
    m.ks = std::max({ks.x, ks.y, ks.z});
    m.os = m.ks > 0.0f ? ks / m.ks : glm::vec3(1.0f);
    m.n = std::max(mt.shininess, 0.0f);
    m.alpha = clamp01(mt.dissolve);
    // map_Kd: the diffuse colour's texture, modulating the lit colour (mode blend), trilinear,
    // repeat, relative to the MTL's folder. Files written on Windows separate folders by '\':
    // where the name as written does not exist, the name with '/' is tried.
    if (!mt.diffuse_texname.empty()) {
        const fs::path dir = fs::path(mtl_path).parent_path();
        const std::string file = (dir / resolvable(dir, trimmed(mt.diffuse_texname))).string();
        try {
            m.texture = load_texture(file, budget.remaining());
            budget.charge(std::uint64_t(m.texture->width()) * m.texture->height() *
                              memory::kTextureBytesPerTexel,
                          [&] { return file; });
        } catch (const Error& e) {
            throw Error(fmt::format("{} (map_Kd of material '{}' in {})", e.what(),
                                    one_line(mt.name), mtl_path));
        }
    }
    return m;
}

// tinyobjloader's reader of the MTL files an OBJ names: each is read and checked like the OBJ
// (obj_text), then parsed by tinyobjloader. A missing MTL file leaves tinyobjloader's default
// material (docs/scene-format.md); a bad one is an error naming the MTL file and line.
class CheckedMaterials : public tinyobj::MaterialReader {
  public:
    CheckedMaterials(fs::path dir, memory::Budget& budget)
        : dir_(std::move(dir)), budget_(budget) {}

    bool operator()(const std::string& name, std::vector<tinyobj::material_t>* materials,
                    std::map<std::string, int>* names, std::string* warn,
                    std::string* err) override {
        const std::string file = (dir_ / name).string();
        std::error_code ec;
        if (!fs::is_regular_file(file, ec)) return false;
        budget_.charge(fs::file_size(file, ec) * memory::kObjBytesPerFileByte,
                       [&] { return file; });
        const obj_text::Text text = obj_text::read(file, scene_keys::kMaxModelFileBytes);
        std::istringstream in(mtl_for_tinyobj(obj_text::check_mtl(text, file)));
        tinyobj::LoadMtl(names, materials, &in, warn, err);
        ends_.emplace_back(materials->size(), file);
        return true;
    }

    // The MTL file material i came from.
    const std::string& file_of(std::size_t i) const {
        for (const auto& [end, file] : ends_)
            if (i < end) return file;
        return ends_.back().second;
    }

  private:
    fs::path dir_;
    memory::Budget& budget_;
    std::vector<std::pair<std::size_t, std::string>> ends_;  // materials' end index, file
};

struct CornerKey {
    int v, vt, vn;
    bool operator==(const CornerKey&) const = default;
};
struct CornerHash {
    std::size_t operator()(const CornerKey& k) const {
        std::size_t h = static_cast<std::size_t>(static_cast<unsigned>(k.v));
        h = h * 0x9e3779b97f4a7c15ull + static_cast<unsigned>(k.vt);
        h = h * 0x9e3779b97f4a7c15ull + static_cast<unsigned>(k.vn);
        return h ^ (h >> 29);
    }
};

// One part under construction: the mesh and the map that unifies (v, vt, vn) corners.
struct PartBuilder {
    Mesh mesh;
    std::unordered_map<CornerKey, std::uint32_t, CornerHash> corners;
    bool all_normals = true;
    bool any_texcoords = false;
};

}  // namespace

LoadedModel load_obj(const std::string& path, std::uint64_t max_memory) {
    memory::Budget budget(max_memory != 0 ? max_memory : default_max_memory());
    return load_obj_within(path, budget);
}

LoadedModel load_obj_within(const std::string& path, memory::Budget& budget) {
    std::error_code ec;
    const std::uintmax_t size = fs::file_size(path, ec);
    if (!ec) budget.charge(size * memory::kObjBytesPerFileByte, [&] { return path; });
    const obj_text::Text text = obj_text::read(path, scene_keys::kMaxModelFileBytes);
    obj_text::check_obj(text, path);

    // tinyobjloader parses the checked, normalised text; its MTL files come through
    // CheckedMaterials, which checks each the same way and remembers which file each material
    // came from.
    tinyobj::attrib_t attrib;
    std::vector<tinyobj::shape_t> shapes;
    std::vector<tinyobj::material_t> materials;
    std::string warn, err;
    CheckedMaterials mtl(fs::path(path).parent_path(), budget);
    std::istringstream stream(for_tinyobj(text.text, fs::path(path).parent_path()));
    if (!tinyobj::LoadObj(&attrib, &shapes, &materials, &warn, &err, &stream, &mtl,
                          /*triangulate=*/true, /*default_vcols_fallback=*/false)) {
        const std::string e = one_line(err);
        throw Error(fmt::format("{}: {}", path, e.empty() ? "cannot parse the file" : e));
    }
    if (const std::string bad = bad_index_warning(warn); !bad.empty())
        throw Error(fmt::format("{}: {}", path, one_line(bad)));

    const std::size_t nv = attrib.vertices.size() / 3;
    const std::size_t nn = attrib.normals.size() / 3;
    const std::size_t nt = attrib.texcoords.size() / 2;
    const bool has_colours = attrib.colors.size() == attrib.vertices.size();
    for (std::size_t i = 0; i < attrib.vertices.size(); ++i)
        if (!std::isfinite(attrib.vertices[i]))
            throw Error(
                fmt::format("{}: vertex {} has a coordinate that is not finite", path, i / 3 + 1));

    LoadedModel model;
    for (std::size_t i = 0; i < materials.size(); ++i)
        model.materials.push_back(to_material(materials[i], mtl.file_of(i), budget));
    const auto mtl_count = static_cast<int>(model.materials.size());
    int default_index = -1;  // appended when some face names no (known) material

    // The part's vertex for an (v, vt, vn) corner, made the first time the part meets it.
    const auto add_corner = [&](PartBuilder& part, const tinyobj::index_t& idx,
                                const char* what) -> std::uint32_t {
        if (idx.vertex_index < 0 || static_cast<std::size_t>(idx.vertex_index) >= nv)
            throw Error(fmt::format("{}: a {} refers to vertex {} but the file has {}", path, what,
                                    idx.vertex_index + 1, nv));
        if (idx.normal_index < -1 ||
            (idx.normal_index >= 0 && static_cast<std::size_t>(idx.normal_index) >= nn))
            throw Error(fmt::format("{}: a {} refers to normal {} but the file has {}", path, what,
                                    idx.normal_index + 1, nn));
        if (idx.texcoord_index < -1 ||
            (idx.texcoord_index >= 0 && static_cast<std::size_t>(idx.texcoord_index) >= nt))
            throw Error(fmt::format("{}: a {} refers to texture coordinate {} but the file has {}",
                                    path, what, idx.texcoord_index + 1, nt));
        const CornerKey key{idx.vertex_index, idx.texcoord_index, idx.normal_index};
        auto [corner, added] =
            part.corners.try_emplace(key, static_cast<std::uint32_t>(part.mesh.positions.size()));
        if (added) {
            const auto v = static_cast<std::size_t>(key.v) * 3;
            Mesh& m = part.mesh;
            m.positions.emplace_back(attrib.vertices[v], attrib.vertices[v + 1],
                                     attrib.vertices[v + 2]);
            if (has_colours)
                m.colours.emplace_back(std::clamp(attrib.colors[v], 0.0f, 1.0f),
                                       std::clamp(attrib.colors[v + 1], 0.0f, 1.0f),
                                       std::clamp(attrib.colors[v + 2], 0.0f, 1.0f), 1.0f);
            glm::vec3 n(0.0f);
            if (key.vn >= 0) {
                const auto ni = static_cast<std::size_t>(key.vn) * 3;
                n = glm::vec3(attrib.normals[ni], attrib.normals[ni + 1], attrib.normals[ni + 2]);
            }
            if (n == glm::vec3(0.0f))
                part.all_normals = false;
            else
                n = divided_by_length(n);
            m.normals.push_back(n);
            glm::vec2 uv(0.0f);
            if (key.vt >= 0) {
                const auto ti = static_cast<std::size_t>(key.vt) * 2;
                uv = glm::vec2(attrib.texcoords[ti], attrib.texcoords[ti + 1]);
                part.any_texcoords = true;
            }
            m.texcoords.push_back(std::isfinite(uv.x) && std::isfinite(uv.y) ? uv
                                                                             : glm::vec2(0.0f));
        }
        return corner->second;
    };

    std::vector<PartBuilder> parts;
    std::unordered_map<int, std::size_t> part_of_material;  // parts in order of first use
    // The part drawing material `mat` (an MTL index; any other value: the default material).
    const auto part_for = [&](int mat) -> PartBuilder& {
        if (mat < 0 || mat >= mtl_count) {
            if (default_index < 0) {
                default_index = static_cast<int>(model.materials.size());
                Material d;
                d.name = "default";
                model.materials.push_back(d);
            }
            mat = default_index;
        }
        auto [it, fresh] = part_of_material.try_emplace(mat, parts.size());
        if (fresh) {
            parts.emplace_back();
            model.part_material.push_back(static_cast<std::uint32_t>(mat));
        }
        return parts[it->second];
    };
    std::uint64_t total = 0;
    const auto count_one = [&](std::uint64_t triangles) {
        total += triangles;
        if (total > scene_keys::kMaxSceneTriangles)
            throw Error(
                fmt::format("{}: more than {} triangles", path, scene_keys::kMaxSceneTriangles));
    };
    for (const tinyobj::shape_t& shape : shapes) {
        const tinyobj::mesh_t& sm = shape.mesh;
        std::size_t offset = 0;
        for (std::size_t f = 0; f < sm.num_face_vertices.size(); ++f) {
            const std::size_t count = sm.num_face_vertices[f];
            if (offset + count > sm.indices.size()) break;
            if (count != 3) {  // triangulation leaves none of these; skip rather than guess
                offset += count;
                continue;
            }
            count_one(1);
            PartBuilder& part = part_for(f < sm.material_ids.size() ? sm.material_ids[f] : -1);
            Triangle tri{};
            for (std::size_t k = 0; k < 3; ++k)
                tri.v[k] = add_corner(part, sm.indices[offset + k], "face");
            part.mesh.triangles.push_back(tri);
            offset += count;
        }
        // tinyobjloader keeps no material for `l` and `p`: they are drawn with the default
        // material (an object's `material` in a scene file replaces it), each polyline as its
        // segments, each counted as the two triangles setup draws it with.
        const tinyobj::lines_t& lines = shape.lines;
        const tinyobj::points_t& points = shape.points;
        if (lines.indices.empty() && points.indices.empty()) continue;
        PartBuilder& part = part_for(-1);
        std::size_t at = 0;
        for (const int n : lines.num_line_vertices) {
            const auto count = static_cast<std::size_t>(n);
            if (n < 2 || at + count > lines.indices.size()) break;
            count_one(2 * (count - 1));
            std::uint32_t previous = add_corner(part, lines.indices[at], "line");
            for (std::size_t k = 1; k < count; ++k) {
                const std::uint32_t next = add_corner(part, lines.indices[at + k], "line");
                part.mesh.lines.push_back({{previous, next}});
                part.mesh.line_continues.push_back(k > 1 ? 1 : 0);  // a polyline: one strip
                previous = next;
            }
            at += count;
        }
        for (const tinyobj::index_t& idx : points.indices) {
            count_one(2);
            part.mesh.points.push_back(add_corner(part, idx, "point"));
        }
    }
    if (parts.empty())
        throw Error(fmt::format("{}: nothing to draw (no faces, lines or points)", path));
    for (PartBuilder& part : parts) {
        // Normals come from the file only if every corner has a usable one; a part of lines and
        // points alone without them has none (drawn unlit, in its colour).
        if (!part.all_normals && part.mesh.triangles.empty()) part.mesh.normals.clear();
        if (!part.all_normals && !part.mesh.triangles.empty()) compute_smooth_normals(part.mesh);
        if (!part.any_texcoords) part.mesh.texcoords.clear();
        model.parts.push_back(std::make_shared<const Mesh>(std::move(part.mesh)));
    }
    return model;
}

}  // namespace tessera

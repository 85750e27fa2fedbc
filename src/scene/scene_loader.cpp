// Scene input: a scene file (JSON, docs/scene-format.md) -> the retained scene of chapter 2 and
// section 1.5: viewport, camera (section 3.4's VRC form or look-at), lights and materials
// (equations 3.1 and 3.2), objects with their meshes and modeling transforms (section 3.1),
// options.
#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>

#include "core/limits.h"
#include "lighting/reflectance.h"
#include "scene/animation_read.h"
#include "scene/camera_read.h"
#include "scene/environment_read.h"
#include "scene/fog_read.h"
#include "scene/json_read.h"
#include "scene/layers_read.h"
#include "scene/light_read.h"
#include "scene/memory_budget.h"
#include "scene/options_read.h"
#include "scene/scene_keys.h"
#include "scene/scene_mesh.h"
#include "scene/stencil_read.h"
#include "scene/unit_vector.h"
#include "tessera/error.h"
#include "tessera/loaders.h"

namespace tessera {
namespace {

namespace fs = std::filesystem;
namespace keys = scene_keys;
using scene_json::Value;

template <std::size_t N>
bool contains(const std::array<std::string_view, N>& set, std::string_view s) {
    return std::find(set.begin(), set.end(), s) != set.end();
}

float non_negative_or(const Value& obj, std::string_view key, float fallback) {
    const auto v = obj.find(key);
    if (!v) return fallback;
    const float f = v->number();
    if (!(f >= 0.0f)) v->fail(fmt::format("must be 0 or more, got {}", f));
    return f;
}

using scene_json::enum_or;

class Loader {
  public:
    Loader(const std::string& file, const std::string& base_dir, memory::Budget& budget)
        : file_(file), base_dir_(base_dir), budget_(budget), meshes_(base_dir, budget) {}

    Scene load(const scene_json::Json& json, const LoadOptions& overrides) {
        const Value root(json, "", file_);
        root.expect_object(keys::kTop);
        read_viewport(root, overrides);
        budget_.charge(
            static_cast<std::uint64_t>(scene_.width) * scene_.height * memory::kFrameBytesPerPixel +
                memory::kFixedFrameBytes,
            [&] { return file_ + ": viewport"; });
        if (const auto v = root.find("options")) read_options(*v, scene_.options);
        scene_.camera =
            read_camera(root, static_cast<float>(scene_.width) / static_cast<float>(scene_.height));
        const Value objects = root["objects"];
        const std::size_t n = objects.array_size();
        plan_meshes(objects);
        if (overrides.on_viewport) overrides.on_viewport(scene_.width, scene_.height);
        read_textures(root);
        read_materials(root);
        read_lights(root);
        if (const auto v = root.find("fog")) scene_.fog = read_fog(*v);
        if (const auto v = root.find("passes"))
            for (std::size_t i = 0; i < v->array_size(); ++i)
                scene_.passes.push_back(read_pass(v->at(i)));
        if (const auto v = root.find("rects"))
            for (std::size_t i = 0; i < v->array_size(); ++i) read_rect(v->at(i));
        if (const auto v = root.find("layers")) scene_.layers = read_layers(*v);
        if (const auto v = root.find("layer_reuse")) scene_.layer_reuse = read_layer_reuse(*v);
        for (std::size_t i = 0; i < n; ++i) read_object(objects.at(i), i);
        drop_unused_default_layer(scene_.layers, scene_.objects);
        if (const auto v = root.find("layers")) check_layer_scene(*v, scene_);
        // Checked here so that a bad animation is refused with the scene; load_animation reads it.
        if (const auto v = root.find("animation")) {
            const Animation a = read_animation(*v);
            if (const std::string t = unmatched_track(scene_, a); !t.empty())
                (*v)["objects"][t].fail("the scene has no object of that name");
        }
        validate(scene_, file_);
        return std::move(scene_);
    }

  private:
    // Before anything is generated or loaded: the triangles every generator and inline mesh will
    // draw (each object counted) within the scene's limit, and their memory within the budget,
    // so that a scene asking for too much is refused before its first mesh is allocated.
    void plan_meshes(const Value& objects) {
        std::uint64_t triangles = 0, bytes = 0;
        std::optional<Value> over;  // the first object past the memory limit
        std::size_t over_index = 0;
        for (std::size_t i = 0; i < objects.array_size(); ++i) {
            const Value o = objects.at(i);
            const auto mesh = o.find("mesh");
            if (!mesh) continue;
            const MeshReader::Plan p = meshes_.plan(*mesh);
            triangles += p.triangles;
            bytes += p.mesh_bytes + p.triangles * memory::kFrameBytesPerTriangle;
            if (!over && bytes > budget_.remaining()) {
                over = mesh;
                over_index = i;
            }
            // Past the triangle limit: that is the reason, unless an earlier object was already
            // past the memory limit.
            if (triangles > keys::kMaxSceneTriangles && !(over && over_index < i))
                mesh->fail(
                    fmt::format("the scene would have {} triangles, more than the limit "
                                "of {}",
                                triangles, keys::kMaxSceneTriangles));
            if (triangles > keys::kMaxSceneTriangles) break;
        }
        if (over)
            over->fail(
                fmt::format("the scene's meshes would need about {} of memory in all, "
                            "more than the {} left under the limit of {} (--max-memory), "
                            "from this object on",
                            memory::format_bytes(bytes), memory::format_bytes(budget_.remaining()),
                            memory::format_bytes(budget_.limit())));
    }

    void read_viewport(const Value& root, const LoadOptions& overrides) {
        if (const auto v = root.find("viewport")) {
            v->expect_object(keys::kViewport);
            scene_.width = scene_json::integer_or(*v, "width", 1, kMaxViewport, scene_.width);
            scene_.height = scene_json::integer_or(*v, "height", 1, kMaxViewport, scene_.height);
            if (const auto b = v->find("background")) scene_.background = b->rgb();
        }
        const auto apply = [&](const std::optional<int>& o, int& field, const char* what) {
            if (!o) return;
            if (*o < 1 || *o > kMaxViewport)
                throw Error(fmt::format("{}: {} override must be 1..{}, got {}", file_, what,
                                        kMaxViewport, *o));
            field = *o;
        };
        apply(overrides.width, scene_.width, "width");
        apply(overrides.height, scene_.height, "height");
    }

    // "textures": each an image file or a procedural texture, with the sampler its materials use.
    void read_textures(const Value& root) {
        const auto list = root.find("textures");
        if (!list) return;
        const std::size_t n = list->array_size();
        for (std::size_t i = 0; i < n; ++i) {
            const Value v = list->at(i);
            v.expect_object(keys::kTexture);
            const Value name = v["name"];
            if (textures_.count(name.string()))
                name.fail(
                    fmt::format("texture {} is defined twice", scene_json::quote(name.string())));
            const bool has_file = v.has("file"), has_procedural = v.has("procedural");
            if (has_file == has_procedural)
                v.fail("needs exactly one of \"file\" and \"procedural\"");
            TextureEntry entry;
            if (has_file) {
                if (v.has("size")) v["size"].fail("applies to procedural textures only");
                const Value file = v["file"];
                const std::string path = (fs::path(base_dir_) / file.string()).string();
                auto& cached = texture_files_[path];
                if (cached.empty()) {
                    try {
                        cached = load_texture_faces(path, budget_.remaining());
                    } catch (const Error& e) {
                        throw Error(
                            fmt::format("{} (referenced by {}: {})", e.what(), file_, file.path()));
                    }
                    for (const auto& face : cached)
                        charge_texture(face->width(), face->height(), file);
                }
                entry.texture = cached[0];
                // A cube map (a KTX2 file of six faces) serves environments only.
                if (cached.size() == 6) std::copy(cached.begin(), cached.end(), entry.cube.begin());
                if (entry.cube[0] && v.has("format"))
                    v["format"].fail("applies to 2D textures only: the file is a cube map");
            } else {
                const Value pattern = v["procedural"];
                if (!contains(keys::kProceduralTextures, pattern.string()))
                    pattern.fail(fmt::format(
                        "unknown procedural texture {} (expected checker, stone or rings)",
                        scene_json::quote(pattern.string())));
                const int size =
                    scene_json::integer_or(v, "size", 1, keys::kMaxProceduralTextureSize, 256);
                // The peak while it is made must fit as well as what it keeps.
                memory::Budget trial = budget_;
                trial.charge(std::uint64_t(size) * size * memory::kTextureLoadBytesPerTexel,
                             [&] { return file_ + ": " + v.path(); });
                charge_texture(size, size, v);
                entry.texture = make_procedural_texture(pattern.string(), size);
            }
            if (const auto f = v.find("format")) {
                TextureFormat format = TextureFormat::RGBA8;
                enum_or(v, "format", parse_texture_format, format, "rgba8, bc1, bc3, bc7 or trec");
                // A .dds file is compressed already: its format is the file's, not a choice.
                if (entry.texture->format() != TextureFormat::RGBA8 &&
                    entry.texture->format() != format)
                    f->fail(fmt::format("the file holds {} blocks",
                                        to_string(entry.texture->format())));
                const int quality = read_trec_quality(v, format);
                try {
                    entry.texture = Texture::compress(entry.texture, format, quality);
                } catch (const Error& e) {
                    f->fail(e.what());
                }
            } else if (const auto q = v.find("trec_quality")) {
                q->fail("applies to \"format\": \"trec\" only");
            }
            read_sampler(v, entry.sampler);
            textures_[name.string()] = std::move(entry);
        }
    }

    // TREC's quality knob, libjpeg's 1..100; the key belongs to trec alone.
    static int read_trec_quality(const Value& v, TextureFormat format) {
        if (format != TextureFormat::TREC) {
            if (const auto q = v.find("trec_quality"))
                q->fail("applies to \"format\": \"trec\" only");
            return kDefaultTrecQuality;
        }
        return scene_json::integer_or(v, "trec_quality", kMinTrecQuality, kMaxTrecQuality,
                                      kDefaultTrecQuality);
    }

    void charge_texture(int width, int height, const Value& where) {
        budget_.charge(std::uint64_t(width) * height * memory::kTextureBytesPerTexel,
                       [&] { return file_ + ": " + where.path(); });
    }

    void read_sampler(const Value& v, Sampler& s) {
        enum_or(v, "filter", parse_texture_filter, s.filter,
                "nearest, bilinear, trilinear or anisotropic");
        enum_or(v, "wrap", parse_texture_wrap, s.wrap_s, "repeat, clamp or mirror");
        s.wrap_t = s.wrap_s;
        enum_or(v, "wrap_s", parse_texture_wrap, s.wrap_s, "repeat, clamp or mirror");
        enum_or(v, "wrap_t", parse_texture_wrap, s.wrap_t, "repeat, clamp or mirror");
        enum_or(v, "mode", parse_texture_mode, s.mode, "off, replace, blend or decal");
        enum_or(v, "lod", parse_lod_rule, s.lod, "pixel or primitive");
        s.lod_bias = scene_json::number_or(v, "lod_bias", s.lod_bias);
        s.min_lod = scene_json::number_or(v, "min_lod", s.min_lod);
        s.max_lod = scene_json::number_or(v, "max_lod", s.max_lod);
        if (!(s.min_lod <= s.max_lod))
            v.fail(fmt::format("min_lod ({}) must not exceed max_lod ({})", s.min_lod, s.max_lod));
        s.max_anisotropy = scene_json::integer_or(v, "max_anisotropy", 1, 16, s.max_anisotropy);
    }

    // A screen rectangle (docs/rects.md): pixels, a colour or a texture of "textures", a depth.
    void read_rect(const Value& v) {
        v.expect_object(keys::kRect);
        ScreenRect r;
        r.position = v["position"].vec2();
        r.size = v["size"].vec2();
        if (!(r.size.x > 0.0f && r.size.y > 0.0f)) v["size"].fail("must be > 0 both ways");
        if (const auto c = v.find("colour")) r.colour = c->rgb();
        if (const auto t = v.find("texture")) {
            const TextureEntry& e = texture_2d(*t);
            r.texture = e.texture;
            r.sampler = e.sampler;
        }
        if (const auto d = v.find("depth")) {
            r.depth = d->number();
            if (!(*r.depth >= 0.0f && *r.depth <= 1.0f))
                d->fail(fmt::format("must lie in [0, 1], got {}", *r.depth));
        }
        scene_.rects.push_back(r);
    }

    void read_material_fields(const Value& v, Material& m) {
        if (const auto t = v.find("texture")) {
            const TextureEntry& e = texture_2d(*t);
            m.texture = e.texture;
            m.sampler = e.sampler;
        }
        m.ka = non_negative_or(v, "ka", m.ka);
        m.kd = non_negative_or(v, "kd", m.kd);
        m.ks = non_negative_or(v, "ks", m.ks);
        m.n = non_negative_or(v, "n", m.n);
        if (const auto c = v.find("od")) m.od = c->rgb();
        if (const auto c = v.find("os")) m.os = c->rgb();
        if (const auto a = v.find("alpha")) {
            m.alpha = a->number();
            if (!(m.alpha >= 0.0f && m.alpha <= 1.0f))
                a->fail(fmt::format("must lie in [0, 1], got {}", m.alpha));
        }
        if (v.has("shading")) {
            Shading shading{};
            enum_or(v, "shading", parse_shading, shading, "flat, gouraud, phong or fast_phong");
            m.shading = shading;
        }
        enum_or(v, "lighting_model", parse_lighting_model, m.model,
                "phong, blinn, cook_torrance or strauss");
        // In [lo, hi], or (lo, hi] when `open`.
        const auto in_range = [&](std::string_view key, float& f, float lo, float hi, bool open) {
            if (const auto x = v.find(key)) {
                f = x->number();
                if (!((open ? f > lo : f >= lo) && f <= hi))
                    x->fail(
                        fmt::format("must lie in {}{}, {}], got {}", open ? '(' : '[', lo, hi, f));
            }
        };
        in_range("roughness", m.roughness, 0.0f, 1.0f, true);
        in_range("line_width", m.line_width, 0.0f, 255.0f, true);
        in_range("point_size", m.point_size, 0.0f, 255.0f, true);
        m.point_smooth = scene_json::boolean_or(v, "point_smooth", m.point_smooth);
        if (v.find("f0") && v.find("ior")) v["f0"].fail("give f0 or ior, not both");
        if (const auto f = v.find("f0")) {
            const float f0 = f->number();
            if (!(f0 >= 0.0f && f0 < 1.0f)) f->fail(fmt::format("must lie in [0, 1), got {}", f0));
            m.ior = ior_from_f0(f0);
        }
        if (const auto n = v.find("ior")) {
            m.ior = n->number();
            if (!(m.ior >= 1.0f)) n->fail(fmt::format("must be 1 or more, got {}", m.ior));
        }
        in_range("smoothness", m.smoothness, 0.0f, 1.0f, false);
        in_range("metalness", m.metalness, 0.0f, 1.0f, false);
        in_range("transparency", m.transparency, 0.0f, 1.0f, false);
        if (const auto s = v.find("stencil")) m.stencil = read_stencil(*s);
        if (const auto s = v.find("line_stipple")) m.line_stipple = read_line_stipple(*s);
        if (const auto e = v.find("environment"))
            m.environment = read_environment(*e, [&](const Value& name) {
                const auto it = textures_.find(name.string());
                if (it == textures_.end())
                    name.fail(fmt::format("unknown texture {}", scene_json::quote(name.string())));
                return EnvironmentTexture{it->second.texture, it->second.sampler, it->second.cube};
            });
    }

    void read_materials(const Value& root) {
        scene_.materials = {Material{}};
        scene_.materials[0].name = "default";
        const auto list = root.find("materials");
        if (!list) return;
        const std::size_t n = list->array_size();
        for (std::size_t i = 0; i < n; ++i) {
            const Value v = list->at(i);
            v.expect_object(keys::kMaterial);
            Material m;
            const Value name = v["name"];
            m.name = name.string();
            if (m.name.empty()) name.fail("must not be empty");
            if (m.name == "default")
                name.fail("'default' is the name of the built-in material; choose another");
            if (materials_.count(m.name))
                name.fail(fmt::format("material {} is defined twice", scene_json::quote(m.name)));
            read_material_fields(v, m);
            materials_[m.name] = static_cast<std::uint32_t>(scene_.materials.size());
            scene_.materials.push_back(std::move(m));
        }
    }

    void read_lights(const Value& root) {
        const auto list = root.find("lights");
        if (!list) {
            Light ambient;
            ambient.type = LightType::Ambient;
            ambient.colour = glm::vec3(0.2f);
            Light sun;
            sun.type = LightType::Directional;
            sun.colour = sun.specular = glm::vec3(0.8f);
            sun.direction = glm::normalize(glm::vec3(-1.0f));
            scene_.lights = {ambient, sun};
            return;
        }
        const std::size_t n = list->array_size();
        for (std::size_t i = 0; i < n; ++i) {
            const Value v = list->at(i);
            if (!v.is_object())
                v.fail(fmt::format("expected an object, got {}", scene_json::type_name(v.json())));
            scene_.lights.push_back(read_light(v));
        }
    }

    void read_object(const Value& v, std::size_t index) {
        v.expect_object(keys::kObject);
        const std::string name =
            v.has("name") ? v["name"].string() : fmt::format("object{}", index);
        const MeshParts mesh = meshes_.read(v["mesh"]);

        std::optional<std::uint32_t> material;
        if (const auto m = v.find("material")) {
            if (m->is_string()) {
                const std::string& wanted = m->string();
                const auto it = materials_.find(wanted);
                if (wanted != "default" && it == materials_.end())
                    m->fail(fmt::format("unknown material {}", scene_json::quote(wanted)));
                material = wanted == "default" ? 0u : it->second;
            } else {
                if (!m->is_object())
                    m->fail(fmt::format("expected a material name or an object, got {}",
                                        scene_json::type_name(m->json())));
                m->expect_object(keys::kInlineMaterial);
                Material inline_material;
                inline_material.name = name;
                read_material_fields(*m, inline_material);
                material = static_cast<std::uint32_t>(scene_.materials.size());
                scene_.materials.push_back(std::move(inline_material));
            }
        }
        const glm::mat4 transform =
            v.has("transforms") ? read_transforms(v["transforms"]) : glm::mat4(1.0f);
        std::string pattern;
        if (const auto p = v.find("pattern")) {
            pattern = p->string();
            if (!contains(keys::kPatterns, pattern))
                p->fail(fmt::format("unknown pattern {} (expected rings, stone or checker)",
                                    scene_json::quote(pattern)));
            for (const auto& part : mesh.parts)
                if (part->texcoords.empty())
                    p->fail("the mesh has no texture coordinates to place the pattern by");
        }
        std::optional<glm::vec4> colour;
        if (const auto c = v.find("colour")) {
            if (!pattern.empty()) c->fail("cannot be combined with \"pattern\"");
            colour = c->rgba();
        }

        std::uint32_t layer = 0;
        if (const auto l = v.find("layer")) {
            if (scene_.layers.empty()) l->fail("the scene has no \"layers\" list");
            layer = layer_index(scene_.layers, &*l);
        } else if (!scene_.layers.empty()) {
            layer = layer_index(scene_.layers, nullptr);
        }
        for (std::size_t k = 0; k < mesh.parts.size(); ++k) {
            Object o;
            o.name = mesh.parts.size() == 1 ? name : fmt::format("{}/part{}", name, k);
            o.mesh = mesh.parts[k];
            if (!pattern.empty() || colour)
                o.mesh = meshes_.recoloured(v, mesh, k, pattern, colour);
            // A glTF model's node hierarchy places each part within the model first.
            o.transform = mesh.model && !mesh.model->part_transform.empty()
                              ? transform * mesh.model->part_transform[k]
                              : transform;
            o.material = material ? *material : model_material(mesh, k);
            o.layer = layer;
            scene_.objects.push_back(std::move(o));
        }
    }

    // The scene material of part k of a mesh: an OBJ model's own, appended to the scene's
    // materials when an object first uses them, or the default.
    std::uint32_t model_material(const MeshParts& mesh, std::size_t k) {
        if (mesh.model == nullptr) return 0;
        auto [it, fresh] = model_materials_.try_emplace(
            mesh.model_key, static_cast<std::uint32_t>(scene_.materials.size()));
        if (fresh)
            scene_.materials.insert(scene_.materials.end(), mesh.model->materials.begin(),
                                    mesh.model->materials.end());
        return it->second + mesh.model->part_material[k];
    }

    struct TextureEntry {
        std::shared_ptr<const Texture> texture;  // a cube map's: its first face
        Sampler sampler;
        std::array<std::shared_ptr<const Texture>, 6> cube;  // a cube map's faces, else none
    };

    // The entry named at `name` as a 2D texture (of a material or rect).
    const TextureEntry& texture_2d(const Value& name) const {
        const auto it = textures_.find(name.string());
        if (it == textures_.end())
            name.fail(fmt::format("unknown texture {}", scene_json::quote(name.string())));
        if (it->second.cube[0])
            name.fail(fmt::format("texture {} is a cube map (an environment's cube only)",
                                  scene_json::quote(name.string())));
        return it->second;
    }

    const std::string& file_;
    const std::string base_dir_;
    memory::Budget& budget_;
    Scene scene_;
    std::map<std::string, TextureEntry> textures_;  // by name
    // By path, loaded once: one texture, or a cube map's six faces.
    std::map<std::string, std::vector<std::shared_ptr<const Texture>>> texture_files_;
    std::map<std::string, std::uint32_t> materials_;        // the file's named materials
    std::map<std::string, std::uint32_t> model_materials_;  // first of each model's, once added
    MeshReader meshes_;
};

}  // namespace

void read_options(const Value& v, Options& o) {
    v.expect_object(keys::kOptions);
    o.chunk_size = scene_json::power_of_two_or(v, "chunk_size", 8, kMaxChunkSize, o.chunk_size);
    enum_or(v, "clip", parse_clip_mode, o.clip, "clip or scissor");
    enum_or(v, "shading", parse_shading, o.shading, "flat, gouraud, phong or fast_phong");
    enum_or(v, "depth_func", parse_depth_func, o.depth_func,
            "never, less, equal, lequal, greater, notequal, gequal or always");
    enum_or(v, "cull", parse_cull_mode, o.cull, "none, back or front");
    enum_or(v, "profile", parse_profile, o.profile, "thesis or gl");
    enum_or(v, "interpolation", parse_interpolation, o.interpolation, "perspective or affine");
    enum_or(v, "antialias", parse_antialias, o.antialias, "none, abuffer8 or abuffer16");
    enum_or(v, "arithmetic", parse_arithmetic, o.arithmetic, "float or fixed");
    enum_or(v, "organisation", parse_organisation, o.organisation,
            "tessera, heresy, talisman or tayra");
    o.threads = scene_json::integer_or(v, "threads", 0, 1024, o.threads);
    o.counters = scene_json::boolean_or(v, "counters", o.counters);
    o.cache_size = scene_json::power_of_two_or(v, "cache_size", 64, 1 << 26, o.cache_size);
    o.cache_line = scene_json::power_of_two_or(v, "cache_line", 4, 4096, o.cache_line);
    o.cache_ways = scene_json::power_of_two_or(v, "cache_ways", 1, 64, o.cache_ways);
}

Scene parse_scene(const std::string& json_text, const std::string& name,
                  const std::string& base_dir, const LoadOptions& overrides) {
    memory::Budget budget(overrides.max_memory != 0 ? overrides.max_memory : default_max_memory());
    budget.charge(json_text.size() * memory::kJsonBytesPerFileByte, [&] { return name; });
    const scene_json::Json json = scene_json::parse(json_text, name);
    return Loader(name, base_dir, budget).load(json, overrides);
}

Scene load_scene(const std::string& path, const LoadOptions& overrides) {
    const std::string text = scene_json::read_file(path, keys::kMaxSceneFileBytes);
    return parse_scene(text, path, fs::path(path).parent_path().string(), overrides);
}

}  // namespace tessera

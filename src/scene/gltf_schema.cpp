// Scene input: glTF JSON -> checked types. The shapes below are the glTF 2.0 schema's (and its
// KHR_lights_punctual and KHR_texture_transform extensions') for every key tessera or tinygltf
// reads; keys they do not list are left alone, as the schema allows extensions and extras.
#include "scene/gltf_schema.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <initializer_list>
#include <string_view>

#include "tessera/error.h"

namespace tessera::gltf {
namespace {

using nlohmann::json;

enum class Kind { String, Number, Uint, Bool, Object, ArrayOf, Numbers, UintMap, Any };

struct Shape;
// A key of an object: its kind, the shape of an object (or of an array's elements), whether it
// must be there, and for Numbers the array's length.
struct Field {
    std::string_view name;
    Kind kind;
    const Shape* shape = nullptr;
    bool required = false;
    int length = 0;
    Kind element = Kind::Any;  // ArrayOf: the elements' kind
};
struct Shape {
    std::initializer_list<Field> fields;
};

// Each shape is a function-local static, so the nested shapes are built in order.
const Shape& texture_transform() {
    static const Shape s{{{"offset", Kind::Numbers, nullptr, false, 2},
                          {"rotation", Kind::Number},
                          {"scale", Kind::Numbers, nullptr, false, 2},
                          {"texCoord", Kind::Uint}}};
    return s;
}
const Shape& texture_extensions() {
    static const Shape s{{{"KHR_texture_transform", Kind::Object, &texture_transform()}}};
    return s;
}
const Shape& texture_info() {
    static const Shape s{{{"index", Kind::Uint, nullptr, true},
                          {"texCoord", Kind::Uint},
                          {"scale", Kind::Number},
                          {"strength", Kind::Number},
                          {"extensions", Kind::Object, &texture_extensions()}}};
    return s;
}
const Shape& pbr() {
    static const Shape s{{{"baseColorFactor", Kind::Numbers, nullptr, false, 4},
                          {"baseColorTexture", Kind::Object, &texture_info()},
                          {"metallicFactor", Kind::Number},
                          {"roughnessFactor", Kind::Number},
                          {"metallicRoughnessTexture", Kind::Object, &texture_info()}}};
    return s;
}
const Shape& material() {
    static const Shape s{{{"name", Kind::String},
                          {"pbrMetallicRoughness", Kind::Object, &pbr()},
                          {"normalTexture", Kind::Object, &texture_info()},
                          {"occlusionTexture", Kind::Object, &texture_info()},
                          {"emissiveTexture", Kind::Object, &texture_info()},
                          {"emissiveFactor", Kind::Numbers, nullptr, false, 3},
                          {"alphaMode", Kind::String},
                          {"alphaCutoff", Kind::Number},
                          {"doubleSided", Kind::Bool}}};
    return s;
}
const Shape& primitive() {
    static const Shape s{{{"attributes", Kind::UintMap, nullptr, true},
                          {"indices", Kind::Uint},
                          {"material", Kind::Uint},
                          {"mode", Kind::Uint},
                          {"targets", Kind::ArrayOf, nullptr, false, 0, Kind::UintMap}}};
    return s;
}
const Shape& mesh() {
    static const Shape s{{{"name", Kind::String},
                          {"primitives", Kind::ArrayOf, &primitive(), true, 0, Kind::Object},
                          {"weights", Kind::ArrayOf, nullptr, false, 0, Kind::Number}}};
    return s;
}
const Shape& node_light() {
    static const Shape s{{{"light", Kind::Uint, nullptr, true}}};
    return s;
}
const Shape& node_extensions() {
    static const Shape s{{{"KHR_lights_punctual", Kind::Object, &node_light()}}};
    return s;
}
const Shape& node() {
    static const Shape s{{{"name", Kind::String},
                          {"camera", Kind::Uint},
                          {"children", Kind::ArrayOf, nullptr, false, 0, Kind::Uint},
                          {"skin", Kind::Uint},
                          {"matrix", Kind::Numbers, nullptr, false, 16},
                          {"mesh", Kind::Uint},
                          {"rotation", Kind::Numbers, nullptr, false, 4},
                          {"scale", Kind::Numbers, nullptr, false, 3},
                          {"translation", Kind::Numbers, nullptr, false, 3},
                          {"weights", Kind::ArrayOf, nullptr, false, 0, Kind::Number},
                          {"extensions", Kind::Object, &node_extensions()}}};
    return s;
}
const Shape& scene() {
    static const Shape s{
        {{"name", Kind::String}, {"nodes", Kind::ArrayOf, nullptr, false, 0, Kind::Uint}}};
    return s;
}
const Shape& sparse_indices() {
    static const Shape s{{{"bufferView", Kind::Uint, nullptr, true},
                          {"byteOffset", Kind::Uint},
                          {"componentType", Kind::Uint, nullptr, true}}};
    return s;
}
const Shape& sparse_values() {
    static const Shape s{{{"bufferView", Kind::Uint, nullptr, true}, {"byteOffset", Kind::Uint}}};
    return s;
}
const Shape& sparse() {
    static const Shape s{{{"count", Kind::Uint, nullptr, true},
                          {"indices", Kind::Object, &sparse_indices(), true},
                          {"values", Kind::Object, &sparse_values(), true}}};
    return s;
}
const Shape& accessor() {
    static const Shape s{{{"name", Kind::String},
                          {"bufferView", Kind::Uint},
                          {"byteOffset", Kind::Uint},
                          {"componentType", Kind::Uint, nullptr, true},
                          {"normalized", Kind::Bool},
                          {"count", Kind::Uint, nullptr, true},
                          {"type", Kind::String, nullptr, true},
                          {"max", Kind::ArrayOf, nullptr, false, 0, Kind::Number},
                          {"min", Kind::ArrayOf, nullptr, false, 0, Kind::Number},
                          {"sparse", Kind::Object, &sparse()}}};
    return s;
}
const Shape& buffer_view() {
    static const Shape s{{{"name", Kind::String},
                          {"buffer", Kind::Uint, nullptr, true},
                          {"byteOffset", Kind::Uint},
                          {"byteLength", Kind::Uint, nullptr, true},
                          {"byteStride", Kind::Uint},
                          {"target", Kind::Uint}}};
    return s;
}
const Shape& buffer() {
    static const Shape s{
        {{"name", Kind::String}, {"uri", Kind::String}, {"byteLength", Kind::Uint, nullptr, true}}};
    return s;
}
const Shape& texture() {
    static const Shape s{{{"name", Kind::String}, {"sampler", Kind::Uint}, {"source", Kind::Uint}}};
    return s;
}
const Shape& image() {
    static const Shape s{{{"name", Kind::String},
                          {"uri", Kind::String},
                          {"mimeType", Kind::String},
                          {"bufferView", Kind::Uint}}};
    return s;
}
const Shape& sampler() {
    static const Shape s{{{"name", Kind::String},
                          {"magFilter", Kind::Uint},
                          {"minFilter", Kind::Uint},
                          {"wrapS", Kind::Uint},
                          {"wrapT", Kind::Uint}}};
    return s;
}
const Shape& perspective() {
    static const Shape s{{{"aspectRatio", Kind::Number},
                          {"yfov", Kind::Number, nullptr, true},
                          {"zfar", Kind::Number},
                          {"znear", Kind::Number, nullptr, true}}};
    return s;
}
const Shape& orthographic() {
    static const Shape s{{{"xmag", Kind::Number, nullptr, true},
                          {"ymag", Kind::Number, nullptr, true},
                          {"zfar", Kind::Number, nullptr, true},
                          {"znear", Kind::Number, nullptr, true}}};
    return s;
}
const Shape& camera() {
    static const Shape s{{{"name", Kind::String},
                          {"type", Kind::String, nullptr, true},
                          {"perspective", Kind::Object, &perspective()},
                          {"orthographic", Kind::Object, &orthographic()}}};
    return s;
}
const Shape& spot() {
    static const Shape s{{{"innerConeAngle", Kind::Number}, {"outerConeAngle", Kind::Number}}};
    return s;
}
const Shape& light() {
    static const Shape s{{{"name", Kind::String},
                          {"type", Kind::String, nullptr, true},
                          {"color", Kind::Numbers, nullptr, false, 3},
                          {"intensity", Kind::Number},
                          {"range", Kind::Number},
                          {"spot", Kind::Object, &spot()}}};
    return s;
}
const Shape& lights() {
    static const Shape s{{{"lights", Kind::ArrayOf, &light(), false, 0, Kind::Object}}};
    return s;
}
const Shape& top_extensions() {
    static const Shape s{{{"KHR_lights_punctual", Kind::Object, &lights()}}};
    return s;
}
const Shape& asset() {
    static const Shape s{{{"version", Kind::String, nullptr, true},
                          {"minVersion", Kind::String},
                          {"generator", Kind::String},
                          {"copyright", Kind::String}}};
    return s;
}
const Shape& top() {
    static const Shape s{{{"asset", Kind::Object, &asset(), true},
                          {"scene", Kind::Uint},
                          {"scenes", Kind::ArrayOf, &scene(), false, 0, Kind::Object},
                          {"nodes", Kind::ArrayOf, &node(), false, 0, Kind::Object},
                          {"meshes", Kind::ArrayOf, &mesh(), false, 0, Kind::Object},
                          {"accessors", Kind::ArrayOf, &accessor(), false, 0, Kind::Object},
                          {"bufferViews", Kind::ArrayOf, &buffer_view(), false, 0, Kind::Object},
                          {"buffers", Kind::ArrayOf, &buffer(), false, 0, Kind::Object},
                          {"materials", Kind::ArrayOf, &material(), false, 0, Kind::Object},
                          {"textures", Kind::ArrayOf, &texture(), false, 0, Kind::Object},
                          {"images", Kind::ArrayOf, &image(), false, 0, Kind::Object},
                          {"samplers", Kind::ArrayOf, &sampler(), false, 0, Kind::Object},
                          {"cameras", Kind::ArrayOf, &camera(), false, 0, Kind::Object},
                          {"skins", Kind::ArrayOf, nullptr, false, 0, Kind::Object},
                          {"animations", Kind::ArrayOf, nullptr, false, 0, Kind::Object},
                          {"extensionsUsed", Kind::ArrayOf, nullptr, false, 0, Kind::String},
                          {"extensionsRequired", Kind::ArrayOf, nullptr, false, 0, Kind::String},
                          {"extensions", Kind::Object, &top_extensions()}}};
    return s;
}

const char* type_of(const json& v) {
    switch (v.type()) {
        case json::value_t::null: return "null";
        case json::value_t::boolean: return "a boolean";
        case json::value_t::string: return "a string";
        case json::value_t::array: return "an array";
        case json::value_t::object: return "an object";
        case json::value_t::number_float: return "a number";
        case json::value_t::number_integer:
        case json::value_t::number_unsigned: return "an integer";
        default: return "something else";
    }
}

class Checker {
  public:
    explicit Checker(const std::string& file) : file_(file) {}

    void object(const json& v, const Shape& shape, const std::string& at) {
        if (!v.is_object()) fail(at, "an object", v);
        for (const Field& f : shape.fields) {
            const auto it = v.find(f.name);
            const std::string key =
                at.empty() ? std::string(f.name) : at + "." + std::string(f.name);
            if (it == v.end()) {
                if (f.required) throw Error(fmt::format("{}: {}: missing (required)", file_, key));
                continue;
            }
            value(*it, f.kind, f.shape, f.length, f.element, key);
        }
        // Every object may carry extensions: an object whose values are objects.
        if (const auto e = v.find("extensions"); e != v.end()) {
            const std::string key = at.empty() ? "extensions" : at + ".extensions";
            if (!e->is_object()) fail(key, "an object", *e);
            for (auto it = e->begin(); it != e->end(); ++it)
                if (!it.value().is_object()) fail(key + "." + it.key(), "an object", it.value());
        }
    }

  private:
    [[noreturn]] void fail(const std::string& at, const char* expected, const json& got) const {
        throw Error(fmt::format("{}: {}: expected {}, got {}", file_, at.empty() ? "top level" : at,
                                expected, type_of(got)));
    }

    void value(const json& v, Kind kind, const Shape* shape, int length, Kind element,
               const std::string& at) {
        switch (kind) {
            case Kind::String:
                if (!v.is_string()) fail(at, "a string", v);
                break;
            case Kind::Number:
                if (!v.is_number()) fail(at, "a number", v);
                break;
            case Kind::Uint:
                if (!v.is_number_integer() || (v.is_number_integer() && !v.is_number_unsigned() &&
                                               v.get<std::int64_t>() < 0)) {
                    if (v.is_number_integer())
                        throw Error(fmt::format("{}: {}: expected an integer >= 0, got {}", file_,
                                                at, v.get<std::int64_t>()));
                    fail(at, "an integer >= 0", v);
                }
                if (v.get<std::uint64_t>() > 0x7fffffffu)
                    throw Error(fmt::format("{}: {}: {} is out of range", file_, at,
                                            v.get<std::uint64_t>()));
                break;
            case Kind::Bool:
                if (!v.is_boolean()) fail(at, "a boolean", v);
                break;
            case Kind::Object:
                if (shape)
                    object(v, *shape, at);
                else if (!v.is_object())
                    fail(at, "an object", v);
                break;
            case Kind::Numbers:
                if (!v.is_array()) fail(at, "an array of numbers", v);
                if (static_cast<int>(v.size()) != length)
                    throw Error(fmt::format("{}: {}: expected {} numbers, got {}", file_, at,
                                            length, v.size()));
                for (std::size_t i = 0; i < v.size(); ++i)
                    if (!v[i].is_number()) fail(fmt::format("{}[{}]", at, i), "a number", v[i]);
                break;
            case Kind::ArrayOf:
                if (!v.is_array()) fail(at, "an array", v);
                for (std::size_t i = 0; i < v.size(); ++i)
                    value(v[i], element, shape, 0, Kind::Any, fmt::format("{}[{}]", at, i));
                break;
            case Kind::UintMap:
                if (!v.is_object()) fail(at, "an object", v);
                for (auto it = v.begin(); it != v.end(); ++it)
                    value(it.value(), Kind::Uint, nullptr, 0, Kind::Any, at + "." + it.key());
                break;
            case Kind::Any: break;
        }
    }

    const std::string& file_;
};

// Extensions tessera reads. A file that requires any other cannot be drawn as its author meant.
constexpr std::array<std::string_view, 3> kSupportedExtensions{
    "KHR_materials_unlit", "KHR_texture_transform", "KHR_lights_punctual"};

}  // namespace

void check_schema(const json& root, const std::string& path) {
    Checker c(path);
    c.object(root, top(), "");
    if (const auto r = root.find("extensionsRequired"); r != root.end())
        for (std::size_t i = 0; i < r->size(); ++i) {
            const std::string& e = (*r)[i].get_ref<const std::string&>();
            if (std::find(kSupportedExtensions.begin(), kSupportedExtensions.end(), e) ==
                kSupportedExtensions.end())
                throw Error(fmt::format(
                    "{}: extensionsRequired[{}]: the file requires {}, which tessera does not "
                    "support",
                    path, i, json(e).dump(-1, ' ', true, json::error_handler_t::replace)));
        }
}

}  // namespace tessera::gltf

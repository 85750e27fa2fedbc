// docs/scene.schema.json agrees with the loader: the same keys for every kind of object, the same
// names for the options, no object in the schema that accepts keys the loader would reject.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "scene/scene_keys.h"
#include "tessera/options.h"
#include "test_util.h"

namespace tessera {
namespace {

using nlohmann::json;
namespace keys = scene_keys;

json load_schema() {
    std::ifstream in(source_path("docs/scene.schema.json"));
    return json::parse(in);
}

template <std::size_t N>
std::set<std::string> set_of(const std::array<std::string_view, N>& a) {
    return {a.begin(), a.end()};
}

std::set<std::string> property_keys(const json& schema, const std::string& pointer) {
    std::set<std::string> out;
    for (const auto& item : schema.at(json::json_pointer(pointer)).at("properties").items())
        out.insert(item.key());
    return out;
}

TEST(SceneSchemaTest, KeysMatchTheLoader) {
    const json s = load_schema();
    EXPECT_EQ(s.at("$schema"), "https://json-schema.org/draft/2020-12/schema");
    const std::pair<std::string, std::set<std::string>> expected[] = {
        {"", set_of(keys::kTop)},
        {"/$defs/viewport", set_of(keys::kViewport)},
        {"/$defs/look_at_camera", set_of(keys::kLookAtCamera)},
        {"/$defs/look_at", set_of(keys::kLookAt)},
        {"/$defs/vrc_camera", set_of(keys::kVrcCamera)},
        {"/$defs/ambient_light", set_of(keys::kAmbientLight)},
        {"/$defs/point_light", set_of(keys::kPointLight)},
        {"/$defs/directional_light", set_of(keys::kDirectionalLight)},
        {"/$defs/spot_light", set_of(keys::kSpotLight)},
        {"/$defs/shadow", set_of(keys::kShadow)},
        {"/$defs/material", set_of(keys::kMaterial)},
        {"/$defs/inline_material", set_of(keys::kInlineMaterial)},
        {"/$defs/object", set_of(keys::kObject)},
        {"/$defs/file_mesh", set_of(keys::kFileMesh)},
        {"/$defs/inline_mesh", set_of(keys::kInlineMesh)},
        {"/$defs/plane_mesh", set_of(keys::kPlaneMesh)},
        {"/$defs/cube_mesh", set_of(keys::kCubeMesh)},
        {"/$defs/sphere_mesh", set_of(keys::kSphereMesh)},
        {"/$defs/cone_mesh", set_of(keys::kConeMesh)},
        {"/$defs/cylinder_mesh", set_of(keys::kCylinderMesh)},
        {"/$defs/torus_mesh", set_of(keys::kTorusMesh)},
        {"/$defs/options", set_of(keys::kOptions)},
        {"/$defs/animation", set_of(keys::kAnimation)},
        {"/$defs/frames", set_of(keys::kFrames)},
        {"/$defs/orbit", set_of(keys::kOrbit)},
        {"/$defs/camera_key", set_of(keys::kCameraKey)},
        {"/$defs/transform_key", set_of(keys::kTransformKey)},
        {"/$defs/key_rotation", set_of(keys::kKeyRotation)},
        {"/$defs/fog", set_of(keys::kFog)},
        {"/$defs/stencil", set_of(keys::kStencil)},
        {"/$defs/pass", set_of(keys::kPass)},
        {"/$defs/rect", set_of(keys::kRect)},
        {"/$defs/line_stipple", set_of(keys::kLineStipple)},
        {"/$defs/layer", set_of(keys::kLayer)},
        {"/$defs/layer_reuse", set_of(keys::kLayerReuse)},
        {"/$defs/environment", set_of(keys::kEnvironment)},
    };
    for (const auto& [pointer, key_set] : expected) {
        SCOPED_TRACE(pointer);
        EXPECT_EQ(property_keys(s, pointer), key_set);
    }
    // Transforms: one single-key schema per transform kind.
    std::set<std::string> transforms;
    for (const json& ref : s.at("/$defs/transform/oneOf"_json_pointer)) {
        const std::string name =
            ref.at("$ref").get<std::string>().substr(std::string("#/$defs/").size());
        const auto props = property_keys(s, "/$defs/" + name);
        EXPECT_EQ(props.size(), 1u) << name;
        transforms.insert(props.begin(), props.end());
    }
    EXPECT_EQ(transforms, set_of(keys::kTransform));
}

TEST(SceneSchemaTest, EnumsMatchTheLoader) {
    const json s = load_schema();
    const json& o = s.at("/$defs/options/properties"_json_pointer);
    for (const json& v : o.at("clip").at("enum"))
        EXPECT_TRUE(parse_clip_mode(v.get<std::string>()));
    for (const json& v : o.at("shading").at("enum"))
        EXPECT_TRUE(parse_shading(v.get<std::string>()));
    for (const json& v : o.at("depth_func").at("enum"))
        EXPECT_TRUE(parse_depth_func(v.get<std::string>()));
    for (const json& v : o.at("cull").at("enum"))
        EXPECT_TRUE(parse_cull_mode(v.get<std::string>()));
    EXPECT_EQ(o.at("clip").at("enum").size(), 2u);
    EXPECT_EQ(o.at("shading").at("enum").size(), 4u);
    for (const char* material :
         {"/$defs/material/properties", "/$defs/inline_material/properties"}) {
        const json& m = s.at(json::json_pointer(material));
        for (const json& v : m.at("shading").at("enum"))
            EXPECT_TRUE(parse_shading(v.get<std::string>()));
        for (const json& v : m.at("lighting_model").at("enum"))
            EXPECT_TRUE(parse_lighting_model(v.get<std::string>()));
        EXPECT_EQ(m.at("shading").at("enum").size(), 4u);
        EXPECT_EQ(m.at("lighting_model").at("enum").size(), 4u);
    }
    EXPECT_EQ(o.at("depth_func").at("enum").size(), 8u);
    EXPECT_EQ(o.at("cull").at("enum").size(), 3u);
    for (const json& v : o.at("profile").at("enum"))
        EXPECT_TRUE(parse_profile(v.get<std::string>()));
    EXPECT_EQ(o.at("profile").at("enum").size(), 2u);
    EXPECT_EQ(o.at("chunk_size").at("enum"), json::parse("[8, 16, 32, 64, 128]"));

    std::set<std::string> patterns;
    for (const json& v : s.at("/$defs/object/properties/pattern/enum"_json_pointer))
        patterns.insert(v.get<std::string>());
    EXPECT_EQ(patterns, set_of(keys::kPatterns));

    std::set<std::string> generators;
    for (const char* g : {"plane", "cube", "sphere", "cone", "cylinder", "torus"})
        generators.insert(s.at(
            json::json_pointer(std::string("/$defs/") + g + "_mesh/properties/generator/const")));
    EXPECT_EQ(generators, set_of(keys::kGenerators));
}

// Every object schema closes itself: additionalProperties false wherever properties are listed.
void expect_closed(const json& node, const std::string& where) {
    if (node.is_object()) {
        if (node.contains("properties") && node.at("properties").is_object()) {
            EXPECT_EQ(node.value("additionalProperties", json(true)), json(false)) << where;
            EXPECT_EQ(node.value("type", json("")), json("object")) << where;
        }
        for (const auto& item : node.items()) {
            // Inside "properties" the keys are names, not schema keywords.
            expect_closed(item.value(), where + "/" + item.key());
        }
    } else if (node.is_array()) {
        for (std::size_t i = 0; i < node.size(); ++i)
            expect_closed(node[i], where + "/" + std::to_string(i));
    }
}

TEST(SceneSchemaTest, EveryObjectSchemaIsClosed) { expect_closed(load_schema(), ""); }

}  // namespace
}  // namespace tessera

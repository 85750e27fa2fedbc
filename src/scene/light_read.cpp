// Scene input, lights: a JSON light object -> Light (docs/scene-format.md, lights).
#include "scene/light_read.h"

#include <fmt/format.h>

#include "scene/scene_keys.h"
#include "scene/shadow_read.h"
#include "scene/unit_vector.h"

namespace tessera {
namespace {

namespace keys = scene_keys;
using scene_json::Value;

// In double: |[1e20, 0, 0]|^2 overflows float.
double length(glm::vec3 v) { return glm::length(glm::dvec3(v)); }

}  // namespace

Light read_light(const Value& v) {
    const Value type = v["type"];
    Light l;
    // A directional light's travel, a spot light's axis: not zero, stored normalised.
    const auto read_direction = [&] {
        const Value d = v["direction"];
        l.direction = d.vec3();
        if (!(length(l.direction) > 0.0)) d.fail("must not be the zero vector");
        l.direction = normalized(l.direction);
    };
    if (type.string() == "ambient") {
        v.expect_object(keys::kAmbientLight);
        l.type = LightType::Ambient;
    } else if (type.string() == "point" || type.string() == "spot") {
        const bool spot = type.string() == "spot";
        if (spot) {
            v.expect_object(keys::kSpotLight);
            l.type = LightType::Spot;
            read_direction();
            // GL's ranges: a cutoff of 0..90 degrees, an exponent of 0..128.
            l.spot_cutoff = scene_json::number_or(v, "cutoff", 30.0f);
            if (!(l.spot_cutoff >= 0.0f && l.spot_cutoff <= 90.0f))
                v["cutoff"].fail("must be 0..90 degrees");
            l.spot_exponent = scene_json::number_or(v, "exponent", 0.0f);
            if (!(l.spot_exponent >= 0.0f && l.spot_exponent <= 128.0f))
                v["exponent"].fail("must be 0..128");
        } else {
            v.expect_object(keys::kPointLight);
            l.type = LightType::Point;
        }
        l.position = v["position"].vec3();
        if (const auto a = v.find("attenuation")) {
            l.attenuation = a->vec3();
            const glm::vec3 c = l.attenuation;
            if (!(c.x >= 0 && c.y >= 0 && c.z >= 0 && c.x + c.y + c.z > 0))
                a->fail("expected [c1, c2, c3], each >= 0 and not all 0");
        }
    } else if (type.string() == "directional") {
        v.expect_object(keys::kDirectionalLight);
        l.type = LightType::Directional;
        read_direction();
    } else {
        type.fail(
            fmt::format("unknown light type {} (expected ambient, point, spot or "
                        "directional)",
                        scene_json::quote(type.string())));
    }
    l.colour = v["colour"].intensity();
    l.specular = v.has("specular") ? v["specular"].intensity() : l.colour;
    l.ambient = v.has("ambient") ? v["ambient"].intensity() : glm::vec3(0.0f);
    if (const auto shadow = v.find("shadow")) l.shadow = read_shadow(*shadow, l.type);
    return l;
}

}  // namespace tessera

// Scene input, a light's shadow map: a JSON "shadow" object -> LightShadow (docs/shadows.md).
#include "scene/shadow_read.h"

#include "scene/scene_keys.h"

namespace tessera {

LightShadow read_shadow(const scene_json::Value& v, LightType type) {
    v.expect_object(scene_keys::kShadow);
    LightShadow s;
    s.size = scene_json::integer_or(v, "size", kShadowMinSize, kShadowMaxSize, s.size);
    if (const auto b = v.find("bias")) {
        s.bias = b->number();
        if (!(*s.bias >= 0.0f)) b->fail("must be >= 0");
    }
    s.slope_bias = scene_json::number_or(v, "slope_bias", s.slope_bias);
    if (!(s.slope_bias >= 0.0f)) v["slope_bias"].fail("must be >= 0");
    if (const auto f = v.find("pcf")) {
        const std::string& name = f->is_string() ? f->string() : std::string();
        if (name == "1")
            s.pcf = 1;
        else if (name == "2x2")
            s.pcf = 2;
        else if (name == "3x3")
            s.pcf = 3;
        else if (name == "5x5")
            s.pcf = 5;
        else
            f->fail("expected \"1\", \"2x2\", \"3x3\" or \"5x5\"");
    }
    if (const auto b = v.find("bounds")) {
        if (type != LightType::Directional) b->fail("only a directional light's map has bounds");
        if (b->array_size() != 2) b->fail("expected [[min x, y, z], [max x, y, z]]");
        s.bounds = ShadowBounds{b->at(0).vec3(), b->at(1).vec3()};
        if (!glm::all(glm::lessThan(s.bounds->min, s.bounds->max)))
            b->fail("min must be below max on every axis");
    }
    if (const auto n = v.find("near")) {
        if (type == LightType::Directional) n->fail("a directional light's map has no near plane");
        s.near = n->number();
        if (!(*s.near > 0.0f)) n->fail("must be > 0");
    }
    return s;
}

}  // namespace tessera

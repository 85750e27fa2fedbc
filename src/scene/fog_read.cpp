// Scene input, fog: a JSON fog object -> Fog (docs/scene-format.md, fog).
#include "scene/fog_read.h"

#include <fmt/format.h>

#include "scene/scene_keys.h"
#include "scene/unit_vector.h"

namespace tessera {

Fog read_fog(const scene_json::Value& v) {
    v.expect_object(scene_keys::kFog);
    Fog f;
    scene_json::enum_or(v, "mode", parse_fog_mode, f.mode, "linear, exp, exp2, height or layer");
    scene_json::enum_or(v, "coordinate", parse_fog_coordinate, f.coordinate, "depth or distance");
    f.start = scene_json::number_or(v, "start", f.start);
    f.end = scene_json::number_or(v, "end", f.end);
    f.density = scene_json::number_or(v, "density", f.density);
    if (!(f.density >= 0.0f))
        v["density"].fail(fmt::format("must be 0 or more, got {}", f.density));
    // GL divides by end - start; tessera refuses the division by zero it would make.
    if (f.mode == FogMode::Linear && !(f.end - f.start != 0.0f))
        (v.has("end") ? v["end"] : v)
            .fail(fmt::format("linear fog's end ({}) must differ from its start ({})", f.end,
                              f.start));
    if (const auto c = v.find("colour")) f.colour = c->rgb();
    f.height = scene_json::number_or(v, "height", f.height);
    f.scale_height = scene_json::number_or(v, "scale_height", f.scale_height);
    if (!(f.scale_height > 0.0f))
        v["scale_height"].fail(fmt::format("must be more than 0, got {}", f.scale_height));
    if (const auto u = v.find("up")) {
        f.up = u->vec3();
        if (is_zero(f.up)) u->fail("must not be zero");
    }
    return f;
}

}  // namespace tessera

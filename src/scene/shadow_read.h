// Scene input, a light's shadow map (docs/scene-format.md, lights; docs/shadows.md): the JSON
// "shadow" object of a point, spot or directional light -> LightShadow. Called by light_read.cpp.
#pragma once

#include "scene/json_read.h"
#include "tessera/scene.h"

namespace tessera {

// Throws tessera::Error naming the file and key for an unknown key, a size outside 16..8192, a
// filter other than "1", "2x2", "3x3" or "5x5", a negative bias, a bounds box that is not
// [min, max] with min < max, bounds on a light that is not directional or a near plane on one
// that is.
LightShadow read_shadow(const scene_json::Value& v, LightType type);

}  // namespace tessera

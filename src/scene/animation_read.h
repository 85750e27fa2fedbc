// Scene files: the "animation" key (include/tessera/animation.h), checked like every other key.
#pragma once

#include "scene/json_read.h"
#include "tessera/animation.h"

namespace tessera {

Animation read_animation(const scene_json::Value& v);

}  // namespace tessera

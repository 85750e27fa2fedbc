// Scene files: the "animation" key (include/tessera/animation.h), checked like every other key.
#pragma once

#include "scene/json_read.h"
#include "tessera/animation.h"

namespace tessera {

Animation read_animation(const scene_json::Value& v);

// The first of the animation's object tracks that moves no object of `scene` ("" if none).
std::string unmatched_track(const Scene& scene, const Animation& animation);

}  // namespace tessera

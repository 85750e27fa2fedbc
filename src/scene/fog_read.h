// Scene input, fog (docs/scene-format.md, fog): the JSON "fog" object -> the scene's Fog
// (OpenGL's glFog state). Called by scene_loader.cpp.
#pragma once

#include "scene/json_read.h"
#include "tessera/fog.h"

namespace tessera {

// Throws tessera::Error naming the file and JSON path for an unknown key or name, a negative
// density, or a linear fog whose end equals its start.
Fog read_fog(const scene_json::Value& v);

}  // namespace tessera

// Scene input, lights (docs/scene-format.md, lights): one JSON light object -> a Light of the
// retained scene (equation 3.1's point and directional lights, the ambient term, OpenGL's spot
// lights). Called by scene_loader.cpp for each entry of "lights".
#pragma once

#include "scene/json_read.h"
#include "tessera/scene.h"

namespace tessera {

// Throws tessera::Error naming the file and JSON path for an unknown type or key, a missing key,
// a zero direction, an attenuation that is not >= 0 and nonzero, or a spot light's cutoff or
// exponent out of GL's range.
Light read_light(const scene_json::Value& v);

}  // namespace tessera

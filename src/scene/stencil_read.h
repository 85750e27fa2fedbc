// Scene input, the stencil buffer and passes (docs/scene-format.md, materials' "stencil" and
// "passes"): JSON objects -> Stencil and Pass (tessera/stencil.h). Called by scene_loader.cpp.
#pragma once

#include "scene/json_read.h"
#include "tessera/scene.h"

namespace tessera {

// Throws tessera::Error naming the file and JSON path for an unknown key or name, or a
// reference or mask outside 0..255.
Stencil read_stencil(const scene_json::Value& v);

// The same for one entry of "passes"; object names are checked against the scene by validate().
Pass read_pass(const scene_json::Value& v);

// A material's "line_stipple": factor 1..256, pattern 0..65535.
LineStipple read_line_stipple(const scene_json::Value& v);

}  // namespace tessera

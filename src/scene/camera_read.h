// Scene input, the camera (docs/scene-format.md, camera): the scene file's "camera", in section
// 3.4's VRC form or the look-at form, -> the retained scene's Camera. Called by scene_loader.cpp.
#pragma once

#include "scene/json_read.h"
#include "tessera/scene.h"

namespace tessera {

// The camera of the scene object `root` for a viewport of width / height `aspect`; the default
// look-at camera when it has none. Throws tessera::Error naming the file and JSON path for an
// unknown key, a mix of the two forms, a zero or parallel direction, planes in the wrong order
// or too close for single precision, or a field of view outside (0, 180).
Camera read_camera(const scene_json::Value& root, float aspect);

}  // namespace tessera

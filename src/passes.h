// Display traversal with passes (thesis section 1.5, OpenGL multi-pass): a scene with passes ->
// the scene as drawn, one object per (pass, object it names) in pass order with the pass's
// transformation applied after the object's own, and one material per (pass, material) so that
// each primitive carries its pass's state to the depth check. Only this file, frame_params.cpp
// and pipeline.cpp see the Scene.
#pragma once

#include <vector>

#include "tessera/scene.h"

namespace tessera {

// The drawn scene of a scene with passes or rectangles (rect_overlay.h, after every pass);
// `material_pass[i]` is the pass of its material i.
Scene expand_passes(const Scene& scene, std::vector<int>& material_pass);

}  // namespace tessera

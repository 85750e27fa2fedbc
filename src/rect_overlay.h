// Rectangles (Tayra's rectangle traversal, thesis section 1.13.3) overlaid on the image: each
// screen rectangle -> an object of two triangles placed in the world so that the camera puts its
// corners back on the rectangle's pixels, unlit (its colour as emission), with a pass of its own
// after the scene's: depth-tested at its depth, or on top (depth test always, no depth write).
#pragma once

#include "tessera/scene.h"

namespace tessera {

// Appends `scene.rects` to `drawn` (the scene as drawn, passes.h): their materials (after
// drawn's, pass index in `material_pass`), objects and passes, in order.
void add_rect_overlays(const Scene& scene, Scene& drawn, std::vector<int>& material_pass);

}  // namespace tessera

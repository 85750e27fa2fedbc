// Talisman's composited image layers (thesis section 1.2.1, docs/layers.md): objects assigned to
// named layers with a priority, each layer rendered by the chunked pipeline into its own image,
// the layers combined at output by priority (or by depth), each warped by a 2D affine transform;
// across frames a layer whose change is within an error of an affine warp of its last rendering
// is re-used warped instead of re-rendered.
#pragma once

#include <optional>
#include <string>

namespace tessera {

// A 2D affine map of pixel coordinates (x right, y down, (0, 0) the image's top-left corner, a
// pixel's centre at +0.5): x' = m[0] x + m[1] y + m[2], y' = m[3] x + m[4] y + m[5]. A layer's
// warp maps the layer's image onto the output.
struct Affine2 {
    double m[6] = {1.0, 0.0, 0.0, 0.0, 1.0, 0.0};
    bool identity() const {
        return m[0] == 1.0 && m[1] == 0.0 && m[2] == 0.0 && m[3] == 0.0 && m[4] == 1.0 &&
               m[5] == 0.0;
    }
};

// When a layer is rendered again across frames: Auto, when its content's change is past the
// error threshold of an affine warp (and the budget lets it); Always, every frame.
enum class LayerUpdate { Auto, Always };

struct Layer {
    std::string name;
    int priority = 0;    // higher in front; the lowest-priority layer carries the background
    bool depth = false;  // composited by depth with the neighbouring depth layers (docs/layers.md)
    Affine2 warp;        // layer image -> output, applied by the compositor
    LayerUpdate update = LayerUpdate::Auto;
    std::optional<float> threshold;  // pixels; none: LayerReuse::threshold
};

// Re-use of layers across the frames one Renderer renders in turn (docs/layers.md).
struct LayerReuse {
    bool enabled = false;
    float threshold = 0.5f;  // pixels: the largest warp error of a bounding-box corner accepted
    int budget = 0;          // layers rendered again at most per frame past the first; 0: no limit
    // Pixels rendered beyond each edge of the frame in every layer (the camera's window widened
    // to match), so that a warp moving a layer brings in what was just off screen; 0: none.
    int margin = 0;
};

}  // namespace tessera

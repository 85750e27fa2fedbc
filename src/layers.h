// Image layers (thesis section 1.2.1, docs/layers.md), orchestrated: for each layer, the reuse
// test decides whether it is rendered again by the chunked pipeline or its last rendering is
// re-used warped; then the compositor combines the layers into the frame.
#pragma once

#include <memory>
#include <vector>

#include <glm/glm.hpp>

#include "pipeline.h"
#include "tessera/renderer.h"
#include "tessera/scene.h"
#include "tessera/stats.h"

namespace tessera {

// What a Renderer keeps of each layer between frames: its last rendering and its bounding
// points then. Reset when the scene's layers change (names, count, size of the frame).
struct LayerMemory {
    struct Kept {
        FrameBuffer image;
        std::vector<glm::dvec2> points;  // bounding points when `image` was rendered
        bool valid = false;
    };
    std::vector<Kept> kept;
    std::vector<std::string> names;
    int width = 0, height = 0, margin = 0;
    void reset() { kept.clear(), names.clear(); }
};

inline constexpr int kMaxLayerMargin = 4096;  // pixels: past it a layer is mostly margin

// Throws tessera::Error naming `where` for layers the compositor cannot take.
void validate_layers(const Scene& scene, const RenderOutputs& outputs, const std::string& where);

// Renders `scene`'s layers (re-using those the reuse test lets it), composites them into `fb`.
Stats render_layers(const Scene& scene, FrameMemory& memory, LayerMemory& layers, FrameBuffer& fb);

}  // namespace tessera

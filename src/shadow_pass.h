// The shadow pass (thesis section 1.2.4, Talisman's multi-pass rendering): before a frame, the
// scene's shadow casters drawn depth-only from each shadowing light, by this same pipeline
// (binning, the chunked depth check; no colour written, nothing shaded), into depth maps the
// frame owns (raster/shadow_map.h), through the views of shadow_views.h. Of the shadow code only
// these two files see the Scene.
#pragma once

#include "pipeline.h"
#include "raster/shadow_map.h"

namespace tessera {

// What the shadow pass keeps from frame to frame: its own frame memory, its depth-only image
// (depths alone, no colour) and the maps.
struct ShadowPass {
    FrameMemoryPtr memory;
    FrameBuffer image;
    ShadowMaps maps;
    tbb::enumerable_thread_specific<ShadowCounters> counters;
};

// Whether any light of the scene casts shadows.
bool has_shadows(const Scene& scene);

// Renders the maps of the scene's shadowing lights, in the order of its lights, into
// pass.maps; books the pass's work and time in `total` (its shadow_* figures).
void render_shadow_maps(const Scene& scene, ShadowPass& pass, Stats& total);

// The shadow pass's work in the shading stage, summed over the workers, into `total`; resets
// the counters for the next frame.
void add_shadow_lookups(ShadowPass& pass, Stats& total);

}  // namespace tessera

// The shadow pass's views (docs/shadows.md): which objects cast shadows, the box they fill, and
// each shadowing light's map fitted to it: an orthographic view along a directional light, a
// perspective one down a spot's cone, six 90-degree views about a point light. The cameras are
// the pass's (it renders through them); the raster half keeps only their matrices.
#pragma once

#include <vector>

#include "raster/shadow_map.h"
#include "tessera/scene.h"

namespace tessera {

// A light's map (depths empty) and the camera of each of its faces, in the faces' order.
struct ShadowViews {
    ShadowMap map;
    std::vector<Camera> cameras;
};

// Whether an object is drawn into the maps: opaque triangles (transparent objects cast none).
bool shadow_casts(const Scene& scene, const Object& o);
// The world-space box of the scene's shadow casters (shadow_casts), for fitting maps.
ShadowBounds shadow_caster_bounds(const Scene& scene);
// The maps' views for a light, fitted to `casters` as LightShadow says.
ShadowViews shadow_views(const Light& light, const ShadowBounds& casters);

}  // namespace tessera

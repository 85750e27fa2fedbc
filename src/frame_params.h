// The per-frame values the stages read, built once per frame from the Scene: the lights ready for
// lighting, each material in the form the stages use, and the rasterization half's parameters.
// Only this file and pipeline.cpp see the Scene; the stages see what is built here.
#pragma once

#include <vector>

#include "geometry/viewing.h"
#include "lighting/light_model.h"
#include "raster/framebuffer.h"
#include "raster/raster_params.h"
#include "tessera/scene.h"

namespace tessera {

// A point or directional light as lighting uses it (directions normalized).
LightSource light_source(const Light& l);

// Ambient lights summed into Ia, directional lights' directions normalized, the eye for the
// view vector, the profile's lighting equation.
LightingEnvironment lighting_environment(const Scene& scene);

// The material as the lighting equations see it (field for field).
LightingMaterial lighting_material(const Material& m);

// Every material of the scene in raster form, into `out` (index for index); material i is drawn
// in pass material_pass[i] (passes.h), whose state its DrawState takes.
void raster_materials(const Scene& scene, const std::vector<int>& material_pass,
                      std::vector<RasterMaterial>& out);

// Whether the frame's depth check needs the stencil stage: a material with a stencil test or a
// line stipple, or passes.
bool needs_stencil_stage(const Scene& scene);

// The raster half's parameters; `shading` is left for the caller, who owns the per-primitive
// lighting arrays it points into.
RasterParams raster_params(const Scene& scene);

// How the outputs turn window depth into eye depth for `scene`'s camera (`view` its transform);
// the images and primitives are left for the caller.
OutputTarget output_view(const Scene& scene, const ViewTransform& view);

// The fog in raster form: its window-to-eye map from `view` (output_view's), and for ground fog
// on to the world by the camera's orientation undone.
FogParams fog_params(const Fog& fog, const OutputTarget& view, const Camera& camera);

}  // namespace tessera

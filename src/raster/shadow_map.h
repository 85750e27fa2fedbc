// Shadow maps (thesis section 1.2.4, Williams 1978): a shadowing light's depth maps, made by the
// shadow pass (shadow_pass.h) from the same chunked pipeline, and the shading stage's question of
// them: what fraction of a lit point the light reaches, by percentage-closer filtering (Reeves,
// Salesin and Cook 1987) of depth comparisons. Called from the lighting equation
// (lighting/light_model.cpp) at pixels and fragments (docs/shadows.md).
#pragma once

#include <cstdint>
#include <vector>

#include <tbb/enumerable_thread_specific.h>
#include <glm/glm.hpp>

#include "tessera/shadow.h"

namespace tessera {

enum class ShadowProjection { Orthographic, Perspective, Cube };

// One depth map: the light's view (the pipeline's own world -> clip matrix) and the window
// depths the pipeline's depth check left, row 0 at the top as in FrameBuffer.
struct ShadowFace {
    glm::mat4 world_to_clip{1.0f};
    std::vector<float> depth;  // size * size, in [0, 1], 1 where nothing was drawn
};

struct ShadowMap {
    ShadowProjection projection = ShadowProjection::Orthographic;
    int size = 0;                          // texels a side of each face
    int pcf = 2;                           // LightShadow::pcf
    float bias = 0.0f, slope_bias = 0.0f;  // world units; LightShadow's, the default resolved
    glm::vec3 position{0.0f};              // perspective and cube: the light
    glm::vec3 axis{0.0f};                  // perspective: the unit direction the map looks along
    // A texel's world size: orthographic, everywhere; perspective and cube, at unit distance
    // along the face's axis (times the distance elsewhere).
    float texel = 0.0f;
    std::vector<ShadowFace> faces;  // 1, or a cube's 6: +x, -x, +y, -y, +z, -z
};

// The shadow pass's work in the shading stage, per worker (only with Options::counters).
struct ShadowCounters {
    std::uint64_t lookups = 0;      // lit fractions asked for
    std::uint64_t texel_reads = 0;  // depth texels compared
};

// A frame's maps, indexed by LightSource::shadow.
struct ShadowMaps {
    std::vector<ShadowMap> maps;
    tbb::enumerable_thread_specific<ShadowCounters>* counters = nullptr;  // none: not counted
};

// The cube face a direction from the light falls in: the axis of its largest component.
int cube_face(const glm::vec3& d);

// The percentage-closer filtered fraction of comparisons z <= stored at window position (x, y)
// (pixels, texel centres at half-integers) of a size x size map: pcf 1 the nearest texel, else
// the mean of (pcf-1)^2 bilinear taps one texel apart, a tent-weighted pcf x pcf block, each of
// its texels read once. Texels past the edge are the edge's. Adds the texels read to `reads`.
float pcf_fraction(const std::vector<float>& depth, int size, int pcf, float x, float y, float z,
                   std::uint64_t& reads);

// The fraction of light `map` reaching world point p with unit normal n (zero: unknown), l the
// unit direction from p to the light: 1 outside the map's view.
float shadow_lit_fraction(const ShadowMaps& maps, int map, const glm::vec3& p, const glm::vec3& n,
                          const glm::vec3& l);

}  // namespace tessera

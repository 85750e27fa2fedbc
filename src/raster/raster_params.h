// The rasterization half's parameters for one frame: one small value built once per frame from
// the scene (frame_params.cpp) and read by every chunk, so that no raster stage sees the Scene.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "raster/bin.h"
#include "raster/coverage.h"
#include "raster/fog.h"
#include "raster/pixel_lighting.h"
#include "tessera/operation_counts.h"
#include "tessera/options.h"

namespace tessera {

struct OutputTarget;
namespace golden {
struct VectorRecorder;
}

struct RasterParams {
    ChunkGrid grid;
    DepthFunc depth_func = DepthFunc::Less;
    // Scissor mode does not clip against the back plane (clip.h): depths outside [0,1] are
    // discarded per pixel instead.
    bool depth_clip = false;
    // The anti-aliasing mode's samples; one at the pixel centre when it is off.
    const SamplePattern* pattern = nullptr;
    glm::vec4 background{0.0f, 0.0f, 0.0f, 1.0f};
    bool any_texture = false;  // some material is textured: else the texture stages are skipped
    // A depth-only frame (pipeline.h, FrameKind): each chunk's depth check and its depths
    // written, nothing else; the frame target has no colour.
    bool depth_only = false;
    int fragment_capacity = 0;  // fragments a chunk's pool holds (limits.h)
    ShadingContext shading;     // materials, per-pixel lighting, fog (pointing into `fog`)
    std::optional<FogParams> fog;
    // Some material has a stencil test or the frame has passes: the depth check goes through
    // the stencil stage (raster/stencil.h), per sample, with each material's DrawState; a pass
    // whose flag is set here clears the chunk's depth before it draws.
    bool stencil = false;
    std::vector<std::uint8_t> pass_clears_depth;
    // Beside the primitives when some material stipples its lines (else empty).
    std::span<const LineStippleStart> stipple_starts;
    const OutputTarget* outputs = nullptr;  // depth, IDs, normals: only when asked for
    bool count_work = false;                // Options::counters: the model's trip counts
    // With counters: each chunk's figures, its texture lines and reads (by chunk index), the
    // frame's per-pixel figures, and the model's texture cache (Options::cache_size,
    // cache_line, cache_ways).
    ChunkFigures* figures = nullptr;
    std::vector<std::uint64_t>* chunk_lines = nullptr;
    std::vector<std::uint64_t>* chunk_reads = nullptr;  // texel reads as cache lines
    PixelFigures* pixels = nullptr;                     // the frame's per-pixel figures
    int cache_size = 0, cache_line = 0, cache_ways = 0;
    // Options::arithmetic fixed: every chunk runs the golden model (golden/fixed_chunk.h), which
    // records its stages' test vectors into `vectors` when set (tessera vectors).
    bool fixed = false;
    golden::VectorRecorder* vectors = nullptr;

    bool antialiased() const { return pattern->count > 1; }
};

}  // namespace tessera

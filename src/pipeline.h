// The whole pipeline for one frame, in the thesis's order (figure 2.1): the geometry half per
// object, then setup and binning, then the rasterization half per chunk. The memory of a frame
// lives in FrameMemory and is reused by the next frame.
#pragma once

#include <memory>

#include "tessera/renderer.h"
#include "tessera/scene.h"
#include "tessera/stats.h"

namespace tessera {

struct FrameMemory;

struct FrameMemoryDeleter {
    void operator()(FrameMemory*) const;
};
using FrameMemoryPtr = std::unique_ptr<FrameMemory, FrameMemoryDeleter>;
FrameMemoryPtr make_frame_memory();

namespace golden {
struct VectorRecorder;
}

// What a frame draws: its colours (and the outputs asked for), or the depth check's window
// depths alone (the shadow pass's maps): nothing shaded, textured, fogged or blended, no colour
// written, FrameBuffer::rgba left empty. A depth-only frame is opaque, one sample a pixel, one
// pass, tessera's chunks in float arithmetic; render_frame refuses it otherwise.
enum class FrameKind { Colour, DepthOnly };

// Renders `scene` (already validated) into `fb`, with the outputs asked for; returns the frame's
// statistics. Under fixed arithmetic, `vectors` (when set) records the chunks it wants.
Stats render_frame(const Scene& scene, const RenderOutputs& outputs, FrameMemory& memory,
                   FrameBuffer& fb, golden::VectorRecorder* vectors = nullptr,
                   FrameKind kind = FrameKind::Colour);

}  // namespace tessera
